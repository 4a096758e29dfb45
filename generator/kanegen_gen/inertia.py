"""A body's generalized inertia M_k(eta) and velocity terms h_k (runtime body_inertia()) unrolled
over the entries of its inertia invariants that can be non-zero.

The invariants are numeric model data (runtime/include/kanegen/engine/body_inertia.hpp): the
generated code reads them from the BodyInvariants at run time. What the generator knows is their
zero pattern (kanegen-export prints `invariant_pattern`, made by the runtime's invariant_pattern()),
which follows from the mode families: an axial mode moves the points along n1 only, a bending_12
mode along n2, and so on, so most products of modes vanish. The generated constructor checks with
invariant_pattern_within() that the model's invariants are zero where the code leaves them out.
"""

import sympy as sp


def _layout(M):
    """(name, C++ accessor format, shape) of every invariant, in invariant_pattern()'s order."""
    out = [("c0", "inv.c0[{i}]", (3, 1)), ("C1", "inv.C1({i}, {j})", (3, M)), ("X0", "inv.X0({i}, {j})", (3, 3))]
    out += [("X1_%d" % r, "inv.X1[%d]({i}, {j})" % r, (3, 3)) for r in range(M)]
    out += [("X2_%d" % k, "inv.X2[%d]({i}, {j})" % k, (3, 3)) for k in range(M * M)]
    out += [("Js", "inv.J_slab({i}, {j})", (3, 3)), ("Jpsi", "inv.Jpsi({i}, {j})", (3, M)),
            ("G0", "inv.Gamma0({i}, {j})", (3, M))]
    out += [("G1_%d" % r, "inv.Gamma1[%d]({i}, {j})" % r, (3, M)) for r in range(M)]
    out += [("Me", "inv.Me({i}, {j})", (M, M))]
    out += [("cw_%d" % k, "inv.w[%d][{i}]" % k, (3, 1)) for k in range(M * M)]
    out += [("A_%d" % r, "inv.A[%d]({i}, {j})" % r, (3, 3)) for r in range(M)]
    out += [("be_%d" % k, "inv.beta[%d][{i}]" % k, (3, 1)) for k in range(M * M)]
    return out


class Invariants:
    """The invariants of one body as sympy matrices: a symbol where the pattern allows a non-zero
    entry, 0 elsewhere. `accessors` maps each symbol's name to the C++ that reads it."""

    def __init__(self, M, pattern, tag):
        self.M = M
        self.accessors = {}
        self.m = {}
        pos = 0
        for name, fmt, (rows, cols) in _layout(M):
            mat = sp.zeros(rows, cols)
            for j in range(cols):
                for i in range(rows):
                    if pattern[pos] == "1":
                        sym = "%s_%s_%d_%d" % (tag, name, i, j)
                        mat[i, j] = sp.Symbol(sym, real=True)
                        self.accessors[sym] = fmt.format(i=i, j=j)
                    pos += 1
            self.m[name] = mat
        if pos != len(pattern):
            raise ValueError("invariant pattern of %d entries, expected %d for %d modes" % (len(pattern), pos, M))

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
    for r in range(M):
        X += eta[r] * (inv["X1_%d" % r] + inv["X1_%d" % r].T)
        Yr = sp.Matrix(inv["X1_%d" % r])
        for s in range(M):
            X += (eta[r] * eta[s]) * inv["X2_%d" % (r * M + s)]
            Yr += eta[s] * inv["X2_%d" % (s * M + r)]
        Y += etad[r] * Yr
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
            Z = inv["X1_%d" % r].T
            cor = sp.zeros(3, 1)
            slab = sp.zeros(3, 1)
            for s in range(M):
                Z += eta[s] * inv["X2_%d" % (r * M + s)]
                cor += etad[s] * inv["cw_%d" % (s * M + r)]
                slab += etad[s] * inv["be_%d" % (r * M + s)]
            h[6 + r] = (wv.T * Z * wv)[0] - w2 * Z.trace() + 2 * wv.dot(cor) + (wv.T * inv["A_%d" % r] * wv)[0] + slab.dot(wv)
    for i in range(3):
        h[i] = hv[i]
        h[3 + i] = hw[i]
    return c, J, G, h
