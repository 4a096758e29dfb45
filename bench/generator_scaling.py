#!/usr/bin/env python3
"""How the generator's cost grows with the model: generation time, generated op count and compile
time for serial chains of N flexible links (N = 1..12), of N rigid links, and for the bundled models.

    bench/generator_scaling.py --build build/release [--flexible 1-12] [--rigid 1,2,3,5,7,10,15]
                               [--csv FILE] [--no-compile] [--compile-flexible 1-6,12] [--compile-timeout S]

Each case: the model file (tools/chain/make_chain.py for the chains, models/*.yaml as they are),
`python3 -m kanegen_gen generate` into a temporary folder (with the build's kanegen-export), the op
counts from the generated banner ("Operations (sympy.count_ops after CSE): kinematics X ...,
dynamics Y"), then `g++ -O2 -std=c++17 -c` of every generated .cpp, one after the other, with the
include paths the project uses. Times are wall-clock seconds and the CPU seconds of the child
processes (on a shared machine the CPU time is the steadier of the two). The growth exponent is the
least-squares slope of log(value) on log(N) over the upper half of the N measured.
"""
import argparse
import csv
import math
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BANNER = re.compile(r"Operations \(sympy\.count_ops after CSE\): kinematics (\d+).*?, dynamics (\d+)")
FIELDS = ["family", "name", "n", "ops_kinematics", "ops_dynamics", "ops_total", "generate_wall_s",
          "generate_cpu_s", "compile_wall_s", "compile_cpu_s", "source_bytes", "note"]


def child_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_timed(cmd, env=None, timeout=None):
    """Runs cmd; returns (wall s, child CPU s). Raises CalledProcessError / TimeoutExpired."""
    c0, t0 = child_cpu(), time.perf_counter()
    subprocess.run(cmd, check=True, env=env, timeout=timeout, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    return time.perf_counter() - t0, child_cpu() - c0


def parse_range(text):
    """'1-12' or '1,2,5' or '1-4,8' -> sorted list of ints."""
    out = set()
    for part in filter(None, text.split(",")):
        if "-" in part:
            a, b = part.split("-")
            out.update(range(int(a), int(b) + 1))
        else:
            out.add(int(part))
    return sorted(out)


def measure(family, name, n, model, work, args):
    row = {"family": family, "name": name, "n": n, "note": ""}
    out_dir = os.path.join(work, name)
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "generator"), PYTHONHASHSEED="0",
               KANEGEN_TEMPLATES=os.path.join(ROOT, "templates"))
    cmd = [args.python, "-m", "kanegen_gen", "generate", model, "--out", out_dir, "--export-tool", args.export_tool]
    try:
        row["generate_wall_s"], row["generate_cpu_s"] = run_timed(cmd, env=env)
    except subprocess.CalledProcessError as e:
        sys.exit("generator_scaling: generating %s failed:\n%s" % (name, e.stderr.decode(errors="replace")))
    with open(os.path.join(out_dir, "kinematics.hpp")) as f:
        m = BANNER.search(f.read())
    if not m:
        sys.exit("generator_scaling: %s/kinematics.hpp has no operation count in its banner" % out_dir)
    row["ops_kinematics"], row["ops_dynamics"] = int(m.group(1)), int(m.group(2))
    row["ops_total"] = row["ops_kinematics"] + row["ops_dynamics"]
    sources = sorted(f for f in os.listdir(out_dir) if f.endswith(".cpp"))
    row["source_bytes"] = sum(os.path.getsize(os.path.join(out_dir, f)) for f in sources)
    if args.no_compile or (args.compile_flexible is not None and family == "flexible" and n not in args.compile_flexible):
        row["note"] = "not compiled"
        return row
    wall = cpu = 0.0
    for src in sources:
        cmd = [args.cxx, "-O2", "-std=c++17", "-c", os.path.join(out_dir, src), "-o", os.path.join(out_dir, src + ".o"),
               "-I", os.path.join(ROOT, "runtime", "include"), "-I", "/usr/include/eigen3", "-I", work]
        try:
            w, c = run_timed(cmd, timeout=args.compile_timeout)
        except subprocess.TimeoutExpired:
            row["note"] = "compile of %s stopped after %.0f s" % (src, args.compile_timeout)
            row["compile_wall_s"] = row["compile_cpu_s"] = ""
            return row
        except subprocess.CalledProcessError as e:
            sys.exit("generator_scaling: compiling %s/%s failed:\n%s" % (name, src, e.stderr.decode(errors="replace")))
        wall, cpu = wall + w, cpu + c
    row["compile_wall_s"], row["compile_cpu_s"] = wall, cpu
    return row


def fit_exponent(rows, key):
    """Least-squares slope of log(value) on log(n) over the upper half of the n measured (at least
    two points), or None when there are fewer than two usable points."""
    pts = sorted((r["n"], float(r[key])) for r in rows if r.get(key) not in (None, "") and float(r[key]) > 0)
    if len(pts) < 2:
        return None
    pts = pts[len(pts) // 2:] if len(pts) >= 4 else pts
    xs = [math.log(n) for n, _ in pts]
    ys = [math.log(v) for _, v in pts]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    if sxx == 0:
        return None
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx, [n for n, _ in pts]


def fits(rows):
    """{family: {metric: (exponent, n used)}} for the chain families."""
    result = {}
    for family in ("flexible", "rigid"):
        fam = [r for r in rows if r["family"] == family]
        if fam:
            result[family] = {k: fit_exponent(fam, k) for k in ("ops_total", "generate_cpu_s", "compile_cpu_s")}
    return result


def read_csv(path):
    rows = []
    with open(path) as f:
        for r in csv.DictReader(f):
            r["n"] = int(r["n"])
            rows.append(r)
    return rows


def fmt(v, digits=2):
    if v in (None, ""):
        return "-"
    return "%.*f" % (digits, float(v))


def table(rows):
    head = "| model | N | ops kinematics | ops dynamics | ops total | generate wall s | generate CPU s | compile wall s | compile CPU s | note |"
    lines = [head, "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for r in rows:
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["name"], r["n"] if r["n"] else "-", r["ops_kinematics"], r["ops_dynamics"], r["ops_total"], fmt(r["generate_wall_s"]),
            fmt(r["generate_cpu_s"]), fmt(r.get("compile_wall_s")), fmt(r.get("compile_cpu_s")), r.get("note") or ""))
    return "\n".join(lines)


def fits_table(rows):
    def cell(fit):
        if not fit:
            return "-"
        ns = fit[1]
        return "N^%.2f (N = %s)" % (fit[0], ", ".join(map(str, ns)))
    lines = ["| chain | ops total | generation CPU time | compile CPU time |", "|---|---:|---:|---:|"]
    for family, f in fits(rows).items():
        lines.append("| %s | %s | %s | %s |" % (family, cell(f["ops_total"]), cell(f["generate_cpu_s"]), cell(f["compile_cpu_s"])))
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build", "release"),
                    help="build folder holding runtime/kanegen-export (default build/release)")
    ap.add_argument("--flexible", default="1-12", help="N of the flexible chains (default 1-12; '' for none)")
    ap.add_argument("--rigid", default="1,2,3,5,7,10,15", help="N of the rigid chains (default 1,2,3,5,7,10,15)")
    ap.add_argument("--no-models", action="store_true", help="leave out the bundled models")
    ap.add_argument("--no-compile", action="store_true", help="generation and op counts only")
    ap.add_argument("--compile-flexible", help="compile only the flexible chains of these N (e.g. 1-6,12; default all)")
    ap.add_argument("--export-tool", help="kanegen-export to use (default <build>/runtime/kanegen-export)")
    ap.add_argument("--compile-timeout", type=float, default=900.0, help="seconds per generated file (default 900)")
    ap.add_argument("--python", default="/usr/bin/python3", help="interpreter of the generator (the project's)")
    ap.add_argument("--cxx", default="g++")
    ap.add_argument("--csv", help="CSV file to write (default <build>/bench/generator_scaling.csv)")
    args = ap.parse_args(argv)
    args.compile_flexible = parse_range(args.compile_flexible) if args.compile_flexible else None
    args.export_tool = args.export_tool or os.path.join(os.path.abspath(args.build), "runtime", "kanegen-export")
    if not os.access(args.export_tool, os.X_OK):
        sys.exit("generator_scaling: %s not found: build the target kanegen-export in %s first" % (args.export_tool, args.build))
    csv_path = args.csv or os.path.join(os.path.abspath(args.build), "bench", "generator_scaling.csv")
    make_chain = os.path.join(ROOT, "tools", "chain", "make_chain.py")

    cases = []
    for n in parse_range(args.flexible):
        cases.append(("flexible", "flexchain%d" % n, n, ["--flexible"]))
    for n in parse_range(args.rigid):
        cases.append(("rigid", "chain%d" % n, n, []))
    rows = []
    os.makedirs(os.path.dirname(os.path.abspath(csv_path)), exist_ok=True)
    work = tempfile.mkdtemp(prefix="kanegen_scaling_")
    try:
        with open(csv_path, "w", newline="") as out:
            w = csv.DictWriter(out, fieldnames=FIELDS)
            w.writeheader()

            def record(row):  # written as measured, so that a stopped run keeps what it has
                rows.append(row)
                w.writerow({k: (("%.4f" % row[k]) if isinstance(row.get(k), float) else row.get(k, "")) for k in FIELDS})
                out.flush()
                print("generator_scaling: %-17s ops %6d  generate %6.1f s  compile %s s  %s" % (
                    row["name"], row["ops_total"], row["generate_wall_s"], fmt(row.get("compile_wall_s"), 1),
                    row["note"]), flush=True)

            for family, name, n, extra in cases:
                model = os.path.join(work, name + ".yaml")
                subprocess.run([args.python, make_chain, "--links", str(n), "--out", model] + extra, check=True)
                record(measure(family, name, n, model, work, args))
            if not args.no_models:
                models_dir = os.path.join(ROOT, "models")
                for f in sorted(os.listdir(models_dir)):
                    if f.endswith(".yaml"):
                        record(measure("bundled", f[:-5], 0, os.path.join(models_dir, f), work, args))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print()
    print(table(read_csv(csv_path)))
    print()
    print("Growth exponents (least squares of log value on log N, upper half of N):")
    print(fits_table(read_csv(csv_path)))
    print("\nwritten: %s" % csv_path)


if __name__ == "__main__":
    main()
