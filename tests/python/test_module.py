# The Python module against the command line of the same build, and its error, thread and stop behaviour.
import json
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import kanegen

# Both sides run the same C++ on the same inputs; the only difference allowed is the text round trip
# of the CLI's output (%.17g and shortest-round-trip CSV numbers: exact), so 1e-14 relative to each
# quantity's largest entry leaves room for nothing but a real difference.
RTOL = 1e-14

BUNDLED = ["kane_beam", "double_pendulum", "space_manipulator", "two_segment_beam"]


def model_path(source_dir, name):
    return os.path.join(source_dir, "models", name + ".yaml")


def close(a, b, rtol=RTOL):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert a.shape == b.shape
    scale = max(np.max(np.abs(b), initial=0.0), 1e-300)
    return np.max(np.abs(a - b), initial=0.0) <= rtol * scale


def perturbed_state(m, seed):
    # Away from the initial state, so that every term of b and f is exercised.
    rng = np.random.default_rng(seed)
    q, y = m.initial_state()
    q = q + 0.01 * rng.standard_normal(q.shape)
    y = y + 0.1 * rng.standard_normal(y.shape)
    return q, y


@pytest.mark.parametrize("name", BUNDLED)
@pytest.mark.parametrize("engine", ["generic", "generated"])
@pytest.mark.parametrize("stiffening", [None, False])
def test_eval_matches_cli(cli, source_dir, tmp_path, name, engine, stiffening):
    path = model_path(source_dir, name)
    m = kanegen.load(path)
    q, y = perturbed_state(m, 15)
    t = 0.7
    state = tmp_path / "state.json"
    state.write_text(json.dumps({"t": t, "q": [float(v) for v in q], "y": [float(v) for v in y]}))
    cmd = [cli, "eval", path, "--state", str(state), "--json", "--engine", engine]
    if stiffening is False:
        cmd.append("--no-stiffening")
    ref = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    e = m.eval(t, q, y, engine=engine, stiffening=stiffening)
    assert ref["speeds"] == m.speed_names
    assert ref["coordinates"] == m.coordinate_names
    assert e.b.shape == (len(m.speed_names), len(m.speed_names)) and e.f.shape == (len(m.speed_names),)
    assert close(e.b, ref["b"]) and close(e.f, ref["f"])
    for ours, theirs in [("kinetic_energy", "kinetic_energy"), ("strain_energy", "strain_energy"),
                         ("potential_energy", "potential_energy")]:
        assert close(getattr(e, ours), ref[theirs])


def test_eval_defaults_and_shape_errors(source_dir):
    m = kanegen.load(model_path(source_dir, "kane_beam"))
    q, y = m.initial_state()
    assert q.shape == (len(m.coordinate_names),) and y.shape == (len(m.speed_names),)
    e0 = m.eval(0.3)
    e1 = m.eval(0.3, q, y)
    assert np.array_equal(e0.b, e1.b) and np.array_equal(e0.f, e1.f)
    with pytest.raises(ValueError, match="q must have shape"):
        m.eval(0.0, q[:-1], y)
    with pytest.raises(ValueError, match="engine"):
        m.eval(0.0, q, y, engine="fast")


@pytest.mark.parametrize("engine", ["generic", "generated"])
def test_simulate_matches_cli(cli, source_dir, tmp_path, engine):
    path = model_path(source_dir, "kane_beam")
    out = tmp_path / "run.csv"
    subprocess.run([cli, "simulate", path, "--scenario", "spin_up_6", "--t-end", "1.5", "--out", str(out), "--engine",
                    engine, "--quiet"], check=True, capture_output=True, text=True)
    with open(out) as fh:
        header = fh.readline().strip().split(",")
    ref = np.loadtxt(out, delimiter=",", skiprows=1, comments="#")
    run = kanegen.load(path).simulate(scenario="spin_up_6", t_end=1.5, engine=engine)
    assert run.completed, run.summary
    assert run.columns == header
    assert run.data.shape == ref.shape
    for j, c in enumerate(header):
        assert close(run.data[:, j], ref[:, j]), c
    assert np.array_equal(run.t, run["t"]) and run.t[-1] == pytest.approx(1.5)
    # to_csv writes what the CLI writes, to the byte.
    mine = tmp_path / "mine.csv"
    run.to_csv(mine)
    assert mine.read_text() == out.read_text()
    s = run.summary
    assert s["steps"] > 0 and s["evaluations"] >= s["steps"] and s["rejected_steps"] >= 0
    assert s["stop_reason"] == "" and s["energy_error"] <= 1e-6 * s["energy_scale"]


def test_simulate_quasi_static_axial_matches_cli(cli, source_dir, tmp_path):
    # axial="quasi-static" is --axial quasi-static: same columns, same numbers.
    path = model_path(source_dir, "kane_beam")
    out = tmp_path / "qs.csv"
    subprocess.run([cli, "simulate", path, "--scenario", "spin_up_6", "--t-end", "1.5", "--out", str(out),
                    "--axial", "quasi-static", "--quiet"], check=True, capture_output=True, text=True)
    ref = np.loadtxt(out, delimiter=",", skiprows=1, comments="#")
    m = kanegen.load(path)
    run = m.simulate(scenario="spin_up_6", t_end=1.5, axial="quasi-static")
    full = m.simulate(scenario="spin_up_6", t_end=1.5)
    assert run.completed, run.summary
    assert run.columns == full.columns and run.data.shape == ref.shape
    for j, c in enumerate(run.columns):
        assert close(run.data[:, j], ref[:, j]), c
    # The axial coordinates are filled in (the foreshortening of the bent beam), not left at zero.
    assert np.max(np.abs(run["beam.axial_1"])) > 0
    with pytest.raises(ValueError, match="axial must be"):
        m.simulate(scenario="spin_up_6", t_end=0.1, axial="static")


def test_run_column_errors(source_dir):
    run = kanegen.load(model_path(source_dir, "double_pendulum")).simulate(t_end=0.05)
    with pytest.raises(KeyError, match="no column"):
        run["nope"]


def test_model_structure(cli, source_dir):
    path = model_path(source_dir, "space_manipulator")
    m = kanegen.load(path)
    assert [b["number"] for b in m.bodies] == list(range(1, len(m.bodies) + 1))
    assert len(m.joints) == len(m.bodies)
    assert m.parents.shape == (len(m.bodies) + 1,)
    assert np.array_equal(m.tree[1], m.parents)  # Gamma^1 is the parent
    assert np.array_equal(m.tree[0][1:], np.arange(1, len(m.bodies) + 1))
    ref = json.loads(subprocess.run([cli, "modes", path, "--json"], check=True, capture_output=True,
                                    text=True).stdout)
    modes = m.modes()
    for body in ref["bodies"]:
        for family, v in body["families"].items():
            w = modes[body["body"]][family]
            assert w.shape == (v["kept"],)
            assert close(w, v["fe_rad_s"][:v["kept"]])


def bad_files(source_dir):
    d = os.path.join(source_dir, "tests", "data", "models", "bad")
    return sorted(os.path.join(d, f) for f in os.listdir(d) if f.endswith(".yaml"))


def expectations(path):
    # The header convention of tests/test_loader.cpp: "# path: KEY.PATH", "# expect: fragment"...,
    # optional "# line: N", else the line ending in "#<-".
    key_path, fragments, line = None, [], None
    with open(path) as fh:
        for n, l in enumerate(fh.read().split("\n"), start=1):
            if l.startswith("# path:"):
                key_path = l[8:] if len(l) > 8 else ""
            elif l.startswith("# expect: "):
                fragments.append(l[10:])
            elif l.startswith("# line: "):
                line = int(l[8:])
            elif l.endswith("#<-"):
                line = n
    return key_path, fragments, line


def test_every_bad_file_is_tested(source_dir):
    assert len(bad_files(source_dir)) >= 60


@pytest.mark.parametrize("path", bad_files(os.environ.get("KANEGEN_SOURCE_DIR") or
                                           os.path.join(os.path.dirname(__file__), "..", "..")),
                         ids=os.path.basename)
def test_bad_input_raises_model_error(path):
    key_path, fragments, line = expectations(path)
    assert key_path is not None and fragments and line is not None
    with pytest.raises(kanegen.ModelError) as info:
        kanegen.load(path)
    e = info.value
    assert isinstance(e, ValueError)
    assert e.file == path and e.key_path == key_path and e.line == line
    if line > 0:
        assert e.column > 0
    assert e.problem and e.expected
    msg = str(e)
    assert msg.startswith(path) and "; expected " in msg
    for f in fragments:
        assert f in msg


def test_unknown_scenario_is_model_error(source_dir):
    with pytest.raises(kanegen.ModelError, match="scenario") as info:
        kanegen.load(model_path(source_dir, "kane_beam"), scenario="nope")
    assert info.value.file.endswith("kane_beam.yaml")
    m = kanegen.load(model_path(source_dir, "kane_beam"))
    with pytest.raises(kanegen.ModelError):
        m.simulate(scenario="nope")


def test_gil_released_during_simulate(source_dir):
    m = kanegen.load(model_path(source_dir, "kane_beam"), scenario="spin_up_6")
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    th = threading.Thread(target=count)
    th.start()
    try:
        t0 = time.perf_counter()
        run = m.simulate(t_end=3.0)
        t1 = time.perf_counter()
    finally:
        done.set()
        th.join()
    assert run.completed
    # The counter thread wakes every ~1 ms; with the GIL held for the whole run it could tick only at
    # the output times' brief GIL acquisitions. Ask for ticks spread over the run: at least one in
    # every quarter of it.
    during = [x for x in ticks if t0 <= x <= t1]
    quarters = {int(4 * (x - t0) / (t1 - t0)) for x in during}
    assert (t1 - t0) > 0.05 and len(during) >= 20 and {0, 1, 2, 3} <= quarters, (t1 - t0, len(during))


def test_stop_request_from_another_thread(source_dir):
    m = kanegen.load(model_path(source_dir, "kane_beam"), scenario="spin_up_6")
    stop = kanegen.StopSource()
    threading.Timer(0.2, stop.request_stop).start()
    t0 = time.perf_counter()
    run = m.simulate(stop=stop)  # 30 s of model time: several seconds of wall time if not stopped
    assert time.perf_counter() - t0 < 5.0
    assert not run.completed and "stop" in run.summary["stop_reason"]
    assert 0 < run.summary["t_reached"] < 30.0
    assert len(run) >= 1 and run.t[-1] <= run.summary["t_reached"] + 1e-12


def test_ctrl_c_stops_the_run(source_dir):
    m = kanegen.load(model_path(source_dir, "kane_beam"), scenario="spin_up_6")
    handler = signal.getsignal(signal.SIGINT)
    threading.Timer(0.2, os.kill, args=(os.getpid(), signal.SIGINT)).start()
    t0 = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        m.simulate()
    assert time.perf_counter() - t0 < 5.0
    assert signal.getsignal(signal.SIGINT) is handler  # nobody replaced Python's handler
    # A stop does not carry over to the next run.
    assert m.simulate(t_end=0.1).completed


def test_study_table(source_dir):
    r = kanegen.study(model_path(source_dir, "kane_beam"), "spin_up_6", t_end=0.5, quick=True,
                      integrators=["dopri5"], tolerances=[1e-6, 1e-8])
    n = len(r["integrator"])
    assert n == 2 and set(r["integrator"]) == {"dopri5"}
    for k in ["tolerance", "wall_s", "steps", "rhs_evals", "max_error_m", "final_error_m"]:
        assert r[k].shape == (n,)
    assert np.all(r["steps"] > 0)
    # Tighter tolerance, smaller error (these two are far above the reference's own difference).
    i6, i8 = list(r["tolerance"]).index(1e-6), list(r["tolerance"]).index(1e-8)
    assert r["max_error_m"][i8] < r["max_error_m"][i6]
