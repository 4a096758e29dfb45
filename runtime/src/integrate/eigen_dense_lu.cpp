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
  // The Schur complement's storage only with a hint (m = n - k, else 0).
  EigenDenseLu(long n, long k, long m)
      : n(n), k(k), lu(n), schur_lu(m), schur(m, m), P(m, k), D(k), rhs_z(m), work(n) {}
  long n;
  long k;  // the hint: the first k rows of the Newton matrix are [I, D, 0] (make_eigen_dense_lu)
  bool blocked = false;  // the last setup found that structure and factored the Schur complement
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;  // sized once: compute() on an n x n matrix reuses its storage
  // Block elimination of the first k states: S = A_zz - A_zq D over the remaining n - k (z), P = A_zq.
  Eigen::PartialPivLU<Eigen::MatrixXd> schur_lu;
  Eigen::MatrixXd schur, P;
  Eigen::VectorXd D;
  Eigen::VectorXd rhs_z;  // r_z - P r_q
  Eigen::VectorXd work;   // a copy of b when x is b
  sunindextype last_flag = 0;
};

EigenDenseLu& content(SUNLinearSolver S) { return *static_cast<EigenDenseLu*>(S->content); }

SUNLinearSolver_Type get_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID get_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver S) {
  content(S).last_flag = 0;
  return SUNLS_SUCCESS;
}

// Rows 0..k-1 of A are e_i + D_i e_{k+i}: for x'_i = x_{k+i}, I - gamma J has exactly that (J's entries there
// are 0 but for the copied state, whose difference quotient is 1 up to rounding, hence D is kept as found).
bool has_copy_rows(const Eigen::Map<const Eigen::MatrixXd>& A, long k) {
  for (long i = 0; i < k; ++i)
    for (long j = 0; j < A.cols(); ++j)
      if (j != k + i && A(i, j) != (j == i ? 1.0 : 0.0)) return false;
  return true;
}

// Zero or non-finite pivots: partial pivoting leaves one only where the column below the diagonal
// was all zero, so the matrix is singular to working precision and the solve would divide by it.
// Returns the first such column (0-based) or -1.
long bad_pivot(const Eigen::PartialPivLU<Eigen::MatrixXd>& lu) {
  const auto pivots = lu.matrixLU().diagonal();
  for (long j = 0; j < pivots.size(); ++j)
    if (pivots[j] == 0.0 || !std::isfinite(pivots[j])) return j;
  return -1;
}

int setup(SUNLinearSolver S, SUNMatrix A) {
  EigenDenseLu& c = content(S);
  if (SM_ROWS_D(A) != c.n || SM_COLUMNS_D(A) != c.n) {
    c.last_flag = SUNLS_ILL_INPUT;
    return SUNLS_ILL_INPUT;
  }
  const Eigen::Map<const Eigen::MatrixXd> a(SM_DATA_D(A), c.n, c.n);
  const long k = c.k, m = c.n - c.k;
  c.blocked = k > 0 && has_copy_rows(a, k);
  long bad = -1;
  if (c.blocked) {
    // dq = r_q - D dy from the first k rows; the rest, with it, is S dz = r_z - P r_q.
    c.D = a.diagonal(k).head(k);
    c.P = a.bottomLeftCorner(m, k);
    c.schur = a.bottomRightCorner(m, m);
    c.schur.leftCols(k) -= c.P * c.D.asDiagonal();
    c.schur_lu.compute(c.schur);
    bad = bad_pivot(c.schur_lu);
    if (bad >= 0) bad += k;
  } else {
    c.lu.compute(a);
    bad = bad_pivot(c.lu);
  }
  if (bad >= 0) {
    c.last_flag = bad + 1;
    return SUNLS_LUFACT_FAIL;
  }
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

// out = A^-1 in from the factors of A = P^-1 L U; in and out must not overlap.
// The substitutions by hand on the factors Eigen computed: PartialPivLU::solve() goes through Eigen's blocked
// triangular solver, whose set-up dominates at our sizes. Under callgrind, per solve of the manipulator's 15
// quasi-static states: 2,550 instructions with PartialPivLU::solve(), 1,890 with these loops (2,200 with them
// kept scalar: the vectorised loops' alias checks and tails nearly eat what they save at 1 to 14 iterations).
void lu_solve(const Eigen::PartialPivLU<Eigen::MatrixXd>& f, const double* in, double* out) {
  const long n = f.rows();
  const double* lu = f.matrixLU().data();
  const auto& perm = f.permutationP().indices();  // (P b)[perm[i]] = b[i]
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
}

int solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  EigenDenseLu& c = content(S);
  const long n = c.n;
  const double* in = N_VGetArrayPointer(b);
  double* out = N_VGetArrayPointer(x);
  if (in == out) {  // SUNDIALS may solve in place
    c.work = Eigen::Map<const Eigen::VectorXd>(in, n);
    in = c.work.data();
  }
  if (!c.blocked) {
    lu_solve(c.lu, in, out);
  } else {
    const long k = c.k, m = n - k;
    double* tz = c.rhs_z.data();
    const double* P = c.P.data();
    for (long i = 0; i < m; ++i) tz[i] = in[k + i];
    for (long j = 0; j < k; ++j) {  // r_z - P r_q, down P's columns
      const double rj = in[j];
      const double* col = P + j * m;
      for (long i = 0; i < m; ++i) tz[i] -= col[i] * rj;
    }
    lu_solve(c.schur_lu, tz, out + k);
    for (long i = 0; i < k; ++i) out[i] = in[i] - c.D[i] * out[k + i];
  }
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

sunindextype last_flag(SUNLinearSolver S) { return content(S).last_flag; }

int space(SUNLinearSolver S, long* lenrw, long* leniw) {
  const EigenDenseLu& c = content(S);
  const long n = c.n, k = c.k, m = k > 0 ? n - k : 0;
  *lenrw = n * n + 2 * m * m + m * k + k + m + n;  // both factorisations, S, P, D, and the two vectors
  *leniw = 2 * (n + m);                            // their permutations and transpositions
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

SUNLinearSolver make_eigen_dense_lu(SUNContext context, long n, long second_order) {
  SUNLinearSolver S = SUNLinSolNewEmpty(context);
  if (!S) return nullptr;
  try {
    const long k = second_order > 0 && 2 * second_order <= n ? second_order : 0;
    S->content = new EigenDenseLu(n, k, k > 0 ? n - k : 0);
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
