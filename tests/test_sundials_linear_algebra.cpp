// The Eigen-backed linear algebra under CVODE and ARKODE (runtime/src/integrate/eigen_dense_lu.hpp,
// serial_vector_ops.hpp): the dense LU solver against the matrix it factors, its diagnosis of a
// singular Newton matrix, and the replaced vector operations against plain loops, called through
// SUNDIALS' generic entry points on a clone (the integrators' work vectors are clones).
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "integrate/eigen_dense_lu.hpp"
#include "integrate/serial_vector_ops.hpp"

namespace {

using kanegen::integrate_detail::make_eigen_dense_lu;
using kanegen::integrate_detail::use_eigen_vector_ops;
constexpr double eps = std::numeric_limits<double>::epsilon();

struct Context {
  Context() { REQUIRE(SUNContext_Create(nullptr, &ctx) == 0); }
  ~Context() { SUNContext_Free(&ctx); }
  SUNContext ctx = nullptr;
};

Eigen::Map<Eigen::VectorXd> map(N_Vector v) { return {NV_DATA_S(v), NV_LENGTH_S(v)}; }

}  // namespace

TEST_CASE("Eigen dense LU for SUNDIALS: solves the Newton matrix, and names the zero pivot of a singular one",
          "[integrate][sundials]") {
  Context c;
  const long n = 23;  // above Eigen's unblocked size (16), so the blocked factorisation runs
  SUNMatrix A = SUNDenseMatrix(n, n, c.ctx);
  N_Vector x = N_VNew_Serial(n, c.ctx), b = N_VNew_Serial(n, c.ctx);
  SUNLinearSolver S = make_eigen_dense_lu(c.ctx, n);
  REQUIRE(S != nullptr);
  CHECK(SUNLinSolGetType(S) == SUNLINEARSOLVER_DIRECT);
  REQUIRE(SUNLinSolInitialize(S) == SUNLS_SUCCESS);

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Map<Eigen::MatrixXd> a(SM_DATA_D(A), n, n);
  // I - gamma J with a J of mixed scales: pivoting is needed (small diagonal entries).
  for (long j = 0; j < n; ++j)
    for (long i = 0; i < n; ++i) a(i, j) = (i == j ? 1e-3 : 0.0) + 10.0 * u(rng);
  const Eigen::MatrixXd a_copy = a;
  for (long i = 0; i < n; ++i) map(b)[i] = u(rng);

  REQUIRE(SUNLinSolSetup(S, A) == SUNLS_SUCCESS);
  REQUIRE(SUNLinSolSolve(S, A, x, b, 0.0) == SUNLS_SUCCESS);
  // Backward stable: residual within a modest multiple of n eps |A| |x|.
  const double residual = (a_copy * map(x) - map(b)).norm();
  const double scale = a_copy.norm() * map(x).norm();
  INFO("residual " << residual << ", scale " << scale);
  CHECK(residual <= 10.0 * n * eps * scale);
  CHECK(a == a_copy);  // the solver factors a copy: SUNDIALS keeps A for the next setup
  // In place (x and b one vector): the same operations on the same numbers, so the same bits.
  N_Vector inplace = N_VClone(b);
  map(inplace) = map(b);
  REQUIRE(SUNLinSolSolve(S, A, inplace, inplace, 0.0) == SUNLS_SUCCESS);
  CHECK(map(inplace) == map(x));
  N_VDestroy(inplace);

  // A zero column stays zero under row operations: its pivot is exactly 0.
  a.col(5).setZero();
  CHECK(SUNLinSolSetup(S, A) == SUNLS_LUFACT_FAIL);
  CHECK(SUNLinSolLastFlag(S) == 6);  // 1-based, as SUNLinSol_Dense reports it
  a = a_copy;
  CHECK(SUNLinSolSetup(S, A) == SUNLS_SUCCESS);
  CHECK(SUNLinSolLastFlag(S) == 0);

  SUNLinSolFree(S);
  N_VDestroy(x);
  N_VDestroy(b);
  SUNMatDestroy(A);
}

TEST_CASE("Eigen dense LU for SUNDIALS: the Newton matrix of a second-order system by block elimination",
          "[integrate][sundials]") {
  // I - gamma J for x = (q, y, w) with q' = y (k = 7), y' = f(q, y, w), w' = g: stiff and mixed in scale,
  // the first k rows [I, -gamma I (up to rounding, as a difference quotient gives it), 0].
  Context c;
  const long k = 7, n = 2 * k + 3;
  SUNMatrix A = SUNDenseMatrix(n, n, c.ctx);
  N_Vector x = N_VNew_Serial(n, c.ctx), x_whole = N_VNew_Serial(n, c.ctx), b = N_VNew_Serial(n, c.ctx);
  SUNLinearSolver blocked = make_eigen_dense_lu(c.ctx, n, k), whole = make_eigen_dense_lu(c.ctx, n);
  REQUIRE(SUNLinSolInitialize(blocked) == SUNLS_SUCCESS);
  REQUIRE(SUNLinSolInitialize(whole) == SUNLS_SUCCESS);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Map<Eigen::MatrixXd> a(SM_DATA_D(A), n, n);
  const double gamma = 2e-3;
  a.setZero();
  for (long i = 0; i < k; ++i) {
    a(i, i) = 1.0;
    a(i, k + i) = -gamma * (1.0 + 1e-9 * u(rng));
  }
  for (long i = k; i < n; ++i)
    for (long j = 0; j < n; ++j) a(i, j) = (i == j ? 1.0 : 0.0) - gamma * (j < k ? 1e6 : 30.0) * u(rng);
  const Eigen::MatrixXd a_copy = a;
  for (long i = 0; i < n; ++i) map(b)[i] = u(rng);

  const auto residual_ok = [&](N_Vector sol) {
    const double residual = (a_copy * map(sol) - map(b)).norm();
    const double scale = a_copy.norm() * map(sol).norm();
    INFO("residual " << residual << ", scale " << scale);
    return residual <= 10.0 * n * eps * scale;
  };
  REQUIRE(SUNLinSolSetup(whole, A) == SUNLS_SUCCESS);
  REQUIRE(SUNLinSolSolve(whole, A, x_whole, b, 0.0) == SUNLS_SUCCESS);
  SECTION("with the structure: the same solution to rounding, in place too") {
    REQUIRE(SUNLinSolSetup(blocked, A) == SUNLS_SUCCESS);
    CHECK(a == a_copy);
    REQUIRE(SUNLinSolSolve(blocked, A, x, b, 0.0) == SUNLS_SUCCESS);
    CHECK(residual_ok(x));
    CHECK((map(x) - map(x_whole)).norm() <= 100.0 * n * eps * map(x_whole).norm() * a_copy.norm());
    CHECK(map(x) != map(x_whole));  // another elimination, other rounding: the block path ran
    N_Vector inplace = N_VClone(b);
    map(inplace) = map(b);
    REQUIRE(SUNLinSolSolve(blocked, A, inplace, inplace, 0.0) == SUNLS_SUCCESS);
    CHECK(map(inplace) == map(x));
    N_VDestroy(inplace);
  }
  SECTION("without it (a coordinate's rate that is not a copy): the whole LU, the same bits as without the hint") {
    a(2, 0) = -gamma * 0.5;
    REQUIRE(SUNLinSolSetup(blocked, A) == SUNLS_SUCCESS);
    REQUIRE(SUNLinSolSetup(whole, A) == SUNLS_SUCCESS);
    REQUIRE(SUNLinSolSolve(blocked, A, x, b, 0.0) == SUNLS_SUCCESS);
    REQUIRE(SUNLinSolSolve(whole, A, x_whole, b, 0.0) == SUNLS_SUCCESS);
    CHECK(map(x) == map(x_whole));
  }
  SECTION("a singular Schur complement names the column of the Newton matrix") {
    for (long i = k; i < n; ++i) a(i, n - 1) = 0.0;  // w enters no equation: S's last column is zero
    CHECK(SUNLinSolSetup(blocked, A) == SUNLS_LUFACT_FAIL);
    CHECK(SUNLinSolLastFlag(blocked) == n);
  }
  SUNLinSolFree(blocked);
  SUNLinSolFree(whole);
  N_VDestroy(x);
  N_VDestroy(x_whole);
  N_VDestroy(b);
  SUNMatDestroy(A);
}

TEST_CASE("Eigen vector operations for SUNDIALS: equal to plain loops, through a clone, with aliasing",
          "[integrate][sundials]") {
  Context c;
  const long n = 37;  // odd: the vectorised loops' tails run
  N_Vector v = N_VNew_Serial(n, c.ctx);
  use_eigen_vector_ops(v);
  std::vector<N_Vector> X;
  for (int i = 0; i < 8; ++i) X.push_back(N_VClone(v));
  N_Vector z = N_VClone(v), w = N_VClone(v);
  CHECK(z->ops->nvlinearcombination == v->ops->nvlinearcombination);
  CHECK(z->ops->nvlinearsum == v->ops->nvlinearsum);

  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (N_Vector x : X)
    for (long i = 0; i < n; ++i) map(x)[i] = u(rng);
  for (long i = 0; i < n; ++i) map(w)[i] = 0.5 + std::abs(u(rng));

  SECTION("linear sum, scale, const, with z one of the operands") {
    const Eigen::VectorXd x0 = map(X[0]), x1 = map(X[1]);
    N_VLinearSum(0.3, X[0], -1.7, X[1], z);
    for (long i = 0; i < n; ++i) CHECK(map(z)[i] == 0.3 * x0[i] + -1.7 * x1[i]);
    N_VLinearSum(2.0, X[0], 0.5, X[1], X[1]);  // z = y
    for (long i = 0; i < n; ++i) CHECK(map(X[1])[i] == 2.0 * x0[i] + 0.5 * x1[i]);
    N_VScale(-3.0, X[0], X[0]);
    for (long i = 0; i < n; ++i) CHECK(map(X[0])[i] == -3.0 * x0[i]);
    N_VConst(4.25, z);
    CHECK(map(z).minCoeff() == 4.25);
    CHECK(map(z).maxCoeff() == 4.25);
  }
  SECTION("weighted norms") {
    double s = 0.0;
    for (long i = 0; i < n; ++i) s += (map(X[2])[i] * map(w)[i]) * (map(X[2])[i] * map(w)[i]);
    CHECK(std::abs(N_VWSqrSumLocal(X[2], w) - s) <= 4 * n * eps * s);
    CHECK(std::abs(N_VWrmsNorm(X[2], w) - std::sqrt(s / n)) <= 4 * n * eps * std::sqrt(s / n));
  }
  SECTION("linear combinations of 1 to 8 vectors, into z and into X[0]") {
    std::vector<double> coef = {0.7, -1.1, 2.3, 0.25, -0.6, 1.9, -2.4, 0.05};
    for (int nvec = 1; nvec <= 8; ++nvec) {
      for (bool into_first : {false, true}) {
        Eigen::VectorXd expect = Eigen::VectorXd::Zero(n), bound = Eigen::VectorXd::Zero(n);
        for (int k = 0; k < nvec; ++k) {
          expect += coef[k] * map(X[k]);
          bound += (coef[k] * map(X[k])).cwiseAbs();
        }
        const Eigen::VectorXd x0 = map(X[0]);
        N_Vector target = into_first ? X[0] : z;
        REQUIRE(N_VLinearCombination(nvec, coef.data(), X.data(), target) == 0);
        INFO("nvec " << nvec << (into_first ? ", into X[0]" : ", into z"));
        for (long i = 0; i < n; ++i) CHECK(std::abs(map(target)[i] - expect[i]) <= 2 * nvec * eps * bound[i]);
        map(X[0]) = x0;
      }
    }
  }
  for (N_Vector x : X) N_VDestroy(x);
  N_VDestroy(z);
  N_VDestroy(w);
  N_VDestroy(v);
}
