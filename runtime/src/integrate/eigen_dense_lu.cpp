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
  explicit EigenDenseLu(long n) : n(n), lu(n) {}
  long n;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;  // sized once: compute() on an n x n matrix reuses its storage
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
  Eigen::Map<Eigen::VectorXd> x_map(N_VGetArrayPointer(x), c.n);
  x_map = c.lu.solve(Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(b), c.n));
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
