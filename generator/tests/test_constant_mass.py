"""dynamics.constant_mass(): whether b is built from the inertia invariants alone, so that the evaluator may
factorise it once (GeneratedModel::kConstantMass). Wrongly true would be the harmful answer: the evaluator
compares b with the one it factorised, bit for bit, but the claim should hold where it is made. That it does
for the bundled models is checked numerically (tests/test_generated.cpp: b the same bits at every state,
time and option)."""

import unittest
from types import SimpleNamespace

import sympy as sp

from kanegen_gen import composite, dynamics

from .helpers import DOUBLE_PENDULUM, FLEXIBLE_TREE, KANE_BEAM, export_tool, have_tool

S = lambda name: sp.Symbol(name, real=True)


def _model(prescribed):
    """Speeds 0..n-1, the listed ones prescribed."""
    return SimpleNamespace(speeds=[SimpleNamespace(index=i, prescribed=p) for i, p in enumerate(prescribed)])


def _body(k, mk, defs=()):
    """A body's own M_k entries [(i, j, expr)] and its inertia terms' definitions [(name, expr)]."""
    return SimpleNamespace(k=k, mk=list(mk), inertia=SimpleNamespace(defs=list(defs)))


def _inward(*statements):
    return [SimpleNamespace(statements=list(statements))]


MK = composite.mk_name(0, 6, 6)  # body 1's ws.Mk0(6, 6)


class ConstantMass(unittest.TestCase):
    def test_a_beams_modal_block_is_constant(self):
        # Speed 0 prescribed (the hub), speed 1 the beam's mode: b = Me(0, 0).
        bodies = [_body(1, [(6, 6, S("inv.Me(0, 0)"))])]
        inward = _inward(("local", "mc0_6_6", S(MK)), ("B", 1, 1, S("mc0_6_6")))
        self.assertTrue(dynamics.constant_mass(_model([True, False]), bodies, inward))

    def test_what_a_child_adds_to_the_composite_varies(self):
        # A child's T^T M T added to the entry: it reads the joint's rotation, a kinematics result.
        bodies = [_body(1, [(6, 6, S("inv.Me(0, 0)"))])]
        inward = _inward(("acc", MK, False, S("x1_0_0") * S("kin.R_BP[1](0, 0)")),
                         ("local", "mc0_6_6", S(MK)), ("B", 1, 1, S("mc0_6_6")))
        self.assertFalse(dynamics.constant_mass(_model([True, False]), bodies, inward))

    def test_a_child_adding_invariants_only_keeps_it_constant(self):
        bodies = [_body(1, [(6, 6, S("inv.Me(0, 0)"))])]
        inward = _inward(("local", "y1", 2 * S("inv.mass")), ("acc", MK, False, S("y1")),
                         ("local", "mc0_6_6", S(MK)), ("B", 1, 1, S("mc0_6_6")))
        self.assertTrue(dynamics.constant_mass(_model([True, False]), bodies, inward))

    def test_inertia_terms_of_the_modal_coordinates_vary(self):
        # J(eta) of a beam, against J of a rigid body (no modal coordinates in its definition).
        for defs, expected in (([("J_22", S("inv.J0(2, 2)") + S("e_0") * S("inv.J1(2, 2)"))], False),
                               ([("J_22", S("inv.J0(2, 2)"))], True)):
            bodies = [_body(1, [(5, 5, S("J_22"))], defs)]
            inward = _inward(("local", "mc0_5_5", S(composite.mk_name(0, 5, 5))), ("B", 0, 0, S("mc0_5_5")))
            self.assertEqual(dynamics.constant_mass(_model([False]), bodies, inward), expected)

    def test_only_the_free_block_counts(self):
        # A varying entry in a prescribed speed's row or column (it feeds the joint's force, not b).
        bodies = [_body(1, [(6, 6, S("inv.Me(0, 0)"))])]
        inward = _inward(("local", "mc0_6_6", S(MK)), ("B", 1, 1, S("mc0_6_6")), ("B", 0, 1, S("kin.S[0](5, 0)")))
        self.assertTrue(dynamics.constant_mass(_model([True, False]), bodies, inward))
        self.assertFalse(dynamics.constant_mass(_model([False, False]), bodies, inward))

    def test_the_column_walks_loop_varies_where_it_writes_b(self):
        bodies = [_body(1, [(6, 6, S("inv.Me(0, 0)"))])]
        walk = ("walk", 2, 2, [0, 1], 100, sp.Tuple(S("cm")))
        self.assertFalse(dynamics.constant_mass(_model([False, False, False]), bodies, _inward(walk)))
        self.assertTrue(dynamics.constant_mass(_model([True, True, False]), bodies, _inward(walk)))


@unittest.skipUnless(have_tool(), "kanegen-export not built (ctest sets KANEGEN_EXPORT)")
class ConstantMassOfModels(unittest.TestCase):
    def _constant(self, path):
        from kanegen_gen.export import export_model
        from kanegen_gen.generate import kinematics_context
        from kanegen_gen.model import from_json
        return kinematics_context(from_json(export_model(path, export_tool(), None))).dyn.constant_mass

    def test_a_beam_on_a_prescribed_hub(self):
        self.assertTrue(self._constant(KANE_BEAM))

    def test_free_joints_and_beams_carrying_bodies(self):
        self.assertFalse(self._constant(DOUBLE_PENDULUM))
        self.assertFalse(self._constant(FLEXIBLE_TREE))


if __name__ == "__main__":
    unittest.main()
