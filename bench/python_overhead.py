#!/usr/bin/env python3
"""Overhead of the Python module against the C++ library it binds.

    KANEGEN_BUILD_DIR=build/release python3 bench/python_overhead.py [--calls 20000] [--t-end 30]

1. One Model.eval() call from Python (argument conversion, the evaluation, copies of b and f into new
   numpy arrays) against the same evaluator's evaluate() timed in a C++ loop (Model._time_eval), per
   model and engine.
2. Model.simulate() of the Kane beam scene (spin_up_6) against `kanegen simulate` of the same build:
   the Python call's wall time against the C++ integration time it reports (summary wall_seconds) and
   against the CLI's. The difference is the rows' copy into numpy and the output-time GIL checks.
Without KANEGEN_BUILD_DIR the installed module is used and the CLI part needs --cli.
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
build = os.environ.get("KANEGEN_BUILD_DIR")
if build:
    sys.path.insert(0, os.path.join(os.path.abspath(build), "python"))

import numpy as np  # noqa: E402

import kanegen  # noqa: E402


def best_of(f, repeats):
    return min(f() for _ in range(repeats))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--calls", type=int, default=20000)
    ap.add_argument("--t-end", type=float, default=30.0)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--cli", default=os.path.join(build, "runtime", "kanegen") if build else None)
    a = ap.parse_args()
    print(f"kanegen {kanegen.__version__} from {os.path.dirname(kanegen.__file__)}")
    print("1. one evaluation of b, f: Python Model.eval() against the C++ evaluate() call (best of "
          f"{a.repeats} x {a.calls} calls)")
    print(f"   {'model':<18} {'engine':<10} {'C++ us':>9} {'Python us':>10} {'overhead us':>12} {'ratio':>7}")
    for name in ["kane_beam", "two_segment_beam", "space_manipulator"]:
        m = kanegen.load(os.path.join(ROOT, "models", name + ".yaml"))
        q, y = m.initial_state()
        q = q + 1e-3
        y = y + 1e-2
        for engine in ["generic", "generated"]:
            cpp = best_of(lambda: m._m._time_eval(0.5, q, y, engine, a.calls), a.repeats)

            def py_loop():
                t0 = time.perf_counter()
                for _ in range(a.calls):
                    m.eval(0.5, q, y, engine=engine)
                return (time.perf_counter() - t0) / a.calls

            py = best_of(py_loop, a.repeats)
            print(f"   {name:<18} {engine:<10} {cpp * 1e6:9.3f} {py * 1e6:10.3f} {(py - cpp) * 1e6:12.3f} "
                  f"{py / cpp:7.2f}")

    print(f"2. Kane beam spin_up_6, t_end {a.t_end} s: Python Model.simulate() against C++ (best of {a.repeats})")
    path = os.path.join(ROOT, "models", "kane_beam.yaml")
    m = kanegen.load(path)
    for engine in ["generated", "generic"]:
        results = []
        for _ in range(a.repeats):
            t0 = time.perf_counter()
            run = m.simulate(scenario="spin_up_6", t_end=a.t_end, engine=engine)
            results.append((time.perf_counter() - t0, run.summary["wall_seconds"], run.data.shape))
        py, inner, shape = min(results)
        line = (f"   {engine:<10} Python call {py:7.3f} s, C++ integration inside it {inner:7.3f} s "
                f"(ratio {py / inner:.3f}; rows x columns {shape[0]} x {shape[1]})")
        if a.cli:
            cli_times = []
            with tempfile.TemporaryDirectory() as d:
                for _ in range(a.repeats):
                    t0 = time.perf_counter()
                    subprocess.run([a.cli, "simulate", path, "--scenario", "spin_up_6", "--t-end", str(a.t_end),
                                    "--engine", engine, "--quiet", "--out", os.path.join(d, "run.csv")],
                                   check=True, capture_output=True)
                    cli_times.append(time.perf_counter() - t0)
            line += f"; kanegen simulate (process, CSV) {min(cli_times):7.3f} s (Python/CLI {py / min(cli_times):.3f})"
        print(line)


if __name__ == "__main__":
    main()
