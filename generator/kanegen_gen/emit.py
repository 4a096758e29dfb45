"""C++ emission: one CSE pass per body over its outputs, pow expansion, op counts, Jinja2.

Python hands the templates structured data (names, indices, sympy expressions, Refs); the only
C++ text made here is the printing of an expression or a reference, by the `cxx` filter.
"""

import os
import re
from dataclasses import dataclass
from typing import Tuple

import jinja2
import sympy as sp
from sympy.printing.cxx import CXX17CodePrinter

from . import VERSION

# The templates live in the project's top-level templates/ folder (fixed layout); an installed
# generator is told where they are by $KANEGEN_TEMPLATES.
TEMPLATES = os.environ.get("KANEGEN_TEMPLATES") or os.path.join(
    os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "templates")


class Printer(CXX17CodePrinter):
    """C++ with integer powers multiplied out and every double written so it reads back exactly.
    Functions are printed unqualified (sin, not std::sin): the generated code is templated on the
    scalar (double, or kanegen::Dual for the exact Jacobian) and brings std's in with a
    using-declaration (MATH_USING), so argument-dependent lookup finds the dual ones."""

    _ns = ""

    def _print_Pow(self, expr):
        b, e = expr.base, expr.exp
        if e.is_Integer and 1 < int(e) <= 4:
            f = "(" + self._print(b) + ")"
            return "*".join([f] * int(e))
        if e == -1:
            return "(1.0/(%s))" % self._print(b)
        if e.is_Integer and -4 <= int(e) < -1:
            f = "(" + self._print(b) + ")"
            return "(1.0/(%s))" % "*".join([f] * -int(e))
        if e == sp.Rational(1, 2):
            return "sqrt(%s)" % self._print(b)
        if e == sp.Rational(-1, 2):
            return "(1.0/sqrt(%s))" % self._print(b)
        return super()._print_Pow(expr)

    def _print_Float(self, expr):
        return repr(float(expr))

    def _print_Integer(self, expr):
        return "%d.0" % int(expr) if abs(int(expr)) < 2 ** 53 else repr(float(expr))

    def _print_Rational(self, expr):
        return "(%s/%s)" % (repr(float(expr.p)), repr(float(expr.q)))


_printer = Printer()

# What the templated generated functions declare before using the elementary functions.
MATH_USING = "using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;"


@dataclass(frozen=True)
class Ref:
    """A place the generated code reads or writes, as a path: strings are member names taken as they
    are, a list [k] an index k, a tuple (i, j) a call such as an Eigen coefficient. For example
    Ref(("kin.R_WB", [0], (1, 2))) is kin.R_WB[0](1, 2)."""
    path: Tuple

    def __str__(self):
        out = []
        for part in self.path:
            if isinstance(part, str):
                out.append(part)
            elif isinstance(part, list):
                out.append("".join("[%d]" % i for i in part))
            else:
                out.append("(%s)" % ", ".join("%d" % i for i in part))
        return "".join(out)


def natural_key(name):
    """Sort key that orders the numbers inside a name by value (q_2 before q_10)."""
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", name)]


def ref(*path):
    return Ref(tuple(path))


def ref_symbol(*path):
    """A sympy symbol that prints as the reference (model data an expression reads in place)."""
    return sp.Symbol(str(ref(*path)), real=True)


def cxx(expr):
    """C++ of an expression, a reference or a number."""
    if isinstance(expr, Ref):
        return str(expr)
    return _printer.doprint(sp.sympify(expr))


def ops(expr):
    return int(sp.count_ops(expr))


def needs_cmath(exprs):
    """True if printing any of `exprs` calls a <cmath> function (what Printer does not multiply out)."""
    for e in exprs:
        if not isinstance(e, sp.Basic):
            continue
        if e.atoms(sp.Function) or any(not (p.exp.is_Integer and -4 <= int(p.exp) <= 4) for p in e.atoms(sp.Pow)):
            return True
    return False


def string_lines(text, width=96):
    """A long string literal's pieces (adjacent C++ literals concatenate), each at most `width`."""
    return [text[i:i + width] for i in range(0, len(text), width)] or [""]


def cse_block(defs, tag):
    """Common subexpressions over one list of (name, expression): returns the temporaries and
    the definitions rewritten, and the op count before and after."""
    names = [n for n, _ in defs]
    exprs = [e for _, e in defs]
    before = sum(sp.count_ops(e) for e in exprs)
    gen = sp.numbered_symbols("t%s_" % tag, real=True)
    reps, reduced = sp.cse(exprs, symbols=gen, order="canonical")
    after = sum(sp.count_ops(e) for _, e in reps) + sum(sp.count_ops(e) for e in reduced)
    temps = [(str(s), e) for s, e in reps]
    outs = list(zip(names, reduced))
    used = set()
    for e in [e for _, e in reps] + list(reduced):
        used |= {str(s) for s in e.free_symbols}
    return temps, outs, before, after, used


def render(template, **ctx):
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES), keep_trailing_newline=True,
                             trim_blocks=True, lstrip_blocks=True, undefined=jinja2.StrictUndefined)
    env.filters["cxx"] = cxx
    env.filters["string_lines"] = string_lines
    env.globals["math_using"] = MATH_USING
    return env.get_template(template).render(generator_version=VERSION, sympy_version=sp.__version__, **ctx)
