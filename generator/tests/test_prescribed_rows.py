"""dynamics.prescribed_rows(): the entries of B's prescribed rows that GeneratedModel::prescribed_forces() sums.
B is symmetric and the recursion writes one triangle, so an entry counts wherever either (r, c) or (c, r) is
written; the order is the runtime's (kanegen::prescribed_forces()): free speeds by their position in y, then
prescribed ones by theirs in u'_p. The sums' bits are checked against the runtime on every generated model
(tests/test_generated.cpp)."""

import unittest
from types import SimpleNamespace

from kanegen_gen import dynamics


def _speed(index, prescribed, index_in_set):
    return SimpleNamespace(index=index, prescribed=prescribed, index_in_set=index_in_set)


class PrescribedRows(unittest.TestCase):
    def test_written_entries_in_the_runtimes_order(self):
        # u = (p0, y0, p1, y1, y2): speeds 0 and 2 prescribed.
        model = SimpleNamespace(speeds=[_speed(0, True, 0), _speed(1, False, 0), _speed(2, True, 1),
                                        _speed(3, False, 1), _speed(4, False, 2)])
        inward = [SimpleNamespace(statements=[("B", 0, 0, None), ("B", 0, 4, None), ("B", 1, 2, None),
                                              ("F", 3, None), ("walk", 2, 3, [0, 2], 0, None)])]
        rows = dynamics.prescribed_rows(model, inward)
        self.assertEqual([r.speed for r in rows], [0, 2])
        # Row 0: (0, 4) written, (0, 3) by the walk of column 3, (0, 0) on the diagonal.
        self.assertEqual((rows[0].free, rows[0].prescribed), ([(1, 3), (2, 4)], [(0, 0)]))
        # Row 2: (1, 2) read as (2, 1), (2, 3) by the walk; nothing at the prescribed speeds.
        self.assertEqual((rows[1].free, rows[1].prescribed), ([(0, 1), (1, 3)], []))

    def test_no_prescribed_speeds(self):
        model = SimpleNamespace(speeds=[_speed(0, False, 0)])
        self.assertEqual(dynamics.prescribed_rows(model, [SimpleNamespace(statements=[("B", 0, 0, None)])]), [])


if __name__ == "__main__":
    unittest.main()
