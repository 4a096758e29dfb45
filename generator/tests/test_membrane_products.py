"""dynamics.membrane_products(): the rows and columns of each G_j that GeneratedModel::membrane_products()
unrolls. The runtime's loops (runtime/src/engine/quasi_static_axial.cpp) sum over G_j's non-zeros by ascending
row, then column; the generated sums must visit the same entries in the same order to give the same bits
(tests/test_quasi_static_axial.cpp checks the bits on four models)."""

import unittest
from types import SimpleNamespace

from kanegen_gen import dynamics


def _pattern(M, entries):
    """G_axial_patterns' column-major string of an M x M pattern with the (row, column) entries set."""
    p = ["0"] * (M * M)
    for i, s in entries:
        p[i + M * s] = "1"
    return "".join(p)


class MembraneProducts(unittest.TestCase):
    def test_rows_and_columns_ascending_per_mode(self):
        M = 4
        beam = SimpleNamespace(n_modes=M, G_axial_patterns=[
            _pattern(M, [(3, 2), (2, 3), (2, 2), (3, 3)]),  # a bending block, listed out of order
            _pattern(M, [(1, 3), (3, 1)]),
            _pattern(M, [])])  # a mode whose G_j is zero
        topo = SimpleNamespace(body=lambda k: {2: beam}[k])
        bodies = [SimpleNamespace(k=1, has_membrane=False), SimpleNamespace(k=2, has_membrane=True)]
        (p,) = dynamics.membrane_products(topo, bodies)
        self.assertEqual((p.k, p.M), (2, M))
        self.assertEqual(p.modes, [[(2, [2, 3]), (3, [2, 3])], [(1, [3]), (3, [1])], []])

    def test_bodies_without_generated_stiffening_have_none(self):
        topo = SimpleNamespace(body=lambda k: None)
        self.assertEqual(dynamics.membrane_products(topo, [SimpleNamespace(k=1, has_membrane=False)]), [])


if __name__ == "__main__":
    unittest.main()
