// kanegen simulate MODEL --out FILE.csv: run a scenario and write its outputs.
#include <unistd.h>

#include <cstdio>
#include <optional>

#include "cli_common.hpp"
#include "kanegen/engine/quasi_static_axial.hpp"
#include "kanegen/engine/simulation.hpp"
#include "kanegen/output/csv_observer.hpp"
#include "progress_bar.hpp"
#include "signal_stop.hpp"

namespace kanegen::cli {

namespace {

struct SimulateArgs {
  std::string model, scenario, out, integrator, membrane, engine = "generic";  // membrane empty: the model's
  std::string axial;  // empty: each beam's axial_dynamics of the model file
  bool no_stiffening = false, quiet = false;
  double rtol = 0, atol = 0, t_end = 0, output_dt = 0, max_step = 0, fixed_step = 0;
  double deflection_limit = 0.1;
  double rho_inf = -1;  // < 0: the default of IntegratorOptions
  int max_order = 0;
};

// The scenario's options with the command line's overrides.
SimulationOptions run_options(const Model& m, const SimulateArgs& a) {
  // A zero or negative value on the command line means "the scenario's".
  const auto given = [](double v) { return v > 0 ? std::optional<double>(v) : std::nullopt; };
  RunOverrides o;
  o.t_end = given(a.t_end);
  o.output_dt = given(a.output_dt);
  o.integrator = a.integrator;
  o.rtol = given(a.rtol);
  o.atol = given(a.atol);
  o.max_step = given(a.max_step);
  o.fixed_step = given(a.fixed_step);
  o.max_order = a.max_order;
  if (a.rho_inf >= 0) o.rho_inf = a.rho_inf;
  if (a.no_stiffening) o.geometric_stiffening = false;
  if (!a.membrane.empty()) o.membrane = membrane_energy(a.membrane);
  o.deflection_limit = a.deflection_limit;
  o.axial_dynamics = axial_dynamics(a.axial);
  return scenario_options(m, a.scenario, o);
}

int run_simulate(const SimulateArgs& a) {
  const Model m = load(a.model, a.scenario);
  const MultibodyModel mb = build_multibody(m);
  const SimulationOptions opt = run_options(m, a);
  const Engine engine = engine_from_string(a.engine);
  const std::unique_ptr<Evaluator> ev = make_evaluator(mb, engine);
  const size_t quasi_static_beams = quasi_static_axial_bodies(mb, opt.eval).size();
  if (opt.eval.axial_dynamics == AxialDynamics::QuasiStatic && quasi_static_beams == 0)
    throw std::invalid_argument("--axial quasi-static: no beam of '" + m.name + "' keeps axial modes");
  CsvObserver csv(a.out);
  ProgressBar bar(opt.t_end);
  std::vector<SimulationObserver*> observers{&csv};
  if (!a.quiet && isatty(fileno(stderr))) observers.push_back(&bar);
  const SignalStop ctrl_c;
  const SimulationSummary s = simulate(*ev, opt, observers, ctrl_c.token());
  const IntegrationStats& st = s.result.stats;
  const bool ok = s.completed();
  std::printf("%s: %s, %s engine, %s, stiffening %s; %s at t = %.6g s; steps %ld, rejected %ld, evaluations %ld, wall %.3f s; "
              "energy balance error %.3e J (%.2e of %.3e J); max cond(b) %.3e; max deflection/length %.3e",
              m.name.c_str(), a.scenario.empty() ? "(no scenario)" : a.scenario.c_str(), to_string(engine),
              opt.integrator.method.c_str(), opt.eval.geometric_stiffening ? "on" : "off",
              ok ? "completed" : "STOPPED", s.result.t_reached, st.steps, st.rejected, st.rhs_evals, st.wall_seconds,
              s.energy_error, s.relative_energy_error(), s.energy_scale,
              s.max_condition, s.max_relative_deflection);
  if (s.quaternion_drift > 0) std::printf("; quaternion norm drift %.2e", s.quaternion_drift);
  if (quasi_static_beams > 0) std::printf("; axial coordinates quasi-static on %zu beam(s)", quasi_static_beams);
  std::printf("\n");
  if (!ok) std::printf("stopped: %s\n", s.diagnosis().c_str());
  std::printf("%s: %s (%ld rows)\n", ok ? "written" : "partial output kept", csv.written_path().c_str(), csv.rows());
  return ok ? kExitOk : kExitRunStopped;
}

}  // namespace

void add_simulate(CLI::App& app, std::function<int()>& run) {
  auto* cmd = app.add_subcommand("simulate", "Integrate a scenario and write t, coordinates, speeds, sensors, energies, work "
                                             "and the forces at prescribed DOFs as CSV");
  auto a = std::make_shared<SimulateArgs>();
  cmd->add_option("model", a->model, "Model file (YAML)")->required();
  cmd->add_option("--scenario", a->scenario, "Scenario of the model file (profiles, end time, tolerances)");
  cmd->add_option("--out", a->out, "CSV file to write (a failed run leaves <stem>.partial.csv)")->required();
  cmd->add_option("--engine", a->engine, "Equations of motion from the generic engine (default) or the code generated for "
                                         "this model file")
      ->check(CLI::IsMember({"generic", "generated"}));
  cmd->add_flag("--no-stiffening", a->no_stiffening, "Leave out geometric stiffening");
  cmd->add_option("--membrane", a->membrane, "Membrane energy behind stiffening: condensed (default), full or cubic (the paper's U^G)")
      ->check(CLI::IsMember({"condensed", "full", "cubic"}));
  cmd->add_option("--axial", a->axial,
                  "Axial modal coordinates of every beam that keeps axial modes: dynamic (states) or quasi-static "
                  "(following their equilibrium; no axial frequency in the ODE). Default: each beam's axial_dynamics")
      ->check(CLI::IsMember({"dynamic", "quasi-static"}));
  cmd->add_option("--integrator", a->integrator, "Integrator")->check(CLI::IsMember(integrator_names()));
  cmd->add_option("--rtol", a->rtol, "Relative tolerance")->check(CLI::PositiveNumber);
  cmd->add_option("--atol", a->atol, "Absolute tolerance")->check(CLI::PositiveNumber);
  cmd->add_option("--t-end", a->t_end, "End time, s")->check(CLI::PositiveNumber);
  cmd->add_option("--output-dt", a->output_dt, "Output interval, s")->check(CLI::PositiveNumber);
  cmd->add_option("--max-step", a->max_step, "Largest step, s")->check(CLI::PositiveNumber);
  cmd->add_option("--max-order", a->max_order, "Highest order of the CVODE methods (BDF: 1-5, Adams: 1-12)")
      ->check(CLI::Range(1, 12));
  cmd->add_option("--fixed-step", a->fixed_step, "Step of the fixed-step methods (rk4, rk4-dense, adams-bashforth3, gen-alpha-fixed), s")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--rho-inf", a->rho_inf,
                  "gen-alpha: spectral radius at infinity, the damping of unresolved modes per step (default 0.8)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--deflection-limit", a->deflection_limit,
                  "Stop when a beam's tip deflection exceeds this fraction of its length (small-deformation limit)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet", a->quiet, "No progress bar");
  cmd->callback([&run, a] { run = [a] { return run_simulate(*a); }; });
}

}  // namespace kanegen::cli
