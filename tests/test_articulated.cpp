// The articulated-body recursion (engine/articulated_solve.hpp) against the LDL^T of b: it never
// reads b, so agreement on trees with multi-speed joints, Euler parameters, a prescribed speed and a
// tilted joint frame checks that b is what the tree's inertias assemble to. Both engines' column
// orders, the evaluators' choice of it on a long chain, solve_again() and the condition estimate.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "engine_test_models.hpp"
#include "free_floating_tree/kinematics.hpp"
#include "kanegen/engine/articulated_solve.hpp"
#include "kanegen/engine/evaluator.hpp"
#include "kanegen/engine/generated_evaluator.hpp"
#include "kanegen/model/loader.hpp"

namespace {

using namespace kanegen;

// A free-floating tree with one of its joints' speeds prescribed: free and prescribed columns mixed.
Model floating_tree_with_prescribed_joint() {
  Model m = test::free_floating_tree();
  m.profiles["wave"] = test::sine_profile("wave", 0.4, 2.0);
  m.joints[2].rotation[2] = test::prescribed_dof("wave");  // the wrist: two free rotations and this one
  test::finish(m);
  return m;
}

// A chain with its second joint locked at an angle (a body without speeds, welded to its parent).
Model chain_with_weld() {
  Model m = test::pendulum_chain({{1.0, 0.5, 0.1, 0.0}, {0.3, 0.2, 0.01, 1.0}, {2.0, 0.4, 0.3, 0.4}, {0.5, 0.3, 0.05, 0.8}}, 9.81);
  m.joints[1].rotation[1] = DofSpec{};
  m.joints[1].rotation[1].initial = 0.7;
  test::finish(m);
  return m;
}

void random_state(const MultibodyModel& mb, std::mt19937& rng, Eigen::VectorXd& q, Eigen::VectorXd& y) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  q = mb.q0;
  for (int i = 0; i < mb.nq; ++i) q[i] += u(rng);
  for (const BodyModel& b : mb.bodies)
    if (b.quaternion) q.segment<4>(b.quat_coord).normalize();
  y.resize(mb.ny);
  for (int i = 0; i < mb.ny; ++i) y[i] = 2.0 * u(rng);
}

// x solves b x = f to rounding: the residual against 100 n eps (|b| |x| + |f|), the bound of a
// backward-stable solve, and x against the LDL^T's solution to the same relative to cond(b).
void check_solution(const Eigen::MatrixXd& b, const Eigen::VectorXd& f, const Eigen::VectorXd& x) {
  const double n = static_cast<double>(b.rows()), eps = 2.2e-16;
  const double residual = (b * x - f).norm();
  const double bound = 100.0 * n * eps * (b.norm() * x.norm() + f.norm());
  INFO("|b x - f| = " << residual << ", bound " << bound);
  CHECK(residual <= bound);
  const Eigen::LLT<Eigen::MatrixXd> llt(b);
  const Eigen::VectorXd ref = llt.solve(f);
  const double cond = b.norm() * llt.solve(Eigen::MatrixXd::Identity(b.rows(), b.cols())).norm();
  INFO("|x - x_llt| = " << (x - ref).norm() << ", cond " << cond);
  CHECK((x - ref).norm() <= 100.0 * n * eps * cond * ref.norm());
}

}  // namespace

TEST_CASE("articulated-body solve: applicable to trees of rigid bodies only", "[articulated]") {
  const Model floating = test::free_floating_tree();  // build_multibody() refers to the model: it is held
  CHECK(detail::ArticulatedSolve::applicable(build_multibody(floating)));
  const Model chain = test::pendulum_chain({{1.0, 0.5, 0.1, 0.0}, {2.0, 0.3, 0.2, 1.0}}, 9.81);
  CHECK(detail::ArticulatedSolve::applicable(build_multibody(chain)));
  const Model flexible = test::flexible_tree(BeamMassModel::Consistent);
  const MultibodyModel mb = build_multibody(flexible);
  CHECK_FALSE(detail::ArticulatedSolve::applicable(mb));
  CHECK_THROWS_AS(detail::ArticulatedSolve(mb, {}, detail::JointColumns::ModelOrder), std::invalid_argument);
}

TEST_CASE("articulated-body solve: the generic engine's trees against the LDL^T of b", "[articulated]") {
  const Model m = GENERATE(as<Model>{}, test::free_floating_tree(), floating_tree_with_prescribed_joint(), chain_with_weld(),
                           test::pendulum_chain({{1.0, 0.5, 0.1, 0.0}, {0.3, 0.2, 0.01, 1.0}, {2.0, 0.4, 0.3, 0.4}}, 9.81));
  const MultibodyModel mb = build_multibody(m);
  INFO(m.name << ", " << mb.ny << " speeds, " << mb.np << " prescribed");
  GenericEvaluator ev(mb);
  CHECK_FALSE(ev.articulated());  // a few speeds: the dense LDL^T is cheaper
  detail::ArticulatedSolve aba(mb, detail::tree_maps(ev.data()), detail::JointColumns::ModelOrder);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q, y;
    random_state(mb, rng, q, y);
    ev.evaluate(0.3 * trial, q, y, EvalOptions{});
    const Eigen::MatrixXd b = ev.view().b;
    const Eigen::VectorXd f = ev.view().f;
    REQUIRE(aba.compute());
    Eigen::VectorXd x(mb.ny);
    REQUIRE(aba.solve(f.data(), x.data()));
    check_solution(b, f, x);
    // The pivots are those of an LDL^T of b: their product is det(b).
    double det = 1.0;
    for (int j = 0; j < mb.ny; ++j) det *= aba.pivot(j);
    CHECK(std::abs(det - b.determinant()) <= 1e-10 * std::abs(b.determinant()));
    // In place (x = f) gives the same.
    Eigen::VectorXd inplace = f;
    REQUIRE(aba.solve(inplace.data(), inplace.data()));
    CHECK((inplace - x).norm() <= 0.0);
  }
}

// Both evaluators, one solving by the recursion and one by its LDL^T, agree: solve(), solve_again(),
// the condition estimate, and solve_holding() (always the LDL^T of the held b) with what follows it.
template <class Ev>
void compare_evaluators(const MultibodyModel& mb, Ev& aba, Ev& ldlt, unsigned seed) {
  REQUIRE(aba.articulated());
  REQUIRE_FALSE(ldlt.articulated());
  std::mt19937 rng(seed);
  const std::vector<int> held{1, mb.ny - 1};
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q, y;
    random_state(mb, rng, q, y);
    aba.evaluate(0.1 * trial, q, y, EvalOptions{});
    ldlt.evaluate(0.1 * trial, q, y, EvalOptions{});
    const Eigen::MatrixXd b = aba.view().b;
    const Eigen::VectorXd f = aba.view().f;
    Eigen::VectorXd x(mb.ny), x_ref(mb.ny), again(mb.ny), again_ref(mb.ny);
    std::string failure;
    REQUIRE(aba.solve(x, failure));
    REQUIRE(ldlt.solve(x_ref, failure));
    check_solution(b, f, x);
    const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(mb.ny, -1.0, 2.0);
    aba.solve_again(rhs, again);
    ldlt.solve_again(rhs, again_ref);
    check_solution(b, rhs, again);
    const double cond = aba.condition_estimate(), cond_ref = ldlt.condition_estimate();
    INFO("condition estimates " << cond << " and " << cond_ref);
    CHECK(std::abs(cond - cond_ref) <= 1e-8 * cond_ref);
    REQUIRE(aba.solve_holding(held, x, failure));
    REQUIRE(ldlt.solve_holding(held, x_ref, failure));
    CHECK((x - x_ref).norm() <= 0.0);  // the same LDL^T of the same held b
    aba.solve_again(rhs, again);
    ldlt.solve_again(rhs, again_ref);
    CHECK((again - again_ref).norm() <= 0.0);
    CHECK(aba.condition_estimate() == ldlt.condition_estimate());
  }
}

TEST_CASE("articulated-body solve: generated kinematics' columns (ascending speeds) against the LDL^T of b", "[articulated][generated]") {
  namespace g = kanegen::generated::free_floating_tree;
  const Model m = load_model(std::string(KANEGEN_TEST_DATA) + "/models/generated/free_floating_tree.yaml");
  const MultibodyModel mb = build_multibody(m);
  using Ev = GeneratedEvaluator<g::GeneratedModel, g::Dynamics>;
  CHECK_FALSE(Ev(mb).articulated());  // 10 speeds: the emitted LDL^T counts fewer operations
  Ev aba(mb, MassSolve::Articulated), ldlt(mb, MassSolve::Ldlt);
  compare_evaluators(mb, aba, ldlt, 11);
}

TEST_CASE("articulated-body solve: the generic evaluator asked for either solve", "[articulated]") {
  const Model m = floating_tree_with_prescribed_joint();  // the engine model refers to its profiles
  const MultibodyModel mb = build_multibody(m);
  GenericEvaluator aba(mb, MassSolve::Articulated), ldlt(mb, MassSolve::Ldlt);
  compare_evaluators(mb, aba, ldlt, 5);
  const Model flexible_model = test::flexible_tree(BeamMassModel::Consistent);
  const MultibodyModel flexible = build_multibody(flexible_model);
  CHECK_THROWS_AS(GenericEvaluator(flexible, MassSolve::Articulated), std::invalid_argument);
  CHECK_FALSE(GenericEvaluator(flexible).articulated());
}

TEST_CASE("articulated-body solve: chosen by the generic evaluator on a long chain, with its diagnoses", "[articulated]") {
  std::vector<test::LinkSpec> links;
  for (int i = 0; i < 40; ++i) links.push_back({1.0 + 0.01 * i, 0.5, 0.08, i == 0 ? 0.0 : 1.0});
  const Model m = test::pendulum_chain(links, 9.81);
  const MultibodyModel mb = build_multibody(m);
  // The rule: fewer operations than the dense LDL^T (40 links: 31,120 against 49,067).
  REQUIRE(detail::ArticulatedSolve::operations(mb) < detail::DenseLdlt::operations(mb.ny));
  GenericEvaluator ev(mb);
  REQUIRE(ev.articulated());
  std::mt19937 rng(3);
  Eigen::VectorXd q, y;
  random_state(mb, rng, q, y);
  ev.evaluate(0.0, q, y, EvalOptions{});
  const Eigen::MatrixXd b = ev.view().b;
  const Eigen::VectorXd f = ev.view().f;
  Eigen::VectorXd ydot(mb.ny), again(mb.ny);
  std::string failure;
  REQUIRE(ev.solve(ydot, failure));
  check_solution(b, f, ydot);
  ev.solve_again(f, again);
  CHECK((again - ydot).norm() <= 0.0);
  // Hager's estimate on the recursion's solves: a lower bound of cond_1(b), and the estimate the
  // same iteration makes on the dense LDL^T of b (the solves differ by rounding only).
  const Eigen::MatrixXd inv = b.inverse();
  const double cond1 = b.cwiseAbs().colwise().sum().maxCoeff() * inv.cwiseAbs().colwise().sum().maxCoeff();
  const double est = ev.condition_estimate();
  detail::DenseLdlt ldlt(mb.ny);
  REQUIRE(ldlt.compute(b));
  detail::ConditionEstimator estimator(mb.ny);
  const double est_ldlt = estimator.estimate(ldlt, b);
  INFO("estimate " << est << ", on the LDL^T " << est_ldlt << ", cond_1 " << cond1);
  CHECK(est <= cond1 * (1.0 + 1e-8));
  CHECK(std::abs(est - est_ldlt) <= 1e-8 * est_ldlt);
  // The other methods leave the composite inputs unwritten: the LDL^T of b solves instead.
  EvalOptions sums;
  sums.method = KaneMethod::ElementSums;
  random_state(mb, rng, q, y);
  ev.evaluate(0.0, q, y, sums);
  REQUIRE(ev.solve(ydot, failure));
  check_solution(ev.view().b, ev.view().f, ydot);
  // A massless link makes b singular: the pivots say so, as the LDL^T's would.
  links.back() = {0.0, 0.5, 0.0, 1.0};
  const Model singular = test::pendulum_chain(links, 9.81);
  const MultibodyModel mbs = build_multibody(singular);
  GenericEvaluator evs(mbs);
  evs.evaluate(0.0, q, y, EvalOptions{});
  CHECK_FALSE(evs.solve(ydot, failure));
  INFO(failure);
  CHECK(!failure.empty());
}
