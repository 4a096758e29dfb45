// Work-precision and discretisation studies (runtime/include/kanegen/study/study.hpp).
#include "kanegen/study/study.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "kanegen/beam/modal_data.hpp"
#include "kanegen/engine/quasi_static_axial.hpp"
#include "kanegen/model/errors.hpp"

namespace kanegen::study {

namespace {

std::vector<int> deflection_sensors(const MultibodyModel& model) {
  std::vector<int> idx;
  for (size_t i = 0; i < model.sensors.size(); ++i)
    if (model.sensors[i].kind == SensorKind::Deflection) idx.push_back(static_cast<int>(i));
  return idx;
}

std::string format_g(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string status_text(const RunRecord& r) {
  if (r.completed()) return "completed";
  std::string s = "stopped: " + r.diagnosis;
  // One CSV field: no commas or quotes, no line breaks.
  for (char& c : s)
    if (c == ',' || c == '"' || c == '\n') c = ';';
  return s;
}

}  // namespace

void check_has_deflection_sensor(const MultibodyModel& model) {
  if (deflection_sensors(model).empty())
    throw std::invalid_argument("model '" + model.name +
                                "' has no deflection sensor; the study measures the error of the deflection sensors "
                                "(add e.g. '{name: tip, type: deflection, body: BEAM}' under sensors)");
}

RunRecord run(const MultibodyModel& model, const StudyOptions& opt, const RunSetup& setup) {
  const std::vector<int> sensors = deflection_sensors(model);
  RunRecord rec;
  rec.setup = setup;
  SimulationOptions so;
  so.t_end = opt.t_end;
  so.output_dt = opt.output_dt;
  so.eval = opt.eval;
  so.deflection_limit = opt.deflection_limit;
  so.monitor_condition = false;  // the study reports no condition estimate
  so.integrator.method = setup.method;
  so.integrator.jacobian = setup.jacobian;
  so.integrator.max_steps = opt.max_steps;
  if (setup.fixed_step()) {
    so.integrator.fixed_step = setup.tolerance;
  } else {
    so.integrator.rtol = setup.tolerance;
    so.integrator.atol = setup.tolerance * opt.atol_ratio;
  }
  const long n_out = std::max<long>(1, std::lround(opt.t_end / opt.output_dt)) + 2;
  TipSeries tips;
  for (int i : sensors) tips.sensors.push_back(model.sensors[i].name);
  tips.t.reserve(n_out);
  tips.u.reserve(n_out * sensors.size());
  FunctionObserver record_tips([&](const OutputSample& o) {
    tips.t.push_back(o.t);
    for (int i : sensors) tips.u.push_back(sensor_value(model, o.eval, model.sensors[i], o.x.head(model.nq)));
    return true;
  });
  const std::unique_ptr<Evaluator> ev = make_evaluator(model, opt.engine);
  rec.wall_seconds = std::numeric_limits<double>::infinity();
  for (int k = 0; k < std::max(1, opt.repeats); ++k) {
    tips.t.clear();
    tips.u.clear();
    const auto w0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const SimulationSummary s = simulate(*ev, so, {&record_tips});
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    if (wall < rec.wall_seconds) {
      rec.wall_seconds = wall;
      rec.cpu_seconds = cpu;
    }
    rec.stats = s.result.stats;
    rec.status = s.result.status;
    rec.diagnosis = s.result.status == IntegrationStatus::Completed ? std::string() : s.diagnosis();
    rec.energy_error = s.energy_error;
    rec.energy_scale = s.energy_scale;
    if (!rec.completed()) break;  // a stopped run is not timed again
  }
  rec.tips = std::move(tips);
  return rec;
}

TipError tip_error(const TipSeries& run, const TipSeries& ref) {
  if (run.t.size() != ref.t.size() || run.sensors != ref.sensors || run.u.size() != ref.u.size())
    throw std::invalid_argument("tip_error: the run and the reference have different output times or sensors");
  TipError e;
  const size_t ns = run.sensors.size();
  for (size_t i = 0; i < run.t.size(); ++i) {
    if (std::abs(run.t[i] - ref.t[i]) > 1e-9 * std::max(1.0, std::abs(ref.t[i])))
      throw std::invalid_argument("tip_error: output times differ");
    double worst = 0;
    for (size_t s = 0; s < ns; ++s) worst = std::max(worst, (run.u[i * ns + s] - ref.u[i * ns + s]).norm());
    e.max = std::max(e.max, worst);
    if (i + 1 == run.t.size()) e.final = worst;
  }
  return e;
}

namespace {

// One untimed run (repeats 1) that must complete; `what` names it in the error.
RunRecord completed_run(const MultibodyModel& model, const StudyOptions& opt, const RunSetup& s, const char* what) {
  StudyOptions once = opt;
  once.repeats = 1;
  RunRecord r = run(model, once, s);
  if (!r.completed())
    throw std::runtime_error(std::string(what) + " (" + s.method + ", rtol " + format_g(s.tolerance) +
                             ") did not complete: " + r.diagnosis);
  return r;
}

}  // namespace

Reference reference(const MultibodyModel& model, const StudyOptions& opt, const RunSetup& a, const RunSetup& b) {
  Reference r;
  r.a = completed_run(model, opt, a, "reference run");
  r.b = completed_run(model, opt, b, "second reference run");
  r.difference = tip_error(r.b.tips, r.a.tips);
  r.a.max_error = r.b.max_error = r.difference.max;
  r.a.final_error = r.b.final_error = r.difference.final;
  return r;
}

FrequencyRange kept_frequencies(const MultibodyModel& model) {
  EvalOptions all_dynamic;
  all_dynamic.axial_dynamics = AxialDynamics::Dynamic;
  return kept_frequencies(model, all_dynamic);
}

FrequencyRange kept_frequencies(const MultibodyModel& model, const EvalOptions& eval) {
  const std::vector<int> quasi_static = quasi_static_axial_bodies(model, eval);
  FrequencyRange f;
  for (size_t k = 0; k < model.bodies.size(); ++k) {
    const BodyModel& b = model.bodies[k];
    if (!b.modal) continue;
    const bool axial_out =
        std::find(quasi_static.begin(), quasi_static.end(), static_cast<int>(k) + 1) != quasi_static.end();
    for (const ModeInfo& m : b.modal->modes) {
      if (!(m.omega > 0)) continue;
      if (axial_out && m.family == ModeFamily::Axial) continue;  // not in the ODE
      f.lowest = f.lowest > 0 ? std::min(f.lowest, m.omega) : m.omega;
      f.highest = std::max(f.highest, m.omega);
    }
  }
  return f;
}

std::vector<double> default_tolerances(bool quick) {
  if (quick) return {1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
  return {1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10};
}

std::vector<RunSetup> default_plan(const MultibodyModel& model, const StudyOptions& opt,
                                   const std::vector<double>& tolerances, bool quick) {
  std::vector<RunSetup> plan;
  const std::vector<std::string> adaptive =
      quick ? std::vector<std::string>{"dopri5", "rkf78", "cvode-bdf"}
            : std::vector<std::string>{"dopri5",         "cash-karp54",    "rkf78",          "cvode-bdf",
                                       "cvode-adams",    "arkode-esdirk3", "arkode-esdirk4", "arkode-esdirk5",
                                       "gen-alpha"};
  for (const std::string& m : adaptive)
    for (double tol : tolerances) plan.push_back({m, tol});
  if (opt.engine == Engine::Generated)
    for (double tol : tolerances) plan.push_back({"cvode-bdf", tol, "difference"});
  // Classical RK4 on y' = lambda y is stable for |h lambda| <= 2.83 on the imaginary axis (undamped modes)
  // and 2.785 on the negative real axis: the smaller over the highest kept frequency is the largest
  // usable step (a rigid model: the output interval). The three-step Adams-Bashforth method is stable for
  // |h lambda| <= 0.7237 on the imaginary axis and 0.545 on the real one: the bundled models' modes are
  // undamped, so its limit is the imaginary one, and its factors from 0.6 down are within the real one too.
  const FrequencyRange f = kept_frequencies(model, opt.eval);
  // The full plan steps by sqrt(2)-ish rather than 2: rk4's error goes as h^4, so a factor of 2
  // moves it 16 times and the fastest step within a tolerance could be missed by up to 2x in cost.
  // 0.95: geometric stiffening raises the highest frequency of a spinning model above the one at rest, so the
  // limit may fall between 0.95 and 1.2, where a run's failure shows it.
  const std::vector<double> factors = quick ? std::vector<double>{1.2, 0.8, 0.4, 0.2, 0.1}
                                            : std::vector<double>{1.2, 0.95, 0.8, 0.6, 0.4, 0.3, 0.2, 0.1};
  const std::vector<std::pair<const char*, double>> fixed_step_methods =
      quick ? std::vector<std::pair<const char*, double>>{{"rk4", 2.785}}
            : std::vector<std::pair<const char*, double>>{{"rk4", 2.785}, {"rk4-dense", 2.785}, {"adams-bashforth3", 0.7237}};
  for (const auto& [method, stability] : fixed_step_methods) {
    const double h_limit = f.highest > 0 ? stability / f.highest : opt.output_dt;
    // rk4-dense and adams-bashforth3 also at the largest step below each that puts every output time, or every
    // k-th step's end, on a step's end: the output row there is the next step's first stage (one evaluation for
    // both; for adams-bashforth3 at the output interval, a step's only one).
    const bool on_outputs = std::string(method) != "rk4" && opt.output_dt > 0;
    std::vector<double> steps;
    for (double factor : factors) {
      const double h = factor * h_limit;
      steps.push_back(h);
      if (on_outputs)
        steps.push_back(h >= opt.output_dt ? opt.output_dt * std::floor(h / opt.output_dt + 1e-9)
                                           : opt.output_dt / std::ceil(opt.output_dt / h - 1e-9));
    }
    std::sort(steps.begin(), steps.end(), std::greater<>());
    for (size_t i = 0; i < steps.size(); ++i) {
      if (opt.t_end / steps[i] > static_cast<double>(opt.max_steps)) continue;
      if (i > 0 && steps[i] >= steps[i - 1] * (1 - 1e-12)) continue;  // a factor's step already on the outputs
      plan.push_back({method, steps[i]});
    }
  }
  return plan;
}

std::vector<RunRecord> work_precision(const MultibodyModel& model, const StudyOptions& opt,
                                      const std::vector<RunSetup>& plan, const Reference& ref,
                                      const std::function<void(const RunRecord&)>& progress) {
  std::vector<RunRecord> out;
  for (const RunSetup& s : plan) {
    RunRecord r = run(model, opt, s);
    if (r.completed()) {
      const TipError e = tip_error(r.tips, ref.a.tips);
      r.max_error = e.max;
      r.final_error = e.final;
    }
    r.tips = TipSeries();  // the table needs only the errors
    if (progress) progress(r);
    out.push_back(std::move(r));
  }
  return out;
}

namespace {

void write_run_row(std::ostream& o, const char* role, const RunRecord& r, const StudyOptions& opt) {
  const bool fixed = r.setup.fixed_step();
  const double rtol = fixed ? std::nan("") : r.setup.tolerance;
  o << role << ',' << r.setup.label() << ',' << format_g(rtol) << ',' << format_g(fixed ? std::nan("") : rtol * opt.atol_ratio)
    << ',' << format_g(fixed ? r.setup.tolerance : std::nan("")) << ',' << format_g(r.wall_seconds) << ','
    << format_g(r.cpu_seconds) << ','
    << r.stats.steps << ',' << r.stats.rejected << ',' << r.stats.rhs_evals << ',' << format_g(r.max_error) << ','
    << format_g(r.final_error) << ',' << format_g(r.energy_error) << ','
    << format_g(r.relative_energy_error()) << ',' << status_text(r) << ',' << r.stats.jac_evals << '\n';
}

void check_written(std::ofstream& f, const std::string& path) {
  f.flush();
  if (!f) throw std::runtime_error("cannot write " + path);
}

}  // namespace

RunRecord modelling_error(const MultibodyModel& model, const StudyOptions& full, const Reference& ref) {
  const RunRecord full_run = completed_run(model, full, ref.a.setup, "reference run");
  RunRecord r = ref.a;
  const TipError e = tip_error(ref.a.tips, full_run.tips);
  r.max_error = e.max;
  r.final_error = e.final;
  r.tips = TipSeries();
  return r;
}

void write_study_csv(const std::string& path, const std::vector<RunRecord>& runs, const Reference& ref,
                     const StudyOptions& opt, const RunRecord* model_row) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "role,integrator,rtol,atol,step_s,wall_s,cpu_s,steps,rejected,rhs_evals,max_error_m,final_error_m,energy_error_J,"
       "energy_error_rel,status,jac_evals\n";
  write_run_row(f, "reference", ref.a, opt);
  write_run_row(f, "reference", ref.b, opt);
  if (model_row) write_run_row(f, "model", *model_row, opt);
  for (const RunRecord& r : runs) write_run_row(f, "study", r, opt);
  check_written(f, path);
}

std::string format_table(const std::vector<RunRecord>& runs) {
  std::ostringstream s;
  char line[512];
  std::snprintf(line, sizeof line, "%-16s %10s %9s %9s %9s %8s %11s %9s %11s %11s %10s  %s\n", "integrator", "rtol/step",
                "wall s", "cpu s", "steps", "rejected", "rhs evals", "jac evals", "max err m", "final err m", "energy rel",
                "status");
  s << line;
  for (const RunRecord& r : runs) {
    const std::string tol = r.setup.fixed_step() ? "h=" + format_g(r.setup.tolerance) : format_g(r.setup.tolerance);
    std::snprintf(line, sizeof line, "%-16s %10s %9.4f %9.4f %9ld %8ld %11ld %9ld %11.3e %11.3e %10.2e  %s\n",
                  r.setup.label().c_str(), tol.c_str(), r.wall_seconds, r.cpu_seconds, r.stats.steps, r.stats.rejected,
                  r.stats.rhs_evals, r.stats.jac_evals, r.max_error,
                  r.final_error, r.relative_energy_error(),
                  r.completed() ? "completed" : ("stopped: " + r.diagnosis).c_str());
    s << line;
  }
  return s.str();
}

// ---------------------------------------------------------------------------------------------
// Discretisation.

Model discretised(const Model& m, const Discretisation& d) {
  Model v = m;
  for (Body& b : v.bodies) {
    if (!b.is_beam()) continue;
    int total = 0;
    for (BeamSegment& seg : b.segments) {
      seg.elements = std::max(1, static_cast<int>(std::lround(seg.elements * d.element_scale)));
      total += seg.elements;
    }
    if (d.bending_modes >= 0) {
      b.modes.bending12 = d.bending_modes;
      b.modes.bending13 = d.bending_modes;
    }
    if (d.axial_modes >= 0) b.modes.axial = d.axial_modes;
    // The limits of models/README.md: the clamped model has `total` nodes with one axial and two
    // bending DOFs per plane each.
    if (b.modes.axial > total || b.modes.torsion > total || b.modes.bending12 > 2 * total ||
        b.modes.bending13 > 2 * total)
      throw ModelError(b.where, "discretisation '" + d.label + "': beam '" + b.name + "' has " + std::to_string(total) +
                                    " elements, too few for the modes asked",
                       "at most 'elements' axial or torsion and 2 x 'elements' bending modes per family");
  }
  return v;
}

std::vector<DiscretisationRecord> discretisation_study(const Model& m, const StudyOptions& opt,
                                                       const std::vector<Discretisation>& cases,
                                                       const Discretisation& fine, const RunSetup& method,
                                                       DiscretisationRecord* fine_out,
                                                       const std::function<void(const DiscretisationRecord&)>& progress) {
  // Only the generic engine: generated code exists for the model file's own discretisation only.
  StudyOptions o = opt;
  o.engine = Engine::Generic;
  auto one = [&](const Discretisation& d, const StudyOptions& so) {
    DiscretisationRecord rec;
    rec.setup = d;
    const Model v = discretised(m, d);
    const MultibodyModel mb = build_multibody(v);
    check_has_deflection_sensor(mb);
    for (const Body& b : v.bodies)
      if (b.is_beam()) {
        if (rec.n_modes == 0) rec.modes = b.modes;
        for (const BeamSegment& s : b.segments) rec.elements += s.elements;
        rec.n_modes += b.modes.total();
      }
    rec.highest_frequency = kept_frequencies(mb).highest;
    rec.run = run(mb, so, method);
    return rec;
  };
  StudyOptions fine_opt = o;
  fine_opt.repeats = 1;
  DiscretisationRecord ref = one(fine, fine_opt);
  if (!ref.run.completed())
    throw std::runtime_error("fine reference discretisation '" + fine.label + "' did not complete: " + ref.run.diagnosis);
  std::vector<DiscretisationRecord> rows;
  for (const Discretisation& d : cases) {
    DiscretisationRecord r = one(d, o);
    if (r.run.completed()) {
      const TipError e = tip_error(r.run.tips, ref.run.tips);
      r.run.max_error = e.max;
      r.run.final_error = e.final;
    }
    r.run.tips = TipSeries();
    if (progress) progress(r);
    rows.push_back(std::move(r));
  }
  if (fine_out) *fine_out = std::move(ref);
  return rows;
}

std::vector<Discretisation> default_discretisations(const Model& m, bool quick) {
  int bending = 0;
  for (const Body& b : m.bodies)
    if (b.is_beam()) bending = std::max(bending, b.modes.bending12);
  std::vector<Discretisation> c;
  // Elements at the file's mode counts, then modes at twice the file's elements.
  const std::vector<double> scales = quick ? std::vector<double>{0.5, 1, 2} : std::vector<double>{0.5, 1, 2, 4};
  for (double s : scales) c.push_back({"elements x" + format_g(s), s, -1, -1});
  const std::vector<int> modes = quick ? std::vector<int>{1, 2, 4} : std::vector<int>{1, 2, 4, 6};
  for (int n : modes)
    if (n != bending) c.push_back({"bending modes " + std::to_string(n), 2, n, -1});
  return c;
}

Discretisation default_fine_discretisation(const Model&, bool quick) {
  return quick ? Discretisation{"fine: elements x4, bending modes 6", 4, 6, -1}
               : Discretisation{"fine: elements x8, bending modes 8", 8, 8, -1};
}

void write_discretisation_csv(const std::string& path, const std::vector<DiscretisationRecord>& rows,
                              const DiscretisationRecord& fine) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "role,label,elements,axial,torsion,bending_12,bending_13,modes,highest_frequency_rad_s,integrator,rtol,wall_s,cpu_s,"
       "steps,max_error_m,final_error_m,status\n";
  auto row = [&](const char* role, const DiscretisationRecord& r) {
    f << role << ',' << r.setup.label << ',' << r.elements << ',' << r.modes.axial << ',' << r.modes.torsion << ','
      << r.modes.bending12 << ',' << r.modes.bending13 << ',' << r.n_modes << ',' << format_g(r.highest_frequency)
      << ',' << r.run.setup.method << ',' << format_g(r.run.setup.tolerance) << ',' << format_g(r.run.wall_seconds)
      << ',' << format_g(r.run.cpu_seconds) << ',' << r.run.stats.steps << ',' << format_g(r.run.max_error) << ',' << format_g(r.run.final_error) << ','
      << status_text(r.run) << '\n';
  };
  row("reference", fine);
  for (const DiscretisationRecord& r : rows) row("study", r);
  check_written(f, path);
}

std::string format_discretisation_table(const std::vector<DiscretisationRecord>& rows) {
  std::ostringstream s;
  char line[512];
  std::snprintf(line, sizeof line, "%-28s %8s %14s %12s %9s %11s %11s  %s\n", "discretisation", "elements",
                "modes a/t/b/b", "omega_max", "wall s", "max err m", "final err m", "status");
  s << line;
  for (const DiscretisationRecord& r : rows) {
    const std::string modes = std::to_string(r.modes.axial) + "/" + std::to_string(r.modes.torsion) + "/" +
                              std::to_string(r.modes.bending12) + "/" + std::to_string(r.modes.bending13);
    std::snprintf(line, sizeof line, "%-28s %8d %14s %12.4g %9.4f %11.3e %11.3e  %s\n", r.setup.label.c_str(),
                  r.elements, modes.c_str(), r.highest_frequency, r.run.wall_seconds, r.run.max_error,
                  r.run.final_error, r.run.completed() ? "completed" : ("stopped: " + r.run.diagnosis).c_str());
    s << line;
  }
  return s.str();
}

}  // namespace kanegen::study
