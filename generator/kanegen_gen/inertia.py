"""A body's generalized inertia M_k(eta) and velocity terms h_k (runtime body_inertia()) unrolled
over the entries of its inertia invariants that can be non-zero.

The invariants are numeric model data (runtime/include/kanegen/engine/body_inertia.hpp): the
generated code reads them from the BodyInvariants at run time. What the generator knows is their
zero pattern (kanegen-export prints `invariant_pattern`, made by the runtime's invariant_pattern(),
and its layout block by block, `invariant_layout`, which check_layout() compares with what is read here),
which follows from the mode families: an axial mode moves the points along n1 only, a bending_12
mode along n2, and so on, so most products of modes vanish. The generated constructor checks with
invariant_pattern_within() that the model's invariants are zero where the code leaves them out.
"""

import sympy as sp

from . import emit


class LayoutError(ValueError):
    """The runtime's invariant layout is not the one body_inertia_terms() was written for."""


def expected_layout(M):
    """(runtime name, tag of the generated symbols, rows, cols, read by index) of every block that
    body_inertia_terms() reads, in the order it expects the runtime's layout to have; `by_index`
    blocks are Vec3 (inv.c0[i]), the others matrices (inv.X0(i, j))."""
    out = [("c0", "c0", 3, 1, True), ("C1", "C1", 3, M, False), ("X0", "X0", 3, 3, False)]
    out += [("X1[%d]" % r, "X1_%d" % r, 3, 3, False) for r in range(M)]
    out += [("X2[%d]" % k, "X2_%d" % k, 3, 3, False) for k in range(M * M)]
    out += [("J_slab", "Js", 3, 3, False), ("Jpsi", "Jpsi", 3, M, False), ("Gamma0", "G0", 3, M, False)]
    out += [("Gamma1[%d]" % r, "G1_%d" % r, 3, M, False) for r in range(M)]
    out += [("Me", "Me", M, M, False)]
    out += [("w[%d]" % k, "cw_%d" % k, 3, 1, True) for k in range(M * M)]
    out += [("A[%d]" % r, "A_%d" % r, 3, 3, False) for r in range(M)]
    out += [("beta[%d]" % k, "be_%d" % k, 3, 1, True) for k in range(M * M)]
    return out


def check_layout(layout, M, pattern_length):
    """Fails unless the runtime's layout (kanegen-export's `invariant_layout`) has, block by block,
    the name, shape and offset that expected_layout(M) reads, and covers the whole pattern."""
    expected = expected_layout(M)
    if len(layout) != len(expected):
        raise LayoutError("invariant layout has %d blocks, the generator reads %d for %d modes"
                          % (len(layout), len(expected), M))
    offset = 0
    for i, (blk, (name, _, rows, cols, _)) in enumerate(zip(layout, expected)):
        if (blk.name, blk.rows, blk.cols, blk.offset) != (name, rows, cols, offset):
            raise LayoutError("invariant block %d is %s (%d x %d at %d), the generator reads %s (%d x %d at %d)"
                              % (i, blk.name, blk.rows, blk.cols, blk.offset, name, rows, cols, offset))
        offset += rows * cols
    if offset != pattern_length:
        raise LayoutError("invariant pattern of %d entries, the layout covers %d" % (pattern_length, offset))


class Invariants:
    """The invariants of one body as sympy matrices: a symbol where the pattern allows a non-zero
    entry, 0 elsewhere. `accessors` maps each symbol's name to the Ref that reads it."""

    def __init__(self, M, pattern, layout, tag):
        check_layout(layout, M, len(pattern))
        self.M = M
        self.accessors = {}
        self.m = {}
        for blk, (_, short, rows, cols, by_index) in zip(layout, expected_layout(M)):
            mat = sp.zeros(rows, cols)
            for j in range(cols):
                for i in range(rows):
                    if pattern[blk.offset + i + rows * j] == "1":
                        sym = "%s_%s_%d_%d" % (tag, short, i, j)
                        mat[i, j] = sp.Symbol(sym, real=True)
                        self.accessors[sym] = emit.ref("inv.", blk.name, [i] if by_index else (i, j))
            self.m[short] = mat

    def __getitem__(self, name):
        return self.m[name]


def _skew(v):
    return sp.Matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def body_inertia_terms(inv, eta, etad, w):
    """c (3), J (3 x 3), G (3 x M, rotation-mode coupling) and h (6 + M): the state-dependent parts
    of M_k and h_k, the same formulas as runtime/src/engine/body_inertia.cpp. The constant blocks
    (mass, C1, Me) are read from the invariants by the generated code directly."""
    M = inv.M
    c = inv["c0"] + inv["C1"] * sp.Matrix(eta) if M else inv["c0"]
    C1etad = inv["C1"] * sp.Matrix(etad) if M else sp.zeros(3, 1)
    X = sp.Matrix(inv["X0"])
    Y = sp.zeros(3, 3)
    # Zq[r] = sum_s eta_s X2[r M + s]: X's quadratic part is sum_r eta_r Zq[r], and h's modal rows read the
    # same sums (Z below), so they are formed once for both. Y's sum_s eta_s X2[s M + r] is Zq[r]^T: the runtime
    # forms X2_sr as X2_rs^T to the bit, which the generated constructor checks (second_moments_symmetric()).
    Zq = []
    for r in range(M):
        z = sp.zeros(3, 3)
        for s in range(M):
            z += eta[s] * inv["X2_%d" % (r * M + s)]
        Zq.append(z)
    for r in range(M):
        X += eta[r] * (inv["X1_%d" % r] + inv["X1_%d" % r].T)
        X += eta[r] * Zq[r]
        Y += etad[r] * (sp.Matrix(inv["X1_%d" % r]) + Zq[r].T)
    J = X.trace() * sp.eye(3) - X + inv["Js"]
    wv = sp.Matrix(w)
    h = [0] * (6 + M)
    hv = wv.cross(wv.cross(c)) + 2 * wv.cross(C1etad)
    hw = wv.cross(J * wv) + 2 * (Y.trace() * wv - Y.T * wv)
    G = sp.zeros(3, M)
    if M:
        G = inv["G0"] + inv["Jpsi"]
        for r in range(M):
            G += eta[r] * inv["G1_%d" % r]
        w2 = wv.dot(wv)
        for r in range(M):
            hw -= etad[r] * (inv["A_%d" % r] * wv)
            Z = inv["X1_%d" % r].T + Zq[r]
            cor = sp.zeros(3, 1)
            slab = sp.zeros(3, 1)
            for s in range(M):
                cor += etad[s] * inv["cw_%d" % (s * M + r)]
                slab += etad[s] * inv["be_%d" % (r * M + s)]
            h[6 + r] = (wv.T * Z * wv)[0] - w2 * Z.trace() + 2 * wv.dot(cor) + (wv.T * inv["A_%d" % r] * wv)[0] + slab.dot(wv)
    for i in range(3):
        h[i] = hv[i]
        h[3 + i] = hw[i]
    return c, J, G, h
