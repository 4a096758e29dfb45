#pragma once
// Solving the reduced system b y' = f by Cholesky, with the diagnoses both engines give: the
// factorisation is the engine's (dense_ldlt.hpp's DenseLdlt for the generic engine's run-time
// sizes; for generated code the generator's straight-line LDL^T over b's structural pattern,
// emitted_ldlt.hpp; SparseLdlt, sparse_ldlt.hpp, the same plan worked out by the C++ compiler;
// or the dense SmallCholesky), the checks are the same.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "kanegen/numeric/finite.hpp"

namespace kanegen::detail {

// Whether the n pivots d_j of an LDL^T are positive (false for a NaN): b positive definite.
inline bool pivots_positive(const double* d, int n) {
  bool positive = true;
  for (int j = 0; j < n; ++j) positive = positive && d[j] > 0.0;
  return positive;
}

// Factorisation b = L D L^T (L unit lower triangular) of a fixed-size symmetric positive definite
// matrix, with loops the compiler unrolls and vectorises: for the small systems of generated code,
// Eigen's fixed-size LLT still runs its general kernels with run-time sizes, and a square root per
// column lies on the critical path; here one division per column does. Right-looking: each column's
// update of the trailing columns is a contiguous axpy.
template <int N>
class SmallCholesky {
 public:
  using Matrix = Eigen::Matrix<double, N, N>;
  using Vector = Eigen::Matrix<double, N, 1>;
  // False if b is not positive definite (a pivot is not positive).
  bool compute(const Matrix& b) {
    Matrix L = b;  // the lower triangle becomes L (strictly below the diagonal) and D (on it)
    Vector inv_d;
    for (int j = 0; j < N; ++j) {
      const double d = L(j, j);
      if (!(d > 0.0)) return false;
      inv_d[j] = 1.0 / d;
      for (int k = j + 1; k < N; ++k) {
        const double c = L(k, j) * inv_d[j];  // l_kj
        for (int i = k; i < N; ++i) L(i, k) -= L(i, j) * c;
      }
      for (int i = j + 1; i < N; ++i) L(i, j) *= inv_d[j];
    }
    L_ = L;
    inv_d_ = inv_d;
    return true;
  }
  // The diagonal of the Cholesky factor L D^(1/2): sqrt of the pivots.
  Vector diagonal() const { return L_.diagonal().cwiseSqrt(); }
  Vector pivots() const { return L_.diagonal(); }
  // x = b^-1 f: L z = f, D w = z, L^T x = w; false if x is not finite.
  template <class F>
  bool solve(const F& f, Eigen::Ref<Eigen::VectorXd> out) const {
    Vector x = f;  // a local: stores into `out` could alias L_ for all the compiler knows
    for (int j = 0; j < N; ++j)
      for (int i = j + 1; i < N; ++i) x[i] -= L_(i, j) * x[j];
    for (int i = 0; i < N; ++i) x[i] *= inv_d_[i];
    for (int i = N - 1; i >= 0; --i) {
      double s = x[i];
      for (int k = i + 1; k < N; ++k) s -= L_(k, i) * x[k];
      x[i] = s;
    }
    const bool finite = all_finite(x.data(), N);
    out = x;
    return finite;
  }

 private:
  Matrix L_ = Matrix::Zero();
  Vector inv_d_ = Vector::Zero();
};

// The same three steps on Eigen's LLT (dynamic sizes): the tests' reference.
inline bool factor(Eigen::LLT<Eigen::MatrixXd>& llt, const Eigen::MatrixXd& b) {
  llt.compute(b);
  return llt.info() == Eigen::Success;
}
// The smallest and largest square of the Cholesky factor's diagonal (the pivots of L D L^T): their
// ratio is a lower bound of cond_2(b).
struct PivotRange {
  double lo, hi;
};
// The range of the n pivots of an LDL^T (c.pivot(j): the squares of the Cholesky diagonal, so no
// roots are needed); {1, 1} for n = 0.
template <class Factor>
PivotRange ldlt_pivot_range(const Factor& c, int n) {
  if (n == 0) return {1.0, 1.0};
  double lo = c.pivot(0), hi = lo;
  for (int j = 1; j < n; ++j) {
    lo = std::min(lo, c.pivot(j));
    hi = std::max(hi, c.pivot(j));
  }
  return {lo, hi};
}
inline PivotRange factor_pivot_range(const Eigen::LLT<Eigen::MatrixXd>& llt) {
  const auto d = llt.matrixLLT().diagonal();
  const double lo = d.minCoeff(), hi = d.maxCoeff();
  return {lo * lo, hi * hi};
}
// The solves return false if x is not finite.
inline bool factor_solve(const Eigen::LLT<Eigen::MatrixXd>& llt, const Eigen::VectorXd& f, Eigen::Ref<Eigen::VectorXd> x) {
  x = f;
  llt.solveInPlace(x);
  return all_finite(x.data(), x.size());
}
template <int N>
bool factor(SmallCholesky<N>& c, const Eigen::Matrix<double, N, N>& b) {
  return c.compute(b);
}
template <int N>
PivotRange factor_pivot_range(const SmallCholesky<N>& c) {
  const Eigen::Matrix<double, N, 1> d = c.pivots();  // the squares of the Cholesky diagonal: no roots needed
  return {d.minCoeff(), d.maxCoeff()};
}
template <int N, class F, class X>
bool factor_solve(const SmallCholesky<N>& c, const F& f, X& x) {
  return c.solve(f, x);
}

// Whether the entries of b that the factorisation reads are finite (all of them, unless the
// factorisation knows b's structural zeros: sparse_ldlt.hpp).
template <class Factor, class BMatrix>
bool factor_input_finite(const Factor&, const BMatrix& b) {
  return b.allFinite();
}

// The diagnoses of a failed solve (kane_solve.cpp): kept out of line so that the solve itself stays
// small enough to inline into the evaluators.
std::string out_of_range_text();
std::string not_positive_definite_text();
std::string singular_text(double condition_bound);

// True, with `failure` set, if the entries of b the factorisation reads or f are not finite: a finite
// state can still be out of range (an explicit step past its stability limit), and that is said
// rather than reporting the NaNs it makes in b as a singular matrix. Cold: only failures get here.
template <class Factor, class BMatrix, class FVector>
[[gnu::cold, gnu::noinline]] bool out_of_range(const Factor& fac, const BMatrix& b, const FVector& f,
                                               std::string& failure) {
  if (factor_input_finite(fac, b) && f.allFinite()) return false;
  failure = out_of_range_text();
  return true;
}

// Solves for ydot on the factorisation of b that an earlier cholesky_solve() made and checked: the
// second half of cholesky_solve(), for a b known to be the same (GeneratedModel::kConstantMass).
template <class Factor, class BMatrix, class FVector, class YVector>
bool solve_factored(const Factor& fac, const BMatrix& b, const FVector& f, YVector& ydot, std::string& failure) {
  if (factor_solve(fac, f, ydot)) return true;
  if (!out_of_range(fac, b, f, failure)) failure = "non-finite derivative: y' overflowed from finite b and f";
  return false;
}

// Factorises b and solves for ydot. False, with `failure` set (the only allocation), if b or f is
// not finite, b is not positive definite, b is singular to working precision, or ydot is not finite.
//
// Finiteness is not tested up front (on a small model that costs as much as the factorisation): a
// NaN or infinity among the entries the factorisation reads reaches a pivot (d_i = a_ii - sum_j
// l_ij^2 d_j) or the pivots' ratio, and one in f reaches ydot, so each failure below is then told
// apart from a genuinely singular b by testing the inputs.
//
// ydot is taken by reference down to the final store: a by-value Eigen::Ref copied right after the
// caller built it is a 16-byte load of two 8-byte stores, a store-forwarding stall measured at half
// of the generated evaluator's solve() on the double pendulum.
template <class Factor, class BMatrix, class FVector, class YVector>
bool cholesky_solve(Factor& fac, const BMatrix& b, const FVector& f, YVector& ydot, std::string& failure) {
  if (!factor(fac, b)) {
    if (!out_of_range(fac, b, f, failure)) failure = not_positive_definite_text();
    return false;
  }
  // Eigen's rcond() estimate allocates, so the hot path uses the ratio of the pivots, a lower bound of
  // cond_2(b) that exposes a b singular to working precision. Compared as hi < 1e15 lo: on a small
  // model the division hi / lo, after the pivots' own, was a tenth of the solve.
  const PivotRange pivots = factor_pivot_range(fac);
  if (!(pivots.hi < 1e15 * pivots.lo)) {
    if (!out_of_range(fac, b, f, failure)) failure = singular_text(pivots.hi / pivots.lo);
    return false;
  }
  return solve_factored(fac, b, f, ydot, failure);
}

// b and f with the rows and columns of the speeds `held` cleared to b's diagonal and f zero there, into
// hb and hf (sized as b and f): the system whose solution has the held accelerations zero and the
// others those of b_oo y'_o = f_o (Evaluator::solve_holding()). Keeping the diagonal leaves the
// pivots and the condition estimate in b's own scale. hold_forces() is f's half alone.
// f_added: Evaluator::solve_holding()'s, added to f (its held entries cleared with f's).
template <class FVector, class HVector>
void hold_forces(const FVector& f, const std::vector<int>& held, HVector& hf, const Eigen::VectorXd* f_added = nullptr) {
  hf = f;
  if (f_added)
    for (Eigen::Index i = 0; i < hf.size(); ++i) hf[i] += (*f_added)[i];
  for (const int i : held) hf[i] = 0.0;
}

template <class BMatrix, class FVector, class HMatrix, class HVector>
void hold_speeds(const BMatrix& b, const FVector& f, const std::vector<int>& held, HMatrix& hb, HVector& hf,
                 const Eigen::VectorXd* f_added = nullptr) {
  hb = b;
  for (const int i : held) {
    const double d = b(i, i);
    hb.row(i).setZero();
    hb.col(i).setZero();
    hb(i, i) = d;
  }
  hold_forces(f, held, hf, f_added);
}

// Estimate of cond_1(b) = |b|_1 |b^-1|_1 on the factorisation of the last solve: |b^-1|_1 by Hager's
// method with Higham's refinements (LAPACK's xLACON; what Eigen's rcond() computes), a handful of
// solves and no factorisation. b is symmetric, so the transposed solves are solves. The workspaces
// are sized once: run monitors call it at every output time, where a refactorised copy of b (the
// former way) cost as much as an evaluation and allocated.
class ConditionEstimator {
 public:
  explicit ConditionEstimator(Eigen::Index n = 0) : x_(Eigen::VectorXd::Zero(n)), y_(Eigen::VectorXd::Zero(n)) {}

  template <class Factor, class BMatrix>
  double estimate(const Factor& fac, const BMatrix& b) {
    const Eigen::Index n = x_.size();
    if (n == 0) return 1.0;
    const double norm_b = b.cwiseAbs().colwise().sum().maxCoeff();
    x_.setConstant(1.0 / static_cast<double>(n));
    factor_solve(fac, x_, y_);
    double inv_norm = y_.template lpNorm<1>();
    Eigen::Index j_last = -1;
    for (int it = 0; it < 5 && n > 1; ++it) {
      for (Eigen::Index i = 0; i < n; ++i) x_[i] = y_[i] >= 0.0 ? 1.0 : -1.0;
      factor_solve(fac, x_, y_);  // the gradient of |b^-1 x|_1 at the sign vector
      Eigen::Index j = 0;
      y_.cwiseAbs().maxCoeff(&j);
      if (j == j_last) break;  // the same vertex again: a local maximum
      x_.setZero();
      x_[j] = 1.0;
      factor_solve(fac, x_, y_);  // column j of b^-1
      const double norm_j = y_.template lpNorm<1>();
      if (norm_j <= inv_norm) break;
      inv_norm = norm_j;
      j_last = j;
    }
    // Higham's alternating vector catches the matrices on which the iteration stalls.
    const double last = static_cast<double>(std::max<Eigen::Index>(1, n - 1));
    for (Eigen::Index i = 0; i < n; ++i) x_[i] = (i % 2 == 0 ? 1.0 : -1.0) * (1.0 + static_cast<double>(i) / last);
    factor_solve(fac, x_, y_);
    inv_norm = std::max(inv_norm, 2.0 * y_.template lpNorm<1>() / (3.0 * static_cast<double>(n)));
    return norm_b * inv_norm;
  }

 private:
  Eigen::VectorXd x_, y_;
};

}  // namespace kanegen::detail
