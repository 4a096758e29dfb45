"""The typed generator: the runtime's invariant layout checked block by block, block copies of the
reduced system, and generated code without (void) casts, unused includes, unused locals or
over-long literals."""

import dataclasses
import os
import re
import subprocess
import sys
import tempfile
import unittest

from kanegen_gen import dynamics, inertia
from kanegen_gen.export import export_model
from kanegen_gen.model import InvariantBlock, from_json

from .helpers import FLEXIBLE_TREE, KANE_BEAM, ROOT, export_tool, have_tool


def _swap(layout, a, b):
    """The layout a runtime would export with blocks a and b exchanged (offsets follow the order)."""
    blocks = list(layout)
    blocks[a], blocks[b] = blocks[b], blocks[a]
    out, offset = [], 0
    for blk in blocks:
        out.append(dataclasses.replace(blk, offset=offset))
        offset += blk.rows * blk.cols
    return out


@unittest.skipUnless(have_tool(), "kanegen-export not built (ctest sets KANEGEN_EXPORT)")
class InvariantLayout(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.beam = from_json(export_model(KANE_BEAM)).bodies[1]

    def names(self):
        return [blk.name for blk in self.beam.invariant_layout]

    def test_runtime_layout_is_the_one_read(self):
        b = self.beam
        inertia.check_layout(b.invariant_layout, b.n_modes, len(b.invariant_pattern))
        self.assertEqual(self.names()[:4], ["c0", "C1", "X0", "X1[0]"])
        self.assertEqual(b.invariant_layout[-1], InvariantBlock("beta[63]", 3, 1, len(b.invariant_pattern) - 3))

    def test_swapped_blocks_of_equal_size_are_caught(self):
        b = self.beam
        names = self.names()
        for first, second in (("X0", "J_slab"), ("X1[0]", "X1[1]"), ("w[5]", "beta[5]"), ("Jpsi", "Gamma0")):
            i, j = names.index(first), names.index(second)
            swapped = _swap(b.invariant_layout, i, j)
            self.assertEqual(sum(blk.rows * blk.cols for blk in swapped), len(b.invariant_pattern))
            with self.assertRaisesRegex(inertia.LayoutError, re.escape(second)):
                inertia.check_layout(swapped, b.n_modes, len(b.invariant_pattern))
            with self.assertRaises(inertia.LayoutError):
                dynamics.inertia_terms(dataclasses.replace(b, invariant_layout=swapped))

    def test_wrong_shape_offset_or_count_is_caught(self):
        b = self.beam
        L, M, n = b.invariant_layout, b.n_modes, len(b.invariant_pattern)
        bad_shape = list(L)
        bad_shape[1] = dataclasses.replace(L[1], rows=L[1].cols, cols=L[1].rows)  # C1 transposed
        bad_offset = list(L)
        bad_offset[2] = dataclasses.replace(L[2], offset=L[2].offset + 1)
        for layout in (bad_shape, bad_offset, L[:-1]):
            with self.assertRaises(inertia.LayoutError):
                inertia.check_layout(layout, M, n)
        with self.assertRaises(inertia.LayoutError):
            inertia.check_layout(L, M, n + 1)


class CommittedCode(unittest.TestCase):
    def test_committed_copies_have_no_void_casts_or_vector_include(self):
        root = os.path.join(ROOT, "generated")
        files = [os.path.join(d, f) for d, _, fs in os.walk(root) for f in fs if f.endswith((".hpp", ".cpp"))]
        self.assertGreaterEqual(len(files), 24)  # six models, four files each
        for path in files:
            with open(path) as fh:
                text = fh.read()
            self.assertNotIn("(void)", text, path)
            self.assertNotIn("#include <vector>", text, path)


class Runs(unittest.TestCase):
    def test_contiguous_runs(self):
        pos = {0: 0, 1: 1, 3: 2, 4: 3, 5: 4, 2: 0}.get
        self.assertEqual(dynamics.runs([0, 1, 3, 4, 5], pos), [dynamics.Run(0, 0, 2), dynamics.Run(3, 2, 3)])
        self.assertEqual(dynamics.runs([2], pos), [dynamics.Run(2, 0, 1)])
        self.assertEqual(dynamics.runs([], pos), [])


@unittest.skipUnless(have_tool(), "kanegen-export not built (ctest sets KANEGEN_EXPORT)")
class GeneratedCode(unittest.TestCase):
    """Generates the Kane beam (free speeds the last ny) and the flexible tree (a prescribed speed
    between free ones) and reads the code."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.files = {}
        env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "generator"))
        for name, path in (("kane_beam", KANE_BEAM), ("flexible_tree", FLEXIBLE_TREE)):
            out = os.path.join(cls.tmp.name, name)
            subprocess.run([sys.executable, "-m", "kanegen_gen", "generate", path, "--out", out,
                            "--export-tool", export_tool()], check=True, env=env, stdout=subprocess.PIPE)
            for f in os.listdir(out):
                with open(os.path.join(out, f)) as fh:
                    cls.files[(name, f)] = fh.read()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_reduced_system_copies(self):
        # The Kane beam's recursion writes 13 of B's 45 upper entries: B's lower triangle and b are copied
        # entry by entry over them (b is diagonal: 8 entries); the flexible tree's writes more than half:
        # the whole triangle, and b in blocks around its prescribed speed.
        beam = self.files[("kane_beam", "dynamics_impl.hpp")]
        self.assertNotIn("triangularView", beam)
        self.assertIn("out.B(5, 0) = out.B(0, 5);", beam)
        self.assertEqual(len(re.findall(r"^  out\.b\(\d+, \d+\) = out\.B\(\d+, \d+\);$", beam, re.M)), 8)
        self.assertIn("out.b(0, 0) = out.B(1, 1);", beam)
        self.assertIn("out.b(7, 7) = out.B(8, 8);", beam)
        self.assertIn("out.f.template segment<8>(0) = out.F.template segment<8>(1);", beam)
        self.assertIn("out.f.template segment<8>(0).noalias() -= out.B.template block<8, 1>(1, 0) * kin.ud_p.template segment<1>(0);", beam)
        tree = self.files[("flexible_tree", "dynamics_impl.hpp")]
        self.assertIn("out.B.template triangularView<Eigen::StrictlyLower>() = out.B.transpose();", tree)
        # Free speeds 0, 1 and 3..14 around the prescribed 2: four blocks of b, two segments of f.
        self.assertIn("out.b.template block<2, 12>(0, 2) = out.B.template block<2, 12>(0, 3);", tree)
        self.assertIn("out.f.template segment<12>(2) = out.F.template segment<12>(3);", tree)
        self.assertNotRegex(tree, r"out\.b\(\d+, \d+\) =")
        for text in (beam, tree):
            self.assertNotRegex(text, r"out\.f\[\d+\] =")

    def test_no_void_casts_or_unused_includes(self):
        for (name, f), text in self.files.items():
            self.assertNotIn("(void)", text, (name, f))
            self.assertNotIn("#include <vector>", text, (name, f))
            if "#include <cmath>" in text:
                self.assertRegex(text, r"(?<![\w:])(sin|cos|sqrt|pow)\(", (name, f))  # unqualified (docs/generator.md)
        self.assertIn("#include <cmath>", self.files[("flexible_tree", "kinematics.cpp")])

    def test_no_long_literals(self):
        for (name, f), text in self.files.items():
            for literal in re.findall(r'"([^"\n]*)"', text):
                self.assertLessEqual(len(literal), 100, (name, f, literal[:40]))

    def test_every_local_is_used(self):
        decl = re.compile(r"^( +)const [\w:<>, ]+?&? (\w+)(?: = |\()")
        for (name, f), text in self.files.items():
            if not f.endswith((".cpp", "_impl.hpp")):  # code, not declarations
                continue
            # A body's or a load's locals live in its block `  {  // ...` to `  }`; the others in
            # the function.
            blocks = re.findall(r"\n  \{  //.*?\n  \}\n", text, re.S)
            for scope in [text] + blocks:
                lines = scope.split("\n")
                for i, line in enumerate(lines):
                    m = decl.match(line)
                    if not m or (scope is text and len(m.group(1)) > 2):
                        continue
                    rest = "\n".join(lines[:i] + lines[i + 1:])
                    self.assertRegex(rest, r"\b%s\b" % re.escape(m.group(2)), (name, f, line.strip()[:80]))

    def test_structural_constant_is_folded(self):
        beam = self.files[("kane_beam", "dynamics_impl.hpp")]
        self.assertNotIn("/ ka", beam)
        self.assertEqual(beam.count("const double ka_inv = md.axial_compliance["), 2)  # two kept axial modes


if __name__ == "__main__":
    unittest.main()
