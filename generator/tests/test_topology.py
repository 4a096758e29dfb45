import unittest

from kanegen_gen.export import export_model
from kanegen_gen.model import everything_present, from_json
from kanegen_gen.topology import Topology

from .helpers import FLEXIBLE_TREE, have_tool


@unittest.skipUnless(have_tool(), "kanegen-export not built (ctest sets KANEGEN_EXPORT)")
class FlexibleTreeExport(unittest.TestCase):
    """The flexible tree (tests/data/models/generated/flexible_tree.yaml): hub (r3 free, t2
    prescribed) - beam1 (6 modes) - beam2 on beam1 at s = 1.4 (r2 free, 6 modes) - tip on beam2."""

    @classmethod
    def setUpClass(cls):
        cls.model = from_json(export_model(FLEXIBLE_TREE))
        cls.topo = Topology(cls.model)

    def test_sizes(self):
        # Coordinates: hub.r3, elbow.r2, 6 + 6 modal (the prescribed t2 has a speed, no coordinate).
        m = self.model
        self.assertEqual((m.nq, m.nu, m.ny, m.np), (14, 15, 14, 1))
        self.assertEqual(len(m.coordinates), 14)
        self.assertFalse(m.gravity_zero)

    def test_speed_order_follows_the_paper(self):
        # Eq. 11: rotations of all bodies, then translations, then modal speeds.
        kinds = [s.kind for s in self.model.speeds]
        self.assertEqual(kinds, ["rotation"] * 2 + ["translation"] + ["modal"] * 12)
        self.assertEqual(self.topo.prescribed_speeds(), [2])
        self.assertEqual(self.model.speeds[2].name, "hub_joint.t2")

    def test_tree_array(self):
        gamma, H = self.topo.tree_array()
        self.assertEqual(self.topo.parent[1:], [0, 1, 2, 3])
        self.assertEqual(H[1:], [0, 1, 2, 3])
        self.assertEqual([gamma[i][4] for i in range(4)], [4, 3, 2, 1])
        self.assertEqual(self.topo.path(4), [4, 3, 2, 1])

    def test_path_speeds(self):
        # The tip moves with every joint speed and both beams' modes except none of its own.
        self.assertEqual(self.topo.path_speeds(1), [0, 2])
        self.assertEqual(self.topo.path_speeds(2), [0, 2])
        self.assertEqual(self.topo.path_speeds(3), [0, 1, 2] + list(range(3, 9)))
        self.assertEqual(self.topo.path_speeds(4), list(range(15)))

    def test_joint_on_beam_and_shape_mask(self):
        b3 = self.model.bodies[2]
        self.assertTrue(b3.joint_on_beam)
        self.assertAlmostEqual(b3.joint_arc_length, 1.4)
        families = self.model.bodies[1].families
        self.assertEqual(families, ["axial", "torsion", "bending12", "bending12", "bending13", "bending13"])
        # An axial mode moves u1 only, so phi* has zeros in rows 2, 3 of its column.
        phi = b3.phi_mask
        self.assertEqual([phi[i][0] for i in range(3)], [1, 0, 0])


@unittest.skipUnless(have_tool(), "kanegen-export not built (ctest sets KANEGEN_EXPORT)")
class EverythingPresent(unittest.TestCase):
    def test_reference_topology_and_saving(self):
        from kanegen_gen.generate import kinematics_context
        model = from_json(export_model(FLEXIBLE_TREE))
        full = everything_present(model)
        # 4 bodies x 6 joint DOFs + 12 modal speeds; 4 x 4 Euler parameters + 4 x 3 + 12 coordinates.
        self.assertEqual((full.nu, full.ny, full.np, full.nq), (36, 36, 0, 40))
        self.assertEqual([s.kind for s in full.speeds], ["rotation"] * 12 + ["translation"] * 12 + ["modal"] * 12)
        self.assertEqual(Topology(full).path_speeds(4), sorted(set(range(24)) | set(range(24, 36))))
        self.assertEqual(model.nu, 15)  # the reference is a copy: the model itself is unchanged
        mine, ref = kinematics_context(model), kinematics_context(full)
        self.assertLess(mine.ops, ref.ops)
        self.assertLess(mine.dyn.ops, ref.dyn.ops)
