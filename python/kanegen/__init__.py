"""kanegen: Kane's equations b y' = f for trees of rigid bodies and flexible beams, from Python.

Every number comes from the C++ library (the compiled module ``kanegen._kanegen``): models are
read and validated by its loader, ``b`` and ``f`` formed by its generic engine or by generated
code, runs integrated by its simulation driver. Arrays are numpy ``float64``.

    >>> import kanegen
    >>> m = kanegen.load("models/kane_beam.yaml", scenario="spinup_4")
    >>> q, y = m.initial_state()
    >>> e = m.eval(0.5, q, y)                  # e.b (ny x ny), e.f (ny), e.kinetic_energy, ...
    >>> run = m.simulate(t_end=2.0)            # GIL released while it integrates; Ctrl-C stops it
    >>> run.t, run["tip.u2"], run.summary["steps"]
    >>> engine = kanegen.build("my_model.yaml")  # generated solver of your own model, cached
    >>> kanegen.load("my_model.yaml").simulate(engine=engine)
"""
import hashlib
import os
import shutil
import subprocess
import sys


from . import _kanegen
from ._kanegen import ModelError, StopSource, Evaluation

__all__ = ["load", "Model", "Run", "ModelError", "StopSource", "Evaluation", "Engine", "build", "study",
           "generated_models", "__version__"]
__version__ = _kanegen.__version__

ModelError.__doc__ = """Bad input (a model file, a scenario name, a state): raised by load() and others.

Attributes: file, line, column (1-based; 0 when unknown), key_path (e.g. "bodies[1].segments[0].E"),
problem (what is wrong) and expected (what was expected); str(e) is the loader's full message
"<file>:<line>:<col>: <key path>: <problem>; expected <what>". A subclass of ValueError."""


class Engine:
    """The generated solver of one model file, made by kanegen.build(); pass it as ``engine=``.

    Attributes: model_file, content_hash (SHA-256 of the file the code was generated from),
    library (the shared library), from_cache (True when build() found it already built)."""

    def __init__(self, model_file, content_hash, library, from_cache):
        self.model_file = model_file
        self.content_hash = content_hash
        self.library = library
        self.from_cache = from_cache

    def __repr__(self):
        return f"kanegen.Engine({self.model_file!r}, library={self.library!r}, from_cache={self.from_cache})"


def _engine_name(model, engine):
    if isinstance(engine, Engine):
        if engine.content_hash != model.content_hash:
            raise ValueError(f"the engine was built from {engine.model_file} (sha256 {engine.content_hash[:12]}...), "
                             f"not from this model's file {model.file} (sha256 {model.content_hash[:12]}...)")
        return "generated"
    if engine not in ("generic", "generated"):
        raise ValueError(f'engine must be "generic", "generated" or a kanegen.Engine, not {engine!r}')
    return engine


class Run:
    """A simulation's output: one row per output time (t0 included), the columns of ``kanegen simulate``'s CSV.

    t        (n,) output times, s
    columns  list of the column names ("t", coordinates, speeds, sensors such as "tip.u2", energies, ...)
    data     (n, len(columns)) array, rows = output times
    run[name] the column of that name, (n,)
    summary  dict: completed, status, t_reached, steps, rejected_steps, evaluations, wall_seconds,
             energy_error (J), energy_scale (J), max_relative_deflection, max_condition, quaternion_drift,
             outputs, stop_reason ("" when completed)
    """

    def __init__(self, columns, data, summary):
        self.columns = list(columns)
        self.data = data
        self.summary = summary
        self._index = {c: i for i, c in enumerate(self.columns)}

    @property
    def t(self):
        return self.data[:, 0]

    @property
    def completed(self):
        return self.summary["completed"]

    def __getitem__(self, name):
        try:
            return self.data[:, self._index[name]]
        except KeyError:
            raise KeyError(f"no column {name!r}; the columns are {', '.join(self.columns)}") from None

    def __len__(self):
        return self.data.shape[0]

    def to_csv(self, path):
        """Writes the run as ``kanegen simulate --out`` does (same header, same number format)."""
        _kanegen._write_csv(os.fspath(path), self.columns, self.data)

    def __repr__(self):
        s = self.summary
        return (f"<kanegen.Run {len(self)} rows x {len(self.columns)} columns, {s['status']} at t = {s['t_reached']:g} s, "
                f"{s['steps']} steps>")


class Model:
    """A model file, loaded and validated (kanegen.load()).

    name, file, content_hash, scenario (the one applied at load, or ""), scenarios (names)
    bodies          list of dicts: name, type ("rigid"|"beam"), number (1..N, paper order), length (beams)
    joints          list of dicts: name, parent, child (joints[k-1] connects body k to its parent)
    coordinate_names q's entries (nq); speed_names: y's entries (ny, the rows of b and f);
    prescribed_speed_names
    parents         (N+1,) int array, parents[k] = parent body of body k (0 = ground; entry 0 unused)
    tree            the tree array gamma, int array (max H + 1, N + 1): tree[i, k] = i-th ancestor of k
    output_columns  the columns of a Run
    """

    def __init__(self, impl):
        self._m = impl
        self._engines = {"generic": "generic", "generated": "generated"}

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        return getattr(self._m, name)

    def __repr__(self):
        return f"<kanegen.Model {self._m.name!r} ({self._m.file}), {len(self._m.bodies)} bodies, " \
               f"{len(self._m.coordinate_names)} coordinates, {len(self._m.speed_names)} free speeds>"

    def initial_state(self):
        """(q0, y0): the model file's initial coordinates (nq,) and free speeds (ny,), new arrays."""
        return self._m.q0, self._m.y0

    def modes(self, all=False):
        """Natural frequencies (rad/s) of every beam: {body: {family: array}}, families "axial",
        "torsion", "bending12", "bending13" (as ``kanegen modes``). The modes kept in the modal
        model, or with all=True every finite-element frequency of the family."""
        return self._m._modes(all)

    def eval(self, t, q=None, y=None, engine="generic", stiffening=None):
        """Kane's equations at one state: an Evaluation with b (ny x ny), f (ny), kinetic_energy,
        strain_energy, potential_energy (J): the numbers ``kanegen eval --json`` prints.

        q (nq,) and y (ny,) default to the initial state. engine: "generic", "generated" (a bundled
        model's code, found by the file's content hash) or an Engine from kanegen.build().
        stiffening: None = the model's (scenario's) option, as ``kanegen eval``; False = --no-stiffening.
        The evaluator is made once per engine and reused, so calls in a loop allocate only the results."""
        # The checks of q and y (shape, dtype) are the C++ side's; this stays a thin call for loops.
        name = self._engines.get(engine) if isinstance(engine, str) else None
        return self._m._eval(t, q, y, name or _engine_name(self._m, engine), stiffening)

    def simulate(self, scenario=None, t_end=None, integrator=None, rtol=None, atol=None, engine="generic",
                 stiffening=None, progress=False, output_dt=None, stop=None, axial=None):
        """Integrates from the initial state, as ``kanegen simulate`` (same options mapping), and returns a Run.

        scenario: a scenario of the file (default: the one given to load()); t_end, output_dt (s), integrator
        (a name of ``kanegen simulate --help``: "dopri5", "rkf78", "rk4", "cvode-bdf", "arkode-esdirk5",
        "gen-alpha", ...), rtol, atol override it.
        stiffening: None = the scenario's, True/False to force. progress: a progress line on stderr.
        axial: None = each beam's axial_dynamics; "quasi-static" or "dynamic" for every beam with axial
        modes (as ``--axial``). The output columns are the same either way.
        stop: a kanegen.StopSource; its request_stop() (from another thread) ends the run early.
        The GIL is released while integrating. Ctrl-C stops the run and raises KeyboardInterrupt.
        A run that stops early (integrator failure, deflection limit, stop request) is returned with
        summary["completed"] False and the cause in summary["stop_reason"]."""
        m = self._m
        columns, data, summary = m._simulate(scenario or "", t_end, output_dt, integrator or "", rtol, atol,
                                             _engine_name(m, engine), stiffening, bool(progress), stop,
                                             axial or "")
        return Run(columns, data, summary)


def load(path, scenario=None):
    """Reads and validates a model file (format: models/README.md) and returns a Model; with a scenario,
    its profiles and options apply (as --scenario). Bad input raises kanegen.ModelError."""
    return Model(_kanegen._load(os.fspath(path), scenario or ""))


def study(path, scenario, t_end=None, engine="generic", tolerances=None, integrators=None, quick=False, repeats=3):
    """The work-precision study of ``kanegen study``: every integrator over a range of tolerances, the
    error of the tip deflections against a reference, and the run time. Returns a dict of numpy arrays,
    one entry per run: integrator (list of str), tolerance (rtol; rk4, rk4-dense, adams-bashforth3: the step, s), wall_s, cpu_s, steps,
    rejected, rhs_evals, max_error_m, final_error_m, energy_error_J, energy_error_rel, status; and
    reference (the two reference set-ups) and reference_difference_m (max, final: errors below it are
    not resolved). The GIL is released while it runs."""
    m = load(path, scenario)
    return m._m._study(scenario, t_end, _engine_name(m._m, engine), list(tolerances or []), list(integrators or []),
                       bool(quick), int(repeats))


def generated_models():
    """Names of the models whose generated code is loaded (the bundled ones and those of build())."""
    return _kanegen._generated_models()


# --- build(): generated code of your own model --------------------------------------------------

_HERE = os.path.dirname(os.path.abspath(__file__))


def _prefix():
    """The installed kanegen CMake package that build() compiles against."""
    p = os.environ.get("KANEGEN_PREFIX") or os.path.join(_HERE, "prefix")
    if not os.path.isfile(os.path.join(p, "lib", "cmake", "kanegen", "kanegenConfig.cmake")):
        raise RuntimeError(f"kanegen.build() needs the installed kanegen package in {p} "
                           "(scripts/install-python installs it; or set KANEGEN_PREFIX)")
    return p


def _cache_dir():
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "kanegen")


def build(path, cache_dir=None, jobs=None, verbose=False):
    """Generates and compiles the solver of a model file and returns an Engine for eval() and simulate().

    The code is generated by the installed generator and compiled, as ``scripts/build-model`` does, by a
    small CMake project on the installed package (find_package(kanegen), kanegen_generate_model()), into a
    shared library linked to the runtime this module uses. The library is cached under
    cache_dir (default $XDG_CACHE_HOME/kanegen or ~/.cache/kanegen), in a folder named by the SHA-256 of
    the model file's bytes: a second call (in any process) for the same content loads it without
    compiling (Engine.from_cache is then True). jobs: parallel compile jobs (default: every core);
    verbose: the build's output on stderr. A bad model file raises ModelError before anything is built;
    a failed compilation raises RuntimeError with the build log's path."""
    path = os.path.abspath(os.fspath(path))
    model = load(path)  # bad input stops here, with the loader's message
    digest = model.content_hash
    with open(path, "rb") as fh:
        if hashlib.sha256(fh.read()).hexdigest() != digest:
            raise RuntimeError(f"{path} changed while it was read")
    cache = os.path.join(cache_dir or _cache_dir(), digest)
    library = os.path.join(cache, "libkanegen_model.so")
    from_cache = os.path.isfile(library)
    if not from_cache:
        _compile(path, digest, cache, library, jobs, verbose)
    if not _kanegen._load_engine_library(library, digest):
        raise RuntimeError(f"{library} does not hold generated code for {path} (sha256 {digest})")
    return Engine(path, digest, library, from_cache)


def _compile(path, digest, cache, library, jobs, verbose):
    prefix = _prefix()
    project = os.path.join(_HERE, "build_project")
    # One build folder per process, so that two processes building the same model do not share one;
    # removed after a successful build, kept (with its build.log) after a failed one.
    work = f"{cache}.build-{os.getpid()}"
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    # The model file is copied next to the build: the library is for these exact bytes.
    model_copy = os.path.join(work, "model.yaml")
    shutil.copyfile(path, model_copy)
    log_path = os.path.join(work, "build.log")
    cmake = shutil.which("cmake") or "cmake"
    generator = ["-G", "Ninja"] if shutil.which("ninja") else []
    steps = [
        [cmake, "-S", project, "-B", work, *generator, "-DCMAKE_BUILD_TYPE=Release", f"-DCMAKE_PREFIX_PATH={prefix}",
         f"-DKANEGEN_MODEL={model_copy}", f"-DKANEGEN_PYRUNTIME={os.path.join(_HERE, 'libkanegen_pyruntime.so')}"],
        [cmake, "--build", work, "-j", str(jobs or os.cpu_count() or 1)],
    ]
    with open(log_path, "w") as log:
        for cmd in steps:
            log.write("$ " + " ".join(cmd) + "\n")
            log.flush()
            r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            log.write(r.stdout)
            if verbose:
                sys.stderr.write(r.stdout)
            if r.returncode != 0:
                tail = "\n".join(r.stdout.splitlines()[-30:])
                raise RuntimeError(f"kanegen.build({path}) failed (log: {log_path}):\n{tail}")
    built = os.path.join(work, "libkanegen_model.so")
    # Into the cache only when complete (rename is atomic), so a crashed build is never a cache hit.
    os.makedirs(os.path.dirname(cache), exist_ok=True)
    staging = cache + ".tmp"
    shutil.rmtree(staging, ignore_errors=True)
    os.makedirs(staging)
    shutil.copyfile(built, os.path.join(staging, "libkanegen_model.so"))
    shutil.copyfile(path, os.path.join(staging, "model.yaml"))
    try:
        os.rename(staging, cache)
    except OSError:  # another process finished first: its library is the same
        shutil.rmtree(staging, ignore_errors=True)
    shutil.rmtree(work, ignore_errors=True)
