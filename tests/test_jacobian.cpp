// The exact state Jacobian (StateJacobian, JacobianMethod::Exact: dual numbers through the generated
// code) against central differences, on every bundled model and the generated test trees; the
// integrators' use of it (CVODE BDF, exact against its own difference quotients).
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "engine_test_models.hpp"
#include "kanegen/engine/dual.hpp"
#include "kanegen/engine/jacobian.hpp"
#include "kanegen/engine/simulation.hpp"
#include "kanegen/model/loader.hpp"
#include "kanegen/study/study.hpp"

namespace {

using namespace kanegen;

std::string source_path(const char* rel) { return std::string(KANEGEN_SOURCE_DIR) + "/" + rel; }

// With two test trees once more, their column walk generated as the runtime's loop (generator/generated.cmake).
const std::vector<std::string> kModels = {
    source_path("models/double_pendulum.yaml"), source_path("models/kane_beam.yaml"),
    source_path("models/space_manipulator.yaml"), source_path("models/two_segment_beam.yaml"),
    source_path("tests/data/models/generated/flexible_tree.yaml"),
    source_path("tests/data/models/generated/free_floating_tree.yaml"),
    source_path("tests/data/models/generated/attachment_tree.yaml"),
    source_path("tests/data/models/generated/flexible_chain.yaml"),
    std::string(KANEGEN_WALK_LOOP_DIR) + "/flexible_tree_walk_loop.yaml",
    std::string(KANEGEN_WALK_LOOP_DIR) + "/free_floating_tree_walk_loop.yaml"};

// A random state: coordinates as the engine tests make them (angles O(1), unit quaternions, small
// modal amplitudes), speeds U(-1, 1), W U(-1, 1) (nothing depends on it).
Eigen::VectorXd random_state(const MultibodyModel& mb, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1, 1);
  Eigen::VectorXd x(mb.nq + mb.ny + 1);
  x.head(mb.nq) = test::random_coordinates(mb, rng);
  for (int i = 0; i < mb.ny; ++i) x[mb.nq + i] = U(rng);
  x[mb.nq + mb.ny] = U(rng);
  return x;
}

// Central differences with h_j = eps^(1/3) max(1, |x_j|) ~ 6e-6 have a truncation error
// h^2/6 |F'''| and a rounding error ~ eps |F| / h ~ 2e-11 |F| per entry. The truncation is what
// shows: small modal amplitudes (~1e-3) make F''' large against F' (the rotations of joints on
// beams, the membrane forces), and the measured worst Frobenius-relative gap over 50 states is
// 4e-12 (kane_beam) .. 3.6e-9 (flexible_tree) .. 3.8e-8 (attachment_tree). The 1e-7 holds
// with a margin of 2.6 on attachment_tree; the Richardson test below shows that the gap is the
// differences' error, not the exact Jacobian's, and checks to 1e-9.
constexpr double kTol = 1e-7;

double relative_difference(const Eigen::MatrixXd& A, const Eigen::MatrixXd& ref) {
  return (A - ref).norm() / std::max(ref.norm(), 1e-300);
}

}  // namespace

TEST_CASE("dual numbers: arithmetic and elementary functions carry the derivative", "[jacobian]") {
  const Dual x(0.7, 1.0);
  const Dual f = sin(x) * cos(x) / sqrt(x) + 2.0 * x - 1.0 / x + x * x * 3.0;
  const double v = 0.7;
  const double df = (std::cos(v) * std::cos(v) - std::sin(v) * std::sin(v)) / std::sqrt(v) -
                    0.5 * std::sin(v) * std::cos(v) / (v * std::sqrt(v)) + 2.0 + 1.0 / (v * v) + 6.0 * v;
  CHECK(f.v == Approx(std::sin(v) * std::cos(v) / std::sqrt(v) + 2.0 * v - 1.0 / v + 3.0 * v * v).epsilon(1e-15));
  CHECK(f.d == Approx(df).epsilon(1e-14));
  CHECK(atan2(Dual(1.0, 1.0), Dual(2.0)).d == Approx(2.0 / 5.0).epsilon(1e-15));
}

TEST_CASE("exact Jacobian (generated) against central differences at 50 random states per model", "[jacobian]") {
  double worst_overall = 0;
  for (const std::string& path : kModels) {
    const Model m = load_model(path);
    const MultibodyModel mb = build_multibody(m);
    EvalOptions opt;
    opt.geometric_stiffening = m.options.geometric_stiffening;
    opt.membrane = m.options.membrane;
    const auto generated = make_evaluator(mb, Engine::Generated);
    const auto generic = make_evaluator(mb, Engine::Generic);
    MultibodySystem gsys(*generated, opt), esys(*generic, opt);
    StateJacobian gjac(gsys), ejac(esys);
    REQUIRE(gjac.exact_available());
    REQUIRE_FALSE(ejac.exact_available());
    const int n = gsys.state_size();
    Eigen::MatrixXd Jx(n, n), Jcd(n, n), Jgeneric(n, n);
    Eigen::VectorXd f_before(n), f_after(n);
    std::mt19937 rng(20261217);
    std::uniform_real_distribution<double> T(0, 5);
    double worst = 0, worst_generic = 0;
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::VectorXd x = random_state(mb, rng);
      const double t = T(rng);
      REQUIRE(gsys.rhs(t, x, f_before));
      REQUIRE(gjac.compute(t, x, Jx, JacobianMethod::Exact));
      CHECK(gjac.rhs_evaluations() == 1);
      CHECK(gjac.tangent_evaluations() == mb.nq + mb.ny);
      // The double results are left as they were at x (the tangent has its own workspace).
      REQUIRE(gsys.rhs(t, x, f_after));
      CHECK(f_after == f_before);
      REQUIRE(gjac.compute(t, x, Jcd, JacobianMethod::CentralDifference));
      REQUIRE(ejac.compute(t, x, Jgeneric, JacobianMethod::CentralDifference));
      const double d = relative_difference(Jcd, Jx), dg = relative_difference(Jgeneric, Jx);
      worst = std::max(worst, d);
      worst_generic = std::max(worst_generic, dg);
      INFO(path << " trial " << trial << ": |J_cd - J_exact| / |J_exact| = " << d << ", generic engine's " << dg);
      CHECK(d <= kTol);
      CHECK(dg <= kTol);
      CHECK(Jx.col(n - 1).isZero(0.0));
    }
    WARN(path << ": worst relative difference, generated central differences " << worst << ", generic " << worst_generic);
    worst_overall = std::max({worst_overall, worst, worst_generic});
  }
  CHECK(worst_overall > 0);  // the two methods are different computations
}

TEST_CASE("exact Jacobian: unavailable for the generic engine, which keeps central differences", "[jacobian]") {
  const Model m = load_model(source_path("models/double_pendulum.yaml"));
  const MultibodyModel mb = build_multibody(m);
  const auto generic = make_evaluator(mb, Engine::Generic);
  MultibodySystem sys(*generic, EvalOptions{});
  StateJacobian jac(sys);
  Eigen::MatrixXd J(sys.state_size(), sys.state_size());
  CHECK_FALSE(jac.compute(0.0, sys.initial_state(), J, JacobianMethod::Exact));
  CHECK_FALSE(jac.failure().empty());
  CHECK_FALSE(static_cast<bool>(sys.ode().jacobian));
  const auto generated = make_evaluator(mb, Engine::Generated);
  MultibodySystem gsys(*generated, EvalOptions{});
  CHECK(static_cast<bool>(gsys.ode().jacobian));
}

TEST_CASE("CVODE BDF with the exact Jacobian: the same motion as with difference quotients", "[jacobian]") {
  const Model m = load_model(source_path("models/kane_beam.yaml"));
  const MultibodyModel mb = build_multibody(m);
  const auto generated = make_evaluator(mb, Engine::Generated);
  SimulationOptions opt = scenario_options(m);
  opt.t_end = 1.0;
  opt.output_dt = 0.1;
  opt.integrator.method = "cvode-bdf";
  opt.integrator.rtol = 1e-8;
  opt.integrator.atol = 1e-10;
  Eigen::VectorXd x_end[2];
  IntegrationStats stats[2];
  const char* choices[2] = {"exact", "difference"};
  for (int k = 0; k < 2; ++k) {
    opt.integrator.jacobian = choices[k];
    struct Last final : SimulationObserver {
      Eigen::VectorXd x;
      bool observe(const OutputSample& s) override {
        x = s.x;
        return true;
      }
    } last;
    const SimulationSummary s = simulate(*generated, opt, {&last});
    REQUIRE(s.completed());
    x_end[k] = last.x;
    stats[k] = s.result.stats;
  }
  INFO("steps exact " << stats[0].steps << ", difference " << stats[1].steps << "; rhs evaluations " << stats[0].rhs_evals
                      << ", " << stats[1].rhs_evals << "; Jacobians " << stats[0].jac_evals << ", " << stats[1].jac_evals);
  CHECK(stats[0].jac_evals > 0);
  CHECK(stats[1].jac_evals > 0);
  // Difference quotients make no rhs evaluations for the exact Jacobian: fewer in all.
  CHECK(stats[0].rhs_evals < stats[1].rhs_evals);
  // Both solve to rtol 1e-8: the end states agree to the integration error, not to rounding.
  CHECK((x_end[0] - x_end[1]).norm() <= 1e-5 * std::max(1.0, x_end[1].norm()));
  opt.integrator.jacobian = "neither";
  CHECK_THROWS_AS(simulate(*generated, opt), std::invalid_argument);
}

// The central differences' gap above (up to 4e-8 on attachment_tree) is their own truncation
// error, h^2/6 F'''. Richardson extrapolation of central differences at h and h/2 removes the h^2
// term and leaves O(h^4) and rounding ~ eps |F| / h. Measured worst gap to the exact Jacobian on
// the trees: 1.3e-8 at h = 1e-3, 5.0e-11 at h = 2.5e-4 (falling as h^4: 256x), 3.8e-11 at 6e-5
// (rounding takes over). So at h = 2.5e-4 the exact Jacobian agrees to ~5e-11, and 1e-9 leaves a
// margin of 20 while an error in any term of J larger than 1e-9 of its norm is caught.
TEST_CASE("exact Jacobian against Richardson-extrapolated central differences", "[jacobian]") {
  for (const std::string& path : kModels) {
    const Model m = load_model(path);
    const MultibodyModel mb = build_multibody(m);
    EvalOptions opt;
    opt.geometric_stiffening = m.options.geometric_stiffening;
    opt.membrane = m.options.membrane;
    const auto generated = make_evaluator(mb, Engine::Generated);
    MultibodySystem sys(*generated, opt);
    StateJacobian jac(sys);
    const int n = sys.state_size();
    Eigen::MatrixXd Jx(n, n), JR(n, n);
    Eigen::VectorXd xp(n), fp(n), fm(n), d1(n), d2(n);
    std::mt19937 rng(7);
    double worst = 0;
    for (int trial = 0; trial < 10; ++trial) {
      const Eigen::VectorXd x = random_state(mb, rng);
      REQUIRE(jac.compute(0.4, x, Jx, JacobianMethod::Exact));
      for (int j = 0; j < n; ++j) {
        const double h = 2.5e-4 * std::max(1.0, std::abs(x[j]));
        for (int k = 0; k < 2; ++k) {
          const double hk = k == 0 ? h : 0.5 * h;
          xp = x;
          xp[j] = x[j] + hk;
          REQUIRE(sys.rhs(0.4, xp, fp));
          xp[j] = x[j] - hk;
          REQUIRE(sys.rhs(0.4, xp, fm));
          (k == 0 ? d1 : d2) = (fp - fm) / (2.0 * hk);
        }
        JR.col(j) = (4.0 * d2 - d1) / 3.0;
      }
      worst = std::max(worst, relative_difference(JR, Jx));
    }
    WARN(path << ": worst |J_richardson - J_exact| / |J_exact| = " << worst);
    CHECK(worst <= 1e-9);
  }
}

TEST_CASE("study plan: cvode-bdf with difference quotients beside the exact Jacobian, generated engine only", "[jacobian]") {
  const Model m = load_model(source_path("models/kane_beam.yaml"));
  const MultibodyModel mb = build_multibody(m);
  study::StudyOptions opt;
  const auto count_dq = [&](Engine e) {
    opt.engine = e;
    int n = 0;
    for (const study::RunSetup& s : study::default_plan(mb, opt, {1e-6, 1e-7}, true))
      if (s.label() == "cvode-bdf-dq") n += s.method == "cvode-bdf" && s.jacobian == "difference";
    return n;
  };
  CHECK(count_dq(Engine::Generic) == 0);
  CHECK(count_dq(Engine::Generated) == 2);
}
