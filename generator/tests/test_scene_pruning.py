"""What a scene's structure leaves out of a body's own step: the terms of h_k in the components of w_B
that the kinematics gives as the number 0 (dynamics.inertia_terms), and the entries of M_k and gen_k that
no statement of the composite recursion reads (composite.workspace_reads). That the evaluations keep their
values is checked numerically (tests/test_generated.cpp against the generic engine; the Kane beam's and the
manipulator's runs gave the same tip deflections, bit for bit, before and after)."""

import unittest
from types import SimpleNamespace

import sympy as sp

from kanegen_gen import composite, dynamics

from .helpers import FREE_FLOATING_TREE, KANE_BEAM, export_tool, have_tool

S = lambda name: sp.Symbol(name, real=True)


def _names(exprs):
    out = set()
    for e in exprs:
        out |= {str(x) for x in sp.sympify(e).free_symbols}
    return out


class WorkspaceReads(unittest.TestCase):
    def test_reads_of_the_pruned_statements(self):
        ib = SimpleNamespace(statements=[
            ("local", "mc0_5_5", S(composite.mk_name(0, 5, 5))),
            ("local", "fc0_5", S(composite.gen_name(0, 5))),
            ("B", 0, 0, S("mc0_5_5")), ("F", 0, S("fc0_5")),
            ("acc", composite.mk_name(0, 5, 5), False, S(composite.mk_name(1, 2, 2)) * S("kin.R_BP[1](0, 0)"))])
        self.assertEqual(composite.workspace_reads([ib]),
                         {composite.mk_name(0, 5, 5), composite.gen_name(0, 5), composite.mk_name(1, 2, 2)})


@unittest.skipUnless(have_tool(), "kanegen-export not built (ctest sets KANEGEN_EXPORT)")
class PrunedModels(unittest.TestCase):
    def _dyn(self, path):
        from kanegen_gen.export import export_model
        from kanegen_gen.generate import kinematics_context
        from kanegen_gen.model import from_json
        return kinematics_context(from_json(export_model(path, export_tool(), None))).dyn

    def test_kane_beam_turns_about_one_axis(self):
        # The hub turns about its z; the beam is clamped: w_B = (0, 0, w). Only the hub's speed and the beam's
        # modal speeds read the beam's composite: of its rigid block the moment about z, J_22 and G's row z.
        beam = self._dyn(KANE_BEAM).bodies[1]
        self.assertEqual([str(w) == "0" for w in beam.w_B], [True, True, False])
        used = _names([e for _, e in beam.inertia.temps + beam.inertia.assigned])
        self.assertFalse(used & {"wB_0", "wB_1"})
        rigid = {(i, j) for i, j, _ in beam.mk if i < 6 and j < 6}
        self.assertEqual(rigid, {(5, 5)})
        self.assertEqual([i for i, e in beam.gen[:6] if e != 0], [5])
        self.assertTrue(all(e != 0 for _, e in beam.gen[6:11]))  # the axial and in-plane bending modes
        self.assertFalse({n for n, _ in beam.inertia.assigned} & {"J_00", "J_11", "J_01"})

    def test_a_free_base_keeps_its_whole_rigid_block(self):
        # The floating base's six free speeds read all of its composite's rigid block and forces.
        base = self._dyn(FREE_FLOATING_TREE).bodies[0]
        self.assertEqual({(i, j) for i, j, _ in base.mk}, {(i, j) for i, j in base.inertia.mk if i <= j})
        self.assertTrue(all(str(w) != "0" for w in base.w_B))


if __name__ == "__main__":
    unittest.main()
