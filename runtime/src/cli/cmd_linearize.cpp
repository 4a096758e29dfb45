// kanegen linearize MODEL (--at T | --steady): the state matrix A of the free coordinates and
// speeds about an operating point (a run's state at T, or the steady state of the prescribed
// motion held at its rate), its eigenvalues as frequencies and damping ratios, and each mode's
// dominant coordinates. The computation is analysis/linearize.hpp's; this file parses and prints.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cli_common.hpp"
#include "kanegen/analysis/linearize.hpp"
#include "kanegen/engine/simulation.hpp"

namespace kanegen::cli {

namespace {

constexpr double kTwoPi = 6.283185307179586;

struct LinearizeArgs {
  std::string model, scenario, engine = "generic";
  double at = -1;  // < 0: not given
  bool steady = false, no_stiffening = false, json = false;
};

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

// JSON has no NaN: null.
std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

struct OperatingPoint {
  double t = 0;
  Eigen::VectorXd x;
  std::string description;
  std::optional<SteadyState> steady;
};

void print_text(const Model& m, const MultibodyModel& mb, const MultibodySystem& sys, const OperatingPoint& op,
                const Linearization& lin, Engine engine) {
  std::printf("%s: %s, %s engine, stiffening %s\n", m.name.c_str(), op.description.c_str(), to_string(engine),
              sys.model().geometric_stiffening ? "on" : "off");
  if (op.steady)
    std::printf("steady state: Newton converged in %d iterations, max |y'| = %.3e (from %.3e)\n", op.steady->iterations,
                op.steady->residual, op.steady->residual_scale);
  for (int j = 0; j < mb.np; ++j)
    std::printf("prescribed %s: rate %.9g\n", mb.speeds[mb.prescribed_speeds[j]].name.c_str(),
                sys.view().u[mb.prescribed_speeds[j]]);
  std::printf("Jacobian: %s%s%s\n", to_string(lin.method), lin.method_note.empty() ? "" : " (",
              lin.method_note.empty() ? "" : (lin.method_note + ")").c_str());
  const int n = static_cast<int>(lin.A.rows());
  std::printf("\nstate matrix A (%d x %d), d/dt [q; y] = A [q; y]; rows and columns:\n", n, n);
  for (int i = 0; i < n; ++i) std::printf("  %3d %s\n", i, lin.state_names[i].c_str());
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) std::printf(" %12.5e", lin.A(i, j));
    std::printf("\n");
  }
  std::printf("\nmodes (ascending omega^2; spectral radius %.6g, real parts below %.3g count as zero):\n", lin.scale,
              lin.tolerance);
  std::printf("   #   omega_n rad/s    omega_n Hz   Im(lambda) rad/s        zeta   Re(lambda) 1/s  mode (kinetic energy shares)\n");
  for (size_t k = 0; k < lin.modes.size(); ++k) {
    const Mode& md = lin.modes[k];
    std::printf("  %2zu  %14.9g  %12.7g  %16.9g  %10.3g  %15.6g  ", k + 1, md.natural_frequency, md.natural_frequency / kTwoPi,
                md.damped_frequency, md.damping_ratio, md.growth_rate);
    for (size_t d = 0; d < md.dominant.size(); ++d)
      std::printf("%s%s %.0f%%", d ? ", " : "", free_speed_label(mb, md.dominant[d]).c_str(), 100 * md.dominant_share[d]);
    if (md.real && !md.single) {
      std::printf("  [real pair %.6g, %.6g", md.lambda.real(), md.lambda_other);
      if (md.omega_squared < 0) std::printf(": negative stiffness, omega^2 = %.6g", md.omega_squared);
      std::printf("]");
    }
    if (md.single) std::printf("  [single real eigenvalue]");
    if (md.unstable) std::printf("  UNSTABLE");
    std::printf("\n");
  }
  std::printf("%s\n", lin.unstable() ? "the operating point is UNSTABLE (a real part above the tolerance)"
                                     : "the operating point is stable to the tolerance (no real part above it)");
}

void print_json(const Model& m, const MultibodyModel& mb, const MultibodySystem& sys, const OperatingPoint& op,
                const Linearization& lin, Engine engine) {
  std::printf("{\"model\": %s, \"engine\": %s, \"geometric_stiffening\": %s,\n", json_string(m.name).c_str(),
              json_string(to_string(engine)).c_str(), sys.model().geometric_stiffening ? "true" : "false");
  std::printf(" \"operating_point\": {\"kind\": %s, \"t\": %s, \"description\": %s", op.steady ? "\"steady\"" : "\"run\"",
              json_number(op.t).c_str(), json_string(op.description).c_str());
  if (op.steady)
    std::printf(", \"newton_iterations\": %d, \"residual\": %s", op.steady->iterations, json_number(op.steady->residual).c_str());
  std::printf(", \"x\": [");
  for (int i = 0; i < op.x.size(); ++i) std::printf("%s%s", i ? ", " : "", json_number(op.x[i]).c_str());
  std::printf("]},\n \"prescribed_rates\": {");
  for (int j = 0; j < mb.np; ++j)
    std::printf("%s%s: %s", j ? ", " : "", json_string(mb.speeds[mb.prescribed_speeds[j]].name).c_str(),
                json_number(sys.view().u[mb.prescribed_speeds[j]]).c_str());
  std::printf("},\n \"jacobian\": %s, \"jacobian_note\": %s,\n", json_string(to_string(lin.method)).c_str(),
              json_string(lin.method_note).c_str());
  std::printf(" \"state_names\": [");
  for (size_t i = 0; i < lin.state_names.size(); ++i) std::printf("%s%s", i ? ", " : "", json_string(lin.state_names[i]).c_str());
  std::printf("],\n \"A\": [");
  for (int i = 0; i < lin.A.rows(); ++i) {
    std::printf("%s[", i ? ",\n       " : "");
    for (int j = 0; j < lin.A.cols(); ++j) std::printf("%s%s", j ? ", " : "", json_number(lin.A(i, j)).c_str());
    std::printf("]");
  }
  std::printf("],\n \"spectral_radius\": %s, \"tolerance\": %s, \"unstable\": %s,\n \"modes\": [",
              json_number(lin.scale).c_str(), json_number(lin.tolerance).c_str(), lin.unstable() ? "true" : "false");
  for (size_t k = 0; k < lin.modes.size(); ++k) {
    const Mode& md = lin.modes[k];
    std::printf("%s\n  {\"lambda\": [%s, %s], \"real_pair\": %s, \"lambda_other\": %s, \"omega_squared\": %s, "
                "\"natural_frequency_rad_s\": %s, \"natural_frequency_hz\": %s, \"damped_frequency_rad_s\": %s, "
                "\"damping_ratio\": %s, \"growth_rate\": %s, \"unstable\": %s, \"label\": %s, \"dominant\": [",
                k ? "," : "", json_number(md.lambda.real()).c_str(), json_number(md.lambda.imag()).c_str(),
                md.real && !md.single ? "true" : "false", md.real && !md.single ? json_number(md.lambda_other).c_str() : "null",
                json_number(md.omega_squared).c_str(), json_number(md.natural_frequency).c_str(),
                json_number(md.natural_frequency / kTwoPi).c_str(), json_number(md.damped_frequency).c_str(),
                json_number(md.damping_ratio).c_str(), json_number(md.growth_rate).c_str(), md.unstable ? "true" : "false",
                json_string(md.label).c_str());
    for (size_t d = 0; d < md.dominant.size(); ++d)
      std::printf("%s{\"coordinate\": %s, \"share\": %s}", d ? ", " : "", json_string(free_speed_label(mb, md.dominant[d])).c_str(),
                  json_number(md.dominant_share[d]).c_str());
    std::printf("]}");
  }
  std::printf("\n]}\n");
}

int run_linearize(const LinearizeArgs& a) {
  if (!a.steady && a.at < 0)
    throw std::invalid_argument("give the operating point: --at T (a run's state) or --steady");
  Model m = load(a.model, a.scenario);
  SimulationOptions opt = scenario_options(m, a.scenario);
  if (a.no_stiffening) opt.eval.geometric_stiffening = false;
  m.options.geometric_stiffening = opt.eval.geometric_stiffening;
  const Engine engine = engine_from_string(a.engine);
  OperatingPoint op;
  // --steady: the rates at --at T if given, else at the end of the scenario's run (a spin-up's final rate).
  const double T = a.at >= 0 ? a.at : opt.t_end;
  op.t = T;
  // The model the linearisation is of: the run's own, or the one with the prescribed rates held.
  const Model lin_model = a.steady ? hold_prescribed_rates(m, T) : m;
  const MultibodyModel mb = build_multibody(lin_model);
  const std::unique_ptr<Evaluator> ev = make_evaluator(mb, engine);
  MultibodySystem sys(*ev, opt.eval);
  char buf[160];
  if (a.steady) {
    SteadyState ss = steady_state(sys, T, sys.initial_state());
    if (!ss.converged) {
      std::fprintf(stderr, "no steady state found at t = %g s (prescribed motion held at its rate there): %s\n", T,
                   ss.failure.c_str());
      return kExitRunStopped;
    }
    std::snprintf(buf, sizeof buf, "steady state, prescribed motion held at its rate at t = %g s", T);
    op.x = ss.x;
    op.steady = std::move(ss);
  } else if (T == 0) {
    op.x = sys.initial_state();
    std::snprintf(buf, sizeof buf, "initial state (t = 0)");
  } else {
    // The run's state at T: the last output of a run to T with the scenario's options.
    SimulationOptions run = opt;
    run.t_end = T;
    FunctionObserver last([&op](const OutputSample& s) {
      op.t = s.t;
      op.x = s.x;
      return true;
    });
    const SimulationSummary s = simulate(*ev, run, {&last});
    if (!s.completed()) {
      std::fprintf(stderr, "the run to t = %g s stopped at t = %g s: %s\n", T, s.result.t_reached, s.diagnosis().c_str());
      return kExitRunStopped;
    }
    std::snprintf(buf, sizeof buf, "state of the run (%s) at t = %.9g s", a.scenario.empty() ? "no scenario" : a.scenario.c_str(),
                  op.t);
  }
  op.description = buf;
  const Linearization lin = linearize(sys, op.t, op.x);
  if (a.json)
    print_json(lin_model, mb, sys, op, lin, engine);
  else
    print_text(lin_model, mb, sys, op, lin, engine);
  return kExitOk;
}

}  // namespace

void add_linearize(CLI::App& app, std::function<int()>& run) {
  auto* cmd = app.add_subcommand("linearize", "State matrix A of the free coordinates and speeds about a run's state or a "
                                              "steady state, its frequencies, damping ratios and mode shapes");
  auto a = std::make_shared<LinearizeArgs>();
  cmd->add_option("model", a->model, "Model file (YAML)")->required();
  cmd->add_option("--scenario", a->scenario, "Scenario of the model file (profiles, end time, tolerances)");
  cmd->add_option("--at", a->at, "Linearise about the state of the scenario's run at this time, s (with --steady: hold the "
                                 "prescribed rates of this time; default the scenario's end time)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--steady", a->steady, "Linearise about the steady state: free coordinates at rest relative to the "
                                       "prescribed motion held at its rate (Newton's method on y' = 0 from the model's initial "
                                       "coordinates: the equilibrium nearest them)");
  cmd->add_option("--engine", a->engine, "Equations of motion from the generic engine (default) or the generated code")
      ->check(CLI::IsMember({"generic", "generated"}));
  cmd->add_flag("--no-stiffening", a->no_stiffening, "Without geometric stiffening");
  cmd->add_flag("--json", a->json, "Print JSON");
  cmd->callback([&run, a] { run = [a] { return run_linearize(*a); }; });
}

}  // namespace kanegen::cli
