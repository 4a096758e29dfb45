"""The structural pattern of b emitted in kinematics.hpp (GeneratedModel::kMassPattern): the
entries of B that the composite recursion writes, at the free speeds' positions in y; and the
LDL^T planned over it (ldlt.py)."""

import os
import re
import subprocess
import sys
import tempfile
import unittest
from types import SimpleNamespace

from kanegen_gen import dynamics, ldlt

from .helpers import FLEXIBLE_TREE, KANE_BEAM, ROOT, export_tool, have_tool


def _speed(index, prescribed, index_in_set):
    return SimpleNamespace(index=index, prescribed=prescribed, index_in_set=index_in_set)


class MassPattern(unittest.TestCase):
    def test_free_speeds_only_symmetric(self):
        # Extended speeds 0..3, speed 1 prescribed: y = (u0, u2, u3).
        model = SimpleNamespace(ny=3, speeds=[_speed(0, False, 0), _speed(1, True, 0), _speed(2, False, 1),
                                              _speed(3, False, 2)])
        inward = [SimpleNamespace(statements=[("B", 0, 0, None), ("local", "x", None), ("B", 0, 1, None),
                                              ("B", 1, 1, None)]),
                  SimpleNamespace(statements=[("B", 0, 3, None), ("F", 2, None), ("B", 2, 2, None),
                                              ("B", 3, 3, None)])]
        self.assertEqual(dynamics.mass_pattern(model, inward),
                         [[True, False, True], [False, True, False], [True, False, True]])

    def test_nothing_written_nothing_in_the_pattern(self):
        model = SimpleNamespace(ny=2, speeds=[_speed(0, False, 0), _speed(1, False, 1)])
        self.assertEqual(dynamics.mass_pattern(model, []), [[False, False], [False, False]])


def _header_pattern(text):
    block = re.search(r"kMassPattern\{\{\n(.*?)\n  \}\};", text, re.S).group(1)
    return [[c == "1" for c in re.findall(r"[01]", row)] for row in block.split("\n")]


def _written(dynamics_cpp):
    """B's entries the inward steps write: out.B(r, c) with r, c a number or s[i], the i-th of the own
    speeds each call of the step passes (a step may be shared by several bodies)."""
    steps = {int(m.group(1)): m.group(2) for m in
             re.finditer(r"^void inward(\d+)\((.*?)^}$", dynamics_cpp, re.M | re.S)}
    out = set()
    for m in re.finditer(r"evaluate_steps::inward(\d+)\(out, \d+,[^;]*?(?:\{\{([\d, ]*)\}\})?\);", dynamics_cpp):
        own = [int(x) for x in m.group(2).split(",")] if m.group(2) else []
        speed = lambda t: own[int(t[2:-1])] if t.startswith("s[") else int(t)
        for r, c in re.findall(r"out\.B\((\d+|s\[\d+\]), (\d+|s\[\d+\])\) =", steps[int(m.group(1))]):
            out.add((speed(r), speed(c)))
    return out


class Elimination(unittest.TestCase):
    def test_a_tree_eliminates_leaves_first_without_fill(self):
        # Speeds of a tree: 0 the root, 1 and 3 its children, 2 a child of 1 (b couples ancestors).
        anc = {0: [], 1: [0], 2: [1, 0], 3: [0]}
        p = [[i == j or j in anc[i] or i in anc[j] for j in range(4)] for i in range(4)]
        plan = ldlt.plan_elimination(p)
        self.assertEqual(plan.fill, 0)
        self.assertEqual(plan.nnz, 4)  # the ancestor pairs
        self.assertEqual(plan.order[-1], 0)  # the root last

    def test_a_cycle_makes_fill(self):
        # A 4-cycle (not a tree's pattern): eliminating any vertex joins its two neighbours.
        p = [[i == j or abs(i - j) in (1, 3) for j in range(4)] for i in range(4)]
        self.assertEqual(ldlt.plan_elimination(p).fill, 1)

    def test_the_emitted_factorisation_solves(self):
        # Run the emitted records (the template's statements) on a random positive definite b over
        # the pattern of a tree of 5 speeds.
        import random
        rng = random.Random(3)
        anc = {0: [], 1: [0], 2: [1, 0], 3: [0], 4: [3, 0]}
        n = 5
        p = [[i == j or j in anc[i] or i in anc[j] for j in range(n)] for i in range(n)]
        A = [[rng.uniform(-1, 1) if p[i][j] else 0.0 for j in range(n)] for i in range(n)]
        b = [[(A[i][j] + A[j][i]) / 2 + (n if i == j else 0.0) for j in range(n)] for i in range(n)]
        flat = [b[r][c] for c in range(n) for r in range(n)]
        k = ldlt.kernel(p)
        self.assertFalse(k.dense)
        a, w, inv_d = [0.0] * k.stored, {}, [0.0] * n
        for op in k.factor:
            if op[0] == "load":
                a[op[1]] = flat[op[2]]
            elif op[0] == "zero":
                a[op[1]] = 0.0
            elif op[0] == "pivot":
                inv_d[op[1]] = 1.0 / a[op[1]]
            elif op[0] == "scale":
                w[op[1]] = a[op[1]]
                a[op[1]] *= inv_d[op[2]]
            else:
                a[op[1]] -= a[op[2]] * w[op[3]]
        f = [rng.uniform(-1, 1) for _ in range(n)]
        x = [f[k.order[i]] for i in range(n)]
        for op in k.solve:
            if op[0] == "divide":
                x[op[1]] *= inv_d[op[1]]
            else:
                x[op[1]] -= a[op[2]] * x[op[3]]
        y = [0.0] * n
        for i in range(n):
            y[k.order[i]] = x[i]
        residual = max(abs(sum(b[i][j] * y[j] for j in range(n)) - f[i]) for i in range(n))
        self.assertLess(residual, 1e-13)

    def test_large_dense_patterns_are_loops(self):
        # A chain's b is dense: at 30 speeds the straight-line code would be 11,225 operations.
        self.assertTrue(ldlt.kernel([[True] * 30] * 30).dense)
        self.assertFalse(ldlt.kernel([[True] * 15] * 15).dense)


@unittest.skipUnless(have_tool(), "kanegen-export not built (ctest sets KANEGEN_EXPORT)")
class EmittedPattern(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.files = {}
        env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "generator"))
        for name, path in (("kane_beam", KANE_BEAM), ("flexible_tree", FLEXIBLE_TREE)):
            out = os.path.join(cls.tmp.name, name)
            subprocess.run([sys.executable, "-m", "kanegen_gen", "generate", path, "--out", out,
                            "--export-tool", export_tool()], check=True, env=env, stdout=subprocess.PIPE)
            for f in ("kinematics.hpp", "dynamics_impl.hpp"):
                with open(os.path.join(out, f)) as fh:
                    cls.files[(name, f)] = fh.read()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_kane_beam_is_diagonal(self):
        # The hub's speed is prescribed; y holds the beam's modes: families of 2, 3 and 3 modes that
        # the invariants' zero pattern leaves uncoupled, each orthonormal in the modal mass, whose
        # off-diagonal entries are exact zeros (runtime/include/kanegen/numeric/orthogonality.hpp).
        p = _header_pattern(self.files[("kane_beam", "kinematics.hpp")])
        self.assertEqual(p, [[i == j for j in range(8)] for i in range(8)])

    def test_pattern_is_what_the_assembly_writes(self):
        # flexible_tree: free speeds 0, 1, 3..14 around the prescribed speed 2.
        for name, free in (("kane_beam", list(range(1, 9))), ("flexible_tree", [0, 1] + list(range(3, 15)))):
            p = _header_pattern(self.files[(name, "kinematics.hpp")])
            pos = {u: i for i, u in enumerate(free)}
            expected = [[False] * len(free) for _ in free]
            for r, c in _written(self.files[(name, "dynamics_impl.hpp")]):
                if r in pos and c in pos:
                    expected[pos[r]][pos[c]] = expected[pos[c]][pos[r]] = True
            self.assertEqual(p, expected, name)
            self.assertTrue(all(p[i][i] for i in range(len(free))), name)


if __name__ == "__main__":
    unittest.main()
