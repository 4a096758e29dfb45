#pragma once
// The rigid serial chain of tools/chain/make_chain.py, as numbers every peer builds from: N uniform
// rods of 1 m and 1 kg, the mass centre at 0.5 m on the body x axis, principal moments about the
// mass centre in body axes, joint k a rotation about the parent's y axis at the parent's tip
// (joint 1 at the world origin), gravity -9.81 along world z. The inertia literals are those the
// chain tool writes, so every model holds the same doubles.
#include <cmath>
#include <vector>

namespace kanegen::bench {

struct ChainSpec {
  static constexpr double kLength = 1.0;  // m; joint k+1 at (kLength, 0, 0) of link k
  static constexpr double kMass = 1.0;    // kg
  static constexpr double kCom = 0.5;     // m along body x
  static constexpr double kIxx = 1.0e-4;  // kg m^2 about the mass centre
  static constexpr double kIyy = 0.0833333333333333;
  static constexpr double kIzz = 0.0833333333333333;
  static constexpr double kGravityZ = -9.81;  // m/s^2
};

// The state at which every peer is checked against ours and timed: angles and rates non-zero and
// all different, so that no term of the mass matrix or of the velocity forces vanishes. The
// benchmarks alternate between two states (variant 0 and 1, 1e-3 rad apart) because DART skips
// all work when it is given the positions it already has.
struct ChainState {
  std::vector<double> q, qd;
  explicit ChainState(int links, int variant = 0) : q(links), qd(links) {
    for (int k = 0; k < links; ++k) {
      q[k] = 0.1 * (k + 1) + 0.05 * std::sin(1.0 + k) + 1e-3 * variant;
      qd[k] = 0.4 * std::cos(0.7 * k) + 0.1 + 1e-3 * variant;
    }
  }
};

}  // namespace kanegen::bench
