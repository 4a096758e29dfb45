#pragma once
// LDL^T of generated code's b over its structural pattern, with the factorisation and the solve
// emitted by the generator as straight-line code (generator/kanegen_gen/ldlt.py; the plan is
// sparse_ldlt.hpp's, worked out at generation time instead of by the C++ compiler). Kernel is the
// generated model's MassLdltKernel:
//   kN, kStored, kOrder      size, stored entries (pivots, then L), elimination order
//   factor(b, a, inv_d)      b column-major kN x kN (its lower triangle is read)
//   finite_probe(b)          0 if every entry factor() reads is finite (0 * x is NaN otherwise)
//   solve(a, inv_d, x)       x := b^-1 x, x in elimination order
#include <algorithm>
#include <array>

#include <Eigen/Core>

#include "kanegen/engine/kane_solve.hpp"

namespace kanegen::detail {

// The kernel of a pattern too large for straight-line code (generator/kanegen_gen/ldlt.py's limit):
// loops over the dense lower triangle in elimination order `order`. Storage: the pivots d_j, then L
// column-major N x N (its strictly lower part). Right-looking, in panels of 4 columns: the trailing
// update subtracts the whole panel from each entry at once, so an entry is loaded and stored once
// per panel rather than once per column (the update is bound by those loads and stores: 2x less
// time than column by column at N = 60).
template <int N>
void dense_ldlt_factor(const double* b, const int* order, double* out, double* inv_d) {
  constexpr int P = 4;
  double* L = out + N;
  for (int j = 0; j < N; ++j)
    for (int i = j; i < N; ++i) {
      const int r = std::max(order[i], order[j]), c = std::min(order[i], order[j]);
      L[i + N * j] = b[r + N * c];
    }
  std::array<std::array<double, N>, P> w{};  // the panel's columns before scaling: l_ij d_j
  for (int j0 = 0; j0 < N; j0 += P) {
    const int j1 = std::min(j0 + P, N);
    for (int j = j0; j < j1; ++j) {
      out[j] = L[j + N * j];
      inv_d[j] = 1.0 / out[j];
      std::array<double, N>& wj = w[static_cast<size_t>(j - j0)];
      for (int i = j + 1; i < N; ++i) {
        wj[static_cast<size_t>(i)] = L[i + N * j];
        L[i + N * j] *= inv_d[j];
      }
      for (int c = j + 1; c < j1; ++c) {
        const double wc = wj[static_cast<size_t>(c)];
        for (int i = c; i < N; ++i) L[i + N * c] -= L[i + N * j] * wc;
      }
    }
    if (j1 - j0 == P) {
      for (int c = j1; c < N; ++c) {
        const double w0 = w[0][static_cast<size_t>(c)], w1 = w[1][static_cast<size_t>(c)];
        const double w2 = w[2][static_cast<size_t>(c)], w3 = w[3][static_cast<size_t>(c)];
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
          const double wc = w[static_cast<size_t>(j - j0)][static_cast<size_t>(c)];
          for (int i = c; i < N; ++i) L[i + N * c] -= L[i + N * j] * wc;
        }
    }
  }
}
template <int N>
double dense_finite_probe(const double* b) {
  double zero = 0.0;
  for (int c = 0; c < N; ++c)
    for (int r = c; r < N; ++r) zero += 0.0 * b[r + N * c];
  return zero;
}
template <int N>
void dense_ldlt_solve(const double* a, const double* inv_d, double* x) {
  const double* L = a + N;
  for (int j = 0; j < N; ++j)
    for (int i = j + 1; i < N; ++i) x[i] -= L[i + N * j] * x[j];
  for (int j = 0; j < N; ++j) x[j] *= inv_d[j];
  for (int j = N - 1; j >= 0; --j)
    for (int i = j + 1; i < N; ++i) x[j] -= L[i + N * j] * x[i];
}

template <class Kernel>
class EmittedLdlt {
 public:
  static constexpr int N = Kernel::kN;
  using Matrix = Eigen::Matrix<double, N, N>;

  // False if b is not positive definite (a pivot is not positive, or not a number).
  bool compute(const Matrix& b) {
    Kernel::factor(b.data(), a_.data(), inv_d_.data());
    bool positive = true;
    for (int j = 0; j < N; ++j) positive = positive && a_[j] > 0.0;
    return positive;
  }
  bool finite(const Matrix& b) const { return Kernel::finite_probe(b.data()) == 0.0; }
  double pivot(int j) const { return a_[j]; }
  // x = b^-1 f; false if x is not finite (tested before the stores, as in SparseLdlt).
  template <class F, class X>
  bool solve(const F& f, X& out) const {
    std::array<double, N> x{};
    for (int k = 0; k < N; ++k) x[k] = f[Kernel::kOrder[k]];
    Kernel::solve(a_.data(), inv_d_.data(), x.data());
    const bool finite = all_finite(x.data(), N);
    for (int k = 0; k < N; ++k) out[Kernel::kOrder[k]] = x[k];
    return finite;
  }

 private:
  std::array<double, Kernel::kStored> a_{};
  std::array<double, N> inv_d_{};
};

template <class K>
bool factor(EmittedLdlt<K>& c, const typename EmittedLdlt<K>::Matrix& b) {
  return c.compute(b);
}
template <class K>
bool factor_input_finite(const EmittedLdlt<K>& c, const typename EmittedLdlt<K>::Matrix& b) {
  return c.finite(b);
}
template <class K>
PivotRange factor_pivot_range(const EmittedLdlt<K>& c) {
  return ldlt_pivot_range(c, EmittedLdlt<K>::N);
}
template <class K, class F, class X>
bool factor_solve(const EmittedLdlt<K>& c, const F& f, X& x) {
  return c.solve(f, x);
}

}  // namespace kanegen::detail
