"""B and F by the composite-body recursion, unrolled per body (the generic engine's
runtime/src/engine/composite_assembly.cpp, resolved at generation time).

From the leaves to the root, body k's composite Mc_k = M_k + sum_children T_c^T Mc_c T_c and its
forces Fc_k = gen_k + sum_children T_c^T Fc_c (only the (v, omega) block of a child's composite
travels up: a child's eta' are its own speeds). B's entries between body k's own speeds and those of
k and its ancestors come from one column walk per own speed: Mc_k s, then T^T up the ancestors.
Every intermediate is a local (a number or a symbol when it folds), so each expression is one step
of the recursion and zeros and ones of the scene propagate (a revolute joint's S is a unit vector,
a rigid link's offset is constant). Returns statements for the template, in order:
("local", name, expr), ("B", r, c, expr) for out.B(r, c) = expr with r <= c, ("F", i, expr) for
out.F[i] += expr, ("walk", k, c, rows, ops, f) for the column walk of speed c as a loop.

The column walk is the recursion's O(N^2) part: unrolled, flexible chains spend most of their
compile time in it (12 flexible links: 70 % of the dual-number translation unit). Above
WALK_UNROLL_LIMIT operations over the tree it is emitted as calls of the runtime's loop
(kanegen/engine/column_walk.hpp) instead, one per own column with a parent: the same arithmetic
over the kinematics' stored S, Tm, R_BP and p_PoBo_P, without the zeros folded.
"""

from dataclasses import dataclass, field
from typing import List, Tuple

import sympy as sp

from . import emit

# Operations of the unrolled column walk over the whole tree above which it is a loop, counted as
# the walk is emitted (before dead locals are pruned: a rigid chain of 60 links 12,402). Measured
# after pruning (unrolled walk; the loop's count): space_manipulator 94 (1,113), attachment_tree
# 2,301 (4,800), the chain of 60 links 12,209 (93,810: its unit joint axes and constant offsets fold
# away unrolled), 8 flexible links 13,412 (18,144), 12 flexible links 32,696 (42,768).
WALK_UNROLL_LIMIT = 15000
# Nor is it unrolled where that saves less than half of the loop's operations (and is more than
# WALK_UNROLL_FLOOR): there the folded zeros buy little at run time, and the unrolled walk is most of
# the compile time (8 flexible links, 13,412 against 18,144: the four files compiled in longer than
# those of 12 flexible links with the loop).
WALK_UNROLL_RATIO = 0.5
WALK_UNROLL_FLOOR = 5000
WALK_FORMS = ("auto", "unrolled", "loop")


def walk_step_ops(n_modes, n_joint_speeds):
    """Operations of one step of the loop (column_walk.hpp) into a parent: Tm^T f, R_BP^T on f's
    halves, r_P x fv, S^T f."""
    return 11 * n_modes + 42 + 11 * n_joint_speeds


class _WalkTooLarge(Exception):
    pass


def _sum(terms):
    return sp.Add(*terms) if terms else sp.Integer(0)


@dataclass
class InwardBody:
    k: int
    name: str
    statements: List[Tuple] = field(default_factory=list)
    ops: int = 0  # after pruning
    reads: List[Tuple] = field(default_factory=list)  # kinematics results the statements read
    parent: int = 0  # the parent's number, 0 on ground
    own: List[int] = field(default_factory=list)  # the body's own speeds (B's columns it starts)
    size: int = 6  # 6 + modes: the body's composite is size x size
    parent_size: int = 6

    def speed(self, i):
        """C++ of speed index i in the generated step: s[j] for the body's own j-th speed (an
        argument, so that bodies of the same make share the code; share.py), else the number."""
        return "s[%d]" % self.own.index(i) if i in self.own else "%d" % i


class _Emitter:
    def __init__(self, body):
        self.body = body

    def local(self, name, expr):
        """A local for `expr`, or the expression itself when it is a number or a symbol."""
        if expr.is_Number or expr.is_Symbol:
            return expr
        self.body.statements.append(("local", name, expr))
        return sp.Symbol(name, real=True)

    def entry(self, r, c, expr):
        if expr != 0:
            self.body.statements.append(("B", min(r, c), max(r, c), expr))

    def force(self, i, expr):
        if expr != 0:
            self.body.statements.append(("F", i, expr))

    def copy(self, name, ref):
        """A local copy of a workspace entry: read once, so that the stores into out.B, which
        may alias it for the compiler, do not force it to be read again."""
        self.body.statements.append(("local", name, ref))
        return sp.Symbol(name, real=True)

    def accumulate(self, target, written, expr):
        """target += expr into a parent's workspace entry; the first write of an entry nothing
        else wrote (`written`) assigns it."""
        if expr != 0:
            assign = target not in written
            written.add(target)
            self.body.statements.append(("acc", target, assign, expr))


def mk_name(ki, i, j):
    """The name of body ki's workspace entry Mk(i, j) in the statements."""
    return str(emit.ref("ws.Mk%d" % ki, (i, j)))



def gen_name(ki, i):
    """The name of body ki's workspace entry gen[i] in the statements."""
    return str(emit.ref("ws.gen%d" % ki, [i]))


def workspace_reads(inward):
    """The workspace entries (mk_name, gen_name) that the statements left after pruning read: what each
    body's own step must write."""
    out = set()
    for ib in inward:
        for st in ib.statements:
            out |= {str(x) for x in st[-1].free_symbols if str(x).startswith(("ws.Mk", "ws.gen"))}
    return out


def _rigid_part(pm):
    """T's columns for the parent's (v, omega): [R_BP, -R_BP [r_P x]; 0, R_BP]."""
    Q, r = pm.R_BP, pm.r_P
    skew = sp.Matrix([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
    T = sp.zeros(6, 6)
    T[0:3, 0:3] = Q
    T[0:3, 3:6] = -Q * skew
    T[3:6, 3:6] = Q
    return T


def _to_parent(em, pm, f, tag):
    """T^T f on the (v, omega) rows: a force and moment carried to the parent's origin and components."""
    Qt = pm.R_BP.T
    fv = Qt * sp.Matrix(f[0:3])
    fv = [em.local("%sv%d" % (tag, i), fv[i]) for i in range(3)]
    fw = Qt * sp.Matrix(f[3:6])
    r = pm.r_P
    m = [r[1] * fv[2] - r[2] * fv[1], r[2] * fv[0] - r[0] * fv[2], r[0] * fv[1] - r[1] * fv[0]]
    return fv + [em.local("%sw%d" % (tag, i), fw[i] + m[i]) for i in range(3)]


def own_columns(topo, o):
    """Body o.k's own speeds in column order and their (6 + M)-vectors: S for the joint's speeds
    (kin.S's order), a unit vector for each modal speed."""
    b = topo.body(o.k)
    NB = 6 + b.n_modes
    cols = []
    for j in sorted(o.map.S):
        s = [o.map.S[j][i] for i in range(6)] + [sp.Integer(0)] * b.n_modes
        cols.append((j, s))
    for r in range(b.n_modes):
        s = [sp.Integer(0)] * NB
        s[6 + r] = sp.Integer(1)
        cols.append((b.modal_speed + r, s))
    return cols


def inward_pass(topo, outs, bodies, walk="auto"):
    """The composite recursion over every body, from the last to the first (children have larger
    numbers than their parents). `bodies`: the BodyDynamics (their mk pattern); `walk`: the column
    walk's form (WALK_FORMS; auto: unrolled up to WALK_UNROLL_LIMIT operations, and up to half the
    loop's above WALK_UNROLL_FLOOR). Returns InwardBody
    per body, in the order emitted."""
    if walk not in WALK_FORMS:
        raise ValueError("column walk %r: expected one of %s" % (walk, ", ".join(WALK_FORMS)))
    if walk == "auto":
        # The deepest bodies come first and have the longest walks: a tree over the limit gives up
        # after little of the unrolled work.
        limit = min(WALK_UNROLL_LIMIT, max(WALK_UNROLL_FLOOR, WALK_UNROLL_RATIO * loop_walk_ops(topo, outs)))
        try:
            return _inward_pass(topo, outs, bodies, loop=False, limit=limit)
        except _WalkTooLarge:
            return _inward_pass(topo, outs, bodies, loop=True, limit=None)
    return _inward_pass(topo, outs, bodies, loop=walk == "loop", limit=None)


def _walk_rows(topo, outs, k):
    """B's rows the walk of a column of body k writes: every speed of k's ancestors, and the
    operations of the loop."""
    rows, ops, child = [], 0, k
    while topo.parent[child]:
        p = topo.parent[child]
        pb = topo.body(p)
        joint = sorted(outs[p - 1].map.S)
        rows += [pb.modal_speed + r for r in range(pb.n_modes)] + joint
        ops += walk_step_ops(pb.n_modes, len(joint))
        child = p
    return rows, ops


def loop_walk_ops(topo, outs):
    """Operations of the column walk over the whole tree as the runtime's loop: one walk per own
    column of a body with a parent."""
    return sum(len(own_columns(topo, o)) * _walk_rows(topo, outs, o.k)[1] for o in outs if topo.parent[o.k])


def _inward_pass(topo, outs, bodies, loop, limit):
    n = topo.n
    walk_ops = 0
    # Per body, the workspace entries written so far: M_k's pattern and all of gen_k (the body's own
    # terms, on the way out), then what its children add.
    written = {bd.k: {mk_name(bd.k - 1, i, j) for i, j, _ in bd.mk} | {gen_name(bd.k - 1, i) for i in range(6 + bd.M)}
               for bd in bodies}
    cols = {o.k: own_columns(topo, o) for o in outs}
    out = []
    for k in range(n, 0, -1):
        o, b, ki = outs[k - 1], topo.body(k), k - 1
        NB = 6 + b.n_modes
        ib = InwardBody(k=k, name=b.name, parent=topo.parent[k], own=[sc for sc, _ in cols[k]], size=NB,
                        parent_size=6 + topo.body(topo.parent[k]).n_modes if topo.parent[k] else 6)
        em = _Emitter(ib)
        mc = {}
        for i in range(NB):
            for j in range(i, NB):
                if mk_name(ki, i, j) in written[k]:
                    mc[(i, j)] = mc[(j, i)] = em.copy("mc%d_%d_%d" % (ki, i, j), sp.Symbol(mk_name(ki, i, j), real=True))
        Mc = sp.Matrix(NB, NB, lambda i, j: mc.get((i, j), 0))
        fc = [em.copy("fc%d_%d" % (ki, i), sp.Symbol(gen_name(ki, i), real=True)) for i in range(NB)]
        own = cols[k]
        for c, (sc, s) in enumerate(own):
            col = Mc * sp.Matrix(s)
            col = [em.local("cm%d_%d_%d" % (ki, c, i), col[i]) for i in range(NB)]
            for r in range(c + 1):
                em.entry(own[r][0], sc, _sum([own[r][1][i] * col[i] for i in range(NB)]))
            if loop:
                if topo.parent[k]:
                    rows, ops = _walk_rows(topo, outs, k)
                    ib.statements.append(("walk", k, sc, rows, ops, sp.Tuple(*col[0:6])))
                continue
            f, child, start = col[0:6], k, len(ib.statements)
            while topo.parent[child]:
                pm, p = outs[child - 1].map, topo.parent[child]
                pb = topo.body(p)
                for r in range(pb.n_modes):
                    em.entry(pb.modal_speed + r, sc, _sum([pm.Tm[i, r] * f[i] for i in range(6)]))
                f = _to_parent(em, pm, f, "cw%d_%d_%d" % (ki, c, p - 1))
                for sp_, s_p in cols[p][:len(outs[p - 1].map.S)]:
                    em.entry(sp_, sc, _sum([s_p[i] * f[i] for i in range(6)]))
                child = p
            if limit is not None:
                walk_ops += sum(_statement_ops(st) for st in ib.statements[start:])
                if walk_ops > limit:
                    raise _WalkTooLarge()
        for sc, s in own:
            em.force(sc, _sum([s[i] * fc[i] for i in range(NB)]))
        p = topo.parent[k]
        if p:
            pm, Mp, pi = o.map, topo.body(p).n_modes, p - 1
            T = _rigid_part(pm)
            I6 = Mc[0:6, 0:6]
            X = I6 * T
            X = sp.Matrix(6, 6, lambda i, j: em.local("x%d_%d_%d" % (ki, i, j), X[i, j]))
            add = T.T * X
            for i in range(6):
                for j in range(i, 6):
                    em.accumulate(mk_name(pi, i, j), written[p], add[i, j])
            if Mp:
                Y = I6 * pm.Tm
                Y = sp.Matrix(6, Mp, lambda i, r: em.local("y%d_%d_%d" % (ki, i, r), Y[i, r]))
                top, low = T.T * Y, pm.Tm.T * Y
                for i in range(6):
                    for r in range(Mp):
                        em.accumulate(mk_name(pi, i, 6 + r), written[p], top[i, r])
                for r in range(Mp):
                    for s_ in range(r, Mp):
                        em.accumulate(mk_name(pi, 6 + r, 6 + s_), written[p], low[r, s_])
            ft = _to_parent(em, pm, fc[0:6], "ft%d_" % ki)
            for i in range(6):
                em.accumulate(gen_name(pi, i), written[p], ft[i])
            for r in range(Mp):
                em.accumulate(gen_name(pi, 6 + r), written[p], _sum([pm.Tm[i, r] * fc[i] for i in range(6)]))
        out.append(ib)
    _prune(out)
    return out


def _statement_ops(st):
    if st[0] == "walk":
        return st[4] + emit.ops(st[-1])
    return emit.ops(st[-1]) + (1 if st[0] == "F" or (st[0] == "acc" and not st[2]) else 0)


def _prune(inward):
    """Drops the locals and workspace writes no B or F entry needs (a root's composite beyond its
    own columns, the entries of a composite its parent map does not reach), backwards over the
    emission order: a parent's statements come before its children's."""
    live = set()
    for ib in reversed(inward):
        kept = []
        for st in reversed(ib.statements):
            if st[0] in ("local", "acc") and st[1] not in live:
                continue
            kept.append(st)
            live |= {str(x) for x in st[-1].free_symbols}
        ib.statements = kept[::-1]
        ib.ops = sum(_statement_ops(st) for st in ib.statements)
