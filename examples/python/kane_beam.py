#!/usr/bin/env python3
"""The Kane et al. (1987) beam spin-up, with and without geometric stiffening, from Python.

    python3 examples/python/kane_beam.py [--rate 6] [--t-end 30] [-o kane_beam_tip.png]

The hub spins up smoothly to `rate` rad/s over 15 s. With stiffening the tip's in-plane deflection
u2 stays bounded; without it, above the first bending frequency (3.80 rad/s), the beam has negative
effective stiffness and the deflection grows until the run stops at the small-deformation limit
(its summary says so). The figure shows tip.u2 of both runs.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")  # a file, no display needed
import matplotlib.pyplot as plt  # noqa: E402

import kanegen  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
MODEL = os.path.join(HERE, "..", "..", "models", "kane_beam.yaml")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rate", type=int, choices=[4, 6, 10], default=6, help="final spin rate, rad/s")
    ap.add_argument("--t-end", type=float, default=None, help="end time, s (default: the scenario's, 30 s)")
    ap.add_argument("--engine", default="generated", choices=["generic", "generated"])
    ap.add_argument("-o", "--out", default="kane_beam_tip.png")
    a = ap.parse_args()

    model = kanegen.load(MODEL)
    runs = {}
    for label, scenario in [("with stiffening", f"spin_up_{a.rate}"),
                            ("without stiffening", f"spin_up_{a.rate}_no_stiffening")]:
        run = model.simulate(scenario=scenario, t_end=a.t_end, engine=a.engine, progress=True)
        s = run.summary
        print(f"{label:>19}: {s['status']} at t = {s['t_reached']:.4g} s, {s['steps']} steps, "
              f"{s['evaluations']} evaluations, {s['wall_seconds']:.2f} s; max |tip.u2| = "
              f"{abs(run['tip.u2']).max():.4g} m" + (f"; stopped: {s['stop_reason']}" if not s["completed"] else ""))
        runs[label] = run

    fig, ax = plt.subplots(figsize=(7, 4))
    for label, run in runs.items():
        ax.plot(run.t, run["tip.u2"], label=label)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("tip deflection u2 (m)")
    ax.set_title(f"Kane beam, spin-up to {a.rate} rad/s ({a.engine} engine)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"written: {a.out}")


if __name__ == "__main__":
    main()
