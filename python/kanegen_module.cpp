// _kanegen: the pybind11 bindings behind the Python package `kanegen` (python/kanegen/__init__.py).
//
// Every number comes from the C++ library: models are loaded by load_model(), evaluated by the
// evaluators of make_evaluator(), integrated by simulate(), studied by kanegen::study. The Python
// layer only names things and builds model libraries (kanegen.build()).
//
// Threads and signals: simulate() and study() run with the GIL released. Ctrl-C reaches a run
// through the library's StopToken: at every output time an observer briefly takes the GIL and calls
// PyErr_CheckSignals(); when Python's SIGINT handler has raised KeyboardInterrupt the observer
// requests the stop, and the exception is raised again once simulate() has returned. No signal
// handler is installed here (Python's own stays in place).
#include <dlfcn.h>

#include <chrono>
#include <cstdio>
#include <array>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "kanegen/beam/modal_data.hpp"
#include "kanegen/engine/evaluator.hpp"
#include "kanegen/engine/generated_registry.hpp"
#include "kanegen/engine/multibody.hpp"
#include "kanegen/engine/observer.hpp"
#include "kanegen/engine/simulation.hpp"
#include "kanegen/engine/stop_token.hpp"
#include "kanegen/model/errors.hpp"
#include "kanegen/model/loader.hpp"
#include "kanegen/output/csv_writer.hpp"
#include "kanegen/study/study.hpp"

namespace py = pybind11;

namespace kanegen::python {

namespace {

// A loaded model: the model data, its multibody form and, per engine, one evaluator reused by every
// eval() call (make_evaluator() allocates; evaluate() does not).
struct PyModel {
  Model base;   // as loaded: another scenario applies to this, not on top of `scenario`'s profiles
  Model model;  // with `scenario` applied
  std::string scenario;
  std::shared_ptr<const MultibodyModel> mb;
  EvalOptions eval_options;  // scenario_options(model, scenario).eval, once
  std::array<std::unique_ptr<Evaluator>, 2> evaluators;  // by Engine, made on first use

  Evaluator& evaluator(Engine e) {
    std::unique_ptr<Evaluator>& ev = evaluators[static_cast<std::size_t>(e)];
    if (!ev) ev = make_evaluator(*mb, e);
    return *ev;
  }
  // The model with scenario `name` applied to the file as loaded.
  Model with(const std::string& name) const { return name.empty() ? base : with_scenario(base, name); }
};

std::shared_ptr<PyModel> load_file(const std::string& path, const std::string& scenario) {
  auto m = std::make_shared<PyModel>();
  m->base = load_model(path);
  m->model = m->with(scenario);
  m->scenario = scenario;
  m->mb = std::make_shared<const MultibodyModel>(build_multibody(m->model));
  m->eval_options = scenario_options(m->model, scenario).eval;
  return m;
}

struct Evaluation {
  double t = 0;
  Eigen::MatrixXd b;
  Eigen::VectorXd f;
  double kinetic = 0, strain = 0, potential = 0;
};

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// q or y as a view onto the caller's array (no copy when it is already contiguous float64), or the
// initial state for None.
Eigen::Map<const Eigen::VectorXd> state_vector(const py::object& v, const Array& held, const Eigen::VectorXd& initial,
                                               const char* what, const char* names) {
  if (v.is_none()) return {initial.data(), initial.size()};
  if (held.ndim() != 1 || held.shape(0) != initial.size())
    throw py::value_error(std::string(what) + " must have shape (" + std::to_string(initial.size()) + ",) (Model." +
                          names + ")");
  return {held.data(), initial.size()};
}

Evaluation evaluate_at(PyModel& m, double t, const py::object& q, const py::object& y, const std::string& engine,
                       std::optional<bool> stiffening) {
  const MultibodyModel& mb = *m.mb;
  const Array qa = q.is_none() ? Array() : Array::ensure(q);
  const Array ya = y.is_none() ? Array() : Array::ensure(y);
  if ((!q.is_none() && !qa) || (!y.is_none() && !ya)) throw py::value_error("q and y must be arrays of numbers");
  const auto qv = state_vector(q, qa, mb.q0, "q", "coordinate_names");
  const auto yv = state_vector(y, ya, mb.y0, "y", "speed_names");
  // The options `kanegen eval` uses: the scenario's (and the model's), stiffening overridden.
  EvalOptions opt = m.eval_options;
  if (stiffening) opt.geometric_stiffening = *stiffening;
  Evaluator& ev = m.evaluator(engine_from_string(engine));
  ev.evaluate(t, qv, yv, opt);
  const EvaluationView& v = ev.view();
  return {t, v.b, v.f, v.energies->kinetic, v.energies->strain, v.energies->potential};
}

// Polls Python's signal handlers at output times, at most every 50 ms (taking the GIL costs a
// fast run more than its steps), and ends the run on a raised exception by returning false: the
// caller's StopSource is the caller's, not ours to trip.
class InterruptObserver final : public SimulationObserver {
 public:
  InterruptObserver(bool progress, double t_end) : progress_(progress), t_end_(t_end) {}
  bool observe(const OutputSample& s) override {
    const auto now = std::chrono::steady_clock::now();
    if (now < next_poll_ && !(progress_ && s.t >= next_report_)) return true;
    next_poll_ = now + std::chrono::milliseconds(50);
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      // KeyboardInterrupt (or whatever a handler raised): kept, and raised after simulate().
      error_ = std::make_unique<py::error_already_set>();
      return false;
    }
    if (progress_ && s.t >= next_report_) {
      std::fprintf(stderr, "\rkanegen: t = %.4g of %.4g s", s.t, t_end_);
      std::fflush(stderr);
      next_report_ = s.t + 0.02 * t_end_;
    }
    return true;
  }
  std::string stop_reason() const override { return "interrupted (a Python signal handler raised)"; }
  void end(const SimulationSummary&) override {
    if (progress_) std::fprintf(stderr, "\n");
  }
  std::unique_ptr<py::error_already_set> error_;

 private:
  bool progress_;
  double t_end_, next_report_ = 0;
  std::chrono::steady_clock::time_point next_poll_{};
};

// Seconds per evaluate() call of the same evaluator Model.eval() uses, timed in C++ over n calls
// (bench/python_overhead.py: the cost of the Python call around it).
double time_eval(PyModel& m, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& y, const std::string& engine,
                 long n) {
  const EvalOptions opt = m.eval_options;
  Evaluator& ev = m.evaluator(engine_from_string(engine));
  const auto t0 = std::chrono::steady_clock::now();
  double sink = 0;
  for (long i = 0; i < n; ++i) {
    ev.evaluate(t, q, y, opt);
    sink += ev.view().f[0];
  }
  const auto t1 = std::chrono::steady_clock::now();
  if (sink == 0.123456789) std::printf(" ");  // keeps the loop from being optimised away
  return std::chrono::duration<double>(t1 - t0).count() / static_cast<double>(n);
}

// A Python-side handle on a StopSource (kanegen.StopSource): request_stop() from any thread.
struct PyStop {
  StopSource source;
};

py::dict summary_dict(const SimulationSummary& s) {
  py::dict d;
  d["completed"] = s.completed();
  d["status"] = std::string(to_string(s.result.status));
  d["t_reached"] = s.result.t_reached;
  d["steps"] = s.result.stats.steps;
  d["rejected_steps"] = s.result.stats.rejected;
  d["evaluations"] = s.result.stats.rhs_evals;
  d["wall_seconds"] = s.result.stats.wall_seconds;
  d["energy_error"] = s.energy_error;
  d["energy_scale"] = s.energy_scale;
  d["quaternion_drift"] = s.quaternion_drift;
  d["max_condition"] = s.max_condition;
  d["max_relative_deflection"] = s.max_relative_deflection;
  d["outputs"] = s.outputs;
  d["stop_reason"] = s.completed() ? std::string() : s.diagnosis();
  return d;
}

py::tuple run_simulation(PyModel& m, const std::string& scenario_arg, std::optional<double> t_end,
                   std::optional<double> output_dt, const std::string& integrator, std::optional<double> rtol,
                   std::optional<double> atol, const std::string& engine, std::optional<bool> stiffening, bool progress,
                   PyStop* stop, const std::string& axial) {
  // A scenario other than the one the model was loaded with: its profiles apply too (as --scenario).
  const std::string scenario = scenario_arg.empty() ? m.scenario : scenario_arg;
  std::shared_ptr<PyModel> other;
  PyModel* run_model = &m;
  if (scenario != m.scenario) {
    other = std::make_shared<PyModel>();
    other->base = m.base;
    other->model = m.with(scenario);
    other->scenario = scenario;
    other->mb = std::make_shared<const MultibodyModel>(build_multibody(other->model));
    run_model = other.get();
  }
  // The same mapping and overrides as `kanegen simulate` (cmd_simulate.cpp).
  RunOverrides overrides;
  overrides.t_end = t_end;
  overrides.output_dt = output_dt;
  overrides.integrator = integrator;
  overrides.rtol = rtol;
  overrides.atol = atol;
  overrides.geometric_stiffening = stiffening;
  if (!axial.empty()) {
    if (axial != "dynamic" && axial != "quasi-static")
      throw std::invalid_argument("axial must be None, 'dynamic' or 'quasi-static', not '" + axial + "'");
    overrides.axial_dynamics = axial == "quasi-static" ? AxialDynamics::QuasiStatic : AxialDynamics::Dynamic;
  }
  const SimulationOptions opt = scenario_options(run_model->model, scenario, overrides);
  const std::unique_ptr<Evaluator> ev = make_evaluator(*run_model->mb, engine_from_string(engine));

  StopSource source = stop ? stop->source : StopSource();
  RunRecorder recorder;
  InterruptObserver interrupt(progress, opt.t_end);
  SimulationSummary summary;
  {
    py::gil_scoped_release release;
    summary = kanegen::simulate(*ev, opt, {&recorder, &interrupt}, source.token());
  }
  if (interrupt.error_) throw std::move(*interrupt.error_);
  const long rows = recorder.rows();
  const long cols = static_cast<long>(recorder.columns().size());
  py::array_t<double> data({rows, cols});
  std::copy(recorder.data().begin(), recorder.data().end(), data.mutable_data());
  return py::make_tuple(recorder.columns(), data, summary_dict(summary));
}

void write_csv(const std::string& path, const std::vector<std::string>& columns,
               const py::array_t<double, py::array::c_style | py::array::forcecast>& data) {
  if (data.ndim() != 2 || data.shape(1) != static_cast<py::ssize_t>(columns.size()))
    throw std::invalid_argument("data must have one column per name");
  CsvRunWriter w(path, columns);
  for (py::ssize_t r = 0; r < data.shape(0); ++r) w.row(data.data(r, 0), columns.size());
  w.finish();
}

py::dict modes(const PyModel& m, bool all) {
  py::dict out;
  for (const Body& b : m.model.bodies) {
    if (!b.is_beam()) continue;
    py::dict fam;
    for (const FamilyFrequencies& ff : beam_frequencies(b)) {  // the frequencies of `kanegen modes`
      const int size = static_cast<int>(ff.omega.size());
      const int n = all ? size : std::min(size, ff.kept);
      py::array_t<double> w(n);
      for (int i = 0; i < n; ++i) w.mutable_at(i) = ff.omega[i];
      fam[to_string(ff.family)] = w;
    }
    out[b.name.c_str()] = fam;
  }
  return out;
}

py::dict run_study(const PyModel& m, const std::string& scenario, std::optional<double> t_end, const std::string& engine,
               const std::vector<double>& tolerances_arg, const std::vector<std::string>& integrators, bool quick,
               int repeats) {
  const Model model = scenario.empty() || scenario == m.scenario ? m.model : m.with(scenario);
  const std::string sc = scenario.empty() ? m.scenario : scenario;
  const SimulationOptions run = scenario_options(model, sc);
  const MultibodyModel mb = build_multibody(model);
  study::check_has_deflection_sensor(mb);
  // The options `kanegen study` uses (cmd_study.cpp).
  study::StudyOptions opt;
  opt.t_end = t_end ? *t_end : run.t_end;
  opt.output_dt = std::min(run.output_dt, opt.t_end);
  opt.repeats = quick ? 1 : repeats;
  opt.atol_ratio = run.integrator.atol / run.integrator.rtol;
  opt.eval = run.eval;
  opt.engine = engine_from_string(engine);
  make_evaluator(mb, opt.engine);  // a missing generated engine is reported before any run
  const std::vector<double> tolerances = tolerances_arg.empty() ? study::default_tolerances(quick) : tolerances_arg;
  std::vector<study::RunSetup> plan = study::default_plan(mb, opt, tolerances, quick);
  if (!integrators.empty()) {
    std::vector<study::RunSetup> kept;
    for (const study::RunSetup& s : plan)
      for (const std::string& n : integrators)
        if (s.method == n || s.label() == n) kept.push_back(s);
    plan = kept;
  }
  study::Reference ref;
  std::vector<study::RunRecord> runs;
  {
    py::gil_scoped_release release;
    ref = study::reference(mb, opt);
    runs = study::work_precision(mb, opt, plan, ref);
  }
  const py::ssize_t n = static_cast<py::ssize_t>(runs.size());
  std::vector<std::string> method, status;
  py::array_t<double> tol(n), wall(n), cpu(n), max_err(n), final_err(n), energy(n), energy_rel(n);
  py::array_t<long> steps(n), rejected(n), evals(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const study::RunRecord& r = runs[i];
    method.push_back(r.setup.label());
    status.push_back(to_string(r.status));
    tol.mutable_at(i) = r.setup.tolerance;
    wall.mutable_at(i) = r.wall_seconds;
    cpu.mutable_at(i) = r.cpu_seconds;
    max_err.mutable_at(i) = r.max_error;
    final_err.mutable_at(i) = r.final_error;
    energy.mutable_at(i) = r.energy_error;
    energy_rel.mutable_at(i) = r.relative_energy_error();
    steps.mutable_at(i) = r.stats.steps;
    rejected.mutable_at(i) = r.stats.rejected;
    evals.mutable_at(i) = r.stats.rhs_evals;
  }
  py::dict d;
  d["integrator"] = method;
  d["tolerance"] = tol;
  d["wall_s"] = wall;
  d["cpu_s"] = cpu;
  d["steps"] = steps;
  d["rejected"] = rejected;
  d["rhs_evals"] = evals;
  d["max_error_m"] = max_err;
  d["final_error_m"] = final_err;
  d["energy_error_J"] = energy;
  d["energy_error_rel"] = energy_rel;
  d["status"] = status;
  d["reference"] = py::make_tuple(ref.a.setup.method, ref.a.setup.tolerance, ref.b.setup.method, ref.b.setup.tolerance);
  d["reference_difference_m"] = py::make_tuple(ref.difference.max, ref.difference.final);
  return d;
}

// Loads a model library built by kanegen.build(); its generated code registers itself in
// GeneratedRegistry while it is loaded. The library stays loaded for the life of the process (its
// factory is in the registry). Returns whether the model file's hash is now registered.
bool load_engine_library(const std::string& path, const std::string& content_hash) {
  const GeneratedRegistry& registry = GeneratedRegistry::instance();
  if (registry.find_by_hash(content_hash) != nullptr) return true;
  void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    const char* e = dlerror();
    throw std::runtime_error("cannot load " + path + ": " + (e ? e : "unknown error"));
  }
  return registry.find_by_hash(content_hash) != nullptr;
}

std::vector<std::string> generated_models() { return GeneratedRegistry::instance().model_names(); }

}  // namespace

}  // namespace kanegen::python

PYBIND11_MODULE(_kanegen, mod) {
  using namespace kanegen;
  using namespace kanegen::python;
  mod.doc() = "Bindings of the kanegen C++ library (use the package `kanegen`, not this module).";

  // ModelError: a Python exception class with the location as attributes (set by the translator).
  static py::exception<ModelError> model_error(mod, "ModelError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ModelError& e) {
      py::object err = py::handle(model_error.ptr())(e.what());
      const SourceLocation& w = e.where();
      err.attr("file") = w.file;
      err.attr("line") = w.line;
      err.attr("column") = w.column;
      err.attr("key_path") = w.key_path;
      err.attr("problem") = e.problem();
      err.attr("expected") = e.expected();
      PyErr_SetObject(model_error.ptr(), err.ptr());
    }
  });

  py::class_<PyStop>(mod, "StopSource", "A stop request for a running simulation (thread-safe).")
      .def(py::init<>())
      .def("request_stop", [](PyStop& s) { s.source.request_stop(); },
           "Asks the run that was given this source to stop at its next step (any thread).")
      .def_property_readonly("stop_requested", [](const PyStop& s) { return s.source.stop_requested(); });

  py::class_<Evaluation>(mod, "Evaluation")
      .def_readonly("t", &Evaluation::t)
      .def_readonly("b", &Evaluation::b, "ny x ny generalized mass of b y' = f (rows, columns: Model.speed_names)")
      .def_readonly("f", &Evaluation::f, "ny right-hand side of b y' = f")
      .def_readonly("kinetic_energy", &Evaluation::kinetic, "J")
      .def_readonly("strain_energy", &Evaluation::strain, "J")
      .def_readonly("potential_energy", &Evaluation::potential, "J");

  py::class_<PyModel, std::shared_ptr<PyModel>>(mod, "_Model")
      .def_property_readonly("name", [](const PyModel& m) { return m.model.name; })
      .def_property_readonly("file", [](const PyModel& m) { return m.model.file; })
      .def_property_readonly("content_hash", [](const PyModel& m) { return m.model.content_hash; })
      .def_property_readonly("scenario", [](const PyModel& m) { return m.scenario; })
      .def_property_readonly("scenarios",
                             [](const PyModel& m) {
                               std::vector<std::string> n;
                               for (const Scenario& s : m.model.scenarios) n.push_back(s.name);
                               return n;
                             })
      .def_property_readonly("bodies",
                             [](const PyModel& m) {
                               py::list l;
                               for (const Body& b : m.model.bodies) {
                                 py::dict d;
                                 d["name"] = b.name;
                                 d["type"] = b.is_beam() ? "beam" : "rigid";
                                 d["number"] = m.model.body_number(b.name);
                                 if (b.is_beam()) d["length"] = b.beam_length();
                                 l.append(d);
                               }
                               return l;
                             })
      .def_property_readonly("joints",
                             [](const PyModel& m) {
                               py::list l;
                               for (const Joint& j : m.model.joints) {
                                 py::dict d;
                                 d["name"] = j.name;
                                 d["parent"] = j.parent;
                                 d["child"] = j.child;
                                 l.append(d);
                               }
                               return l;
                             })
      .def_property_readonly("coordinate_names", [](const PyModel& m) { return m.mb->coord_names; })
      .def_property_readonly("speed_names",
                             [](const PyModel& m) {
                               std::vector<std::string> n;
                               for (int i : m.mb->free_speeds) n.push_back(m.mb->speeds[i].name);
                               return n;
                             })
      .def_property_readonly("prescribed_speed_names",
                             [](const PyModel& m) {
                               std::vector<std::string> n;
                               for (int i : m.mb->prescribed_speeds) n.push_back(m.mb->speeds[i].name);
                               return n;
                             })
      .def_property_readonly("parents",
                             [](const PyModel& m) {
                               const auto& p = m.model.tree.parent;
                               return py::array_t<int>(static_cast<py::ssize_t>(p.size()), p.data());
                             })
      .def_property_readonly("tree",
                             [](const PyModel& m) {
                               const auto& g = m.model.tree.gamma;
                               const py::ssize_t rows = static_cast<py::ssize_t>(g.size());
                               const py::ssize_t cols = rows ? static_cast<py::ssize_t>(g[0].size()) : 0;
                               py::array_t<int> a({rows, cols});
                               for (py::ssize_t i = 0; i < rows; ++i)
                                 for (py::ssize_t k = 0; k < cols; ++k) a.mutable_at(i, k) = g[i][k];
                               return a;
                             })
      .def_property_readonly("q0", [](const PyModel& m) { return Eigen::VectorXd(m.mb->q0); })
      .def_property_readonly("y0", [](const PyModel& m) { return Eigen::VectorXd(m.mb->y0); })
      .def_property_readonly("output_columns", [](const PyModel& m) { return output_columns(*m.mb); })
      .def("_time_eval", &time_eval)
      .def("_modes", &modes, py::arg("all") = false)
      .def("_eval", &evaluate_at, py::arg("t"), py::arg("q"), py::arg("y"), py::arg("engine"), py::arg("stiffening"))
      .def("_simulate", &run_simulation, py::arg("scenario"), py::arg("t_end"), py::arg("output_dt"), py::arg("integrator"),
           py::arg("rtol"), py::arg("atol"), py::arg("engine"), py::arg("stiffening"), py::arg("progress"),
           py::arg("stop"), py::arg("axial"))
      .def("_study", &run_study, py::arg("scenario"), py::arg("t_end"), py::arg("engine"), py::arg("tolerances"),
           py::arg("integrators"), py::arg("quick"), py::arg("repeats"));

  mod.def("_load", &load_file, py::arg("path"), py::arg("scenario"));
  mod.def("_write_csv", &write_csv);
  mod.def("_load_engine_library", &load_engine_library);
  mod.def("_generated_models", &generated_models);
  mod.attr("__version__") = KANEGEN_VERSION;
}
