"""Symbolic tree walk at generation time: the recursion of runtime/src/engine/multibody_eval.cpp.

Each body's results (R_WB, p_WBo, w_WB, v_WBo, a_bias, alpha_bias and the composite recursion's
inputs) are expressed in the coordinates q_i, extended speeds u_j, prescribed joint values and run-time
constants (the connection-point shapes), and in the parent's results. A parent result that is a
number (a constant rotation, a zero) enters its children as that number, so the zeros of the
scene propagate; any other parent result enters as the symbol of the local variable that holds
it, so expressions stay the size of one recursion step (the generated code keeps the same
order, body by body).

The partial velocities W, V (the generic engine's per-body form) are not formed: the composite
recursion maps velocities from parent to child and never needs them, and their columns grow as the
tree's speeds do, so for a chain of N bodies they were O(N^2) of the generated kinematics (60 % of
the lines at 12 flexible links) for tests alone.
"""

import math
from dataclasses import dataclass
from typing import Dict, Optional

import sympy as sp

from . import emit


def vec(a, b, c):
    return sp.Matrix([a, b, c])


def zero3():
    return sp.zeros(3, 1)


def cross(a, b):
    return sp.Matrix([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def axis_rotation(axis, c, s):
    R = sp.eye(3)
    i, j = (axis + 1) % 3, (axis + 2) % 3
    R[i, i] = c
    R[i, j] = -s
    R[j, i] = s
    R[j, j] = c
    return R


def quaternion_rotation(w, x, y, z):
    """Eigen's normalized().toRotationMatrix(), written out."""
    n = sp.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    tx, ty, tz = 2 * x, 2 * y, 2 * z
    twx, twy, twz = tx * w, ty * w, tz * w
    txx, txy, txz = tx * x, ty * x, tz * x
    tyy, tyz, tzz = ty * y, tz * y, tz * z
    return sp.Matrix([[1 - (tyy + tzz), txy - twz, txz + twy],
                      [txy + twz, 1 - (txx + tzz), tyz - twx],
                      [txz - twy, tyz + twx, 1 - (txx + tyy)]])


def num(x):
    """A model constant as an exact sympy number when it is an integer, else a double Float."""
    x = float(x)
    if x == int(x) and abs(x) < 2 ** 31:
        return sp.Integer(int(x))
    return sp.Float(x, 17)


class Symbols:
    """Run-time inputs of the generated code (name -> the Ref that initialises it) and the places
    where later code reads a body's results (name -> Ref)."""

    def __init__(self):
        self.inputs = {}
        self.accessors = {}

    def get(self, name, source):
        self.inputs[name] = source
        return sp.Symbol(name, real=True)

    def q(self, i):
        return self.get("q_%d" % i, emit.ref("q", [i]))

    def u(self, j):
        return self.get("u_%d" % j, emit.ref("out.u", [j]))


@dataclass
class BodyKinematics:
    """The outputs of one body (entries are symbols of locals or numbers) and what children read."""
    k: int
    R_WB: sp.Matrix
    p_WBo: sp.Matrix
    w_WB: sp.Matrix
    v_WBo: sp.Matrix
    a_bias: sp.Matrix
    alpha_bias: sp.Matrix
    map: Optional["ParentMap"] = None  # None for a body on ground


@dataclass
class ParentMap:
    """The composite recursion's inputs of one body (runtime MultibodyData::ParentMap), body
    components: (v, omega) = T (v, omega, eta')_parent + S u_joint with T = [R_BP, -R_BP [r_P x],
    Tm_v; 0, R_BP, Tm_w]. S: each of the joint's own speeds -> its 6 x 1 column."""
    R_BP: Optional[sp.Matrix]  # None (and r_P, Tm) on ground
    r_P: Optional[sp.Matrix]  # O_parent -> O_k, parent components
    Tm: Optional[sp.Matrix]  # 6 x (parent's modes)
    S: Dict[int, sp.Matrix]


@dataclass
class JointFrame:
    """The joint frame n^{k*} at the connection point: orientation and motion (world components),
    before the joint's own translation and rotation."""
    R_WJ: sp.Matrix
    p_WJ: sp.Matrix
    w_WJ: sp.Matrix
    v_WJ: sp.Matrix
    alpha_WJ: sp.Matrix
    a_WJ: sp.Matrix


@dataclass
class ConnectionPoint:
    """Where and how the connection point sits on the parent, in parent components: offset d_P and
    its rate, rotation C of the deformation, E th_d its angular velocity and Ed_thd the bias."""
    d_P: sp.Matrix
    dd_P: sp.Matrix
    C: sp.Matrix
    E: sp.Matrix
    th_d: sp.Matrix
    Ed_thd: sp.Matrix
    phi: Optional[sp.Matrix] = None
    psi: Optional[sp.Matrix] = None


def _known(body_index, kind, j, d, syms):
    """(value, rate) of a joint DOF that is not free: literals when locked, profile samples else."""
    if d.mode == "locked":
        return num(d.locked_value), sp.Integer(0)
    pre = "%s%d_%d" % (kind, body_index, j)
    src = "ps_%s" % pre
    th = syms.get("pq_" + pre, emit.ref(src, ".q"))
    thd = syms.get("u_%d" % d.speed, emit.ref(src, ".qd"))
    return th, thd


def _symbolise(expr, name, defs, access=None, accessors=None):
    """A parent's result as a number if it is one, else as the symbol of its local variable
    (`access`: where the generated code stores it, for code that reads the results later)."""
    if expr.is_Number:
        return expr
    s = sp.Symbol(name, real=True)
    defs.append((name, expr))
    if accessors is not None:
        accessors[name] = access
    return s


def _connection_point(b, k, pb, syms):
    """The connection point of body k on its parent pb: fixed, or moving with a flexible parent's
    deformation through the shapes phi*, psi* (run-time data where the mask allows a non-zero)."""
    d_P = sp.Matrix([num(x) for x in b.joint_position])
    if not b.joint_on_beam:
        return ConnectionPoint(d_P=d_P, dd_P=zero3(), C=sp.eye(3), E=sp.eye(3), th_d=zero3(), Ed_thd=zero3())
    M = pb.n_modes
    phi, psi = sp.zeros(3, M), sp.zeros(3, M)
    for i in range(3):
        for r in range(M):
            if b.phi_mask[i][r]:
                phi[i, r] = syms.get("jphi%d_%d_%d" % (k, i, r), emit.ref("mb_.bodies", [k - 1], ".joint_shape.phi", (i, r)))
            if b.psi_mask[i][r]:
                psi[i, r] = syms.get("jpsi%d_%d_%d" % (k, i, r), emit.ref("mb_.bodies", [k - 1], ".joint_shape.psi", (i, r)))
    eta = sp.Matrix([syms.q(pb.modal_coord + r) for r in range(M)])
    etad = sp.Matrix([syms.u(pb.modal_speed + r) for r in range(M)])
    th, th_d = psi * eta, psi * etad
    Rx = axis_rotation(0, sp.cos(th[0]), sp.sin(th[0]))
    Ry = axis_rotation(1, sp.cos(th[1]), sp.sin(th[1]))
    e1, a2, a3 = vec(1, 0, 0), Rx * vec(0, 1, 0), Rx * Ry * vec(0, 0, 1)
    w1 = e1 * th_d[0]
    w12 = w1 + a2 * th_d[1]
    return ConnectionPoint(d_P=vec(num(b.joint_arc_length), 0, 0) + phi * eta, dd_P=phi * etad,
                           C=Rx * Ry * axis_rotation(2, sp.cos(th[2]), sp.sin(th[2])),
                           E=sp.Matrix.hstack(e1, a2, a3), th_d=th_d,
                           Ed_thd=cross(w1, a2) * th_d[1] + cross(w12, a3) * th_d[2], phi=phi, psi=psi)


def _joint_frame(topo, b, k, parents, syms):
    """Stage 1: the joint frame n^{k*}, from ground or from the parent's results through the
    connection point (paper eqs. 14, 28, 29 for a point on a flexible parent). Returns it and the
    ConnectionPoint (None on ground)."""
    R_PJ = sp.Matrix([[num(x) for x in row] for row in b.R_PJ])
    if b.parent == 0:
        return JointFrame(R_WJ=R_PJ, p_WJ=sp.Matrix([num(x) for x in b.joint_position]), w_WJ=zero3(),
                          v_WJ=zero3(), alpha_WJ=zero3(), a_WJ=zero3()), None
    pk, pb = parents[b.parent], topo.body(b.parent)
    R_WP, w_P = pk.R_WB, pk.w_WB
    cp = _connection_point(b, k, pb, syms)
    r_W = R_WP * cp.d_P
    rd_W = R_WP * cp.dd_P
    wrel_W = R_WP * (cp.E * cp.th_d)
    return JointFrame(
        R_WJ=R_WP * cp.C * R_PJ, p_WJ=pk.p_WBo + r_W, w_WJ=w_P + wrel_W,
        v_WJ=pk.v_WBo + cross(w_P, r_W) + rd_W,
        alpha_WJ=pk.alpha_bias + cross(w_P, wrel_W) + R_WP * cp.Ed_thd,
        a_WJ=pk.a_bias + cross(pk.alpha_bias, r_W) + cross(w_P, cross(w_P, r_W)) + 2 * cross(w_P, rd_W)), cp


def _translate(b, k, jf, syms):
    """Stage 2: the joint's translation zeta along n^{k*}. Returns the origin's p, v, a_bias and
    zeta (joint components)."""
    zeta, zetad = zero3(), zero3()
    for t in b.translations:
        if t.free:
            zeta[t.axis], zetad[t.axis] = syms.q(t.coord), syms.u(t.speed)
        else:
            zeta[t.axis], zetad[t.axis] = _known(k, "tr", t.index, t, syms)
    rho_W = jf.R_WJ * zeta
    zetad_W = jf.R_WJ * zetad
    p_WBo = jf.p_WJ + rho_W
    v_WBo = jf.v_WJ + cross(jf.w_WJ, rho_W) + zetad_W
    a_bias = (jf.a_WJ + cross(jf.alpha_WJ, rho_W) + cross(jf.w_WJ, cross(jf.w_WJ, rho_W))
              + 2 * cross(jf.w_WJ, zetad_W))
    return p_WBo, v_WBo, a_bias, zeta


def _rotate(b, k, jf, syms):
    """Stage 3: the rotation of n^k relative to n^{k*} (Euler parameters or an angle sequence).
    Returns R_WB, w_WB, alpha_bias, R_JB and the rotation speeds' axes (joint components)."""
    R_JB = sp.eye(3)
    axes = {}
    wrel_J, wreld_bias_J = zero3(), zero3()
    if b.quaternion:
        c = b.quat_coord
        R_JB = quaternion_rotation(syms.q(c), syms.q(c + 1), syms.q(c + 2), syms.q(c + 3))
        wrel_J = vec(syms.u(b.quat_speed), syms.u(b.quat_speed + 1), syms.u(b.quat_speed + 2))
        for a in range(3):
            axes[b.quat_speed + a] = sp.eye(3)[:, a]
    for ang in ([] if b.quaternion else b.angles):
        if ang.free:
            th, thd = syms.q(ang.coord), syms.u(ang.speed)
        else:
            th, thd = _known(k, "ang", ang.index, ang, syms)
        axis_J = R_JB[:, ang.axis]
        wreld_bias_J = wreld_bias_J + cross(wrel_J, axis_J) * thd
        wrel_J = wrel_J + axis_J * thd
        if ang.speed >= 0:
            axes[ang.speed] = axis_J
        if ang.mode == "locked":
            cs, sn = num(math.cos(ang.locked_value)), num(math.sin(ang.locked_value))
        else:
            cs, sn = sp.cos(th), sp.sin(th)
        R_JB = R_JB * axis_rotation(ang.axis, cs, sn)
    wrel_W = jf.R_WJ * wrel_J
    return (jf.R_WJ * R_JB, jf.w_WJ + wrel_W, jf.alpha_WJ + cross(jf.w_WJ, wrel_W) + jf.R_WJ * wreld_bias_J,
            R_JB, axes)


def _parent_map(b, pb, cp, zeta, R_JB, axes):
    """Stage 3b: the composite recursion's inputs (ParentMap) from the joint's own rotations and
    offsets, so that a revolute joint's map is its elementary rotation, not a product of world
    rotations. S holds every own joint speed; T is None on ground."""
    R_JB_T = R_JB.T
    S = {}
    for t in b.translations:
        if t.speed >= 0:
            S[t.speed] = sp.Matrix.vstack(R_JB_T * sp.eye(3)[:, t.axis], zero3())
    for j in sorted(axes):
        S[j] = sp.Matrix.vstack(zero3(), R_JB_T * axes[j])
    if cp is None:
        return ParentMap(R_BP=None, r_P=None, Tm=None, S=S)
    R_PJ = cp.C * sp.Matrix([[num(x) for x in row] for row in b.R_PJ])
    R_BP = (R_PJ * R_JB).T
    rho_P = R_PJ * zeta
    M = pb.n_modes
    Tm = sp.zeros(6, M)
    if b.joint_on_beam:
        Epsi = cp.E * cp.psi
        for r in range(M):
            Tm[0:3, r] = R_BP * (cp.phi[:, r] - cross(rho_P, Epsi[:, r]))
            Tm[3:6, r] = R_BP * Epsi[:, r]
    return ParentMap(R_BP=R_BP, r_P=cp.d_P + rho_P, Tm=Tm, S=S)


def _as_locals(k, R_WB, p_WBo, w_WB, v_WBo, a_bias, alpha_bias, pmap, syms):
    """Stage 4: every result that is not a number becomes a local of the generated code (children
    see the local's symbol). Returns the BodyKinematics and the (local, expression) list."""
    ki, defs, acc = k - 1, [], syms.accessors

    def mat(name, fld, M):
        R = sp.zeros(M.rows, M.cols)
        for i in range(M.rows):
            for j in range(M.cols):
                if M.cols > 1:
                    R[i, j] = _symbolise(M[i, j], "%s%d_%d%d" % (name, ki, i, j), defs, emit.ref("kin." + fld, [ki], (i, j)), acc)
                else:
                    R[i, j] = _symbolise(M[i, j], "%s%d_%d" % (name, ki, i), defs, emit.ref("kin." + fld, [ki, i]), acc)
        return R

    out = BodyKinematics(k=k, R_WB=mat("R", "R_WB", R_WB), p_WBo=mat("p", "p_WBo", p_WBo),
                         w_WB=mat("w", "w_WB", w_WB), v_WBo=mat("v", "v_WBo", v_WBo),
                         alpha_bias=mat("al", "alpha_bias", alpha_bias), a_bias=mat("a", "a_bias", a_bias))
    sc = {j: c for c, j in enumerate(sorted(pmap.S))}  # the speed's column of kin.S

    def entries(name, fld, M, col=lambda j: j):
        return sp.Matrix(M.rows, M.cols, lambda i, j: _symbolise(
            M[i, j], "%s%d_%d_%d" % (name, ki, i, col(j)), defs, emit.ref("kin." + fld, [ki], (i, col(j))), acc))

    S = {j: entries("S", "S", pmap.S[j], lambda _, j=j: sc[j]) for j in sorted(pmap.S)}
    if pmap.R_BP is None:
        out.map = ParentMap(R_BP=None, r_P=None, Tm=None, S=S)
    else:
        out.map = ParentMap(R_BP=entries("RBP", "R_BP", pmap.R_BP), r_P=entries("rP", "p_PoBo_P", pmap.r_P),
                            Tm=entries("Tm", "Tm", pmap.Tm), S=S)
    return out, defs


def body_kinematics(topo, k, parents, syms):
    """Returns (outputs, defs): outputs a BodyKinematics whose entries are symbols or numbers,
    defs the (local name, expression) list that computes them, in order."""
    b = topo.body(k)
    jf, cp = _joint_frame(topo, b, k, parents, syms)
    p_WBo, v_WBo, a_bias, zeta = _translate(b, k, jf, syms)
    R_WB, w_WB, alpha_bias, R_JB, axes = _rotate(b, k, jf, syms)
    pmap = _parent_map(b, topo.body(b.parent) if b.parent else None, cp, zeta, R_JB, axes)
    return _as_locals(k, R_WB, p_WBo, w_WB, v_WBo, a_bias, alpha_bias, pmap, syms)


def tree_kinematics(topo):
    """Kinematics of every body: (list of BodyKinematics, list of per-body defs, Symbols)."""
    syms = Symbols()
    outs = {}
    all_defs = []
    for k in range(1, topo.n + 1):
        o, d = body_kinematics(topo, k, outs, syms)
        outs[k] = o
        all_defs.append(d)
    return [outs[k] for k in range(1, topo.n + 1)], all_defs, syms


@dataclass
class FrameTerms:
    """The body's own terms in body components, entries symbols of locals or numbers."""
    acc: sp.Matrix  # (a, alpha, 0): bias accelerations
    v_B: sp.Matrix  # origin velocity
    w_B: sp.Matrix  # angular velocity
    g_B: Optional[sp.Matrix]  # None when gravity is zero


def body_frame_terms(topo, o, gravity):
    """The terms of body o.k in body components (multibody_eval.cpp's body_inertia_forces): acc =
    (a, alpha, 0), the velocities v_B, w_B and gravity g_B (None when gravity is zero). Returns
    (FrameTerms, defs) with defs the (name, expression) list of the non-constant entries."""
    b = topo.body(o.k)
    NB = 6 + b.n_modes
    Rt = o.R_WB.T
    acc = sp.zeros(NB, 1)
    acc[0:3, 0] = Rt * o.a_bias
    acc[3:6, 0] = Rt * o.alpha_bias
    g_B = None if all(float(x) == 0.0 for x in gravity) else Rt * sp.Matrix([num(x) for x in gravity])
    ki = o.k - 1
    defs = []

    def sym(M, tag):
        S = sp.zeros(M.rows, M.cols)
        for i in range(M.rows):
            for j in range(M.cols):
                S[i, j] = _symbolise(M[i, j], "%s%d_%d_%d" % (tag, ki, i, j), defs)
        return S

    terms = FrameTerms(acc=sym(acc, "acc"), v_B=sym(Rt * o.v_WBo, "vB"), w_B=sym(Rt * o.w_WB, "wB"),
                       g_B=None if g_B is None else sym(g_B, "gB"))
    return terms, defs
