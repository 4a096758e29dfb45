"""Kane's equations as structured data for templates/dynamics_impl.hpp.j2. Per body, on the way out:
acc, v_B, w_B, g_B symbolic; M_k, h_k unrolled over the inertia invariants' non-zero pattern; the
body's generalized forces gen = -h - M acc; stiffness and the condensed membrane forces over the
non-zero entries of K and G_axial. Then B and F by the composite recursion (composite.py). Every
statement is (target, sympy expression); the template writes the C++."""

from dataclasses import dataclass, field
from types import SimpleNamespace
from typing import Dict, List, Optional, Tuple

import sympy as sp

from . import composite, emit, inertia, ldlt
from .kinematics import body_frame_terms

Expr = sp.Expr
Defs = List[Tuple[str, Expr]]


@dataclass
class InertiaTerms:
    """M_k(eta) and h_k of one body over its invariants' possibly non-zero entries."""
    M: int
    ki: int
    inv: inertia.Invariants
    defs: Defs  # c_i, J_ij, G_i_r, h_i before CSE
    mk: Dict[Tuple[int, int], Expr]  # non-zero entries of M_k (symmetric)
    h: Dict[int, Expr]
    c: List[Expr]  # c(eta): a symbol where it can be non-zero, else 0
    locals: List[Tuple[str, emit.Ref]] = field(default_factory=list)
    reads: List[Tuple[str, emit.Ref]] = field(default_factory=list)
    temps: Defs = field(default_factory=list)
    assigned: Defs = field(default_factory=list)
    ops: int = 0


@dataclass
class AxialMembrane:
    """The condensed membrane energy's terms of one kept axial mode r (membrane.cpp): q = eta^T G_a
    eta over G_a's non-zero rows, the stretch N / k = eta_r + q / (2 k) and the energy."""
    mode: int
    matrix: int  # index into md.G_axial
    ge: Defs  # (row i, G_a eta row i) for the rows that can be non-zero
    qa: Expr
    N_over_k: Expr
    strain: Expr


@dataclass
class BodyDynamics:
    k: int
    name: str
    M: int
    modal_coord: int
    modal_speed: int
    temps: Defs  # CSE of acc, v_B, w_B, g_B
    assigned: Defs
    w_B: List[Expr]
    g_B: Optional[List[Expr]]
    inertia: InertiaTerms
    acc: Defs
    gen: List[Tuple[int, Expr]]  # gen = -h - M acc, every entry
    mk: List[Tuple[int, int, Expr]]  # Mk(i, j) = expr, the non-zero entries with i <= j
    nu: Defs  # nu = (v_B, w_B, eta')
    kinetic: Expr  # nu^T M nu
    stiffness: List[Tuple[int, Expr]]  # g[r] = (K eta)_r
    membrane: List[AxialMembrane]
    has_membrane: bool  # geometric stiffening is generated for this body
    damping: bool
    uses_inv: bool
    uses_etad: bool
    frame_ops: int  # P, acc, w_B, g_B after CSE
    ops: int  # everything of the body
    reads: List[Tuple[str, emit.Ref]] = field(default_factory=list)  # kinematics results it reads
    # Where its inertia.reads start in GeneratedModel's inertia pack (the invariants' entries it reads, copied
    # contiguous at construction).
    pack_offset: int = 0

    @property
    def ki(self):
        return self.k - 1


def _sum(terms):
    return sp.Add(*terms) if terms else sp.Integer(0)


def inertia_terms(b, w_B=None):
    """M_k(eta) and h_k of body b unrolled over its invariants' possibly non-zero entries. w_B: the body's
    angular velocity in its own components as the kinematics gives it (None: all unknown); an entry that
    is the number 0 there (a body turning about one joint axis) is 0 in h_k, whose terms in it are left out."""
    M, ki = b.n_modes, b.index
    inv = inertia.Invariants(M, b.invariant_pattern, b.invariant_layout, "i%d" % ki)
    eta = [sp.Symbol("e_%d" % r, real=True) for r in range(M)]
    etad = [sp.Symbol("ed_%d" % r, real=True) for r in range(M)]
    w = [sp.Symbol("wB_%d" % i, real=True) if w_B is None or w_B[i] != 0 else sp.Integer(0)
         for i in range(3)]
    c, J, G, h = inertia.body_inertia_terms(inv, eta, etad, w)
    defs = [("c_%d" % i, c[i]) for i in range(3) if c[i] != 0]
    defs += [("J_%d%d" % (i, j), J[i, j]) for i in range(3) for j in range(i, 3) if J[i, j] != 0]
    defs += [("G_%d_%d" % (i, r), G[i, r]) for r in range(M) for i in range(3) if G[i, r] != 0]
    defs += [("h_%d" % i, h[i]) for i in range(6 + M) if h[i] != 0]
    S = lambda name: sp.Symbol(name, real=True)
    # The non-zero entries of M_k (symmetric): mass, [c x], J, C1, Gamma, Me.
    mk = {}

    def put(i, j, v):
        mk[(i, j)] = mk[(j, i)] = v

    for i in range(3):
        put(i, i, emit.ref_symbol("inv.mass"))
    skew = {(0, 1): (2, -1), (0, 2): (1, 1), (1, 0): (2, 1), (1, 2): (0, -1), (2, 0): (1, -1), (2, 1): (0, 1)}
    for (i, j), (k, sign) in skew.items():
        if c[k] != 0:
            put(3 + i, j, sign * S("c_%d" % k))  # (omega, v) block: [c x]
    for i in range(3):
        for j in range(i, 3):
            if J[i, j] != 0:
                put(3 + i, 3 + j, S("J_%d%d" % (i, j)))
    for r in range(M):
        for i in range(3):
            if inv["C1"][i, r] != 0:
                put(i, 6 + r, emit.ref_symbol("inv.C1", (i, r)))
            if G[i, r] != 0:
                put(3 + i, 6 + r, S("G_%d_%d" % (i, r)))
        for s_ in range(M):
            if inv["Me"][r, s_] != 0:
                mk[(6 + r, 6 + s_)] = emit.ref_symbol("inv.Me", (r, s_))
    h_nz = {i: S("h_%d" % i) for i in range(6 + M) if h[i] != 0}
    return InertiaTerms(M=M, ki=ki, inv=inv, defs=defs, mk=mk, h=h_nz,
                        c=[S("c_%d" % i) if c[i] != 0 else sp.Integer(0) for i in range(3)])


def inertia_cse(it, consumed):
    """CSE of the inertia terms whose names are in `consumed`; fills the reads and locals."""
    defs = [(n, e) for n, e in it.defs if n in consumed]
    temps, assigned, _, after, used = emit.cse_block(defs, "m%d" % it.ki)
    it.reads = [(n, it.inv.accessors[n]) for n in sorted(used) if n in it.inv.accessors]
    it.locals = [("e_%d" % r, emit.ref("eta", [r])) for r in range(it.M) if "e_%d" % r in used]
    it.locals += [("ed_%d" % r, emit.ref("etad", [r])) for r in range(it.M) if "ed_%d" % r in used]
    it.locals += [("wB_%d" % i, emit.ref("w_B", [i])) for i in range(3) if "wB_%d" % i in used]
    it.temps, it.assigned, it.ops = temps, assigned, after
    defined = {n for n, _ in defs}
    it.c = [c if str(c) in defined else sp.Integer(0) for c in it.c]


@dataclass
class Sums:
    """The body's own sums: acc's locals, gen = -h - M acc, M_k's entries to keep, the kinetic energy."""
    acc: Defs
    gen: List[Tuple[int, Expr]]
    mk: List[Tuple[int, int, Expr]]
    nu: Defs
    kinetic: Expr


def body_sums(terms, it, NB):
    """gen = -h - M acc over the non-zero entries of M and acc; M_k's non-zero upper triangle (the
    start of the body's composite); the kinetic energy nu^T M nu with nu = (v_B, w_B, eta')."""
    mk = it.mk
    S = lambda name: sp.Symbol(name, real=True)
    acc = terms.acc
    an = {i: S("a%d" % i) for i in range(NB) if acc[i] != 0}
    gen = [(i, -it.h.get(i, 0) - _sum([mk[(i, j)] * an[j] for j in sorted(an) if (i, j) in mk])) for i in range(NB)]
    nu_src = list(terms.v_B) + list(terms.w_B) + [emit.ref_symbol("etad", [r]) for r in range(NB - 6)]
    nu = {i: (S("nu%d" % i), e) for i, e in enumerate(nu_src) if e != 0}
    kinetic = _sum([(1 if i == j else 2) * nu[i][0] * v * nu[j][0]
                    for (i, j), v in sorted(mk.items()) if i <= j and i in nu and j in nu])
    return Sums(acc=[(str(an[i]), acc[i]) for i in sorted(an)], gen=gen,
                mk=[(i, j, v) for (i, j), v in sorted(mk.items()) if i <= j],
                nu=[(str(s), e) for _, (s, e) in sorted(nu.items())], kinetic=kinetic)


def stiffness(b):
    """g = K eta over the non-zero entries of K: (row, expression)."""
    M = b.n_modes
    eta = lambda s: emit.ref_symbol("eta", [s])
    return [(r, _sum([emit.ref_symbol("md.K", (r, s)) * eta(s) for s in range(M) if b.K_pattern[r + M * s] == "1"]))
            for r in range(M)]


def condensed_membrane(b):
    """The condensed membrane energy's forces and energy (runtime/src/engine/membrane.cpp) per kept
    axial mode, over the non-zero entries of its G_axial matrix. N / k is folded to
    eta_r + q / (2 k): one reciprocal of the stiffness per call instead of two divisions."""
    M, axial = b.n_modes, b.axial_modes
    if len(axial) != len(b.G_axial_patterns):
        raise ValueError("body %s: %d axial modes but %d G_axial matrices" % (b.name, len(axial), len(b.G_axial_patterns)))
    eta = lambda s: emit.ref_symbol("eta", [s])
    qa, ka_inv, half = sp.Symbol("qa", real=True), sp.Symbol("ka_inv", real=True), sp.Float(0.5)
    out = []
    for j, (r, pat) in enumerate(zip(axial, b.G_axial_patterns)):
        ge = [(i, _sum([emit.ref_symbol("Ga", (i, s)) * eta(s) for s in range(M) if pat[i + M * s] == "1"]))
              for i in range(M)]
        ge = [(i, e) for i, e in ge if e != 0]
        if not ge:
            continue
        out.append(AxialMembrane(
            mode=r, matrix=j, ge=ge, qa=_sum([eta(i) * sp.Symbol("ge%d" % i, real=True) for i, _ in ge]),
            N_over_k=eta(r) + half * qa * ka_inv,
            strain=half * eta(r) * qa + sp.Float(0.125) * qa * qa * ka_inv))
    return out


def _names(exprs):
    out = set()
    for e in exprs:
        out |= {str(s) for s in sp.sympify(e).free_symbols}
    return out


def _statement_ops(sums, stiff, membrane):
    """Multiplies and adds of the statements (an accumulation `+=` counts one add)."""
    n = sum(emit.ops(e) for _, e in sums.gen)
    n += sum(emit.ops(e) for _, e in sums.nu) + emit.ops(sums.kinetic) + 2
    n += sum(emit.ops(e) for _, e in stiff)
    for m in membrane:
        n += sum(emit.ops(e) for _, e in m.ge) + emit.ops(m.qa) + emit.ops(m.N_over_k) + emit.ops(m.strain) + 1
        n += 1 + 2 + 2 * len(m.ge)  # the reciprocal, g[r] += q / 2, g[i] += (N / k) ge_i
    return n


def _own_terms(topo, o, gravity):
    """Body o.k's frame terms (and their definitions), its inertia terms and its sums, before any pruning."""
    b = topo.body(o.k)
    terms, defs = body_frame_terms(topo, o, gravity)
    it = inertia_terms(b, [terms.w_B[i] for i in range(3)])
    return SimpleNamespace(b=b, terms=terms, defs=defs, it=it, sums=body_sums(terms, it, 6 + b.n_modes))


def _mk_pattern(own, o):
    """What the composite recursion needs of body o.k (own: its _own_terms) before its own step is formed: its
    number, modes and M_k's non-zero entries (i, j, expression) with i <= j."""
    return SimpleNamespace(k=o.k, M=own.b.n_modes, mk=own.sums.mk)


def body_dynamics(model, o, live, own):
    """The Kane assembly of body o.k (kinematics output o) as structured data. live: the workspace
    entries (composite.mk_name, composite.gen_name) that the composite recursion reads; M_k's other
    entries are not formed, and gen_k's are zero. own: the body's _own_terms, which the recursion's plan
    read M_k's pattern from; its sums are pruned here."""
    b, terms, defs, it, sums = own.b, own.terms, own.defs, own.it, own.sums
    M = b.n_modes
    ki = o.k - 1
    sums.mk = [(i, j, e) for i, j, e in sums.mk if composite.mk_name(ki, i, j) in live]
    sums.gen = [(i, e if composite.gen_name(ki, i) in live else sp.Integer(0)) for i, e in sums.gen]
    used = _names([e for _, e in sums.gen])
    sums.acc = [(n, e) for n, e in sums.acc if n in used]
    frame = _names([e for _, e in sums.acc + sums.nu] + list(terms.w_B) + list(terms.g_B or []))
    defs = [(n, e) for n, e in defs if n in frame]
    temps, assigned, _, after, _ = emit.cse_block(defs, "d%d" % b.index)
    g_B = terms.g_B
    consumed = _names([e for _, e in sums.gen] + [e for _, _, e in sums.mk] + [sums.kinetic])
    if g_B is not None:
        consumed |= {"c_0", "c_1", "c_2"}
    inertia_cse(it, consumed)
    stiff = stiffness(b) if M else []
    has_membrane = M > 0 and b.n_membrane_elements > 0 and model.geometric_stiffening
    membrane = condensed_membrane(b) if M else []
    statements = ([e for _, e in sums.gen] + [e for _, _, e in sums.mk] + [sums.kinetic]
                  + [e for _, e in it.temps] + [e for _, e in it.assigned])
    uses_inv = bool(it.reads) or g_B is not None or any(n.startswith("inv.") for n in _names(statements))
    ops = after + it.ops + _statement_ops(sums, stiff, membrane if has_membrane else [])
    return BodyDynamics(
        k=o.k, name=b.name, M=M, modal_coord=b.modal_coord, modal_speed=b.modal_speed, temps=temps,
        assigned=assigned, w_B=[terms.w_B[i] for i in range(3)],
        g_B=None if g_B is None else [g_B[i] for i in range(3)], inertia=it, acc=sums.acc,
        gen=sums.gen, mk=sums.mk, nu=sums.nu, kinetic=sums.kinetic, stiffness=stiff,
        membrane=membrane, has_membrane=has_membrane, damping=b.has_damping, uses_inv=uses_inv,
        uses_etad=(b.has_damping or any(n.startswith("ed_") for n, _ in it.locals)
                   or any(n.startswith("etad[") for n in _names([e for _, e in sums.nu]))),
        frame_ops=after, ops=ops)


@dataclass
class LoadTerms:
    index: int
    k: int
    body: str
    force: bool
    world: bool
    profile: bool
    M: int
    modal_coord: int
    modal_speed: int

    @property
    def ki(self):
        return self.k - 1


@dataclass(frozen=True)
class Run:
    """A contiguous run of n speeds: extended indices u .. u + n - 1, in their set from y."""
    u: int
    y: int
    n: int


def runs(indices, position):
    """Maximal runs of consecutive extended speed indices (and consecutive positions in their set)."""
    out = []
    for j in indices:
        last = out[-1] if out else None
        if last and j == last.u + last.n and position(j) == last.y + last.n:
            out[-1] = Run(last.u, last.y, last.n + 1)
        else:
            out.append(Run(j, position(j), 1))
    return out


@dataclass
class Reduction:
    """b y' = f from B, F: blocks of the free speeds' runs, the prescribed accelerations' terms."""
    free: List[Run]
    prescribed: List[Run]
    tail: bool  # the free speeds are the last ny: b, f are B's bottom-right corner, F's tail


def reduction(model):
    pos = lambda j: model.speeds[j].index_in_set
    free = runs(model.free_speeds(), pos)
    tail = len(free) == 1 and free[0].u + free[0].n == model.nu
    return Reduction(free=free, prescribed=runs(model.prescribed_speeds(), pos), tail=tail)


def mass_pattern(model, inward):
    """b's structural pattern (ny x ny, symmetric, row-major): the entries of B that the composite
    recursion writes, at the free speeds' positions in y. Everything else in b stays zero (DynamicsT's
    constructor clears B, and the assembly only assigns the entries it writes), so a factorisation may
    eliminate over this pattern alone."""
    pos = {s.index: s.index_in_set for s in model.speeds if not s.prescribed}
    pattern = [[False] * model.ny for _ in range(model.ny)]
    entries = [(st[1], st[2]) for ib in inward for st in ib.statements if st[0] == "B"]
    entries += [(r, st[2]) for ib in inward for st in ib.statements if st[0] == "walk" for r in st[3]]
    for r, c in entries:
        if r in pos and c in pos:
            pattern[pos[r]][pos[c]] = pattern[pos[c]][pos[r]] = True
    return pattern


@dataclass
class SymmetricCopies:
    """B's lower triangle and b from the entries the recursion writes, one statement each, where they are
    few: mirror holds (r, c), r < c, for B(c, r) = B(r, c); b holds (i, j, r, c) for b(i, j) = B(r, c)."""
    mirror: List[Tuple[int, int]]
    b: List[Tuple[int, int, int, int]]


# Above this share of B's upper triangle written, or this many statements, the whole triangle and block are
# copied (Eigen's loops): kane_beam_axial's recursion writes 30 of its 153 entries, where the whole copies cost
# 910 instructions per quasi-static right-hand side (callgrind of the adams-bashforth3 run, 2,006 of them).
SYMMETRIC_COPIES_SHARE = 0.5
SYMMETRIC_COPIES_MAX = 2000


def symmetric_copies(model, inward):
    """SymmetricCopies of the entries the composite recursion writes (its "B" and "walk" statements, upper
    triangle), or None where the whole copies are the cheaper code."""
    entries = {(st[1], st[2]) for ib in inward for st in ib.statements if st[0] == "B"}
    if any(r > c for r, c in entries):
        raise ValueError("the composite recursion writes B below its diagonal")
    # detail::walk_column() writes B(min(r, c), max(r, c)).
    entries |= {(min(r, st[2]), max(r, st[2])) for ib in inward for st in ib.statements if st[0] == "walk"
                for r in st[3]}
    nu = model.nu
    mirror = sorted((r, c) for r, c in entries if r < c)
    pos = {sp.index: sp.index_in_set for sp in model.speeds if not sp.prescribed}
    b = [(pos[r], pos[c], r, c) for r, c in entries if r in pos and c in pos]
    b += [(pos[c], pos[r], r, c) for r, c in entries if r != c and r in pos and c in pos]
    if len(entries) > SYMMETRIC_COPIES_SHARE * nu * (nu + 1) / 2 or len(mirror) + len(b) > SYMMETRIC_COPIES_MAX:
        return None
    return SymmetricCopies(mirror=mirror, b=sorted(b))


@dataclass
class PrescribedRow:
    """One prescribed speed's row of lambda_p = B_py y' + B_pp u'_p - F_p (kanegen::prescribed_forces()):
    the entries of B's row that the composite recursion writes, as (position in y or u'_p, speed)."""
    speed: int  # the prescribed speed's index in u
    free: List[Tuple[int, int]]
    prescribed: List[Tuple[int, int]]


def prescribed_rows(model, inward):
    """The prescribed speeds' rows of B over the entries the recursion writes (B is symmetric; both
    triangles are filled before the reduction), in the order of the runtime's sums: the free speeds by
    their position in y, then the prescribed ones by theirs in u'_p."""
    written = set()
    entries = [(st[1], st[2]) for ib in inward for st in ib.statements if st[0] == "B"]
    entries += [(r, st[2]) for ib in inward for st in ib.statements if st[0] == "walk" for r in st[3]]
    for r, c in entries:
        written |= {(r, c), (c, r)}
    by_position = lambda prescribed: sorted((s.index_in_set, s.index) for s in model.speeds if s.prescribed == prescribed)
    free, presc = by_position(False), by_position(True)
    return [PrescribedRow(speed=e, free=[(j, c) for j, c in free if (e, c) in written],
                          prescribed=[(j, c) for j, c in presc if (e, c) in written]) for _, e in presc]


def held_speeds(model, topo, bodies):
    """The speeds (positions in y) that QuasiStaticAxial holds when every beam's axial coordinates are
    quasi-static: each beam's axial modes, beam by beam in body order, modes in order (its axial_speeds_)."""
    out = []
    for bd in sorted(bodies, key=lambda bd: bd.k):
        b = topo.body(bd.k)
        out += [model.speeds[b.modal_speed + r].index_in_set for r in b.axial_modes]
    return out


def held_pattern(pattern, held):
    """b's pattern with the held speeds' rows and columns cleared to the diagonal (detail::hold_speeds())."""
    held = set(held)
    n = len(pattern)
    return [[pattern[i][j] and (i == j or (i not in held and j not in held)) for j in range(n)] for i in range(n)]


def _invariant(name):
    """A model constant the generated code reads: the bodies' inertia invariants and modal data."""
    return name.startswith(("inv.", "md."))


def _constant_names(bodies):
    """The inertia terms (c_i, J_ij, G_i_r of dynamics.inertia_terms) of each body that are built from
    its invariants alone: those of a rigid body, where there are no modal coordinates."""
    varying = ("e_", "ed_", "wB_")
    out = set()
    for bd in bodies:
        for name, expr in bd.inertia.defs:
            if not any(str(x).startswith(varying) for x in sp.sympify(expr).free_symbols):
                out.add((bd.k, name))
    return out


def constant_mass(model, bodies, inward):
    """Whether b depends on nothing that changes in a run (the state, the time, the options): every entry
    of B between two free speeds that the composite recursion writes is built from the bodies' inertia
    invariants and numbers alone, through the workspace entries it reads. So it is where the free speeds
    are the modal speeds of beams whose composite no child's motion reaches: a beam on prescribed joints
    (the Kane beam, the manipulator's flexible link), whose block is the modal mass, the identity of
    mass-normalised modes. The evaluator then factorises b once (GeneratedEvaluator). Conservative: any
    kinematics result (a joint's rotation, a profile's angle) or column-walk loop counts as varying."""
    constant_terms = _constant_names(bodies)

    def term_constant(k, sym):
        name = str(sym)
        return _invariant(name) or (k, name) in constant_terms

    # The workspace entries ws.Mk<ki>(i, j): the body's own M_k on the way out, then what its children add.
    mk = {}
    for bd in bodies:
        for i, j, v in bd.mk:
            mk[composite.mk_name(bd.k - 1, i, j)] = all(term_constant(bd.k, x) for x in sp.sympify(v).free_symbols)
    locals_ = set()  # the inward pass's locals that are constant

    def constant(expr):
        for x in sp.sympify(expr).free_symbols:
            name = str(x)
            if not (name in locals_ or mk.get(name, False) or _invariant(name)):
                return False
        return True

    free = {s.index for s in model.speeds if not s.prescribed}
    for ib in inward:  # leaves first: a child's accumulations come before its parent reads them
        for st in ib.statements:
            kind = st[0]
            if kind == "local":
                if constant(st[2]):
                    locals_.add(st[1])
            elif kind == "acc":
                mk[st[1]] = (st[2] or mk.get(st[1], False)) and constant(st[3])
            elif kind == "B":
                if st[1] in free and st[2] in free and not constant(st[3]):
                    return False
            elif kind == "walk":
                if st[2] in free and any(r in free for r in st[3]):
                    return False
    return True


@dataclass
class WalkBody:
    """A body as the column walk's loop reads it (kanegen/engine/column_walk.hpp's WalkBody)."""
    parent: int
    modal_speed: int
    n_modes: int
    joint_speeds: List[int]  # kin.S's column order

    def initializer(self):
        js = self.joint_speeds + [0] * (6 - len(self.joint_speeds))
        return "{%d, %d, %d, %d, {{%s}}}" % (self.parent, self.modal_speed, self.n_modes, len(self.joint_speeds),
                                             ", ".join(str(j) for j in js))


def walk_bodies(topo, outs):
    out = []
    for o in outs:
        b = topo.body(o.k)
        out.append(WalkBody(parent=topo.parent[o.k], modal_speed=b.modal_speed if b.n_modes else 0,
                            n_modes=b.n_modes, joint_speeds=sorted(o.map.S)))
    return out


@dataclass
class MembraneProducts:
    """One beam's products for the membrane guess of quasi-static axial coordinates
    (GeneratedModel::membrane_products, runtime/src/engine/quasi_static_axial.cpp): for its j-th axial
    mode, the rows i of G_j eta that can be non-zero, each with its columns s, ascending as the runtime's
    loop over G_j's non-zeros sums them, so that both give the same bits."""
    k: int
    M: int
    modes: List[List[Tuple[int, List[int]]]]  # modes[j]: (row i, columns s) of G_j's pattern
    # Where every G_j has the same non-empty pattern (the bundled beams'): its entries packed mode-innermost,
    # [row i][column s][mode j], from `pack_offset` of GeneratedModel's membrane pack; each product is then a
    # loop over the modes, which the compiler vectorises. None: each mode unrolled on its own.
    shared: Optional[List[Tuple[int, List[int]]]] = None
    pack_offset: int = 0


def membrane_products(topo, bodies):
    """The beams whose geometric stiffening is generated (BodyDynamics.has_membrane) and their G_j
    patterns, row by row."""
    out = []
    offset = 0
    for bd in bodies:
        if not bd.has_membrane:
            continue
        b = topo.body(bd.k)
        M = b.n_modes
        modes = []
        for pat in b.G_axial_patterns:
            rows = [(i, [s for s in range(M) if pat[i + M * s] == "1"]) for i in range(M)]
            modes.append([(i, cols) for i, cols in rows if cols])
        shared = modes[0] if modes and modes[0] and all(m == modes[0] for m in modes) else None
        out.append(MembraneProducts(k=bd.k, M=M, modes=modes, shared=shared, pack_offset=offset))
        if shared:
            offset += len(modes) * sum(len(cols) for _, cols in shared)
    return out


def membrane_pack_size(products):
    """The membrane pack's length: every shared pattern's entries, for all its modes."""
    return sum(len(p.modes) * sum(len(cols) for _, cols in p.shared) for p in products if p.shared)


@dataclass
class DynamicsContext:
    bodies: List[BodyDynamics]
    inward: List[composite.InwardBody]  # from the last body to the first
    gravity: Optional[List[float]]  # None when gravity is zero
    loads: List[LoadTerms]
    reduction: Reduction
    mass_pattern: List[List[bool]]  # b's structural non-zeros, row-major
    symmetric_copies: Optional[SymmetricCopies]  # None: B's lower triangle and b copied whole
    constant_mass: bool  # b is the same at every state, time and option (constant_mass())
    membrane_products: List[MembraneProducts]
    membrane_pack: int  # membrane_pack_size() of them
    inertia_pack: int  # the bodies' inertia.reads, all of them
    prescribed_rows: List[PrescribedRow]
    held_speeds: List[int]  # held_speeds()
    held_ldlt: Optional[ldlt.Kernel]  # the LDL^T of b with them held, None without any
    walk_bodies: Optional[List[WalkBody]]  # the column walk's table, None when it is unrolled
    ldlt: ldlt.Kernel  # b's LDL^T over that pattern
    uses_opt: bool
    uses_cmath: bool
    ops: int


def dynamics_context(model, topo, outs, syms, column_walk="auto"):
    """Per body its own terms, the composite recursion (its column walk in the form `column_walk`,
    composite.WALK_FORMS), the applied loads, the reduction to b y' = f and b's LDL^T."""
    own = [_own_terms(topo, o, model.gravity) for o in outs]
    inward = composite.inward_pass(topo, outs, [_mk_pattern(w, o) for w, o in zip(own, outs)], column_walk)
    # The bodies' own steps with what the recursion reads: on a body whose joints leave DOFs locked, the entries
    # of M_k and gen_k that reach no free or prescribed speed (the Kane beam's out-of-plane moments, J_00, J_11).
    live = composite.workspace_reads(inward)
    bodies = [body_dynamics(model, o, live, w) for w, o in zip(own, outs)]
    looped = any(st[0] == "walk" for ib in inward for st in ib.statements)
    def reads_of(exprs):
        return sorted(((n, syms.accessors[n]) for n in _names(exprs) if n in syms.accessors),
                      key=lambda x: emit.natural_key(x[0]))

    for bd in bodies:
        bd.reads = reads_of([e for _, e in bd.temps + bd.assigned + bd.acc + bd.gen + bd.nu + bd.stiffness]
                            + [e for _, _, e in bd.mk] + bd.w_B + (bd.g_B or []) + [bd.kinetic])
    for ib in inward:
        ib.reads = reads_of([st[-1] for st in ib.statements])
    loads = []
    for i, l in enumerate(model.loads):
        b = topo.body(l.body)
        loads.append(LoadTerms(index=i, k=l.body, body=b.name, force=l.kind == "force", world=l.frame == "world",
                               profile=l.has_profile, M=b.n_modes, modal_coord=b.modal_coord, modal_speed=b.modal_speed))
    pattern = mass_pattern(model, inward)
    held = held_speeds(model, topo, bodies)
    inertia_pack = 0
    for bd in bodies:
        bd.pack_offset = inertia_pack
        inertia_pack += len(bd.inertia.reads)
    products = membrane_products(topo, bodies)
    return DynamicsContext(bodies=bodies, inward=inward, ldlt=ldlt.kernel(pattern), gravity=None if model.gravity_zero else list(model.gravity),
                           loads=loads, reduction=reduction(model),
                           mass_pattern=pattern, symmetric_copies=symmetric_copies(model, inward),
                           constant_mass=constant_mass(model, bodies, inward),
                           membrane_products=products, membrane_pack=membrane_pack_size(products),
                           inertia_pack=inertia_pack,
                           prescribed_rows=prescribed_rows(model, inward), held_speeds=held,
                           held_ldlt=ldlt.kernel(held_pattern(pattern, held)) if held else None,
                           walk_bodies=walk_bodies(topo, outs) if looped else None, uses_opt=any(bd.has_membrane for bd in bodies),
                           uses_cmath=emit.needs_cmath([e for bd in bodies for _, e in bd.temps + bd.assigned
                                                        + bd.inertia.temps + bd.inertia.assigned]
                                                       + [st[-1] for ib in inward for st in ib.statements]),
                           ops=sum(bd.ops for bd in bodies) + sum(ib.ops for ib in inward))
