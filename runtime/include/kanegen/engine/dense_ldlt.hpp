#pragma once
// LDL^T of a dense symmetric positive definite b: the generated code's kernel above its straight-line
// limit (emitted_ldlt.hpp, compile-time size) and the generic engine's factorisation (DenseLdlt,
// run-time size). One algorithm for both, written over the size's type: an int, or
// std::integral_constant<int, N>, with which the compiler knows every loop bound.
//
// Loops over the dense lower triangle in elimination order `order`. Storage: the pivots d_j, then L
// column-major N x N (its strictly lower part). Right-looking, in panels of 4 columns: the trailing
// update subtracts the whole panel from each entry at once, so an entry is loaded and stored once
// per panel rather than once per column (the update is bound by those loads and stores: 2x less
// time than column by column at N = 60).
#include <algorithm>
#include <numeric>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "kanegen/engine/kane_solve.hpp"

namespace kanegen::detail {

// w: 4 N doubles of workspace, the panel's columns before scaling (l_ij d_j).
template <class Size>
void dense_ldlt_factor_sized(Size N, const double* b, const int* order, double* out, double* inv_d, double* w) {
  constexpr int P = 4;
  double* L = out + N;
  for (int j = 0; j < N; ++j)
    for (int i = j; i < N; ++i) {
      const int r = std::max(order[i], order[j]), c = std::min(order[i], order[j]);
      L[i + N * j] = b[r + N * c];
    }
  for (int j0 = 0; j0 < N; j0 += P) {
    const int j1 = std::min<int>(j0 + P, N);
    for (int j = j0; j < j1; ++j) {
      out[j] = L[j + N * j];
      inv_d[j] = 1.0 / out[j];
      double* wj = w + N * (j - j0);
      for (int i = j + 1; i < N; ++i) {
        wj[i] = L[i + N * j];
        L[i + N * j] *= inv_d[j];
      }
      for (int c = j + 1; c < j1; ++c) {
        const double wc = wj[c];
        for (int i = c; i < N; ++i) L[i + N * c] -= L[i + N * j] * wc;
      }
    }
    if (j1 - j0 == P) {
      for (int c = j1; c < N; ++c) {
        const double w0 = w[c], w1 = w[N + c], w2 = w[2 * N + c], w3 = w[3 * N + c];
        const double* l0 = L + N * j0;
        const double* l1 = l0 + N;
        const double* l2 = l1 + N;
        const double* l3 = l2 + N;
        double* lc = L + N * c;
        for (int i = c; i < N; ++i) lc[i] -= (l0[i] * w0 + l1[i] * w1) + (l2[i] * w2 + l3[i] * w3);
      }
    } else {
      for (int c = j1; c < N; ++c)
        for (int j = j0; j < j1; ++j) {
          const double wc = w[N * (j - j0) + c];
          for (int i = c; i < N; ++i) L[i + N * c] -= L[i + N * j] * wc;
        }
    }
  }
}
template <class Size>
double dense_finite_probe_sized(Size N, const double* b) {
  double zero = 0.0;
  for (int c = 0; c < N; ++c)
    for (int r = c; r < N; ++r) zero += 0.0 * b[r + N * c];
  return zero;
}
// x := b^-1 x, x in elimination order.
template <class Size>
void dense_ldlt_solve_sized(Size N, const double* a, const double* inv_d, double* x) {
  const double* L = a + N;
  for (int j = 0; j < N; ++j)
    for (int i = j + 1; i < N; ++i) x[i] -= L[i + N * j] * x[j];
  for (int j = 0; j < N; ++j) x[j] *= inv_d[j];
  for (int j = N - 1; j >= 0; --j)
    for (int i = j + 1; i < N; ++i) x[j] -= L[i + N * j] * x[i];
}

// The generic engine's factorisation of b, sized once (nothing allocates after the constructor), in
// the natural order: b is dense in general. Eigen's dynamic LLT, which it replaces, was 35% of the
// generic forward dynamics of a 60-link chain (bench/peers) and twice this kernel's time.
class DenseLdlt {
 public:
  explicit DenseLdlt(int n = 0)
      : n_(n), order_(static_cast<size_t>(n)), a_(static_cast<size_t>(n + n * n)), inv_d_(static_cast<size_t>(n)),
        w_(static_cast<size_t>(4 * n)) {
    std::iota(order_.begin(), order_.end(), 0);
  }
  // False if b is not positive definite (a pivot is not positive, or not a number).
  bool compute(const Eigen::MatrixXd& b) {
    dense_ldlt_factor_sized(n_, b.data(), order_.data(), a_.data(), inv_d_.data(), w_.data());
    return pivots_positive(a_.data(), n_);
  }
  double pivot(int j) const { return a_[static_cast<size_t>(j)]; }
  int size() const { return n_; }
  // Floating-point operations of compute() and one solve (a multiply and an add count 2).
  static long operations(int n) {
    const long m = n;
    return 2 * m * m * m / 3 + 4 * m * m;
  }
  // x := b^-1 x.
  void solve_in_place(double* x) const { dense_ldlt_solve_sized(n_, a_.data(), inv_d_.data(), x); }

 private:
  int n_;
  std::vector<int> order_;
  std::vector<double> a_, inv_d_;
  std::vector<double> w_;  // the factorisation's panel workspace
};

inline bool factor(DenseLdlt& c, const Eigen::MatrixXd& b) { return c.compute(b); }
inline PivotRange factor_pivot_range(const DenseLdlt& c) { return ldlt_pivot_range(c, c.size()); }
template <class F, class X>
bool factor_solve(const DenseLdlt& c, const F& f, X& x) {
  x = f;
  c.solve_in_place(x.data());
  return all_finite(x.data(), c.size());
}

}  // namespace kanegen::detail
