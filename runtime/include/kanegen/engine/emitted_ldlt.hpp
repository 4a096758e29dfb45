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

#include "kanegen/engine/dense_ldlt.hpp"
#include "kanegen/engine/kane_solve.hpp"

namespace kanegen::detail {

// The kernel of a pattern too large for straight-line code (generator/kanegen_gen/ldlt.py's limit)
// is dense_ldlt.hpp's at the pattern's compile-time size.
template <int N>
void dense_ldlt_factor(const double* b, const int* order, double* out, double* inv_d) {
  std::array<double, 4 * N> w;  // written before it is read
  dense_ldlt_factor_sized(std::integral_constant<int, N>{}, b, order, out, inv_d, w.data());
}
template <int N>
double dense_finite_probe(const double* b) {
  return dense_finite_probe_sized(std::integral_constant<int, N>{}, b);
}
template <int N>
void dense_ldlt_solve(const double* a, const double* inv_d, double* x) {
  dense_ldlt_solve_sized(std::integral_constant<int, N>{}, a, inv_d, x);
}

template <class Kernel>
class EmittedLdlt {
 public:
  static constexpr int N = Kernel::kN;
  using Matrix = Eigen::Matrix<double, N, N>;

  // False if b is not positive definite (a pivot is not positive, or not a number).
  bool compute(const Matrix& b) {
    Kernel::factor(b.data(), a_.data(), inv_d_.data());
    return pivots_positive(a_.data(), N);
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
