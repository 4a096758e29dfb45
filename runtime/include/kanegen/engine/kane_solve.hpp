#pragma once
// Solving the reduced system b y' = f by Cholesky, with the diagnoses both engines give: the
// factorisation is the engine's (Eigen's LLT for the generic engine's run-time sizes; for generated
// code SparseLdlt over b's emitted structural pattern, sparse_ldlt.hpp, or the dense SmallCholesky),
// the checks are the same.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace kanegen::detail {

// Whether n doubles are all finite, by their exponent bits (all ones: infinity or NaN). Integer
// tests of every entry that the compiler vectorises, without a branch per entry: Eigen's
// allFinite() branches per entry and its sum() has a set-up cost that dominates small vectors.
inline bool all_finite(const double* p, Eigen::Index n) {
  constexpr std::uint64_t kExponent = 0x7ff0000000000000ULL;
  std::uint64_t bad = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, p + i, sizeof bits);
    bad |= static_cast<std::uint64_t>((bits & kExponent) == kExponent);
  }
  return bad == 0;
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
  // x = b^-1 f: L z = f, D w = z, L^T x = w.
  template <class F>
  void solve(const F& f, Eigen::Ref<Eigen::VectorXd> out) const {
    Vector x = f;  // a local: stores into `out` could alias L_ for all the compiler knows
    for (int j = 0; j < N; ++j)
      for (int i = j + 1; i < N; ++i) x[i] -= L_(i, j) * x[j];
    for (int i = 0; i < N; ++i) x[i] *= inv_d_[i];
    for (int i = N - 1; i >= 0; --i) {
      double s = x[i];
      for (int k = i + 1; k < N; ++k) s -= L_(k, i) * x[k];
      x[i] = s;
    }
    out = x;
  }

 private:
  Matrix L_ = Matrix::Zero();
  Vector inv_d_ = Vector::Zero();
};

// The same three steps on Eigen's LLT (dynamic sizes: the generic engine).
inline bool factor(Eigen::LLT<Eigen::MatrixXd>& llt, const Eigen::MatrixXd& b) {
  llt.compute(b);
  return llt.info() == Eigen::Success;
}
// (max / min of the Cholesky factor's diagonal)^2: a lower bound of cond_2(b).
inline double factor_condition_bound(const Eigen::LLT<Eigen::MatrixXd>& llt) {
  const auto d = llt.matrixLLT().diagonal();
  const double r = d.maxCoeff() / d.minCoeff();
  return r * r;
}
inline void factor_solve(const Eigen::LLT<Eigen::MatrixXd>& llt, const Eigen::VectorXd& f, Eigen::Ref<Eigen::VectorXd> x) {
  x = f;
  llt.solveInPlace(x);
}
template <int N>
bool factor(SmallCholesky<N>& c, const Eigen::Matrix<double, N, N>& b) {
  return c.compute(b);
}
template <int N>
double factor_condition_bound(const SmallCholesky<N>& c) {
  const Eigen::Matrix<double, N, 1> d = c.pivots();  // the squares of the Cholesky diagonal: no roots needed
  return d.maxCoeff() / d.minCoeff();
}
template <int N, class F>
void factor_solve(const SmallCholesky<N>& c, const F& f, Eigen::Ref<Eigen::VectorXd> x) {
  c.solve(f, x);
}

// Whether the entries of b that the factorisation reads are finite (all of them, unless the
// factorisation knows b's structural zeros: sparse_ldlt.hpp).
template <class Factor, class BMatrix>
bool factor_input_finite(const Factor&, const BMatrix& b) {
  return b.allFinite();
}

// Factorises b and solves for ydot. False, with `failure` set (the only allocation), if b or f is
// not finite, b is not positive definite, or b is singular to working precision.
//
// Finiteness is not tested up front (on a small model that costs as much as the factorisation): a
// NaN or infinity among the entries the factorisation reads reaches a pivot (d_i = a_ii - sum_j
// l_ij^2 d_j) or the pivots' ratio, and one in f reaches ydot, so each failure below is then told
// apart from a genuinely singular b by testing the inputs.
template <class Factor, class BMatrix, class FVector>
bool cholesky_solve(Factor& fac, const BMatrix& b, const FVector& f, Eigen::Ref<Eigen::VectorXd> ydot, std::string& failure) {
  // A finite state can still be out of range (an explicit step past its stability limit): say so
  // rather than report the NaNs it makes in b as a singular matrix.
  const auto out_of_range = [&] {
    if (factor_input_finite(fac, b) && f.allFinite()) return false;
    failure = "non-finite generalized mass matrix b or forces f: the state has grown out of range "
              "(an unstable step or a divergent motion)";
    return true;
  };
  if (!factor(fac, b)) {
    if (!out_of_range())
      failure = "generalized mass matrix b is not positive definite (singular configuration or non-physical inertia)";
    return false;
  }
  // Eigen's rcond() estimate allocates, so the hot path uses the ratio of the Cholesky factor's
  // diagonal: its square is a lower bound of cond_2(b) and exposes a b singular to working precision.
  const double bound = factor_condition_bound(fac);
  if (!(bound < 1e15)) {
    if (!out_of_range()) {
      std::ostringstream s;
      s << "generalized mass matrix b is singular to working precision (condition number at least " << bound << ")";
      failure = s.str();
    }
    return false;
  }
  factor_solve(fac, f, ydot);
  if (!all_finite(ydot.data(), ydot.size()) && out_of_range()) return false;
  return true;
}

}  // namespace kanegen::detail
