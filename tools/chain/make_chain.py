#!/usr/bin/env python3
"""Writes the model file of a serial chain of N links on revolute joints (benchmarks, scaling studies).

    python3 tools/chain/make_chain.py --links N [--flexible] [--out FILE]

Rigid (default): N uniform rods, 1 m and 1 kg each (m L^2/12 about the transverse axes, a small
axial moment), each joint a free rotation about the parent's y axis (r2) at the parent's tip,
under gravity; initial angles 0.1, 0.2, ... rad so that no state is special. The same chain is
built in each peer's own input form by bench/peers/ (same lengths, masses, inertias, axes).

Flexible (--flexible): N aluminium beams of 1 m (2 elements each, modes axial 1, bending_12 2,
bending_13 2), joint k a free r2 at the previous beam's tip, geometric stiffening on, gravity on.
"""
import argparse
import sys


def rigid_chain(n):
    lines = ["# Serial chain of %d rigid rods on revolute joints about y (tools/chain/make_chain.py)." % n,
             "name: chain%d" % n, "gravity: [0, 0, -9.81]", "", "bodies:"]
    for k in range(1, n + 1):
        lines += ["  - name: link%d" % k, "    type: rigid", "    mass: 1.0", "    com: [0.5, 0, 0]",
                  "    inertia: [1.0e-4, 0.0833333333333333, 0.0833333333333333]",
                  "    points: {tip: [1, 0, 0]}"]
    lines += ["", "joints:"]
    for k in range(1, n + 1):
        parent = "ground" if k == 1 else "link%d" % (k - 1)
        at = "[0, 0, 0]" if k == 1 else "tip"
        lines += ["  - name: joint%d" % k, "    parent: %s" % parent, "    child: link%d" % k,
                  "    at: %s" % at, "    r2: {mode: free, initial: %r, rate: 0.0}" % round(0.1 * k, 10)]
    lines += ["", "sensors:", "  - {name: end, type: position, body: link%d, at: tip}" % n, "",
              "scenarios:", "  swing:", "    t_end: 2.0", "    output_dt: 0.01"]
    return "\n".join(lines) + "\n"


def flexible_chain(n):
    lines = ["# Serial chain of %d flexible beams on revolute joints about y (tools/chain/make_chain.py)." % n,
             "name: flexchain%d" % n, "gravity: [0, 0, -9.81]", "options:", "  geometric_stiffening: true", "",
             "bodies:"]
    for k in range(1, n + 1):
        # Eigenmodes only, so the benchmarks keep measuring the structure of bench/RESULTS.md
        # (attachment modes would complete each 2-element beam's basis: 9 modes instead of 5).
        lines += ["  - name: beam%d" % k, "    type: beam", "    mass_model: lumped", "    modal_damping: 0.0",
                  "    attachment_modes: none",
                  "    modes: {axial: 1, torsion: 0, bending_12: 2, bending_13: 2}",
                  "    segments:",
                  "      - {length: 1.0, E: 7.0e10, G: 2.7e10, rho: 2700.0, A: 1.0e-4, I2: 1.0e-9, I3: 1.0e-9,",
                  "         J: 2.0e-9, k2: 0.0, k3: 0.0, elements: 2}"]
    lines += ["", "joints:"]
    for k in range(1, n + 1):
        parent = "ground" if k == 1 else "beam%d" % (k - 1)
        at = "[0, 0, 0]" if k == 1 else "tip"
        lines += ["  - name: joint%d" % k, "    parent: %s" % parent, "    child: beam%d" % k,
                  "    at: %s" % at, "    r2: {mode: free, initial: %r, rate: 0.0}" % round(0.1 * k, 10)]
    lines += ["", "sensors:", "  - {name: tip, type: deflection, body: beam%d}" % n, "",
              "scenarios:", "  swing:", "    t_end: 1.0", "    output_dt: 0.01"]
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--links", type=int, required=True, help="number of links N >= 1")
    ap.add_argument("--flexible", action="store_true", help="flexible beams instead of rigid rods")
    ap.add_argument("--out", help="output file (default: stdout)")
    a = ap.parse_args(argv)
    if a.links < 1:
        ap.error("--links must be at least 1")
    text = flexible_chain(a.links) if a.flexible else rigid_chain(a.links)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
