"""Model JSON -> generated C++ files (kinematics and partial velocities)."""

import os
import re

from . import emit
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
              ("mb.gravity == Vec3(%s)" % ", ".join(repr(float(x)) for x in model["gravity"]), "gravity"),
              ("mb.geometric_stiffening == %s" % ("true" if model["options"]["geometric_stiffening"] else "false"),
               "geometric_stiffening option")]
    for key in ("nq", "nu", "ny", "np"):
        checks.append(("mb.%s == %d" % (key, model[key]), key))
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
            checks.append(("%s.membrane.size() == %d && (%s.modal->damping.size() == %d) == %s" % (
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
    """Per body: the Kane assembly (P, acc, w_B, g_B symbolic; M_k, h_k from body_inertia numerically)."""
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
        fills = []
        for i in range(P.rows):
            for c in range(P.cols):
                if P[i, c] != 0:
                    fills.append("P(%d, %d) = %s;" % (i, c, emit.cxx(P[i, c])))
        for i in range(6):
            if terms["acc"][i] != 0:
                fills.append("acc[%d] = %s;" % (i, emit.cxx(terms["acc"][i])))
        w_B = ", ".join(emit.cxx(terms["w_B"][i]) for i in range(3))
        g_B = None if terms["g_B"] is None else ", ".join(emit.cxx(terms["g_B"][i]) for i in range(3))
        bodies.append(dict(k=o.k, ki=o.k - 1, name=b["name"], M=M, NB=6 + M, NC=len(cols), cols=cols,
                           temps=temps, assigned=assigned, fills=fills, w_B=w_B, g_B=g_B, ops=after,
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
