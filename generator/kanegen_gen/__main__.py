"""python3 -m kanegen_gen generate MODEL --out DIR [--export-tool PATH] [--scenario NAME]
python3 -m kanegen_gen export MODEL   (prints the export JSON the generator reads)"""

import argparse
import json
import os
import sys


def _deterministic():
    # sympy's CSE walks sets of expressions: fix Python's hash seed so the output is byte-identical.
    if os.environ.get("PYTHONHASHSEED") != "0":
        env = dict(os.environ, PYTHONHASHSEED="0")
        os.execve(sys.executable, [sys.executable, "-m", "kanegen_gen"] + sys.argv[1:], env)


def main(argv=None):
    from .composite import WALK_FORMS
    ap = argparse.ArgumentParser(prog="kanegen_gen")
    sub = ap.add_subparsers(dest="cmd", required=True)
    g = sub.add_parser("generate", help="generate C++ for a model file")
    g.add_argument("model")
    g.add_argument("--out", required=True)
    g.add_argument("--export-tool")
    g.add_argument("--scenario")
    g.add_argument("--json", action="store_true", help="MODEL is an export JSON file, not a model file")
    g.add_argument("--column-walk", choices=WALK_FORMS, default="auto",
                   help="the composite recursion's column walk: unrolled per column and ancestor, a loop of the "
                        "runtime over the ancestors, or auto (unrolled up to a size; default)")
    g.add_argument("--report", action="store_true",
                   help="print op counts against an everything-present generation (all 6 DOFs free, gravity on)")
    e = sub.add_parser("export", help="print the model's export JSON")
    e.add_argument("model")
    e.add_argument("--export-tool")
    e.add_argument("--scenario")
    args = ap.parse_args(argv)

    from .export import export_model
    if args.cmd == "export":
        json.dump(export_model(args.model, args.export_tool, args.scenario), sys.stdout, indent=1, sort_keys=True)
        sys.stdout.write("\n")
        return 0
    from .generate import generate, report
    from .model import from_json
    try:
        if args.json:
            with open(args.model) as f:
                model = json.load(f)
        else:
            model = export_model(args.model, args.export_tool, args.scenario)
        model = from_json(model)
    except (RuntimeError, FileNotFoundError) as err:
        sys.stderr.write("kanegen_gen: %s\n" % err)
        return 1
    try:
        ops = generate(model, args.out, args.column_walk)
    except ValueError as err:  # a model or runtime layout the generator was not written for
        sys.stderr.write("kanegen_gen: %s\n" % err)
        return 1
    for k in sorted(ops):
        sys.stdout.write("%s: %d operations\n" % (k, ops[k]))
    if args.report:
        sys.stdout.write(report(model))
    return 0


if __name__ == "__main__":
    _deterministic()
    sys.exit(main())
