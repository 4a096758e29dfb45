#!/usr/bin/env python3
"""Draw a kanegen work-precision study (matplotlib, Agg backend, PNG output).

Command line (what `kanegen study` runs):
    plot_study.py DIR/study.csv [--title T] [--time wall|cpu] -o DIR/study.png
    plot_study.py DIR/discretisation.csv [--title T] -o DIR/discretisation.png

study.csv: maximum tip error against wall time, log-log, one line per integrator (rk4: one point per
step size); runs that stopped are listed in the legend; the difference between the two reference
solutions is drawn as a horizontal line (errors below it are not resolved).
discretisation.csv: maximum tip error against wall time, one point per discretisation, labelled.
Exit status 2 for a file that is not such a CSV.
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(text):
    try:
        return float(text) if text != "" else math.nan
    except ValueError:
        return math.nan


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def plot_study(rows, title, out, time_column="wall_s"):
    fig, ax = plt.subplots(figsize=(7.0, 4.8))
    refs = [r for r in rows if r["role"] == "reference"]
    study = [r for r in rows if r["role"] == "study"]
    methods = []
    for r in study:
        if r["integrator"] not in methods:
            methods.append(r["integrator"])
    markers = "osD^vP*X"
    for i, m in enumerate(methods):
        pts = [(number(r[time_column]), number(r["max_error_m"]), r) for r in study if r["integrator"] == m]
        ok = [(w, e, r) for w, e, r in pts if r["status"] == "completed" and e > 0 and w > 0]
        stopped = len(pts) - len(ok)
        label = m + (f" ({stopped} stopped)" if stopped else "")
        if ok:
            ax.loglog([p[0] for p in ok], [p[1] for p in ok], marker=markers[i % len(markers)], label=label)
            for w, e, r in ok:
                tag = f"{float(r['rtol']):.0e}" if r["rtol"] else f"h={float(r['step_s']):.1e}"
                ax.annotate(tag, (w, e), fontsize=6, alpha=0.7, xytext=(3, 3), textcoords="offset points")
        else:
            ax.plot([], [], marker=markers[i % len(markers)], linestyle="none", label=label)
    if refs:
        diff = number(refs[0]["max_error_m"])
        if diff > 0:
            ax.axhline(diff, color="grey", linestyle=":", linewidth=1,
                       label=f"reference accuracy ({refs[0]['integrator']} vs {refs[1]['integrator']})")
    ax.set_xlabel("wall time per run, s (best of repeats)" if time_column == "wall_s" else
                  "CPU time per run, s (of the fastest repeat)")
    ax.set_ylabel("max tip deflection error, m")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(title or "work-precision", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=80)


def plot_discretisation(rows, title, out):
    fig, ax = plt.subplots(figsize=(7.0, 4.8))
    study = [r for r in rows if r["role"] == "study" and r["status"] == "completed"]
    for group, marker in (("elements", "o"), ("bending", "s")):
        pts = [(number(r["wall_s"]), number(r["max_error_m"]), r["label"]) for r in study if r["label"].startswith(group)]
        pts = [p for p in pts if p[0] > 0 and p[1] > 0]
        if not pts:
            continue
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], marker=marker, linestyle="none",
                  label="varying " + ("elements" if group == "elements" else "bending modes per family"))
        for w, e, lab in pts:
            ax.annotate(lab, (w, e), fontsize=6, xytext=(3, 3), textcoords="offset points")
    ax.set_xlabel("wall time per run, s")
    ax.set_ylabel("max tip deflection error against the fine model, m")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    ref = [r for r in rows if r["role"] == "reference"]
    sub = f" (reference: {ref[0]['label'].replace('fine: ', '')})" if ref else ""
    ax.set_title((title or "discretisation") + sub, fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=80)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("csv")
    p.add_argument("--title", default="")
    p.add_argument("-o", "--out", required=True)
    p.add_argument("--time", choices=("wall", "cpu"), default="wall",
                   help="x axis: wall time (default) or CPU time (cpu_s column; steadier on a loaded machine)")
    a = p.parse_args(argv)
    try:
        rows = read_rows(a.csv)
    except OSError as e:
        print(f"error: {a.csv}: {e.strerror}", file=sys.stderr)
        return 2
    if not rows:
        print(f"error: {a.csv}: no rows; expected a study.csv or discretisation.csv", file=sys.stderr)
        return 2
    cols = set(rows[0].keys())
    if {"role", "integrator", "wall_s", "max_error_m", "status"} <= cols and "label" not in cols:
        if a.time == "cpu" and "cpu_s" not in cols:
            print(f"error: {a.csv}: no cpu_s column for --time cpu", file=sys.stderr)
            return 2
        plot_study(rows, a.title, a.out, "cpu_s" if a.time == "cpu" else "wall_s")
    elif {"role", "label", "wall_s", "max_error_m", "status"} <= cols:
        plot_discretisation(rows, a.title, a.out)
    else:
        print(f"error: {a.csv}: unknown columns; expected a study.csv or discretisation.csv", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
