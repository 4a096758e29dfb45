"""dynamics.held_speeds() and held_pattern(): the speeds that QuasiStaticAxial holds when every beam's axial
coordinates are quasi-static (its axial_speeds_: beam by beam, modes in order, as positions in y), and b's
pattern with them held, on which GeneratedModel::HeldLdltKernel is planned. That the kernel's solves are the
held system's is checked numerically (tests/test_quasi_static_axial.cpp, both engines)."""

import unittest
from types import SimpleNamespace

from kanegen_gen import dynamics, ldlt


class HeldSpeeds(unittest.TestCase):
    def test_axial_speeds_beam_by_beam(self):
        # u = (hub, beam 2's modes a, b, a; beam 3's modes b, a); y drops the hub.
        speeds = [SimpleNamespace(index_in_set=0)] + [SimpleNamespace(index_in_set=i) for i in range(5)]
        model = SimpleNamespace(speeds=speeds)
        beams = {2: SimpleNamespace(modal_speed=1, axial_modes=[0, 2]), 3: SimpleNamespace(modal_speed=4, axial_modes=[1]),
                 1: SimpleNamespace(modal_speed=0, axial_modes=[])}
        topo = SimpleNamespace(body=lambda k: beams[k])
        bodies = [SimpleNamespace(k=3), SimpleNamespace(k=1), SimpleNamespace(k=2)]  # any order in
        self.assertEqual(dynamics.held_speeds(model, topo, bodies), [0, 2, 4])

    def test_held_rows_and_columns_keep_the_diagonal(self):
        full = [[True] * 3 for _ in range(3)]
        held = dynamics.held_pattern(full, [1])
        self.assertEqual(held, [[True, False, True], [False, True, False], [True, False, True]])
        # The held speed is eliminated alone: its pivot and nothing else, no fill.
        k = ldlt.kernel(held)
        self.assertEqual(k.fill, 0)
        self.assertLess(k.ops, ldlt.kernel(full).ops)


if __name__ == "__main__":
    unittest.main()
