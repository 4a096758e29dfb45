#!/usr/bin/env python3
"""Draw a Campbell diagram written by `kanegen campbell` (matplotlib, Agg backend, PNG output).

Command line (what `kanegen campbell` runs):
    plot_campbell.py DIR/campbell.csv [--title T] [--fmax F] -o DIR/campbell.png

One line per tracked mode (frequency Im(lambda) in rad/s against the spin rate), labelled at its
end; the per-revolution lines 1P, 2P, ... (omega = n Omega); the rates where a mode is unstable
(a real part above the linearisation's tolerance) marked with red crosses and shaded; rates
without a steady state marked on the axis.
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    header = ""
    rows = []
    with open(path, newline="") as f:
        lines = []
        for line in f:
            if line.startswith("#"):
                header = line[1:].strip()
            else:
                lines.append(line)
    for r in csv.DictReader(lines):
        rows.append(r)
    return header, rows


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("-o", "--out", required=True)
    ap.add_argument("--title", default="")
    ap.add_argument("--fmax", type=float, default=0.0, help="upper frequency limit, rad/s (default: the modes')")
    a = ap.parse_args(argv)
    header, rows = read(a.csv)
    modes = {}
    no_steady = []
    unstable_rates = set()
    for r in rows:
        rate = float(r["rate"])
        if r["steady"] != "1":
            no_steady.append(rate)
            continue
        k = int(r["mode"])
        m = modes.setdefault(k, {"label": r["label"], "rate": [], "f": [], "unstable": []})
        m["rate"].append(rate)
        m["f"].append(float(r["damped_frequency_rad_s"]))
        m["unstable"].append(r["unstable"] == "1")
        if r["unstable"] == "1":
            unstable_rates.add(rate)
    if not modes:
        print("plot_campbell.py: no steady state at any rate: nothing to draw", file=sys.stderr)
        return 1
    all_rates = sorted({x for m in modes.values() for x in m["rate"]} | set(no_steady))
    fmax = a.fmax or 1.08 * max(max((f for f in m["f"] if math.isfinite(f)), default=0.0) for m in modes.values())
    rmin, rmax = all_rates[0], all_rates[-1]
    fig, ax = plt.subplots(figsize=(8, 5.5))
    # Per-revolution lines nP up to the frequency range.
    # At most 8, and none whose label would sit in the first quarter of the rate axis (they crowd it).
    for n in range(1, 9):
        if rmax <= 0 or fmax / n < rmin + 0.25 * (rmax - rmin):
            break
        ax.plot([rmin, rmax], [n * rmin, n * rmax], color="0.6", lw=0.8, ls="--", zorder=1)
        xe, ye = (rmax, n * rmax) if n * rmax <= fmax else (fmax / n, fmax)
        ax.annotate(f"{n}P", (xe, ye), fontsize=8, color="0.4", ha="right", va="bottom")
    # Unstable ranges: shade the spans of consecutive unstable rates (half a step either side).
    step = (all_rates[1] - all_rates[0]) if len(all_rates) > 1 else 1.0
    shaded = False
    for x in sorted(unstable_rates):
        ax.axvspan(x - step / 2, x + step / 2, color="tab:red", alpha=0.12, lw=0,
                   label=None if shaded else "unstable steady state")
        shaded = True
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, (k, m) in enumerate(sorted(modes.items())):
        c = colors[i % len(colors)]
        ax.plot(m["rate"], m["f"], "-o", ms=2.5, color=c, lw=1.4, label=f"{k}: {m['label']}", zorder=3)
        ux = [x for x, u in zip(m["rate"], m["unstable"]) if u]
        uy = [f for f, u in zip(m["f"], m["unstable"]) if u]
        if ux:
            ax.plot(ux, uy, "x", color="tab:red", ms=6, mew=1.5, zorder=4)
        finite = [(x, f) for x, f in zip(m["rate"], m["f"]) if math.isfinite(f) and f <= fmax]
        if finite:
            ax.annotate(str(k), finite[-1], xytext=(3, 0), textcoords="offset points", fontsize=8, color=c, va="center")
    if no_steady:
        ax.plot(no_steady, [0] * len(no_steady), "v", color="k", ms=6, label="no steady state", clip_on=False)
    ax.set_xlim(rmin, rmax if rmax > rmin else rmin + 1)
    ax.set_ylim(0, fmax if fmax > 0 else 1)
    ax.set_xlabel("spin rate $\\Omega$ (rad/s)")
    ax.set_ylabel("frequency Im($\\lambda$) (rad/s)")
    ax.set_title(a.title or f"Campbell diagram: {header}", fontsize=10)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7, loc="upper left", framealpha=0.9)
    fig.tight_layout()
    fig.savefig(a.out, dpi=130)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
