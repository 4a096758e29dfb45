#!/usr/bin/env python3
"""The paper's scenes: run them with kanegen, draw the figures, print the summary table.

    scenes.py [--kanegen PATH] [--out DIR] [--jobs N] [--docs-figures]
    scenes.py --update-references [--kanegen PATH]

Scenes: the space manipulator of the paper's Sec. V (models/space_manipulator.yaml: deployment,
spin-up, spin-up with deployment, each with and without geometric stiffening) and the Kane et al.
(1987) beam (models/kane_beam.yaml: spin-up to 4, 6, 10 rad/s, with and without stiffening).
Each run writes DIR/<model>.<scenario>.csv (or .partial.csv when it stopped); the figures are
DIR/*.png and the table DIR/summary.md. --docs-figures also copies the figures to docs/figures/.

--update-references regenerates tests/data/scenes/*.csv, the stored references of
tests/test_scenes.cpp: the first 3 s of every scene at tight tolerances with rkf78 (see there).
"""
import argparse
import concurrent.futures
import math
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import plot_run  # noqa: E402

SM = "models/space_manipulator.yaml"
KB = "models/kane_beam.yaml"

# (model, scenario, stiffening)
SCENES = [(SM, s + suffix, not suffix) for s in ("deployment", "spin_up", "spin_up_deploy")
          for suffix in ("", "_no_stiffening")]
SCENES += [(KB, "spin_up_%d%s" % (rate, suffix), not suffix) for rate in (6, 4, 10)
           for suffix in ("", "_no_stiffening")]

# Stored references for tests/test_scenes.cpp: same scenes, shortened; tight tolerances with a
# different (8th-order) integrator, so that the reference error is negligible next to the test
# run's (tests/test_scenes.cpp derives its tolerance from the step counts and tolerances of both).
REF_T_END = 3.0
REF_OUTPUT_DT = 0.1
REF_INTEGRATOR = "rkf78"
REF_RTOL = 1e-11
REF_ATOL = 1e-13

# Kane beam data (formulation note, section 4) for the quasi-static estimate.
KB_RHO_A, KB_L, KB_EI, KB_T = 1.2, 10.0, 1.4e4, 15.0


def stem(model, scenario):
    return "%s.%s" % (os.path.splitext(os.path.basename(model))[0], scenario)


def run_scene(kanegen, model, scenario, out_dir, extra=(), engine="generated"):
    csv = os.path.join(out_dir, stem(model, scenario) + ".csv")
    cmd = [kanegen, "simulate", os.path.join(ROOT, model), "--scenario", scenario, "--out", csv,
           "--quiet", "--engine", engine] + list(extra)
    t0 = time.time()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.time() - t0
    if p.returncode not in (0, 1):
        raise SystemExit("scenes.py: %s failed (exit %d):\n%s" % (" ".join(cmd), p.returncode, p.stdout))
    info = {"model": model, "scenario": scenario, "csv": csv, "wall": wall, "log": p.stdout,
            "completed": p.returncode == 0}
    m = re.search(r"energy balance error ([0-9.eE+-]+) J", p.stdout)
    info["energy_error"] = float(m.group(1)) if m else float("nan")
    m = re.search(r"steps (\d+)", p.stdout)
    info["steps"] = int(m.group(1)) if m else -1
    m = re.search(r", (generic|generated) engine,", p.stdout)
    info["engine"] = m.group(1) if m else "?"
    m = re.search(r"^stopped: (.*)$", p.stdout, re.M)
    info["stop"] = m.group(1) if m else ""
    m = re.search(r"at t = ([0-9.eE+-]+) s", p.stdout)
    info["t_reached"] = float(m.group(1)) if m else float("nan")
    return info


def peak(t, y):
    i = max(range(len(y)), key=lambda k: abs(y[k]))
    return abs(y[i]), t[i]


def summary_rows(infos, runs):
    rows = []
    for info in infos:
        r = runs[(info["model"], info["scenario"])]
        u2, u3 = r.columns["tip.u2"], r.columns["tip.u3"]
        p2, t2 = peak(r.t, u2)
        p3, t3 = peak(r.t, u3)
        status = "completed" if info["completed"] else "stopped at t = %.2f s" % r.t_stop
        rows.append([stem(info["model"], "").rstrip("."), info["scenario"].replace("_no_stiffening", ""),
                     "on" if info["stiffening"] else "off",
                     "%.4g (%.2f s)" % (p2, t2), "%.4g (%.2f s)" % (p3, t3),
                     "%.4g" % u2[-1], "%.4g" % u3[-1], "%.2e" % info["energy_error"],
                     "%.1f" % info["wall"], status, info["engine"]])
    return rows


HEADER = ["model", "scene", "stiffening", "peak |u2| m (t)", "peak |u3| m (t)", "final u2 m", "final u3 m",
          "energy balance error J", "wall s", "run", "engine"]


def table_text(rows):
    widths = [max(len(HEADER[i]), *(len(r[i]) for r in rows)) for i in range(len(HEADER))]
    line = lambda cells: "  ".join(c.ljust(w) for c, w in zip(cells, widths))  # noqa: E731
    return "\n".join([line(HEADER), line(["-" * w for w in widths])] + [line(r) for r in rows])


def table_markdown(rows):
    out = ["| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


def quasi_static_kane(rate, t):
    """Quasi-static in-plane tip deflection of the Kane beam under the hub's angular acceleration:
    w_tip = 11 q_L L^4 / (120 EI), q_L = rho A L dOmega/dt (a linearly varying load; centrifugal
    effects neglected). An estimate, not a solution: negative because the beam lags the hub."""
    w = []
    for ti in t:
        alpha = (rate / KB_T) * (1 - math.cos(2 * math.pi * ti / KB_T)) if ti <= KB_T else 0.0
        w.append(-11 * KB_RHO_A * KB_L * alpha * KB_L ** 4 / (120 * KB_EI))
    return w


def figures(runs, out_dir):
    def pair(model, scenario):
        a = runs[(model, scenario)]
        b = runs[(model, scenario + "_no_stiffening")]
        a.label, b.label = "with geometric stiffening", "without geometric stiffening"
        return [a, b]

    made = []

    def draw(name, rs, cols, title, styles=None):
        path = os.path.join(out_dir, name)
        plot_run.plot_runs(rs, cols, title, path, styles=styles)
        made.append(path)

    draw("fig4_deployment.png", pair(SM, "deployment"), ["tip.u2", "tip.u3"],
         "Space manipulator, deployment (paper Fig. 4, eqs. 49-51): tip deflection")
    draw("fig6_spin_up_u2.png", pair(SM, "spin_up"), ["tip.u2"],
         "Space manipulator, spin-up to 6 rad/s (paper Fig. 6, eq. 52): tip u2")
    draw("fig7_spin_up_deploy_u2.png", pair(SM, "spin_up_deploy"), ["tip.u2"],
         "Space manipulator, spin-up with deployment (paper Fig. 7, eqs. 52-53): tip u2")
    draw("fig8_spin_up_deploy_u3.png", pair(SM, "spin_up_deploy"), ["tip.u3"],
         "Space manipulator, spin-up with deployment (paper Fig. 8, eqs. 52-53): tip u3")
    torques = ["force.joint1.r2", "force.joint2.r3", "force.joint3.r3"]
    for sc, what in (("deployment", "deployment"), ("spin_up", "spin-up"),
                     ("spin_up_deploy", "spin-up with deployment")):
        draw("torques_%s.png" % sc, pair(SM, sc), torques, "Space manipulator, %s: joint torques" % what)
    for rate in (6, 4, 10):
        rs = pair(KB, "spin_up_%d" % rate)
        est = plot_run.Run("", "quasi-static estimate 11 q_L L^4/(120 EI)",
                           {"t": rs[0].t, "tip.u2": quasi_static_kane(rate, rs[0].t)}, False)
        draw("kane_beam_%d.png" % rate, rs + [est], ["tip.u2"],
             "Kane beam, spin-up to %d rad/s: tip deflection u2 (plane of rotation)" % rate,
             styles=[{}, {}, {"linestyle": "--", "color": "gray"}])
        draw("kane_beam_%d_torque.png" % rate, rs, ["force.hub_joint.r3"],
             "Kane beam, spin-up to %d rad/s: hub torque" % rate)
    return made


def update_references(kanegen):
    ref_dir = os.path.join(ROOT, "tests", "data", "scenes")
    os.makedirs(ref_dir, exist_ok=True)
    tmp = os.path.join(ref_dir, ".tmp")
    os.makedirs(tmp, exist_ok=True)
    extra = ["--t-end", repr(REF_T_END), "--output-dt", repr(REF_OUTPUT_DT), "--integrator", REF_INTEGRATOR,
             "--rtol", repr(REF_RTOL), "--atol", repr(REF_ATOL)]
    for model, scenario, _ in SCENES:
        info = run_scene(kanegen, model, scenario, tmp, extra, engine="generic")
        if not info["completed"]:
            raise SystemExit("scenes.py: reference run %s stopped: %s" % (scenario, info["stop"]))
        r = plot_run.read_run(info["csv"])
        path = os.path.join(ref_dir, stem(model, scenario) + ".csv")
        with open(path, "w") as f:
            f.write("# reference of tests/test_scenes.cpp, written by scripts/scenes.py --update-references\n")
            f.write("# integrator %s rtol %r atol %r steps %d\n" % (REF_INTEGRATOR, REF_RTOL, REF_ATOL, info["steps"]))
            f.write("t,tip.u2,tip.u3\n")
            for t, u2, u3 in zip(r.t, r.columns["tip.u2"], r.columns["tip.u3"]):
                f.write("%r,%r,%r\n" % (t, u2, u3))
        os.remove(info["csv"])
        print("written: %s (%d rows, %d steps)" % (os.path.relpath(path, ROOT), len(r.t), info["steps"]))
    shutil.rmtree(tmp)
    return 0


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--kanegen", default=os.path.join(ROOT, "build", "release", "runtime", "kanegen"))
    p.add_argument("--out", default=os.path.join(ROOT, "out"))
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    p.add_argument("--engine", choices=["generic", "generated"], default="generated",
                   help="equations of motion: the code generated for each bundled model (default) or the generic engine")
    p.add_argument("--docs-figures", action="store_true", help="copy the figures to docs/figures/")
    p.add_argument("--update-references", action="store_true", help="rewrite tests/data/scenes/*.csv")
    a = p.parse_args(argv)
    if a.update_references:
        return update_references(a.kanegen)
    os.makedirs(a.out, exist_ok=True)
    t0 = time.time()
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        futures = [pool.submit(run_scene, a.kanegen, m, s, a.out, engine=a.engine) for m, s, _ in SCENES]
        infos = [f.result() for f in futures]
    for info, (_, _, stiff) in zip(infos, SCENES):
        info["stiffening"] = stiff
    runs = {(i["model"], i["scenario"]): plot_run.read_run(i["csv"]) for i in infos}
    rows = summary_rows(infos, runs)
    made = figures(runs, a.out)
    with open(os.path.join(a.out, "summary.md"), "w") as f:
        f.write(table_markdown(rows) + "\n")
    print(table_text(rows))
    for i in infos:
        if i["stop"]:
            print("%s %s stopped: %s" % (stem(i["model"], "").rstrip("."), i["scenario"], i["stop"]))
    print("figures: %s" % ", ".join(os.path.basename(x) for x in made))
    if a.docs_figures:
        dest = os.path.join(ROOT, "docs", "figures")
        os.makedirs(dest, exist_ok=True)
        for x in made:
            shutil.copy(x, dest)
    print("scenes: %d runs, %.1f s wall; results in %s" % (len(infos), time.time() - t0, a.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
