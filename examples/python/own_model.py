#!/usr/bin/env python3
"""Your own model's generated solver from Python: kanegen.build(), then both engines compared.

    python3 examples/python/own_model.py [MODEL.yaml] [--scenario NAME] [--t-end T]

Without MODEL.yaml it writes a model that is not bundled (a two-segment beam on a spinning hub,
below) into the current directory. build() generates and compiles the model's code once (tens of
seconds) and caches it by the file's content hash in ~/.cache/kanegen (or $XDG_CACHE_HOME/kanegen):
run the script twice and the second build() returns at once.
"""
import argparse
import os
import time

import numpy as np

import kanegen

MY_MODEL = """\
name: my_rotor
gravity: [0, 0, 0]
bodies:
  - {name: hub, type: rigid, mass: 50.0, inertia: [2.0, 2.0, 4.0]}
  - name: blade
    type: beam
    segments:
      - {length: 2.0, E: 7.0e10, G: 2.6e10, rho: 2700, A: 6.0e-4, I2: 8.0e-9, I3: 2.0e-8, J: 2.0e-8, elements: 4}
      - {length: 2.0, E: 7.0e10, G: 2.6e10, rho: 2700, A: 3.0e-4, I2: 2.0e-9, I3: 6.0e-9, J: 6.0e-9, elements: 4}
    modes: {axial: 1, torsion: 1, bending_12: 3, bending_13: 3}
joints:
  - {name: spin, parent: ground, child: hub, at: [0, 0, 0], r3: {mode: prescribed, profile: spin}}
  - {name: root, parent: hub, child: blade, at: [0.3, 0, 0]}
profiles:
  spin: {type: spin_up, rate: 3.0, duration: 5.0}
sensors:
  - {name: tip, type: deflection, body: blade}
scenarios:
  spin_up: {t_end: 8.0, output_dt: 0.01, rtol: 1.0e-8, atol: 1.0e-10}
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("model", nargs="?", help="model file (default: write my_rotor.yaml here)")
    ap.add_argument("--scenario", default=None, help="default: the file's first scenario")
    ap.add_argument("--t-end", type=float, default=None)
    a = ap.parse_args()
    path = a.model
    if path is None:
        path = "my_rotor.yaml"
        with open(path, "w") as fh:
            fh.write(MY_MODEL)

    model = kanegen.load(path)
    print(model)
    t0 = time.perf_counter()
    engine = kanegen.build(path)
    print(f"build: {time.perf_counter() - t0:.1f} s ({'from the cache' if engine.from_cache else 'compiled'}): "
          f"{engine.library}")

    # One evaluation with each engine at a state away from the initial one.
    q, y = model.initial_state()
    q = q + 1e-3
    y = y + 1e-2
    generic = model.eval(0.5, q, y, engine="generic")
    generated = model.eval(0.5, q, y, engine=engine)
    db = np.abs(generic.b - generated.b).max() / np.abs(generic.b).max()
    df = np.abs(generic.f - generated.f).max() / np.abs(generic.f).max()
    print(f"b, f: generated vs generic relative difference {db:.2e}, {df:.2e}")

    scenario = a.scenario or (model.scenarios[0] if model.scenarios else None)
    runs = {}
    for name, e in [("generic", "generic"), ("generated", engine)]:
        run = model.simulate(scenario=scenario, t_end=a.t_end, engine=e)
        s = run.summary
        print(f"{name:>9}: {s['status']} at t = {s['t_reached']:.4g} s, {s['steps']} steps, "
              f"{s['evaluations']} evaluations, {s['wall_seconds']:.3f} s, energy error {s['energy_error']:.2e} J")
        runs[name] = run
    sensors = [c for c in runs["generic"].columns if c.startswith("tip.")]
    if sensors and len(runs["generic"]) == len(runs["generated"]):
        d = max(np.abs(runs["generic"][c] - runs["generated"][c]).max() for c in sensors)
        scale = max(np.abs(runs["generic"][c]).max() for c in sensors)
        print(f"tip deflection, generated vs generic run: largest difference {d:.3e} m (relative {d / scale:.2e})")
        print(f"speed-up of the generated engine: "
              f"{runs['generic'].summary['wall_seconds'] / runs['generated'].summary['wall_seconds']:.1f}x")


if __name__ == "__main__":
    main()
