"""Model JSON -> generated C++ files (kinematics and partial velocities)."""

import os
import re

import sympy as sp

from . import emit, inertia
from .kinematics import body_frame_terms, tree_kinematics
from .topology import Topology


def identifier(name):
    s = re.sub(r"[^A-Za-z0-9_]", "_", name)
    return ("m_" + s) if not s or s[0].isdigit() else s


def _prescribed(model):
    """(speed, sample name, body index, member, index) of every prescribed joint DOF, in speed order."""
    out = []
    for k, b in enumerate(model["bodies"], start=1):
        for kind, member in (("ang", "angles"), ("tr", "translations")):
            for d in b[member]:
                if d["mode"] == "prescribed":
                    out.append((d["speed"], "ps_%s%d_%d" % (kind, k, d["index"]), k - 1, member, d["index"]))
    return sorted(out)


def _fingerprint(model):
    """Run-time checks (C++ boolean expressions, message) that the MultibodyModel has the structure
    the code was generated for."""
    checks = [("static_cast<int>(mb.bodies.size()) == %d" % len(model["bodies"]), "number of bodies"),
              ("static_cast<int>(mb.loads.size()) == %d" % len(model["loads"]), "number of applied loads"),
              ("mb.gravity == Vec3(%s)" % ", ".join(repr(float(x)) for x in model["gravity"]), "gravity")]
    # Code generated with the stiffening terms switches them off at run time (a scenario may); code
    # generated without them cannot switch them on.
    if not model["options"]["geometric_stiffening"]:
        checks.append(("!mb.geometric_stiffening", "geometric_stiffening option (generated without it)"))
    for key in ("nq", "nu", "ny", "np"):
        checks.append(("mb.%s == %d" % (key, model[key]), key))
    for k, b in enumerate(model["bodies"]):
        checks.append(("mb.bodies[%d].invariants && invariant_pattern_within(*mb.bodies[%d].invariants, \"%s\")"
                       % (k, k, b["invariant_pattern"]),
                       "body %d (%s): inertia invariants non-zero where the generated code leaves them out" % (k + 1, b["name"])))
    for k, b in enumerate(model["bodies"]):
        if b["n_modes"] == 0:
            continue
        what = "body %d (%s): " % (k + 1, b["name"])
        checks.append(("mb.bodies[%d].modal && pattern_within(zero_pattern(mb.bodies[%d].modal->K), \"%s\")"
                       % (k, k, b["K_pattern"]), what + "modal stiffness non-zero where the generated code leaves it out"))
        checks.append(("mb.bodies[%d].modal->G_axial.size() == %d" % (k, len(b["G_axial_patterns"])),
                       what + "number of axial G matrices"))
        for j, pat in enumerate(b["G_axial_patterns"]):
            checks.append(("pattern_within(zero_pattern(mb.bodies[%d].modal->G_axial[%d]), \"%s\")" % (k, j, pat),
                           what + "axial G matrix %d non-zero where the generated code leaves it out" % j))
    for i, l in enumerate(model["loads"]):
        ld = "mb.loads[%d]" % i
        checks.append(("%s.body == %d && %s.kind == LoadKind::%s && %s.frame == LoadFrame::%s && (%s.profile != nullptr) == %s" % (
            ld, l["body"], ld, "Force" if l["kind"] == "force" else "Torque", ld,
            "World" if l["frame"] == "world" else "Body", ld, "true" if l["has_profile"] else "false"),
            "applied load %d (body, force or torque, frame, profile)" % (i + 1)))
    for k, b in enumerate(model["bodies"]):
        bb = "mb.bodies[%d]" % k
        what = "body %d (%s)" % (k + 1, b["name"])
        checks.append(("%s.parent == %d && %s.n_modes == %d && %s.flexible == %s && %s.quaternion == %s" % (
            bb, b["parent"], bb, b["n_modes"], bb, "true" if b["flexible"] else "false", bb,
            "true" if b["quaternion"] else "false"), what + ": parent, modes, kind, quaternion"))
        checks.append(("%s.joint_on_beam == %s && %s.angles.size() == %d && %s.translations.size() == %d" % (
            bb, "true" if b["joint_on_beam"] else "false", bb, len(b["angles"]), bb, len(b["translations"])),
            what + ": joint structure"))
        if b["quaternion"]:
            checks.append(("%s.quat_coord == %d && %s.quat_speed == %d" % (bb, b["quat_coord"], bb, b["quat_speed"]),
                           what + ": Euler parameters"))
        if b["n_modes"]:
            checks.append(("%s.modal_coord == %d && %s.modal_speed == %d" % (bb, b["modal_coord"], bb, b["modal_speed"]),
                           what + ": modal coordinates"))
            checks.append(("%s.modal->membrane.size() == %d && (%s.modal->damping.size() == %d) == %s" % (
                bb, b["n_membrane_elements"], bb, b["n_modes"], "true" if b["has_damping"] else "false"),
                what + ": membrane elements, damping"))
        for member in ("angles", "translations"):
            for d in b[member]:
                m = "%s.%s[%d]" % (bb, member, d["index"])
                mode = {"free": "Free", "locked": "Locked", "prescribed": "Prescribed"}[d["mode"]]
                c = "%s.axis == %d && %s.mode == DofMode::%s && %s.coord == %d && %s.speed == %d" % (
                    m, d["axis"], m, mode, m, d["coord"], m, d["speed"])
                if d["mode"] == "locked":
                    c += " && %s.locked_value == %s" % (m, repr(float(d["locked_value"])))
                checks.append((c, what + ": " + d["name"]))
        if b["joint_on_beam"]:
            for shape in ("phi", "psi"):
                for i, row in enumerate(b["joint_shape_mask"][shape]):
                    for r, nz in enumerate(row):
                        if not nz:
                            checks.append(("%s.joint_shape.%s(%d, %d) == 0.0" % (bb, shape, i, r),
                                           what + ": zero pattern of the connection-point shape"))
    return checks


def kinematics_context(model):
    topo = Topology(model)
    outs, defs, syms = tree_kinematics(topo)
    bodies = []
    total_before = total_after = 0
    used = set()
    for o, d in zip(outs, defs):
        temps, assigned, before, after, u = emit.cse_block(d, "b%d" % (o.k - 1))
        used |= u
        total_before += before
        total_after += after
        writes = []
        ki = o.k - 1

        def put(field, M, fmt):
            for i in range(M.rows):
                for j in range(M.cols):
                    writes.append(fmt % (field, ki, i, j) + " = " + emit.cxx(M[i, j]) + ";")

        put("R_WB", o.R_WB, "out.%s[%d](%d, %d)")
        for field, attr in (("p_WBo", "p_WBo"), ("w_WB", "w_WB"), ("v_WBo", "v_WBo"),
                            ("a_bias", "a_bias"), ("alpha_bias", "alpha_bias")):
            M = getattr(o, attr)
            for i in range(3):
                writes.append("out.%s[%d][%d] = %s;" % (field, ki, i, emit.cxx(M[i])))
        cols = []
        for field, D in (("W", o.W), ("V", o.V)):
            for j in sorted(D):
                for i in range(3):
                    if D[j][i] != 0:
                        cols.append("out.%s[%d](%d, %d) = %s;" % (field, ki, i, j, emit.cxx(D[j][i])))
        bodies.append(dict(k=o.k, name=model["bodies"][ki]["name"], temps=temps, assigned=assigned,
                           writes=writes, cols=cols, ops=after, ops_before=before))
    pres = _prescribed(model)
    u_src = {}
    for i, s in enumerate(model["speeds"]):
        if not s["prescribed"]:
            u_src[s["index"]] = "y[%d]" % s["index_in_set"]
    samples = []
    ud_list = []
    for speed, name, bi, member, idx in pres:
        u_src[speed] = "%s.qd" % name
        ud_list.append((model["speeds"][speed]["index_in_set"], "%s.qdd" % name))
        samples.append(dict(name=name, src="*mb_.bodies[%d].%s[%d].profile" % (bi, member, idx)))
    inputs = []
    for name in sorted(syms.inputs, key=lambda n: (n.split("_")[0], [int(x) if x.isdigit() else x for x in re.split(r"(\d+)", n)])):
        if name.startswith("u_") or name not in used:
            continue
        inputs.append((name, syms.inputs[name].replace("mb.", "mb_.")))
    used_u = sorted(int(n[2:]) for n in used if n.startswith("u_"))
    ctx_dyn = dynamics_context(model, topo, outs, syms)
    return dict(dyn=ctx_dyn, ud_list=sorted(ud_list), topo=topo, bodies=bodies, samples=samples, inputs=inputs,
                u_list=[(j, u_src[j]) for j in range(model["nu"])], used_u=used_u,
                uses_t=bool(samples), uses_q=any(n.startswith("q_") for n, _ in inputs), uses_mb=bool(samples) or any(n.startswith("jp") for n, _ in inputs),
                ops=total_after, ops_before=total_before, fingerprint=_fingerprint(model))


def dynamics_context(model, topo, outs, syms):
    """Per body: the Kane assembly (P, acc, w_B, g_B symbolic; M_k, h_k unrolled over the inertia
    invariants' non-zero pattern; the products over the non-zero entries only)."""
    gravity_on = not model["gravity_zero"]
    bodies = []
    used = set()
    total = 0
    for o in outs:
        b = topo.body(o.k)
        cols, defs, terms = body_frame_terms(topo, o, model["gravity"])
        temps, assigned, before, after, u = emit.cse_block(defs, "d%d" % (o.k - 1))
        total += after
        used |= u
        M = b["n_modes"]
        P = terms["P"]
        w_B = ", ".join(emit.cxx(terms["w_B"][i]) for i in range(3))
        g_B = None if terms["g_B"] is None else ", ".join(emit.cxx(terms["g_B"][i]) for i in range(3))
        inert = inertia_context(b, o.k - 1)
        assembly, ops_a = assembly_statements(P, terms["acc"], inert, cols, 6 + M)
        forces, ops_f = force_statements(P, cols, 6 + M, inert)
        ops_i = inertia_cse(inert, assembly + forces, terms["g_B"] is not None)
        stiff, condensed, ops_s = stiffness_statements(b) if M else ([], [], 0)
        total += ops_i + ops_a + ops_f + ops_s
        bodies.append(dict(k=o.k, ki=o.k - 1, name=b["name"], M=M, NB=6 + M, NC=len(cols), cols=cols, inertia=inert,
                           temps=temps, assigned=assigned, assembly=assembly, forces=forces, stiffness=stiff, condensed=condensed, w_B=w_B, g_B=g_B, ops=after,
                           modal_coord=b["modal_coord"], modal_speed=b["modal_speed"],
                           membrane=b["n_membrane_elements"] > 0 and model["options"]["geometric_stiffening"],
                           damping=b["has_damping"]))
    reads = sorted(((n, syms.accessors[n]) for n in used if n in syms.accessors),
                   key=lambda x: [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", x[0])])
    free = [s["index"] for s in model["speeds"] if not s["prescribed"]]
    pres = [s["index"] for s in model["speeds"] if s["prescribed"]]
    loads = []
    for i, l in enumerate(model["loads"]):
        b = topo.body(l["body"])
        loads.append(dict(index=i, k=l["body"], ki=l["body"] - 1, body=b["name"], force=l["kind"] == "force",
                          world=l["frame"] == "world", profile=l["has_profile"], M=b["n_modes"],
                          modal_coord=b["modal_coord"], modal_speed=b["modal_speed"]))
    return dict(bodies=bodies, reads=reads, gravity_on=gravity_on, loads=loads, gravity=[repr(float(x)) for x in model["gravity"]],
                free=free, pres=pres, ops=total)


def inertia_context(b, ki):
    """M_k(eta) and h_k of one body unrolled over its invariants' possibly non-zero entries
    (inertia.py): reads of the invariants, CSE temporaries, and the statements that fill Mk, gen
    (= -h_k) and the first moment c."""
    M = b["n_modes"]
    inv = inertia.Invariants(M, b["invariant_pattern"], "i%d" % ki)
    eta = [sp.Symbol("e_%d" % r, real=True) for r in range(M)]
    etad = [sp.Symbol("ed_%d" % r, real=True) for r in range(M)]
    w = [sp.Symbol("wB_%d" % i, real=True) for i in range(3)]
    c, J, G, h = inertia.body_inertia_terms(inv, eta, etad, w)
    defs = [("c_%d" % i, c[i]) for i in range(3) if c[i] != 0]
    defs += [("J_%d%d" % (i, j), J[i, j]) for i in range(3) for j in range(i, 3) if J[i, j] != 0]
    defs += [("G_%d_%d" % (i, r), G[i, r]) for r in range(M) for i in range(3) if G[i, r] != 0]
    defs += [("h_%d" % i, h[i]) for i in range(6 + M) if h[i] != 0]
    # The non-zero entries of M_k (symmetric): mass, [c x], J, C1, Gamma, Me.
    mk = {}

    def put(i, j, v):
        mk[(i, j)] = v
        mk[(j, i)] = v

    for i in range(3):
        put(i, i, "inv.mass")
    skew = {(0, 1): (2, "-"), (0, 2): (1, ""), (1, 0): (2, ""), (1, 2): (0, "-"), (2, 0): (1, "-"), (2, 1): (0, "")}
    for (i, j), (k, sign) in skew.items():
        if c[k] != 0:
            put(3 + i, j, "(-c_%d)" % k if sign else "c_%d" % k)  # (omega, v) block: [c x]
    for i in range(3):
        for j in range(i, 3):
            if J[i, j] != 0:
                put(3 + i, 3 + j, "J_%d%d" % (i, j))
    for r in range(M):
        for i in range(3):
            if inv["C1"][i, r] != 0:
                put(i, 6 + r, "inv.C1(%d, %d)" % (i, r))
            if G[i, r] != 0:
                put(3 + i, 6 + r, "G_%d_%d" % (i, r))
        for s_ in range(M):
            if inv["Me"][r, s_] != 0:
                mk[(6 + r, 6 + s_)] = "inv.Me(%d, %d)" % (r, s_)
    h_nz = {i: "h_%d" % i for i in range(6 + M) if h[i] != 0}
    return dict(defs=defs, inv=inv, M=M, ki=ki, mk=mk, h=h_nz, c_zero=[c[i] == 0 for i in range(3)])


def inertia_cse(inert, lines, uses_c):
    """CSE of the inertia terms the assembly `lines` consume (and c when gravity needs it)."""
    consumed = set(re.findall(r"[A-Za-z_][A-Za-z_0-9]*", " ".join(lines)))
    if uses_c:
        consumed |= {"c_0", "c_1", "c_2"}
    defs = [(n, e) for n, e in inert["defs"] if n in consumed]
    temps, assigned, before, after, used = emit.cse_block(defs, "m%d" % inert["ki"])
    inv, M = inert["inv"], inert["M"]
    inert["reads"] = [(n, inv.accessors[n]) for n in sorted(used) if n in inv.accessors]
    inert["locals"] = [("e_%d" % r, "eta[%d]" % r) for r in range(M) if "e_%d" % r in used]
    inert["locals"] += [("ed_%d" % r, "etad[%d]" % r) for r in range(M) if "ed_%d" % r in used]
    inert["locals"] += [("wB_%d" % i, "w_B[%d]" % i) for i in range(3) if "wB_%d" % i in used]
    inert.update(temps=temps, assigned=assigned, ops=after, ops_before=before)
    inert["c_zero"] = [z or ("c_%d" % i) not in {n for n, _ in defs} for i, z in enumerate(inert["c_zero"])]
    return after


def stiffness_statements(b):
    """g = K eta and, for the condensed membrane energy (the default), its forces and energy
    (runtime/src/engine/membrane.cpp) over the non-zero entries of K and G_axial only. Returns
    (stiffness lines, condensed-membrane lines, op count)."""
    M = b["n_modes"]
    K = b["K_pattern"]
    lines, ops = [], 0
    for r in range(M):
        terms = ["md.K(%d, %d) * eta[%d]" % (r, s_, s_) for s_ in range(M) if K[r + M * s_] == "1"]
        ops += 2 * len(terms)
        lines.append("g[%d] = %s;" % (r, _sum(terms)))
    mem = []
    axial = [r for r, f in enumerate(b["families"]) if f == "axial"]
    if len(axial) != len(b["G_axial_patterns"]):
        raise ValueError("body %s: %d axial modes but %d G_axial matrices" % (b["name"], len(axial), len(b["G_axial_patterns"])))
    for j, (r, pat) in enumerate(zip(axial, b["G_axial_patterns"])):
        rows = []
        mem.append("{  // axial mode %d: q = eta^T G_a eta, N = k eta_a + q / 2" % r)
        for i in range(M):
            terms = ["Ga(%d, %d) * eta[%d]" % (i, s_, s_) for s_ in range(M) if pat[i + M * s_] == "1"]
            if terms:
                rows.append(i)
                ops += 2 * len(terms)
                mem.append("  const double ge%d = %s;" % (i, _sum(terms)))
        if not rows:
            mem.append("}")
            continue
        mem.insert(len(mem) - len(rows), "  const Eigen::MatrixXd& Ga = md.G_axial[%d];" % j)
        mem.append("  const double qa = %s;" % _sum(["eta[%d] * ge%d" % (i, i) for i in rows]))
        mem.append("  const double ka = md.K(%d, %d);" % (r, r))
        mem.append("  const double Nk = (ka * eta[%d] + 0.5 * qa) / ka;" % r)
        mem.append("  g[%d] += 0.5 * qa;" % r)
        mem += ["  g[%d] += Nk * ge%d;" % (i, i) for i in rows]
        mem.append("  out.strain += 0.5 * eta[%d] * qa + qa * qa / (8.0 * ka);" % r)
        mem.append("}")
        ops += 2 * len(rows) + 12
    return lines, mem, ops


def _sum(terms):
    return " + ".join(terms) if terms else "0.0"


def _mul(a, b):
    """a * b for C++ factors where "1" stands for a structural one."""
    if a == "1":
        return b
    if b == "1":
        return a
    return "%s * %s" % (a, b)


def _p_names(P, NB, NC):
    """The non-zero entries of P: "1" for a structural one, else the name of a local variable."""
    pn = {}
    for a in range(NC):
        for i in range(NB):
            if P[i, a] == 1:
                pn[(i, a)] = "1"
            elif P[i, a] != 0:
                pn[(i, a)] = "p%d_%d" % (i, a)
    return pn


def assembly_statements(P, acc, inert, cols, NB):
    """Kane's sums of one body over the non-zero entries only: gen = -h - M acc, P^T M P into B (upper
    triangle, mirrored once after all bodies), P^T gen into F, and the kinetic energy. Returns the C++
    statements and their multiply/add count."""
    mk, h = inert["mk"], inert["h"]
    NC = len(cols)
    ops = 0
    pn = _p_names(P, NB, NC)
    lines = ["const double %s = %s;" % (pn[(i, a)], emit.cxx(P[i, a])) for a in range(NC) for i in range(NB)
             if pn.get((i, a), "1") != "1"]
    an = {}
    for i in range(NB):
        if acc[i] != 0:
            an[i] = "a%d" % i
            lines.append("const double a%d = %s;" % (i, emit.cxx(acc[i])))
    lines.append("Eigen::Matrix<double, %d, 1> gen;" % NB)
    for i in range(NB):
        terms = [_mul(mk[(i, j)], an[j]) for j in sorted(an) if (i, j) in mk]
        ops += 2 * len(terms)
        rhs = ("-" + h[i]) if i in h else "0.0"
        lines.append("gen[%d] = %s%s;" % (i, rhs, "".join(" - " + t for t in terms)))
    ptm = {}
    for a in range(NC):
        for j in range(NB):
            if not any((j, c) in pn for c in range(a, NC)):
                continue  # consumed by no entry of the upper triangle
            terms = [_mul(pn[(i, a)], mk[(i, j)]) for i in range(NB) if (i, a) in pn and (i, j) in mk]
            if terms:
                ptm[(a, j)] = "ptm%d_%d" % (a, j)
                ops += 2 * len(terms) - 1
                lines.append("const double ptm%d_%d = %s;" % (a, j, _sum(terms)))
    for a in range(NC):
        for c in range(a, NC):
            terms = [_mul(ptm[(a, j)], pn[(j, c)]) for j in range(NB) if (a, j) in ptm and (j, c) in pn]
            if terms:
                ops += 2 * len(terms)
                lines.append("out.B(%d, %d) += %s;" % (min(cols[a], cols[c]), max(cols[a], cols[c]), _sum(terms)))
    return lines, ops


def force_statements(P, cols, NB, inert):
    """P^T gen into F and the kinetic energy nu^T M nu / 2 with nu = P u (after gravity is in gen)."""
    mk = inert["mk"]
    NC = len(cols)
    lines, ops = [], 0
    pn = _p_names(P, NB, NC)
    for a in range(NC):
        terms = [_mul(pn[(i, a)], "gen[%d]" % i) for i in range(NB) if (i, a) in pn]
        if terms:
            ops += 2 * len(terms)
            lines.append("out.F[%d] += %s;" % (cols[a], _sum(terms)))
    nu = {}
    for i in range(NB):
        terms = [_mul(pn[(i, a)], "kin.u[%d]" % cols[a]) for a in range(NC) if (i, a) in pn]
        if terms:
            nu[i] = "nu%d" % i
            ops += 2 * len(terms) - 1
            lines.append("const double nu%d = %s;" % (i, _sum(terms)))
    terms = []
    for (i, j), v in sorted(mk.items()):
        if i <= j and i in nu and j in nu:
            terms.append(("%s * %s * %s" if i == j else "2.0 * %s * %s * %s") % (nu[i], v, nu[j]))
    ops += 3 * len(terms)
    lines.append("out.kinetic += 0.5 * (%s);" % _sum(terms))
    return lines, ops


def everything_present(model):
    """The same topology with every joint's six DOFs free (Euler parameters), gravity on, and full
    connection-point shapes: the reference the --report compares with."""
    import copy
    full = copy.deepcopy(model)
    if full["gravity_zero"]:
        full["gravity"] = [0.0, 0.0, -9.81]
        full["gravity_zero"] = False
    coords, speeds = [], []

    def add(kind, body, name):
        speeds.append(dict(index=len(speeds), name=name, kind=kind, body=body, prescribed=False,
                           index_in_set=len(speeds)))
        return len(speeds) - 1

    for k, b in enumerate(full["bodies"], start=1):
        b["quaternion"] = True
        b["angles"] = []
        b["quat_coord"] = len(coords)
        coords += ["%s.q%s" % (b["name"], c) for c in "wxyz"]
        b["quat_speed"] = add("rotation", k, b["name"] + ".w1")
        add("rotation", k, b["name"] + ".w2")
        add("rotation", k, b["name"] + ".w3")
    for k, b in enumerate(full["bodies"], start=1):
        b["translations"] = []
        for a in range(3):
            name = "%s.t%d" % (b["name"], a + 1)
            b["translations"].append(dict(index=a, name=name, axis=a, mode="free", locked_value=0.0,
                                          coord=len(coords), speed=add("translation", k, name)))
            coords.append(name)
    for k, b in enumerate(full["bodies"], start=1):
        if b["n_modes"]:
            b["modal_coord"] = len(coords)
            b["modal_speed"] = len(speeds)
            for r in range(b["n_modes"]):
                coords.append("%s.mode%d" % (b["name"], r + 1))
                add("modal", k, coords[-1])
        if b["joint_on_beam"]:
            M = full["bodies"][b["parent"] - 1]["n_modes"]
            b["joint_shape_mask"] = {"phi": [[1] * M for _ in range(3)], "psi": [[1] * M for _ in range(3)]}
    full["speeds"] = speeds
    full["coordinates"] = coords
    full["nq"], full["nu"], full["ny"], full["np"] = len(coords), len(speeds), len(speeds), 0
    return full


def report(model):
    """Operation counts of this model's outputs against the everything-present generation."""
    mine = kinematics_context(model)
    ref = kinematics_context(everything_present(model))
    lines = ["%-12s %10s %16s %8s" % ("output", "this model", "all present", "saving")]
    for key, a, b in (("kinematics", mine["ops"], ref["ops"]), ("dynamics", mine["dyn"]["ops"], ref["dyn"]["ops"])):
        saving = "%.0f%%" % (100.0 * (1 - a / b)) if b else "-"
        lines.append("%-12s %10d %16d %8s" % (key, a, b, saving))
    return "\n".join(lines) + "\n"


def generate(model, out_dir):
    """Writes the generated files of `model` (export JSON) into out_dir; returns {file: op count}."""
    ident = identifier(model["name"])
    ctx = kinematics_context(model)
    common = dict(model=model, ident=ident, n=len(model["bodies"]), **ctx)
    os.makedirs(out_dir, exist_ok=True)
    files = {"kinematics.hpp": "kinematics.hpp.j2", "kinematics.cpp": "kinematics.cpp.j2",
             "dynamics.cpp": "dynamics.cpp.j2", "registry.cpp": "registry.cpp.j2"}
    for fname, tpl in sorted(files.items()):
        text = emit.render(tpl, **common)
        path = os.path.join(out_dir, fname)
        with open(path, "w", newline="\n") as f:
            f.write(text)
    return {"kinematics": ctx["ops"], "dynamics": ctx["dyn"]["ops"]}
