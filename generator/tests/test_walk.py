"""The composite recursion's column walk, unrolled or as the runtime's loop (composite.py): which
form the generator takes, and that the loop's B entries enter b's pattern. That both forms compute
the same B is checked numerically against the generic engine (tests/test_generated.cpp,
flexible_tree_walk_loop)."""

import unittest
from types import SimpleNamespace
from unittest import mock

from kanegen_gen import composite, dynamics

from .helpers import FLEXIBLE_TREE, export_tool, have_tool


def _walks(ctx):
    return [st for ib in ctx.dyn.inward for st in ib.statements if st[0] == "walk"]


class WalkPattern(unittest.TestCase):
    def test_the_loop_rows_enter_the_pattern(self):
        # Speed 2 walks up to rows 0 and 1; speed 1 is prescribed, so only (0, 2) shows in b.
        speeds = [SimpleNamespace(index=0, prescribed=False, index_in_set=0),
                  SimpleNamespace(index=1, prescribed=True, index_in_set=0),
                  SimpleNamespace(index=2, prescribed=False, index_in_set=1)]
        model = SimpleNamespace(ny=2, speeds=speeds)
        inward = [SimpleNamespace(statements=[("B", 2, 2, None), ("walk", 2, 2, [1, 0], 0, None)])]
        self.assertEqual(dynamics.mass_pattern(model, inward), [[False, True], [True, True]])

    def test_step_operations(self):
        # Tm^T f (11 per mode), R_BP^T on both halves (30), r_P x fv added (12), S^T f (11 per speed).
        self.assertEqual(composite.walk_step_ops(0, 1), 53)
        self.assertEqual(composite.walk_step_ops(6, 0), 108)

    def test_an_unknown_form_is_refused(self):
        with self.assertRaises(ValueError):
            composite.inward_pass(None, [], [], walk="rolled")


@unittest.skipUnless(have_tool(), "kanegen-export not built (ctest sets KANEGEN_EXPORT)")
class WalkForm(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        from kanegen_gen.export import export_model
        from kanegen_gen.generate import kinematics_context
        from kanegen_gen.model import from_json
        model = from_json(export_model(FLEXIBLE_TREE, export_tool(), None))
        cls.ctx = {form: kinematics_context(model, form) for form in ("auto", "unrolled", "loop")}
        with mock.patch.object(composite, "WALK_UNROLL_LIMIT", 100):
            cls.small_limit = kinematics_context(model, "auto")
        # flexible_tree's unrolled walk is below the floor, and saves more than half of the loop's.
        with mock.patch.multiple(composite, WALK_UNROLL_FLOOR=0, WALK_UNROLL_RATIO=1e-3):
            cls.small_saving = kinematics_context(model, "auto")
        cls.model = model

    def test_auto_unrolls_below_the_limit(self):
        self.assertEqual(_walks(self.ctx["auto"]), [])
        self.assertIsNone(self.ctx["auto"].dyn.walk_bodies)
        self.assertEqual(self.ctx["auto"].dyn.ops, self.ctx["unrolled"].dyn.ops)

    def test_auto_loops_above_the_limit(self):
        self.assertEqual(len(_walks(self.small_limit)), len(_walks(self.ctx["loop"])))
        self.assertIsNotNone(self.small_limit.dyn.walk_bodies)

    def test_auto_loops_where_unrolling_saves_little(self):
        self.assertEqual(len(_walks(self.small_saving)), len(_walks(self.ctx["loop"])))
        self.assertIsNotNone(self.small_saving.dyn.walk_bodies)

    def test_the_loop_operations_are_those_of_its_walks(self):
        from kanegen_gen.kinematics import tree_kinematics
        from kanegen_gen.topology import Topology
        topo = Topology(self.model)
        outs, _, _ = tree_kinematics(topo)
        self.assertEqual(composite.loop_walk_ops(topo, outs), sum(st[4] for st in _walks(self.ctx["loop"])))

    def test_one_walk_per_own_column_below_the_root(self):
        # flexible_tree: hub (2 joint speeds, a root), beam1 (6 modes), beam2 (1 joint speed,
        # 6 modes), tip mass (no speeds): beam1's and beam2's 6 and 7 columns walk.
        walks = _walks(self.ctx["loop"])
        self.assertEqual(sorted((st[1], st[2]) for st in walks),
                         sorted([(2, c) for c in range(3, 9)] + [(3, c) for c in [1] + list(range(9, 15))]))
        for st in walks:
            path = [st[1]]
            while self.ctx["loop"].model.body(path[-1]).parent:
                path.append(self.ctx["loop"].model.body(path[-1]).parent)
            steps = [(self.ctx["loop"].model.body(p).n_modes, len(self.ctx["loop"].dyn.walk_bodies[p - 1].joint_speeds))
                     for p in path[1:]]
            self.assertEqual(st[4], sum(composite.walk_step_ops(m, j) for m, j in steps))

    def test_the_loop_pattern_holds_the_unrolled_one(self):
        a, b = self.ctx["unrolled"].dyn.mass_pattern, self.ctx["loop"].dyn.mass_pattern
        n = len(a)
        self.assertTrue(all(b[i][j] for i in range(n) for j in range(n) if a[i][j]))


if __name__ == "__main__":
    unittest.main()
