// The sparse LDL^T of generated code (kanegen/engine/sparse_ldlt.hpp): its elimination plan (no
// fill for the patterns of trees and beam mode families), its solutions against Eigen's dense LLT
// on random SPD matrices with a given pattern and on the bundled models' b, its diagnoses.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "double_pendulum/kinematics.hpp"
#include "engine_test_models.hpp"
#include "flexible_tree/kinematics.hpp"
#include "free_floating_tree/kinematics.hpp"
#include "kane_beam/kinematics.hpp"
#include "kanegen/engine/dense_ldlt.hpp"
#include "kanegen/engine/emitted_ldlt.hpp"
#include "kanegen/engine/evaluator.hpp"
#include "kanegen/engine/kane_solve.hpp"
#include "kanegen/engine/sparse_ldlt.hpp"
#include "kanegen/model/loader.hpp"
#include "space_manipulator/kinematics.hpp"
#include "two_segment_beam/kinematics.hpp"

namespace {

using namespace kanegen;
using detail::SparsityPattern;

template <int N>
constexpr SparsityPattern<N> tree_pattern(const std::array<int, N>& parent) {
  // b_ij can be non-zero iff i and j lie on one root-to-leaf path (one is the other's ancestor).
  SparsityPattern<N> p{};
  for (int i = 0; i < N; ++i)
    for (int a = i; a >= 0; a = parent[a]) p[i][a] = p[a][i] = true;
  return p;
}

template <int N>
constexpr SparsityPattern<N> block_pattern(const std::array<int, N>& block) {
  SparsityPattern<N> p{};
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) p[i][j] = block[i] == block[j];
  return p;
}

template <int N>
constexpr SparsityPattern<N> cycle_pattern() {
  SparsityPattern<N> p{};
  for (int i = 0; i < N; ++i) {
    p[i][i] = true;
    p[i][(i + 1) % N] = p[(i + 1) % N][i] = true;
  }
  return p;
}

struct Patterns {
  // A branched tree in paper order (parents before children): root 0, branches at 1 and 4.
  static constexpr SparsityPattern<9> kTree = tree_pattern<9>({-1, 0, 1, 2, 1, 4, 5, 4, 0});
  // Mode families of a beam (hub speed first) that only the hub couples: an arrow whose hub is
  // eliminated first by the natural order, filling everything.
  static constexpr SparsityPattern<7> kArrow = [] {
    SparsityPattern<7> p = block_pattern<7>({0, 1, 1, 2, 2, 2, 3});
    for (int i = 0; i < 7; ++i) p[0][i] = p[i][0] = true;
    return p;
  }();
  static constexpr SparsityPattern<8> kBlocks = block_pattern<8>({0, 0, 1, 1, 1, 2, 2, 2});
  static constexpr SparsityPattern<6> kCycle = cycle_pattern<6>();
  static constexpr SparsityPattern<5> kDense = block_pattern<5>({0, 0, 0, 0, 0});
  static constexpr SparsityPattern<4> kDiagonal = block_pattern<4>({0, 1, 2, 3});
};

template <int N>
int pattern_edges(const SparsityPattern<N>& p) {
  int n = 0;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < i; ++j) n += p[i][j] || p[j][i];
  return n;
}

template <int N>
void check_plan(const detail::EliminationPlan<N>& plan, const SparsityPattern<N>& p, int fill) {
  std::array<int, N> order = plan.order;
  std::sort(order.begin(), order.end());
  for (int k = 0; k < N; ++k) CHECK(order[k] == k);  // a permutation
  CHECK(plan.fill == fill);
  CHECK(plan.nnz == pattern_edges<N>(p) + fill);
  // L holds at least b's pattern, permuted.
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < i; ++j)
      if (p[plan.order[i]][plan.order[j]]) CHECK(plan.L[i][j]);
}

TEST_CASE("sparse LDL^T plan: no fill for trees, mode-family blocks and arrows; the minimum for a cycle", "[sparse]") {
  static_assert(detail::plan_elimination<9>(Patterns::kTree).fill == 0, "a tree's pattern is chordal");
  check_plan<9>(detail::plan_elimination<9>(Patterns::kTree), Patterns::kTree, 0);
  check_plan<7>(detail::plan_elimination<7>(Patterns::kArrow), Patterns::kArrow, 0);
  check_plan<8>(detail::plan_elimination<8>(Patterns::kBlocks), Patterns::kBlocks, 0);
  check_plan<5>(detail::plan_elimination<5>(Patterns::kDense), Patterns::kDense, 0);
  check_plan<4>(detail::plan_elimination<4>(Patterns::kDiagonal), Patterns::kDiagonal, 0);
  // A cycle of n is not chordal: any elimination fills, at least n - 3 entries (a triangulation).
  check_plan<6>(detail::plan_elimination<6>(Patterns::kCycle), Patterns::kCycle, 3);
  // The arrow's hub goes last: eliminating it first would fill the whole matrix.
  CHECK(detail::plan_elimination<7>(Patterns::kArrow).order[6] == 0);
}

// A random SPD matrix with exactly pattern p (diagonally dominant, then scaled symmetrically by
// factors spread over `decades` so that the condition number is large), entries outside p NaN: a
// factorisation that reads them gives NaN.
template <int N>
Eigen::Matrix<double, N, N> random_spd(const SparsityPattern<N>& p, std::mt19937& rng, double decades) {
  std::uniform_real_distribution<double> U(-1, 1);
  Eigen::Matrix<double, N, N> a = Eigen::Matrix<double, N, N>::Zero();
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < i; ++j)
      if (p[i][j]) a(i, j) = a(j, i) = U(rng);
  for (int i = 0; i < N; ++i) a(i, i) = a.row(i).cwiseAbs().sum() + 0.1 + std::abs(U(rng));
  Eigen::Matrix<double, N, 1> s;
  for (int i = 0; i < N; ++i) s[i] = std::pow(10.0, decades * U(rng));
  a = s.asDiagonal() * a * s.asDiagonal();
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j)
      if (i != j && !p[i][j]) a(i, j) = std::numeric_limits<double>::quiet_NaN();
  return a;
}

// Both solutions are backward stable: each has a relative error of at most about (3N + 1) eps
// cond_2(b) (Higham, Accuracy and Stability, Thm 10.4, normwise), so they differ by at most twice that.
template <class M>
double solve_tolerance(const M& b) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(b).eigenvalues();
  const double cond = ev.maxCoeff() / ev.minCoeff();
  return 2.0 * (3.0 * b.rows() + 1.0) * std::numeric_limits<double>::epsilon() * cond;
}

template <int N, const SparsityPattern<N>& P>
void check_random_solves(double decades) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1, 1);
  detail::SparseLdlt<N, P> ldlt;
  for (int trial = 0; trial < 25; ++trial) {
    const Eigen::Matrix<double, N, N> b = random_spd<N>(P, rng, decades);
    Eigen::Matrix<double, N, N> dense = b;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j)
        if (std::isnan(dense(i, j))) dense(i, j) = 0.0;
    Eigen::Matrix<double, N, 1> f;
    for (int i = 0; i < N; ++i) f[i] = U(rng);
    REQUIRE(ldlt.compute(b));
    Eigen::VectorXd x(N);
    ldlt.solve(f, x);
    const Eigen::VectorXd ref = Eigen::LLT<Eigen::MatrixXd>(dense).solve(Eigen::VectorXd(f));
    INFO("N " << N << " trial " << trial);
    CHECK((x - ref).norm() <= solve_tolerance(dense) * ref.norm());
    // The factor's diagonal is that of a Cholesky factor of b permuted: its squares' product is det(b).
    const double log_det = 2.0 * ldlt.diagonal().array().log().sum();
    const double ref_log_det = 2.0 * Eigen::LLT<Eigen::MatrixXd>(dense).matrixLLT().diagonal().array().log().sum();
    CHECK(std::abs(log_det - ref_log_det) <= 1e-10 * (1.0 + std::abs(ref_log_det)));
  }
}

TEST_CASE("sparse LDL^T: random SPD matrices with a given pattern against Eigen's LLT, never reading outside it", "[sparse]") {
  for (double decades : {0.0, 2.0, 4.0}) {
    check_random_solves<9, Patterns::kTree>(decades);
    check_random_solves<7, Patterns::kArrow>(decades);
    check_random_solves<8, Patterns::kBlocks>(decades);
    check_random_solves<6, Patterns::kCycle>(decades);
    check_random_solves<5, Patterns::kDense>(decades);
    check_random_solves<4, Patterns::kDiagonal>(decades);
  }
}

// The generated code's kernel above the straight-line limit (emitted_ldlt.hpp): loops over the dense
// lower triangle in a given elimination order, against Eigen's LLT; the same tolerance. And the same
// kernel at run-time size, the generic engine's (dense_ldlt.hpp's DenseLdlt).
template <int N>
void check_dense_kernel(double decades) {
  std::mt19937 rng(11);
  std::array<int, N> order{};
  for (int i = 0; i < N; ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  std::array<double, N + N * N> a{};
  std::array<double, N> inv_d{}, x{};
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix<double, N, N> b = random_spd<N>(block_pattern<N>(std::array<int, N>{}), rng, decades);
    const Eigen::Matrix<double, N, 1> f = Eigen::Matrix<double, N, 1>::Random();
    detail::dense_ldlt_factor<N>(b.data(), order.data(), a.data(), inv_d.data());
    CHECK(detail::dense_finite_probe<N>(b.data()) == 0.0);
    for (int k = 0; k < N; ++k) x[k] = f[order[k]];
    detail::dense_ldlt_solve<N>(a.data(), inv_d.data(), x.data());
    Eigen::Matrix<double, N, 1> y;
    for (int k = 0; k < N; ++k) y[order[k]] = x[k];
    const Eigen::MatrixXd dense = b;
    const Eigen::VectorXd ref = Eigen::LLT<Eigen::MatrixXd>(dense).solve(Eigen::VectorXd(f));
    INFO("N " << N << " decades " << decades << " trial " << trial);
    CHECK((Eigen::VectorXd(y) - ref).norm() <= solve_tolerance(dense) * ref.norm());
    // The generic engine's run-time-size kernel, in the natural order.
    detail::DenseLdlt generic(N);
    REQUIRE(generic.compute(dense));
    Eigen::VectorXd z(N);
    REQUIRE(detail::factor_solve(generic, Eigen::VectorXd(f), z));
    CHECK((z - ref).norm() <= solve_tolerance(dense) * ref.norm());
  }
  Eigen::Matrix<double, N, N> b = random_spd<N>(block_pattern<N>(std::array<int, N>{}), rng, 0.0);
  b(N - 1, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK(std::isnan(detail::dense_finite_probe<N>(b.data())));
}

TEST_CASE("dense LDL^T kernel of large generated patterns: random SPD matrices against Eigen's LLT", "[sparse]") {
  for (double decades : {0.0, 2.0, 4.0}) {
    check_dense_kernel<5>(decades);
    check_dense_kernel<33>(decades);
  }
}

// cond_1(b) = |b|_1 |b^-1|_1 estimated on each factorisation (detail::ConditionEstimator) against the
// explicit inverse: every candidate of Hager's method is |b^-1 v|_1 / |v|_1 for some v, so the
// estimate is a lower bound up to the inverse's rounding (relative, about N eps cond_1; 10 times
// that allowed); it is exact for a diagonal b (the column of the smallest pivot is found in one
// step); on random matrices it is rarely off by more than 3 (Higham, ACM TOMS 14, 1988, table 6.1):
// 10 is allowed.
template <int N, const SparsityPattern<N>& P>
void check_condition_estimates(double decades, bool diagonal = false) {
  std::mt19937 rng(5);
  detail::SparseLdlt<N, P> ldlt;
  detail::SmallCholesky<N> small;
  Eigen::LLT<Eigen::MatrixXd> llt(N);
  detail::DenseLdlt generic(N);
  detail::ConditionEstimator estimator(N);
  for (int trial = 0; trial < 25; ++trial) {
    Eigen::Matrix<double, N, N> b = random_spd<N>(P, rng, decades);
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j)
        if (std::isnan(b(i, j))) b(i, j) = 0.0;
    const Eigen::MatrixXd dense = b;
    const double exact =
        dense.cwiseAbs().colwise().sum().maxCoeff() * dense.inverse().cwiseAbs().colwise().sum().maxCoeff();
    REQUIRE(ldlt.compute(b));
    REQUIRE(small.compute(b));
    llt.compute(dense);
    REQUIRE(generic.compute(dense));
    INFO("N " << N << " decades " << decades << " trial " << trial << " cond_1 " << exact);
    for (const double e : {estimator.estimate(ldlt, b), estimator.estimate(small, b), estimator.estimate(llt, dense),
                           estimator.estimate(generic, dense)}) {
      CHECK(e <= exact * (1.0 + 10.0 * N * std::numeric_limits<double>::epsilon() * exact));
      if (diagonal)
        CHECK(e >= exact * (1.0 - 1e-12));
      else
        CHECK(e >= exact / 10.0);
    }
  }
}

TEST_CASE("condition estimate on the factorisation: a lower bound of cond_1(b), exact for a diagonal b", "[sparse]") {
  for (double decades : {0.0, 1.0, 2.0}) {
    check_condition_estimates<9, Patterns::kTree>(decades);
    check_condition_estimates<7, Patterns::kArrow>(decades);
    check_condition_estimates<6, Patterns::kCycle>(decades);
    check_condition_estimates<5, Patterns::kDense>(decades);
    check_condition_estimates<4, Patterns::kDiagonal>(decades, true);
  }
}

// The finiteness test of every solve and every integrator callback (kanegen/numeric/finite.hpp): a
// bit trick on the exponent, so each kind of non-finite value at each position, and the finite values
// next to them (the largest, the smallest subnormal, -0), against std::isfinite.
TEST_CASE("all_finite: every position, every non-finite value and the extreme finite ones", "[sparse]") {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> values{inf, -inf, std::numeric_limits<double>::quiet_NaN(),
                                   -std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::signaling_NaN(),
                                   std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
                                   std::numeric_limits<double>::denorm_min(), -0.0, 0.0, 1.0};
  for (int n : {1, 2, 3, 15, 16, 17}) {
    std::vector<double> x(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) x[static_cast<size_t>(i)] = 0.25 * i - 1.0;
    CHECK(detail::all_finite(x.data(), n));
    for (int k = 0; k < n; ++k)
      for (double v : values) {
        std::vector<double> w = x;
        w[static_cast<size_t>(k)] = v;
        INFO("n = " << n << ", entry " << k << " = " << v);
        CHECK(detail::all_finite(w.data(), n) == std::isfinite(v));
      }
  }
  CHECK(detail::all_finite(nullptr, 0));
}

TEST_CASE("sparse LDL^T: the diagnoses of the dense solve", "[sparse]") {
  using Dense = detail::SmallCholesky<7>;
  using Sparse = detail::SparseLdlt<7, Patterns::kArrow>;
  std::mt19937 rng(3);
  Eigen::Matrix<double, 7, 7> b = random_spd<7>(Patterns::kArrow, rng, 0.0);
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j)
      if (std::isnan(b(i, j))) b(i, j) = 0.0;
  const Eigen::Matrix<double, 7, 1> f = Eigen::Matrix<double, 7, 1>::Ones();
  auto failure_of = [&](const Eigen::Matrix<double, 7, 7>& m, const Eigen::Matrix<double, 7, 1>& rhs) {
    Dense dense;
    Sparse sparse;
    detail::DenseLdlt generic(7);
    Eigen::VectorXd x(7);
    std::string dense_failure, sparse_failure, generic_failure;
    const bool dense_ok = detail::cholesky_solve(dense, m, rhs, x, dense_failure);
    const bool sparse_ok = detail::cholesky_solve(sparse, m, rhs, x, sparse_failure);
    const Eigen::MatrixXd m_dynamic = m;
    const Eigen::VectorXd rhs_dynamic = rhs;
    const bool generic_ok = detail::cholesky_solve(generic, m_dynamic, rhs_dynamic, x, generic_failure);
    CHECK(dense_ok == sparse_ok);
    CHECK(generic_ok == sparse_ok);
    CHECK(generic_failure.substr(0, 12) == sparse_failure.substr(0, 12));
    return sparse_failure;
  };
  CHECK(failure_of(b, f).empty());
  Eigen::Matrix<double, 7, 1> f_nan = f;
  f_nan[3] = std::numeric_limits<double>::infinity();
  CHECK_THAT(failure_of(b, f_nan), Catch::Contains("non-finite"));
  Eigen::Matrix<double, 7, 7> b_nan = b;
  b_nan(4, 5) = b_nan(5, 4) = std::numeric_limits<double>::quiet_NaN();  // inside the pattern
  CHECK_THAT(failure_of(b_nan, f), Catch::Contains("non-finite"));
  Eigen::Matrix<double, 7, 7> indefinite = b;
  indefinite(4, 4) = -1.0;
  CHECK_THAT(failure_of(indefinite, f), Catch::Contains("not positive definite"));
  // One family's speeds scaled by 1e-9 (a congruence: still positive definite), cond ~ 1e18.
  Eigen::Matrix<double, 7, 1> s = Eigen::Matrix<double, 7, 1>::Ones();
  s.segment<2>(1).setConstant(1e-9);
  const Eigen::Matrix<double, 7, 7> near_singular = s.asDiagonal() * b * s.asDiagonal();
  CHECK_THAT(failure_of(near_singular, f), Catch::Contains("singular to working precision"));
}

// Every entry of b outside the emitted pattern is zero at random states, and the generated
// evaluator's solve (over the pattern) agrees with Eigen's dense LLT of the same b.
template <class GeneratedModel>
void check_model(const std::string& path) {
  const Model m = load_model(path);
  const MultibodyModel mb = build_multibody(m);
  constexpr auto& pattern = GeneratedModel::kMassPattern;
  constexpr int ny = static_cast<int>(pattern.size());
  REQUIRE(mb.ny == ny);
  // Trees and mode families: the order found has no fill; the generator's plan (ldlt.py, what the
  // generated evaluator runs) is this one.
  CHECK(detail::plan_elimination<ny>(pattern).fill == 0);
  CHECK(GeneratedModel::MassLdltKernel::kOrder == detail::plan_elimination<ny>(pattern).order);
  const std::unique_ptr<Evaluator> ev = make_evaluator(mb, Engine::Generated);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = test::random_coordinates(mb, rng);
    Eigen::VectorXd y(mb.ny);
    for (int i = 0; i < mb.ny; ++i) y[i] = 2.0 * U(rng);
    ev->evaluate(0.5 + trial, q, y, EvalOptions{});
    const EvaluationView& v = ev->view();
    INFO(m.name << " trial " << trial);
    for (int i = 0; i < ny; ++i)
      for (int j = 0; j < ny; ++j)
        if (!pattern[i][j]) CHECK(v.b(i, j) == 0.0);
    Eigen::VectorXd x(ny);
    std::string failure;
    REQUIRE(ev->solve(x, failure));
    const Eigen::VectorXd ref = Eigen::LLT<Eigen::MatrixXd>(v.b).solve(Eigen::VectorXd(v.f));
    CHECK((x - ref).norm() <= solve_tolerance(Eigen::MatrixXd(v.b)) * ref.norm());
  }
}

TEST_CASE("sparse LDL^T on the bundled models' b: zero outside the emitted pattern, the dense solution", "[sparse][generated]") {
  const std::string models = std::string(KANEGEN_SOURCE_DIR) + "/models/";
  const std::string data = std::string(KANEGEN_TEST_DATA) + "/models/generated/";
  check_model<generated::double_pendulum::GeneratedModel>(models + "double_pendulum.yaml");
  check_model<generated::kane_beam::GeneratedModel>(models + "kane_beam.yaml");
  check_model<generated::two_segment_beam::GeneratedModel>(models + "two_segment_beam.yaml");
  check_model<generated::space_manipulator::GeneratedModel>(models + "space_manipulator.yaml");
  check_model<generated::flexible_tree::GeneratedModel>(data + "flexible_tree.yaml");
  check_model<generated::free_floating_tree::GeneratedModel>(data + "free_floating_tree.yaml");
}

}  // namespace
