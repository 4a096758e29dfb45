// kanegen study MODEL --scenario NAME -o DIR: work-precision study (error of the tip deflections against
// wall time, every integrator over a range of tolerances) or, with --discretisation, the error against
// the element and mode counts. Library: kanegen/study/study.hpp; figures: scripts/plot_study.py.

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "kanegen/engine/quasi_static_axial.hpp"
#include "kanegen/engine/simulation.hpp"
#include "kanegen/study/study.hpp"


namespace kanegen::cli {

namespace {

struct StudyArgs {
  std::string model, scenario, out, engine = "generic";
  std::vector<std::string> integrators;
  std::vector<double> tolerances;
  double t_end = 0, output_dt = 0;
  int repeats = 3;
  bool quick = false, discretisation = false, no_plot = false;
  std::string disc_integrator = "dopri5";
  std::string axial;  // empty: the model file's axial_dynamics
  double disc_rtol = 1e-9;
};

// Runs scripts/plot_study.py CSV -o PNG with the interpreter `kanegen plot` uses.
int draw(const std::string& csv, const std::string& png, const std::string& title) {
  const char* env_python = std::getenv("KANEGEN_PYTHON");
  const std::string python = (env_python && *env_python) ? env_python : KANEGEN_PYTHON;
  const std::string script = std::string(KANEGEN_SOURCE_DIR) + "/scripts/plot_study.py";
  std::vector<std::string> args{python, script, csv, "--title", title, "-o", png};
  const int rc = run_child(args);
  if (rc == 127) std::fprintf(stderr, "(set KANEGEN_PYTHON to a Python 3 with matplotlib)\n");
  return rc == 0 ? kExitOk : kExitRunStopped;
}

void print_frequencies(const MultibodyModel& mb, const EvalOptions& eval) {
  const study::FrequencyRange f = study::kept_frequencies(mb, eval);
  if (f.highest > 0)
    std::printf("kept natural frequencies %.4g .. %.4g rad/s: stiffness ratio %.4g\n", f.lowest, f.highest, f.ratio());
}

// The quasi-static option's modelling error: the reduced model's reference against the full model
// by the same method. The full model can be too stiff for that method; then the row is left out and
// said so (nullopt), and the runs measured so far are still written (exit status 1).
std::optional<study::RunRecord> modelling_error_row(const MultibodyModel& mb, const study::StudyOptions& opt,
                                                    const study::Reference& ref) {
  study::StudyOptions full = opt;
  full.eval.axial_dynamics = AxialDynamics::Dynamic;
  try {
    const study::RunRecord row = study::modelling_error(mb, full, ref);
    std::printf("model: quasi-static axial coordinates against the full model (both %s rtol %g): %.3e m (max), "
                "%.3e m (final)\n",
                ref.a.setup.method.c_str(), ref.a.setup.tolerance, row.max_error, row.final_error);
    return row;
  } catch (const std::runtime_error& e) {
    std::printf("model: not measured: the full model's %s\n", e.what());
    return std::nullopt;
  }
}

int run_study(const StudyArgs& a) {
  // Everything that can be bad input is checked before DIR is created.
  const Model m = load(a.model, a.scenario);
  const SimulationOptions run = scenario_options(m, a.scenario);
  const MultibodyModel mb = build_multibody(m);
  study::check_has_deflection_sensor(mb);
  study::StudyOptions opt;
  opt.t_end = a.t_end > 0 ? a.t_end : run.t_end;
  opt.output_dt = a.output_dt > 0 ? a.output_dt : run.output_dt;
  opt.repeats = a.quick ? 1 : a.repeats;
  opt.atol_ratio = run.integrator.atol / run.integrator.rtol;
  opt.eval = run.eval;
  if (!a.axial.empty()) opt.eval.axial_dynamics = axial_dynamics(a.axial);
  const bool reduced = !quasi_static_axial_bodies(mb, opt.eval).empty();
  if (a.axial == "quasi-static" && !reduced)
    throw std::invalid_argument("--axial quasi-static: no beam of '" + m.name + "' keeps axial modes");
  if (reduced && a.discretisation)
    throw std::invalid_argument("--discretisation varies the full model; leave out quasi-static axial coordinates");
  opt.engine = engine_from_string(a.engine);
  make_evaluator(mb, opt.engine);  // throws (exit 2) if no generated code is linked for the model
  if (opt.output_dt > opt.t_end) throw std::invalid_argument("--output-dt must not exceed the end time");
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec) throw std::invalid_argument(a.out + ": cannot create the output directory: " + ec.message());
  char title_buf[256];
  std::snprintf(title_buf, sizeof title_buf, "%s %s, t_end %g s, %s engine", m.name.c_str(), a.scenario.c_str(),
                opt.t_end, to_string(opt.engine));
  const std::string title = title_buf;
  std::printf("%s, scenario %s, t_end %g s, output every %g s, %s engine, stiffening %s\n", m.name.c_str(),
              a.scenario.c_str(), opt.t_end, opt.output_dt, to_string(opt.engine),
              opt.eval.geometric_stiffening ? "on" : "off");
  print_frequencies(mb, opt.eval);

  if (a.discretisation) {
    const std::vector<study::Discretisation> cases = study::default_discretisations(m, a.quick);
    const study::Discretisation fine = study::default_fine_discretisation(m, a.quick);
    for (const study::Discretisation& d : cases) study::discretised(m, d);  // limits: bad input before running
    study::discretised(m, fine);
    study::DiscretisationRecord ref;
    std::printf("reference: %s, %s at rtol %g\n", fine.label.c_str(), a.disc_integrator.c_str(), a.disc_rtol);
    const auto rows = study::discretisation_study(
        m, opt, cases, fine, {a.disc_integrator, a.disc_rtol}, &ref,
        [](const study::DiscretisationRecord& r) { std::fprintf(stderr, "  %s: %.3f s\n", r.setup.label.c_str(), r.run.wall_seconds); });
    std::printf("reference run: %d elements, %d modes, highest kept frequency %.4g rad/s, %.3f s\n", ref.elements,
                ref.n_modes, ref.highest_frequency, ref.run.wall_seconds);
    std::printf("%s", study::format_discretisation_table(rows).c_str());
    const std::string csv = a.out + "/discretisation.csv";
    study::write_discretisation_csv(csv, rows, ref);
    std::printf("written: %s\n", csv.c_str());
    if (!a.no_plot) {
      if (draw(csv, a.out + "/discretisation.png", title) != kExitOk) return kExitRunStopped;
      std::printf("written: %s/discretisation.png\n", a.out.c_str());
    }
    return kExitOk;
  }

  const std::vector<double> tolerances = a.tolerances.empty() ? study::default_tolerances(a.quick) : a.tolerances;
  std::vector<study::RunSetup> plan = study::default_plan(mb, opt, tolerances, a.quick);
  if (!a.integrators.empty()) {
    std::vector<study::RunSetup> kept;
    for (const study::RunSetup& s : plan)
      for (const std::string& n : a.integrators)
        if (s.method == n || s.label() == n) kept.push_back(s);
    plan = kept;
  }
  const study::Reference ref = study::reference(mb, opt);
  std::printf("reference: %s rtol %g (%.2f s) against %s rtol %g: they differ by %.3e m (max), %.3e m (final); "
              "errors below that are not resolved\n",
              ref.a.setup.method.c_str(), ref.a.setup.tolerance, ref.a.wall_seconds, ref.b.setup.method.c_str(),
              ref.b.setup.tolerance, ref.difference.max, ref.difference.final);
  const std::vector<study::RunRecord> runs = study::work_precision(mb, opt, plan, ref, [](const study::RunRecord& r) {
    std::fprintf(stderr, "  %s %g: %.3f s%s\n", r.setup.label().c_str(), r.setup.tolerance, r.wall_seconds,
                 r.completed() ? "" : " (stopped)");
  });
  std::printf("%s", study::format_table(runs).c_str());
  const std::optional<study::RunRecord> model_row = reduced ? modelling_error_row(mb, opt, ref) : std::nullopt;
  const std::string csv = a.out + "/study.csv";
  study::write_study_csv(csv, runs, ref, opt, model_row ? &*model_row : nullptr);
  std::printf("written: %s\n", csv.c_str());
  if (!a.no_plot) {
    if (draw(csv, a.out + "/study.png", title) != kExitOk) return kExitRunStopped;
    std::printf("written: %s/study.png\n", a.out.c_str());
  }
  return reduced && !model_row ? kExitRunStopped : kExitOk;
}

}  // namespace

void add_study(CLI::App& app, std::function<int()>& run) {
  auto* cmd = app.add_subcommand("study", "Work-precision study: tip-deflection error against wall time for every "
                                          "integrator and tolerance (or, with --discretisation, element and mode "
                                          "counts); writes DIR/study.csv and DIR/study.png");
  auto a = std::make_shared<StudyArgs>();
  cmd->add_option("model", a->model, "Model file (YAML)")->required();
  cmd->add_option("--scenario", a->scenario, "Scenario of the model file")->required();
  cmd->add_option("-o,--out", a->out, "Output directory")->required();
  cmd->add_option("--engine", a->engine, "generic (default) or generated")->check(CLI::IsMember({"generic", "generated"}));
  cmd->add_option("--t-end", a->t_end, "End time, s (default: the scenario's)")->check(CLI::PositiveNumber);
  cmd->add_option("--output-dt", a->output_dt, "Output interval, s (default: the scenario's)")->check(CLI::PositiveNumber);
  cmd->add_option("--repeats", a->repeats, "Runs per set-up; the wall time is the best (default 3)")->check(CLI::Range(1, 100));
  cmd->add_option("--integrators", a->integrators, "Only these integrators")
      ->delimiter(',')
      ->check(CLI::IsMember(integrator_names()));
  cmd->add_option("--tolerances", a->tolerances, "Relative tolerances of the adaptive methods (default 1e-4 .. 1e-10)")
      ->delimiter(',')
      ->check(CLI::Range(1e-14, 1e-1));
  cmd->add_flag("--quick", a->quick, "Fewer integrators (dopri5, rkf78, cvode-bdf, rk4), tolerances 1e-4 .. 1e-8, one repeat");
  cmd->add_flag("--discretisation", a->discretisation,
                "Vary the element count and the bending modes per family instead (DIR/discretisation.csv, .png)");
  cmd->add_option("--disc-integrator", a->disc_integrator, "Integrator of the discretisation study (default dopri5)")
      ->check(CLI::IsMember(integrator_names()));
  cmd->add_option("--disc-rtol", a->disc_rtol, "Its relative tolerance (default 1e-9)")->check(CLI::Range(1e-14, 1e-2));
  cmd->add_flag("--no-plot", a->no_plot, "CSV only");
  cmd->add_option("--axial", a->axial,
                  "Axial coordinates of every beam with axial modes: dynamic or quasi-static. Quasi-static: errors "
                  "against the reduced model's own reference, and its modelling error against the full model's "
                  "reference as the row 'model' of study.csv")
      ->check(CLI::IsMember({"dynamic", "quasi-static"}));
  cmd->callback([&run, a] { run = [a] { return run_study(*a); }; });
}

}  // namespace kanegen::cli
