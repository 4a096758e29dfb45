// The simulation driver as a library: it leaves the process's signal handlers alone, stops through
// the caller's StopToken only, passes every output to its observers, and maps a scenario to a run's
// options in one place.
#include <catch2/catch.hpp>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "kanegen/engine/evaluator.hpp"
#include "kanegen/engine/simulation.hpp"
#include "kanegen/model/loader.hpp"
#include "kanegen/output/csv_observer.hpp"

using namespace kanegen;

namespace {

const std::string kPendulum = std::string(KANEGEN_SOURCE_DIR) + "/models/double_pendulum.yaml";

volatile std::sig_atomic_t g_own_handler_calls = 0;
extern "C" void own_handler(int) { g_own_handler_calls = g_own_handler_calls + 1; }

SimulationOptions short_run() {
  SimulationOptions opt;
  opt.t_end = 1.0;
  opt.output_dt = 0.1;
  return opt;
}

}  // namespace

TEST_CASE("driver: a program's own SIGINT handler survives two runs; a stop in the first does not stop the second",
          "[driver]") {
  struct sigaction mine {}, before {};
  mine.sa_handler = own_handler;
  sigemptyset(&mine.sa_mask);
  REQUIRE(sigaction(SIGINT, &mine, &before) == 0);
  const Model m = load_model(kPendulum);
  const MultibodyModel mb = build_multibody(m);
  GenericEvaluator ev(mb);

  // Run 1: the program's SIGINT arrives mid-run; its handler (not the library) maps it to a stop.
  StopSource first;
  FunctionObserver raise_at_half([&](const OutputSample& s) {
    if (s.t >= 0.5 && g_own_handler_calls == 0) {
      std::raise(SIGINT);
      if (g_own_handler_calls > 0) first.request_stop();  // the program's own reaction to its signal
    }
    return true;
  });
  const SimulationSummary s1 = simulate(ev, short_run(), {&raise_at_half}, first.token());
  CHECK(g_own_handler_calls == 1);
  CHECK(s1.result.status == IntegrationStatus::StoppedByObserver);
  CHECK(s1.diagnosis().find("stopped on request") != std::string::npos);
  CHECK(s1.result.t_reached < 1.0);

  // Run 2, with a new token: completes although the first run's stop was requested.
  const SimulationSummary s2 = simulate(ev, short_run(), {}, StopSource().token());
  CHECK(s2.completed());
  CHECK(s2.result.t_reached == 1.0);

  // The program's handler is still the one installed.
  struct sigaction now {};
  REQUIRE(sigaction(SIGINT, nullptr, &now) == 0);
  CHECK(now.sa_handler == &own_handler);
  std::raise(SIGINT);
  CHECK(g_own_handler_calls == 2);
  sigaction(SIGINT, &before, nullptr);
}

namespace {

// An evaluator that counts its evaluations and requests a stop at its n-th (none for n = 0), as another
// thread or a signal handler may at any moment: inside an integration step, not at an output time.
class StopAtEvaluation final : public Evaluator {
 public:
  StopAtEvaluation(const MultibodyModel& mb, long n, const StopSource& stop)
      : Evaluator(mb), inner_(mb), n_(n), stop_(stop) {
    set_view(inner_.view());
  }
  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& y,
                const EvalOptions& opt) override {
    if (++count_ == n_) stop_.request_stop();
    inner_.evaluate(t, q, y, opt);
  }
  bool solve(Eigen::Ref<Eigen::VectorXd> ydot, std::string& failure) override { return inner_.solve(ydot, failure); }
  double condition_estimate() const override { return inner_.condition_estimate(); }
  Engine engine() const override { return Engine::Generic; }
  long count() const { return count_; }

 private:
  GenericEvaluator inner_;
  long n_, count_ = 0;
  StopSource stop_;
};

}  // namespace

TEST_CASE("driver: a stop requested inside a step ends the run at the next evaluation", "[driver]") {
  const MultibodyModel mb = build_multibody(load_model(kPendulum));
  StopSource stop;
  StopAtEvaluation ev(mb, 40, stop);
  SimulationOptions opt = short_run();
  opt.output_dt = 0.5;  // few outputs: the 40th evaluation falls inside a step
  const SimulationSummary s = simulate(ev, opt, {}, stop.token());
  CHECK(ev.count() == 40);  // no evaluation after the request
  CHECK(s.result.status == IntegrationStatus::StoppedByObserver);
  CHECK(s.diagnosis().find("stopped on request at t = ") != std::string::npos);
  CHECK(s.result.t_reached < 1.0);
}

TEST_CASE("driver: rhs() at the state of its last evaluation returns it without evaluating again", "[driver]") {
  const MultibodyModel mb = build_multibody(load_model(kPendulum));
  StopSource never;
  StopAtEvaluation ev(mb, 0, never);
  MultibodySystem sys(ev, EvalOptions{});
  const OdeSystem ode = sys.ode();
  Eigen::VectorXd x = sys.initial_state(), x2 = x, first(x.size()), again(x.size());
  x2[0] += 0.1;
  REQUIRE(sys.rhs(0.5, x, first));
  const double kinetic = sys.view().energies->kinetic;
  CHECK(ev.count() == 1);
  REQUIRE(sys.rhs(0.5, x, again));  // the output row's evaluation again
  REQUIRE(ode.rhs(0.5, x, again));  // the next step's first stage: it needs less than the row had
  CHECK(ev.count() == 1);
  CHECK(again == first);
  CHECK(sys.view().energies->kinetic == kinetic);
  REQUIRE(ode.rhs(0.5, x2, again));  // another state, without the kinetic energy
  REQUIRE(sys.rhs(0.5, x2, again));  // so an output row there evaluates
  CHECK(ev.count() == 3);
  REQUIRE(sys.rhs(0.5 + 1e-12, x2, again));  // another time
  CHECK(ev.count() == 4);
  sys.forget_evaluation();
  REQUIRE(sys.rhs(0.5 + 1e-12, x2, again));
  CHECK(ev.count() == 5);

  SECTION("rk4-dense with steps of four output intervals: the row at a step's end is the next step's stage 1") {
    SimulationOptions opt = short_run();
    opt.integrator.method = "rk4-dense";
    opt.integrator.fixed_step = 4 * opt.output_dt;
    StopAtEvaluation counted(mb, 0, never);
    RunRecorder rows;
    const SimulationSummary s = simulate(counted, opt, {&rows});
    REQUIRE(s.completed());
    CHECK(s.result.stats.steps == 3);  // 0.4, 0.8, and 1.0 shortened
    CHECK(rows.rows() == 11);
    // 4 stages a step, one per row, less the first stage of each step: it is the row at the step's start.
    CHECK(s.result.stats.rhs_evals == 4 * 3);
    CHECK(counted.count() == 4 * 3 + 11 - 3);
  }
  SECTION("adams-bashforth3 at the output interval: a step's one evaluation is its start's row") {
    SimulationOptions opt = short_run();
    opt.integrator.method = "adams-bashforth3";
    opt.integrator.fixed_step = opt.output_dt;
    StopAtEvaluation counted(mb, 0, never);
    RunRecorder rows;
    const SimulationSummary s = simulate(counted, opt, {&rows});
    REQUIRE(s.completed());
    CHECK(s.result.stats.steps == 10);
    CHECK(rows.rows() == 11);
    CHECK(s.result.stats.rhs_evals == 10 + 6);  // each step's start, and the stages 2 to 4 of two RK4 starting steps
    CHECK(counted.count() == 11 + 6);           // the steps' starts are the rows at t0 .. 0.9
  }
  SECTION("rkf78 lands on the output times: each row is the next step's first stage") {
    SimulationOptions opt = short_run();
    opt.integrator.method = "rkf78";
    StopAtEvaluation counted(mb, 0, never);
    const SimulationSummary s = simulate(counted, opt, {});
    REQUIRE(s.completed());
    // 11 rows evaluate (t0 and 10 outputs); of the integrator's evaluations, the first stage at t0 and at the
    // end of each of the 10 steps that land on an output are those rows' evaluations.
    CHECK(counted.count() == 11 + (s.result.stats.rhs_evals - 11));
  }
}

TEST_CASE("driver: observers see every output row; an observer can stop the run with its reason", "[driver]") {
  const Model m = load_model(kPendulum);
  const MultibodyModel mb = build_multibody(m);
  GenericEvaluator ev(mb);
  RunRecorder rec;
  FunctionObserver stopper([](const OutputSample& s) { return s.t < 0.35; }, "enough");
  const SimulationSummary s = simulate(ev, short_run(), {&rec, &stopper});
  CHECK(s.result.status == IntegrationStatus::StoppedByObserver);
  CHECK(s.diagnosis() == "enough at t = 0.4 s");
  REQUIRE(rec.columns() == output_columns(mb));
  CHECK(rec.rows() == 5);  // 0, 0.1, 0.2, 0.3, 0.4: the recorder saw the row that stopped the run
  const std::vector<double> t = rec.column("t");
  CHECK(t.back() == Approx(0.4));
  CHECK_THROWS_AS(rec.column("no such column"), std::invalid_argument);
}

TEST_CASE("driver: the CSV observer keeps a partial file for a stopped run and the final one otherwise", "[driver]") {
  namespace fs = std::filesystem;
  const std::string dir = std::string(KANEGEN_TEST_OUTPUT) + "/driver";
  fs::create_directories(dir);
  const MultibodyModel mb = build_multibody(load_model(kPendulum));
  GenericEvaluator ev(mb);
  {
    CsvObserver csv(dir + "/done.csv");
    RunRecorder rec;
    REQUIRE(simulate(ev, short_run(), {&csv, &rec}).completed());
    CHECK(csv.written_path() == dir + "/done.csv");
    CHECK(csv.rows() == rec.rows());
    CHECK(fs::exists(dir + "/done.csv"));
  }
  {
    CsvObserver csv(dir + "/stopped.csv");
    FunctionObserver stopper([](const OutputSample& s) { return s.t < 0.25; }, "enough");
    simulate(ev, short_run(), {&csv, &stopper});
    CHECK(csv.written_path() == dir + "/stopped.partial.csv");
    CHECK_FALSE(fs::exists(dir + "/stopped.csv"));
    std::ifstream in(csv.written_path());
    std::string line, last;
    while (std::getline(in, line)) last = line;
    CHECK(last == "# failed: enough at t = 0.3 s");
  }
}

TEST_CASE("driver: a scenario maps to a run's options in one place; entries left out take the defaults", "[driver]") {
  const Model m = load_model(std::string(KANEGEN_SOURCE_DIR) + "/models/kane_beam.yaml");
  const SimulationOptions defaults;
  const SimulationOptions none = scenario_options(m);
  CHECK(none.t_end == defaults.t_end);
  CHECK(none.integrator.method == defaults.integrator.method);
  CHECK(none.eval.geometric_stiffening == m.options.geometric_stiffening);
  CHECK(none.eval.membrane == m.options.membrane);
  const Scenario& sc = find_scenario(m, "spin_up_6_no_stiffening");
  const SimulationOptions o = scenario_options(m, sc.name);
  CHECK(o.t_end == sc.t_end.value_or(defaults.t_end));
  CHECK(o.output_dt == sc.output_dt.value_or(defaults.output_dt));
  CHECK(o.integrator.rtol == sc.rtol.value_or(defaults.integrator.rtol));
  CHECK(o.integrator.atol == sc.atol.value_or(defaults.integrator.atol));
  REQUIRE(sc.geometric_stiffening.has_value());
  CHECK(o.eval.geometric_stiffening == *sc.geometric_stiffening);
  CHECK_FALSE(o.eval.geometric_stiffening);
  CHECK_THROWS_AS(scenario_options(m, "no_such_scenario"), ModelError);
}

TEST_CASE("driver: the integrators' right-hand side is rhs() without the kinetic energy, full and reduced", "[driver]") {
  // The manipulator: prescribed joints (their power enters W'), a beam with axial modes (reduced).
  const Model m = with_scenario(load_model(std::string(KANEGEN_SOURCE_DIR) + "/models/space_manipulator.yaml"),
                                "spin_up_deploy");
  const MultibodyModel mb = build_multibody(m);
  for (const Engine engine : {Engine::Generic, Engine::Generated}) {
    for (const bool reduced : {false, true}) {
      const std::unique_ptr<Evaluator> ev = make_evaluator(mb, engine);
      EvalOptions eval = scenario_options(m, "spin_up_deploy").eval;
      eval.axial_dynamics = reduced ? AxialDynamics::QuasiStatic : AxialDynamics::Dynamic;
      MultibodySystem sys(*ev, eval);
      CHECK(sys.reduce_quasi_static_axial() == reduced);
      const OdeSystem ode = sys.ode();
      // q' = y entry by entry: the 9 modal coordinates, 7 without the 2 axial ones.
      CHECK(ode.second_order == (reduced ? 7 : 9));
      Eigen::VectorXd x = sys.initial_state();
      for (int i = 0; i + 1 < x.size(); ++i) x[i] += 1e-3 * std::sin(1.0 + i);  // away from rest
      Eigen::VectorXd with(sys.state_size()), without(sys.state_size());
      INFO("engine " << (engine == Engine::Generic ? "generic" : "generated") << ", reduced " << reduced);
      REQUIRE(ode.rhs(7.5, x, without));
      CHECK(sys.view().energies->kinetic == 0.0);
      REQUIRE(sys.rhs(7.5, x, with));
      CHECK(sys.view().energies->kinetic > 0.0);
      CHECK(with == without);  // the same bits: the kinetic energy enters no derivative
    }
  }
}

TEST_CASE("driver: a run without the condition monitor has the same rows and reports no condition estimate",
          "[driver]") {
  const Model m = load_model(kPendulum);
  const MultibodyModel mb = build_multibody(m);
  GenericEvaluator ev(mb);
  RunRecorder monitored, unmonitored;
  SimulationOptions opt = short_run();
  const SimulationSummary with = simulate(ev, opt, {&monitored});
  opt.monitor_condition = false;
  const SimulationSummary without = simulate(ev, opt, {&unmonitored});
  REQUIRE(with.completed());
  REQUIRE(without.completed());
  CHECK(with.max_condition > 1.0);  // the pendulum's b is not a multiple of the identity
  CHECK(without.max_condition == 0.0);
  CHECK(monitored.data() == unmonitored.data());  // the estimate only reads the factorisation
  CHECK(with.energy_error == without.energy_error);
}

TEST_CASE("driver: a state with Euler parameters is not second order for the linear solver", "[driver]") {
  const Model m = load_model(std::string(KANEGEN_SOURCE_DIR) + "/tests/data/models/generated/free_floating_tree.yaml");
  const MultibodyModel mb = build_multibody(m);
  GenericEvaluator ev(mb);
  MultibodySystem sys(ev, scenario_options(m).eval);
  CHECK(sys.ode().second_order == 0);
  const MultibodyModel pendulum = build_multibody(load_model(kPendulum));
  GenericEvaluator ev2(pendulum);
  MultibodySystem sys2(ev2, {});
  CHECK(sys2.ode().second_order == pendulum.nq);
  CHECK(pendulum.nq == 2);
}
