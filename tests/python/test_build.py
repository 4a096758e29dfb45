# kanegen.build(): a model that is not bundled, generated and compiled against an installed package
# in a fresh directory, then found in the cache without compiling (ctest python:build, label slow).
import os
import subprocess
import sys
import time

import numpy as np
import pytest

import kanegen

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def prefix(build_dir, tmp_path_factory):
    # The installed package build() compiles against, as scripts/install-python installs it.
    p = tmp_path_factory.mktemp("prefix")
    subprocess.run(["cmake", "--install", build_dir, "--prefix", str(p)], check=True, capture_output=True)
    return str(p)


def own_model(source_dir, directory):
    # Not a bundled file: the Kane beam with another stiffness and mass, so its content hash is new.
    text = open(os.path.join(source_dir, "models", "kane_beam.yaml")).read()
    assert "name: kane_beam" in text
    text = text.replace("name: kane_beam", "name: my_beam", 1) + "\n# a user's variant\n"
    path = os.path.join(directory, "my_beam.yaml")
    with open(path, "w") as fh:
        fh.write(text)
    return path


def test_build_then_cache(source_dir, prefix, tmp_path, monkeypatch):
    monkeypatch.setenv("KANEGEN_PREFIX", prefix)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    work = tmp_path / "fresh"
    work.mkdir()
    monkeypatch.chdir(work)
    path = own_model(source_dir, str(work))
    m = kanegen.load(path)
    with pytest.raises(Exception, match="generated"):
        m.eval(0.0, engine="generated")  # nothing generated for this file yet

    engine = kanegen.build(path)
    assert not engine.from_cache and os.path.isfile(engine.library)
    assert engine.library.startswith(str(tmp_path / "cache" / "kanegen" / m.content_hash))
    assert "my_beam" in kanegen.generated_models()

    q, y = m.initial_state()
    q = q + 1e-3
    y = y + 1e-2
    a = m.eval(0.4, q, y, engine="generic")
    b = m.eval(0.4, q, y, engine=engine)
    # Same equations, two codes: rounding differences only (relative to the largest entry).
    assert np.max(np.abs(a.b - b.b)) <= 1e-12 * np.max(np.abs(a.b))
    assert np.max(np.abs(a.f - b.f)) <= 1e-12 * np.max(np.abs(a.f))
    run_gen = m.simulate(scenario="spin_up_6", t_end=1.0, engine=engine)
    run_gen_named = m.simulate(scenario="spin_up_6", t_end=1.0, engine="generated")
    assert np.array_equal(run_gen.data, run_gen_named.data)
    run_gen_ref = m.simulate(scenario="spin_up_6", t_end=1.0)
    assert run_gen.completed and run_gen_ref.completed
    assert np.max(np.abs(run_gen["tip.u2"] - run_gen_ref["tip.u2"])) <= 1e-6 * np.max(np.abs(run_gen_ref["tip.u2"]))

    # Second call, this process: from the cache.
    again = kanegen.build(path)
    assert again.from_cache and again.library == engine.library

    # Second call, a new process, another directory: from the cache, no compiler run (no build folder
    # is made again; seconds, not the tens of seconds of a compilation).
    cache_root = os.path.dirname(os.path.dirname(engine.library))
    assert os.listdir(cache_root) == [m.content_hash]  # the build folder is gone after a good build
    mtime = os.path.getmtime(engine.library)
    other = tmp_path / "other"
    other.mkdir()
    t0 = time.perf_counter()
    out = subprocess.run([sys.executable, "-c",
                          "import kanegen, sys; e = kanegen.build(sys.argv[1]); "
                          "m = kanegen.load(sys.argv[1]); m.eval(0.0, engine=e); print(e.from_cache)", path],
                         cwd=other, check=True, capture_output=True, text=True,
                         # No cmake, no compiler on PATH: a build attempt would fail.
                         env={**os.environ, "PATH": str(other),
                              "PYTHONPATH": os.path.dirname(os.path.dirname(kanegen.__file__))})
    elapsed = time.perf_counter() - t0
    assert out.stdout.strip() == "True"
    # No compilation: no build folder appeared and the library was not rewritten.
    assert os.listdir(cache_root) == [m.content_hash]
    assert os.path.getmtime(engine.library) == mtime
    assert elapsed < 10.0

    # Another engine for this model is refused.
    other_model = kanegen.load(os.path.join(source_dir, "models", "kane_beam.yaml"))
    with pytest.raises(ValueError, match="built from"):
        other_model.eval(0.0, engine=engine)


def test_build_bad_model(tmp_path, prefix, monkeypatch):
    monkeypatch.setenv("KANEGEN_PREFIX", prefix)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    bad = tmp_path / "bad.yaml"
    bad.write_text("bodies: 3\n")
    with pytest.raises(kanegen.ModelError):
        kanegen.build(str(bad))
    assert not (tmp_path / "cache").exists()
