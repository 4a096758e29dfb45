#pragma once
// Generated code that sums in the order of a runtime loop gives the same bits as the loop when neither
// side's multiply-adds may be contracted into fused ones: the project's x86-64 baseline build (no FMA).
// A build that may contract them (-march=native on a CPU with FMA) rounds each side its own way, so
// tests that compare such sums bit for bit compare them to 1e-13 relative there instead.
#include <cmath>

#include <Eigen/Core>

namespace kanegen::test {

#ifdef __FMA__
inline constexpr bool kSameOrderSameBits = false;
#else
inline constexpr bool kSameOrderSameBits = true;
#endif

template <class A, class B>
bool same_order_sums(const A& a, const B& b) {
  if constexpr (kSameOrderSameBits) {
    return a == b;
  } else {
    const Eigen::ArrayXd x = Eigen::Map<const Eigen::ArrayXd>(&a[0], a.size());
    const Eigen::ArrayXd y = Eigen::Map<const Eigen::ArrayXd>(&b[0], b.size());
    return x.size() == y.size() && ((x - y).abs() <= 1e-13 * (x.abs() + y.abs()).maxCoeff()).all();
  }
}

inline bool same_order_sums(double a, double b) {
  if constexpr (kSameOrderSameBits) return a == b;
  else return std::abs(a - b) <= 1e-13 * (std::abs(a) + std::abs(b));
}

}  // namespace kanegen::test
