#pragma once
// Finiteness tests of double arrays, shared by the engines' solves and the integrators' callbacks,
// which test every state and derivative they are handed.
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace kanegen::detail {

// Whether n doubles are all finite, by their exponent bits (all ones: infinity or NaN). The exponent
// field plus one carries into the sign bit exactly when it is all ones, so the test of every entry is an
// and, an add and an or, which the compiler vectorises with SSE2's 64-bit adds (a compare of 64-bit
// lanes needs SSE4.1), without a branch per entry: Eigen's allFinite() branches per entry and its sum()
// has a set-up cost that dominates small vectors.
inline bool all_finite(const double* p, std::ptrdiff_t n) {
  constexpr std::uint64_t kExponent = 0x7ff0000000000000ULL, kExponentOne = 0x0010000000000000ULL;
  std::uint64_t carry = 0;
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, p + i, sizeof bits);
    carry |= (bits & kExponent) + kExponentOne;
  }
  return (carry >> 63) == 0;
}

}  // namespace kanegen::detail
