// SUNLinearSolver by Eigen's PartialPivLU (eigen_dense_lu.hpp).
#include "eigen_dense_lu.hpp"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <new>

#include <Eigen/LU>

namespace kanegen::integrate_detail {

namespace {

struct EigenDenseLu {
  explicit EigenDenseLu(long n) : n(n), lu(n), work(n) {}
  long n;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;  // sized once: compute() on an n x n matrix reuses its storage
  Eigen::VectorXd work;                     // a copy of b when x is b
  sunindextype last_flag = 0;
};

EigenDenseLu& content(SUNLinearSolver S) { return *static_cast<EigenDenseLu*>(S->content); }

SUNLinearSolver_Type get_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID get_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver S) {
  content(S).last_flag = 0;
  return SUNLS_SUCCESS;
}

int setup(SUNLinearSolver S, SUNMatrix A) {
  EigenDenseLu& c = content(S);
  if (SM_ROWS_D(A) != c.n || SM_COLUMNS_D(A) != c.n) {
    c.last_flag = SUNLS_ILL_INPUT;
    return SUNLS_ILL_INPUT;
  }
  c.lu.compute(Eigen::Map<const Eigen::MatrixXd>(SM_DATA_D(A), c.n, c.n));
  // Partial pivoting leaves a zero (or non-finite) pivot only where the column below the diagonal
  // was all zero: the matrix is singular to working precision, and the solve would divide by it.
  const auto pivots = c.lu.matrixLU().diagonal();
  for (long k = 0; k < c.n; ++k) {
    if (pivots[k] == 0.0 || !std::isfinite(pivots[k])) {
      c.last_flag = k + 1;
      return SUNLS_LUFACT_FAIL;
    }
  }
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

int solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  EigenDenseLu& c = content(S);
  // The substitutions by hand on the factors Eigen computed: PartialPivLU::solve() goes through Eigen's blocked
  // triangular solver, whose set-up dominates at our sizes. Under callgrind, per solve of the manipulator's 15
  // quasi-static states: 2,550 instructions with PartialPivLU::solve(), 1,890 with these loops (2,200 with them
  // kept scalar: the vectorised loops' alias checks and tails nearly eat what they save at 1 to 14 iterations).
  const long n = c.n;
  const double* in = N_VGetArrayPointer(b);
  double* out = N_VGetArrayPointer(x);
  if (in == out) {  // SUNDIALS may solve in place
    c.work = Eigen::Map<const Eigen::VectorXd>(in, n);
    in = c.work.data();
  }
  const double* lu = c.lu.matrixLU().data();
  const auto& perm = c.lu.permutationP().indices();  // (P b)[perm[i]] = b[i]
  for (long i = 0; i < n; ++i) out[perm[i]] = in[i];
  for (long j = 0; j < n; ++j) {  // L z = P b, L unit lower; column-oriented: the inner loops run down columns
    const double zj = out[j];
    const double* col = lu + j * n;
    for (long i = j + 1; i < n; ++i) out[i] -= col[i] * zj;
  }
  for (long j = n - 1; j >= 0; --j) {  // U x = z
    const double* col = lu + j * n;
    const double xj = out[j] / col[j];
    out[j] = xj;
    for (long i = 0; i < j; ++i) out[i] -= col[i] * xj;
  }
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

sunindextype last_flag(SUNLinearSolver S) { return content(S).last_flag; }

int space(SUNLinearSolver S, long* lenrw, long* leniw) {
  const long n = content(S).n;
  *lenrw = n * n;
  *leniw = 2 * n;  // the permutation and the transpositions
  return SUNLS_SUCCESS;
}

int free_solver(SUNLinearSolver S) {
  if (!S) return SUNLS_SUCCESS;
  delete static_cast<EigenDenseLu*>(S->content);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_eigen_dense_lu(SUNContext context, long n) {
  SUNLinearSolver S = SUNLinSolNewEmpty(context);
  if (!S) return nullptr;
  try {
    S->content = new EigenDenseLu(n);
  } catch (const std::bad_alloc&) {
    SUNLinSolFreeEmpty(S);
    return nullptr;
  }
  S->ops->gettype = get_type;
  S->ops->getid = get_id;
  S->ops->initialize = initialize;
  S->ops->setup = setup;
  S->ops->solve = solve;
  S->ops->lastflag = last_flag;
  S->ops->space = space;
  S->ops->free = free_solver;
  return S;
}

}  // namespace kanegen::integrate_detail
