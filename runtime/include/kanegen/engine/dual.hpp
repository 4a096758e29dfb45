#pragma once
// Forward-mode dual numbers for the exact state Jacobian: x = v + d eps with eps^2 = 0, one
// direction at a time, so an evaluation of the generated code at (q + eps dq, y + eps dy) gives the
// values in .v and their directional derivatives in .d, exact to rounding. Two doubles, no heap.
// Eigen can hold them (NumTraits below) and mix them with double in expressions and products
// (ScalarBinaryOpTraits). The elementary functions are found by argument-dependent lookup, so
// generic code calls them unqualified after `using std::sin;` etc.
#include <cmath>

#include <Eigen/Core>

namespace kanegen {

struct Dual {
  double v = 0, d = 0;
  constexpr Dual() = default;
  constexpr Dual(double value) : v(value) {}  // NOLINT: a constant, implicitly
  constexpr Dual(double value, double deriv) : v(value), d(deriv) {}

  Dual& operator+=(const Dual& o) { v += o.v; d += o.d; return *this; }
  Dual& operator-=(const Dual& o) { v -= o.v; d -= o.d; return *this; }
  Dual& operator*=(const Dual& o) { d = d * o.v + v * o.d; v *= o.v; return *this; }
  Dual& operator/=(const Dual& o) { const double r = v / o.v; d = (d - r * o.d) / o.v; v = r; return *this; }
  Dual& operator+=(double o) { v += o; return *this; }
  Dual& operator-=(double o) { v -= o; return *this; }
  Dual& operator*=(double o) { v *= o; d *= o; return *this; }
  Dual& operator/=(double o) { v /= o; d /= o; return *this; }
};

inline Dual operator+(const Dual& a) { return a; }
inline Dual operator-(const Dual& a) { return {-a.v, -a.d}; }
inline Dual operator+(const Dual& a, const Dual& b) { return {a.v + b.v, a.d + b.d}; }
inline Dual operator-(const Dual& a, const Dual& b) { return {a.v - b.v, a.d - b.d}; }
inline Dual operator*(const Dual& a, const Dual& b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
inline Dual operator/(const Dual& a, const Dual& b) {
  const double r = a.v / b.v;
  return {r, (a.d - r * b.d) / b.v};
}
inline Dual operator+(const Dual& a, double b) { return {a.v + b, a.d}; }
inline Dual operator+(double a, const Dual& b) { return {a + b.v, b.d}; }
inline Dual operator-(const Dual& a, double b) { return {a.v - b, a.d}; }
inline Dual operator-(double a, const Dual& b) { return {a - b.v, -b.d}; }
inline Dual operator*(const Dual& a, double b) { return {a.v * b, a.d * b}; }
inline Dual operator*(double a, const Dual& b) { return {a * b.v, a * b.d}; }
inline Dual operator/(const Dual& a, double b) { return {a.v / b, a.d / b}; }
inline Dual operator/(double a, const Dual& b) {
  const double r = a / b.v;
  return {r, -r * b.d / b.v};
}
inline bool operator==(const Dual& a, const Dual& b) { return a.v == b.v; }
inline bool operator!=(const Dual& a, const Dual& b) { return a.v != b.v; }
inline bool operator<(const Dual& a, const Dual& b) { return a.v < b.v; }
inline bool operator>(const Dual& a, const Dual& b) { return a.v > b.v; }
inline bool operator<=(const Dual& a, const Dual& b) { return a.v <= b.v; }
inline bool operator>=(const Dual& a, const Dual& b) { return a.v >= b.v; }

inline Dual sin(const Dual& a) { return {std::sin(a.v), std::cos(a.v) * a.d}; }
inline Dual cos(const Dual& a) { return {std::cos(a.v), -std::sin(a.v) * a.d}; }
inline Dual tan(const Dual& a) {
  const double t = std::tan(a.v);
  return {t, (1.0 + t * t) * a.d};
}
inline Dual sqrt(const Dual& a) {
  const double s = std::sqrt(a.v);
  return {s, a.d / (2.0 * s)};
}
inline Dual exp(const Dual& a) {
  const double e = std::exp(a.v);
  return {e, e * a.d};
}
inline Dual log(const Dual& a) { return {std::log(a.v), a.d / a.v}; }
inline Dual abs(const Dual& a) { return a.v < 0 ? -a : a; }
inline Dual fabs(const Dual& a) { return abs(a); }
inline Dual atan2(const Dual& y, const Dual& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  return {std::atan2(y.v, x.v), (x.v * y.d - y.v * x.d) / r2};
}
inline Dual pow(const Dual& a, double p) {
  const double r = std::pow(a.v, p);
  return {r, p * std::pow(a.v, p - 1.0) * a.d};
}
inline bool isfinite(const Dual& a) { return std::isfinite(a.v) && std::isfinite(a.d); }

// The value of a double or a dual (for code templated on the scalar).
inline double value_of(double a) { return a; }
inline double value_of(const Dual& a) { return a.v; }
// The derivative part (zero for a double).
inline double deriv_of(double) { return 0.0; }
inline double deriv_of(const Dual& a) { return a.d; }

}  // namespace kanegen

namespace Eigen {

template <>
struct NumTraits<kanegen::Dual> : NumTraits<double> {
  using Real = kanegen::Dual;
  using NonInteger = kanegen::Dual;
  using Nested = kanegen::Dual;
  using Literal = kanegen::Dual;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 0,
    ReadCost = 2,
    AddCost = 2,
    MulCost = 3,
  };
};

template <typename BinaryOp>
struct ScalarBinaryOpTraits<kanegen::Dual, double, BinaryOp> {
  using ReturnType = kanegen::Dual;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, kanegen::Dual, BinaryOp> {
  using ReturnType = kanegen::Dual;
};

}  // namespace Eigen
