import os
import subprocess
import sys
import tempfile
import unittest

import sympy as sp

from kanegen_gen import emit

from .helpers import DOUBLE_PENDULUM, ROOT, export_tool, have_tool


class Printer(unittest.TestCase):
    def test_integer_powers_are_multiplied_out(self):
        x, y = sp.symbols("x y", real=True)
        self.assertEqual(emit.cxx(x ** 2), "(x)*(x)")
        self.assertEqual(emit.cxx(x ** -2), "(1.0/((x)*(x)))")
        self.assertEqual(emit.cxx(sp.sqrt(x + y)), "sqrt(x + y)")  # unqualified: found for double and Dual
        self.assertNotIn("pow", emit.cxx((x + y) ** 3 * sp.cos(x) ** 2))

    def test_doubles_read_back_exactly(self):
        v = 0.1 + 0.2  # not the double nearest 0.3: 17 significant digits are needed
        text = emit.cxx(sp.Float(v, 17) * sp.Symbol("x"))
        self.assertIn(repr(v), text)

    def test_cse_counts_operations(self):
        x, y = sp.symbols("x y", real=True)
        temps, outs, before, after, used = emit.cse_block(
            [("a", sp.sin(x + y) * 2), ("b", sp.sin(x + y) * 3)], "T")
        self.assertEqual(len(temps), 1)  # sin(x + y) once
        self.assertLess(after, before)
        self.assertEqual(used, {"x", "y", "tT_0"})


@unittest.skipUnless(have_tool(), "kanegen-export not built (ctest sets KANEGEN_EXPORT)")
class Generation(unittest.TestCase):
    def run_generator(self, out):
        env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "generator"))
        env.pop("PYTHONHASHSEED", None)  # the generator must fix it itself
        subprocess.run([sys.executable, "-m", "kanegen_gen", "generate", DOUBLE_PENDULUM, "--out", out,
                        "--export-tool", export_tool()], check=True, env=env, stdout=subprocess.PIPE)
        with open(os.path.join(out, "kinematics.cpp")) as f:
            cpp = f.read()
        with open(os.path.join(out, "kinematics.hpp")) as f:
            hpp = f.read()
        return hpp, cpp

    def test_deterministic_and_banner(self):
        with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b:
            first = self.run_generator(a)
            second = self.run_generator(b)
        self.assertEqual(first, second)
        hpp, cpp = first
        for text in (hpp, cpp):
            self.assertIn("Model: double_pendulum", text)
            self.assertIn("sympy " + sp.__version__, text)
            self.assertRegex(text, r"Model content hash \(SHA-256\): [0-9a-f]{64}")
        self.assertNotIn("pow(", cpp)

    def test_bad_model_is_reported(self):
        env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "generator"))
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "bad.yaml")
            with open(bad, "w") as f:
                f.write("name: x\nbodies: 3\n")
            res = subprocess.run([sys.executable, "-m", "kanegen_gen", "generate", bad, "--out", d,
                                  "--export-tool", export_tool()], env=env, stdout=subprocess.PIPE,
                                 stderr=subprocess.PIPE, universal_newlines=True)
        self.assertEqual(res.returncode, 1)
        self.assertIn("bodies", res.stderr)
