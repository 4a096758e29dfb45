#!/usr/bin/env python3
"""Writes the model file of a serial chain of N links on revolute joints (benchmarks, scaling studies).

    python3 tools/chain/make_chain.py --links N [--flexible | --tree] [--out FILE]

Rigid (default): N uniform rods, 1 m and 1 kg each (m L^2/12 about the transverse axes, a small
axial moment), each joint a free rotation about the parent's y axis (r2) at the parent's tip,
under gravity; initial angles 0.1, 0.2, ... rad so that no state is special. The same chain is
built in each peer's own input form by bench/peers/ (same lengths, masses, inertias, axes).

Binary tree (--tree): the same rods as a complete binary tree of N links, numbered depth first
(bench/peers/chain_spec.hpp's TreeShape: MuJoCo's order for nested bodies); a first child at its
parent's tip, a second at its parent's middle.

Flexible (--flexible): N aluminium beams of 1 m (2 elements each, modes axial 1, bending_12 2,
bending_13 2), joint k a free r2 at the previous beam's tip, geometric stiffening on, gravity on.
"""
import argparse
import sys


def rigid_rod(k, points):
    return ["  - name: link%d" % k, "    type: rigid", "    mass: 1.0", "    com: [0.5, 0, 0]",
            "    inertia: [1.0e-4, 0.0833333333333333, 0.0833333333333333]", "    points: {%s}" % points]


def rigid_chain(n):
    lines = ["# Serial chain of %d rigid rods on revolute joints about y (tools/chain/make_chain.py)." % n,
             "name: chain%d" % n, "gravity: [0, 0, -9.81]", "", "bodies:"]
    for k in range(1, n + 1):
        lines += rigid_rod(k, "tip: [1, 0, 0]")
    lines += ["", "joints:"]
    for k in range(1, n + 1):
        parent = "ground" if k == 1 else "link%d" % (k - 1)
        at = "[0, 0, 0]" if k == 1 else "tip"
        lines += ["  - name: joint%d" % k, "    parent: %s" % parent, "    child: link%d" % k,
                  "    at: %s" % at, "    r2: {mode: free, initial: %r, rate: 0.0}" % round(0.1 * k, 10)]
    lines += ["", "sensors:", "  - {name: end, type: position, body: link%d, at: tip}" % n, "",
              "scenarios:", "  swing:", "    t_end: 2.0", "    output_dt: 0.01"]
    return "\n".join(lines) + "\n"


def binary_tree(n):
    """parent[k] (0: ground) of links 1..n numbered depth first, and each joint's point on its parent."""
    parent, at = [0] * (n + 1), ["[0, 0, 0]"] * (n + 1)
    counter = [0]

    def visit(h, p):
        counter[0] += 1
        k = counter[0]
        parent[k] = p
        for c in (2 * h, 2 * h + 1):
            if c <= n:
                visit(c, k)

    visit(1, 0)
    children = [0] * (n + 1)
    for k in range(2, n + 1):
        at[k] = "tip" if children[parent[k]] == 0 else "mid"
        children[parent[k]] += 1
    return parent, at


def rigid_tree(n):
    parent, at = binary_tree(n)
    lines = ["# Binary tree of %d rigid rods on revolute joints about y (tools/chain/make_chain.py --tree)." % n,
             "name: tree%d" % n, "gravity: [0, 0, -9.81]", "", "bodies:"]
    for k in range(1, n + 1):
        lines += rigid_rod(k, "tip: [1, 0, 0], mid: [0.5, 0, 0]")
    lines += ["", "joints:"]
    for k in range(1, n + 1):
        lines += ["  - name: joint%d" % k, "    parent: %s" % ("ground" if parent[k] == 0 else "link%d" % parent[k]),
                  "    child: link%d" % k, "    at: %s" % at[k],
                  "    r2: {mode: free, initial: %r, rate: 0.0}" % round(0.1 * k, 10)]
    lines += ["", "scenarios:", "  swing:", "    t_end: 2.0", "    output_dt: 0.01"]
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
    ap.add_argument("--tree", action="store_true", help="a binary tree of rigid rods instead of a chain")
    ap.add_argument("--out", help="output file (default: stdout)")
    a = ap.parse_args(argv)
    if a.links < 1:
        ap.error("--links must be at least 1")
    if a.flexible and a.tree:
        ap.error("--tree is of rigid rods: not with --flexible")
    text = flexible_chain(a.links) if a.flexible else rigid_tree(a.links) if a.tree else rigid_chain(a.links)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
