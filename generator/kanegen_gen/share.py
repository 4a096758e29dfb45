"""Bodies of the same make share one generated function.

A body's steps (templates/dynamics_impl.hpp.j2: `outward<k>`, its M_k, gen_k, energies and own
forces; `inward<k>`, its step of the composite recursion) take the body's index, its workspace and its
parent's, its modal offsets and its own speeds as arguments, so that they read nothing of the body's
place in the tree but what their expressions print: the per-body entries of the kinematics
(`kin.R_WB[2]`), the body's model data (`mb_.bodies[2]`) and the workspace entries (`ws.Mk2(0, 1)`).
With those written through the arguments, two bodies whose steps then read the same, up to the names
of their locals, run the same code: a chain of equal links, the blades of a rotor. The later ones
call the first one's function and their own is left out, which the compiler would otherwise
optimise once per body (at 12 flexible links the steps are nearly all of the dynamics code). Nothing
else changes: the shared function computes for each caller exactly what that caller's own would have,
and a step that reads anything else of its body's place (an ancestor's speed in an unrolled column
walk, a load) differs from the others and keeps its own function.
"""

import re

# The kinematics' per-body arrays (KinematicsT) and the model's bodies: an index into them that is
# the body's own becomes the argument k.
_PER_BODY_ARRAYS = r"kin\.(?:R_WB|p_WBo|w_WB|v_WBo|a_bias|alpha_bias|S|R_BP|p_PoBo_P|Tm)|mb_\.bodies"
_PER_BODY = re.compile(r"\b(%s)\[(\d+)\]" % _PER_BODY_ARRAYS)
_PER_BODY_K = re.compile(r"\b(%s)\[k\]" % _PER_BODY_ARRAYS)
# A local's definition in generated code ("const T name =", "const auto name =", "const Vec3T name(").
_LOCAL = re.compile(r"^\s*(?:const\s+)?(?:T|auto|double|Vec3T)\s+(\w+)\s*[=(]", re.M)
_IDENT = re.compile(r"\b[A-Za-z_]\w*\b")
_STEP = re.compile(r"^template <class T>\nvoid (outward|inward)(\d+)\(.*?^}\n", re.M | re.S)


def _through_arguments(step, k, parent):
    """The step with its body's own entries (and its parent's workspace) written as the arguments."""
    step = _PER_BODY.sub(lambda m: "%s[k]" % m.group(1) if int(m.group(2)) == k else m.group(0), step)
    step = re.sub(r"\bws\.Mk%d\(" % k, "Mk(", step)
    step = re.sub(r"\bws\.gen%d\[" % k, "gen[", step)
    if parent is not None:
        step = re.sub(r"\bws\.Mk%d\(" % parent, "Mkp(", step)
        step = re.sub(r"\bws\.gen%d\[" % parent, "genp[", step)
    return step


def _specialised(step, k, numbers):
    """A step only its own body runs, with the arguments that are numbers written as those numbers
    again in its body (not its signature): indices the compiler folds, as before the steps took them
    as arguments. numbers: an outward step's (modal_coord, modal_speed) or None, an inward step's own
    speeds (a list)."""
    head, brace, body = step.partition(") {\n")
    body = _PER_BODY_K.sub(lambda m: "%s[%d]" % (m.group(1), k), body)
    if isinstance(numbers, tuple):
        body = re.sub(r"\bmodal_coord\b", "%d" % numbers[0], body)
        body = re.sub(r"\bmodal_speed\b", "%d" % numbers[1], body)
    elif isinstance(numbers, list):
        body = body.replace("kWalkBodies, k + 1,", "kWalkBodies, %d," % (k + 1))
        body = re.sub(r"\bs\[(\d+)\]", lambda m: "%d" % numbers[int(m.group(1))], body)
    return head + brace + body


def _canonical(step):
    """The step with its locals renamed in order of definition: equal for steps that differ only in
    those names."""
    names = {}
    for m in _LOCAL.finditer(step):
        names.setdefault(m.group(1), "\x00%d" % len(names))
    return _IDENT.sub(lambda m: names.get(m.group(0), m.group(0)), step)


def share_steps(text, parents, own, offsets):
    """dynamics_impl.hpp's text with every step that equals an earlier one of its kind (see above)
    left out and its call made to the earlier one's function. By body index (0-based), what the
    template passed each step: `parents` the parent's index or None, `own` the own speeds (inward),
    `offsets` (modal_coord, modal_speed) or None (outward). Returns (text, {(kind, body index): index
    of the body whose function it calls})."""
    steps = []
    first = {}
    shared = {}
    for m in _STEP.finditer(text):
        kind, k = m.group(1), int(m.group(2))
        step = _through_arguments(m.group(0), k, parents.get(k) if kind == "inward" else None)
        key = (kind, _canonical(step.replace("%s%d(" % (kind, k), "%s(" % kind, 1)))
        if key in first:
            shared[(kind, k)] = first[key]
            steps.append((m, "// (the same code as body %d's: evaluate_steps::%s%d)\n" % (first[key] + 1, kind, first[key])))
        else:
            first[key] = k
            steps.append((m, step))
    # Steps that other bodies call keep their arguments; the rest are specialised back.
    called = {(kind, j) for (kind, _), j in shared.items()}
    pieces = []
    pos = 0
    for m, step in steps:
        kind, k = m.group(1), int(m.group(2))
        if step.startswith("template") and (kind, k) not in called:
            step = _specialised(step, k, own.get(k, []) if kind == "inward" else offsets.get(k))
        pieces.append(text[pos:m.start()])
        pieces.append(step)
        pos = m.end()
    pieces.append(text[pos:])
    out = "".join(pieces)
    for (kind, k), j in shared.items():
        call = "evaluate_steps::%s%d(%s, %d," % (kind, k, "mb_, q, opt, out" if kind == "outward" else "out", k)
        if out.count(call) != 1:
            raise RuntimeError("share_steps: the call of body %d's %s step is not where expected" % (k + 1, kind))
        out = out.replace(call, call.replace("%s%d(" % (kind, k), "%s%d(" % (kind, j), 1))
    return out, shared
