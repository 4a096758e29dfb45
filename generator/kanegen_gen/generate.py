"""Model -> generated C++ files: the kinematics stage (kinematics.py), the dynamics stage
(dynamics.py), rendered by the templates (templates/*.j2)."""

import os
import re
from dataclasses import dataclass
from typing import List, Tuple

import sympy as sp

from . import emit
from .dynamics import DynamicsContext, dynamics_context
from .kinematics import tree_kinematics
from .model import ExportedModel, everything_present, from_json
from .share import share_steps
from .topology import Topology


def identifier(name):
    s = re.sub(r"[^A-Za-z0-9_]", "_", name)
    return ("m_" + s) if not s or s[0].isdigit() else s


@dataclass(frozen=True)
class Sample:
    """A prescribed joint DOF's profile sampled once per call: ps_<kind><body>_<index>."""
    speed: int
    name: str
    profile: emit.Ref


def _samples(model):
    out = []
    for b in model.bodies:
        for kind, member in (("ang", "angles"), ("tr", "translations")):
            for d in getattr(b, member):
                if d.mode == "prescribed":
                    out.append(Sample(d.speed, "ps_%s%d_%d" % (kind, b.number, d.index),
                                      emit.ref("mb_.bodies", [b.index], "." + member, [d.index], ".profile")))
    return sorted(out, key=lambda s: s.speed)


@dataclass
class KinematicsBody:
    k: int
    name: str
    temps: List[Tuple[str, object]]
    assigned: List[Tuple[str, object]]
    writes: List[Tuple[emit.Ref, object]]  # R_WB, p_WBo, ... entry by entry
    ops: int
    inputs: List[Tuple[str, emit.Ref]]  # the run-time inputs it reads (coordinates, model data, samples)
    used_u: List[int]  # the extended speeds it reads
    reads: List[Tuple[str, emit.Ref]]  # the ancestors' results it reads, where they were stored


@dataclass
class KinematicsContext:
    model: ExportedModel
    bodies: List[KinematicsBody]
    samples: List[Sample]
    u_list: List[Tuple[int, emit.Ref]]  # out.u[j] from y or a profile
    ud_list: List[Tuple[int, emit.Ref]]  # out.ud_p[i] from a profile
    uses_q: bool
    uses_y: bool
    uses_cmath: bool
    max_joint_speeds: int  # over the bodies, at least 1 (kinematics.hpp's array sizes)
    max_parent_modes: int
    ops: int
    ops_before: int
    dyn: DynamicsContext


def _writes(o):
    ki = o.k - 1
    writes = [(emit.ref("out.R_WB", [ki], (i, j)), o.R_WB[i, j]) for i in range(3) for j in range(3)]
    for fld in ("p_WBo", "w_WB", "v_WBo", "a_bias", "alpha_bias"):
        M = getattr(o, fld)
        writes += [(emit.ref("out." + fld, [ki, i]), M[i]) for i in range(3)]
    pm = o.map
    for c, j in enumerate(sorted(pm.S)):
        writes += [(emit.ref("out.S", [ki], (i, c)), pm.S[j][i]) for i in range(6)]
    if pm.R_BP is not None:
        writes += [(emit.ref("out.R_BP", [ki], (i, j)), pm.R_BP[i, j]) for i in range(3) for j in range(3)]
        writes += [(emit.ref("out.p_PoBo_P", [ki, i]), pm.r_P[i]) for i in range(3)]
        writes += [(emit.ref("out.Tm", [ki], (i, r)), pm.Tm[i, r]) for r in range(pm.Tm.cols) for i in range(6)]
    return writes


def _input_order(name):
    return (name.split("_")[0], emit.natural_key(name))


def kinematics_context(model, column_walk="auto"):
    topo = Topology(model)
    outs, defs, syms = tree_kinematics(topo)
    bodies = []
    total_before = total_after = 0
    for o, d in zip(outs, defs):
        temps, assigned, before, after, u = emit.cse_block(d, "b%d" % (o.k - 1))
        writes = _writes(o)
        for _, e in writes:
            u |= {str(x) for x in sp.sympify(e).free_symbols}
        total_before += before
        total_after += after
        mine = {n for n, _ in temps + assigned}
        bodies.append(KinematicsBody(
            k=o.k, name=topo.body(o.k).name, temps=temps, assigned=assigned, writes=writes, ops=after,
            inputs=[(n, syms.inputs[n]) for n in sorted(u, key=_input_order) if n in syms.inputs and not n.startswith("u_")],
            used_u=sorted(int(n[2:]) for n in u if n.startswith("u_")),
            reads=[(n, syms.accessors[n]) for n in sorted(u - mine, key=_input_order) if n in syms.accessors]))
    samples = _samples(model)
    u_src = {s.index: emit.ref("y", [s.index_in_set]) for s in model.speeds if not s.prescribed}
    u_src.update({s.speed: emit.ref(s.name, ".qd") for s in samples})
    return KinematicsContext(
        model=model, bodies=bodies, samples=samples, u_list=[(j, u_src[j]) for j in range(model.nu)],
        ud_list=sorted((model.speeds[s.speed].index_in_set, emit.ref(s.name, ".qdd")) for s in samples),
        uses_q=any(n.startswith("q_") for b in bodies for n, _ in b.inputs), uses_y=any(not s.prescribed for s in model.speeds),
        uses_cmath=emit.needs_cmath([e for b in bodies for _, e in b.temps + b.assigned + b.writes]),
        max_joint_speeds=max([1] + [len(o.map.S) for o in outs]),
        max_parent_modes=max([1] + [o.map.Tm.cols for o in outs if o.map.Tm is not None]),
        ops=total_after, ops_before=total_before, dyn=dynamics_context(model, topo, outs, syms, column_walk))


def report(model):
    """Operation counts of this model's outputs against the everything-present generation."""
    mine = kinematics_context(model)
    ref = kinematics_context(everything_present(model))
    lines = ["%-12s %10s %16s %8s" % ("output", "this model", "all present", "saving")]
    for key, a, b in (("kinematics", mine.ops, ref.ops), ("dynamics", mine.dyn.ops, ref.dyn.ops)):
        saving = "%.0f%%" % (100.0 * (1 - a / b)) if b else "-"
        lines.append("%-12s %10d %16d %8s" % (key, a, b, saving))
    return "\n".join(lines) + "\n"


def step_arguments(dyn):
    """What templates/dynamics_impl.hpp.j2 passes each body's steps (share.share_steps' arguments):
    parents, own speeds and modal offsets by 0-based body index."""
    parents = {ib.k - 1: ib.parent - 1 if ib.parent else None for ib in dyn.inward}
    own = {ib.k - 1: list(ib.own) for ib in dyn.inward}
    offsets = {b.ki: (b.modal_coord, b.modal_speed) if b.M else None for b in dyn.bodies}
    return parents, own, offsets


def generate(model, out_dir, column_walk="auto"):
    """Writes the generated files of `model` (an ExportedModel, or the export JSON as a dict) into
    out_dir, the column walk in the form `column_walk` (composite.WALK_FORMS); returns {output: op
    count}."""
    if isinstance(model, dict):
        model = from_json(model)
    ctx = kinematics_context(model, column_walk)
    os.makedirs(out_dir, exist_ok=True)
    files = {"kinematics.hpp": "kinematics.hpp.j2", "kinematics.cpp": "kinematics.cpp.j2",
             "dynamics_impl.hpp": "dynamics_impl.hpp.j2", "dynamics.cpp": "dynamics.cpp.j2",
             "dynamics_dual.cpp": "dynamics_dual.cpp.j2", "registry.cpp": "registry.cpp.j2"}
    for fname, tpl in sorted(files.items()):
        text = emit.render(tpl, ctx=ctx, model=model, ident=identifier(model.name), n=len(model.bodies))
        if fname == "dynamics_impl.hpp":
            text, _ = share_steps(text, *step_arguments(ctx.dyn))
        with open(os.path.join(out_dir, fname), "w", newline="\n") as f:
            f.write(text)
    return {"kinematics": ctx.ops, "dynamics": ctx.dyn.ops}
