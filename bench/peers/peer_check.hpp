#pragma once
// The comparison is of the same system: at the test state of chain_spec.hpp, every peer's mass
// matrix and accelerations agree with our generated code's, and so do the generic engine's.
#include <ostream>
#include <string>
#include <vector>

#include "chain_spec.hpp"

namespace kanegen::bench {

// The bound on the relative difference. Every side computes in double from the same
// doubles; the mass matrix is a sum of O(N^2) well-scaled products (relative rounding ~1e-15) and
// the accelerations pass through a solve with cond(M) ~ 1e2..1e4 for these chains, so agreeing
// implementations differ by 1e-12 or less, and a modelling difference (an axis, an offset, an
// inertia about the wrong point) by 1e-3 or more.
constexpr double kAgreement = 1e-10;

struct PeerAgreement {
  std::string peer;     // "generic" (our generic engine) or a peer's name
  std::string tree;     // TreeShape::name()
  double mass_error = 0;   // |M_peer - M_ours|_F / |M_ours|_F
  double accel_error = 0;  // |qdd_peer - qdd_ours|_2 / |qdd_ours|_2
  bool ok() const { return mass_error <= kAgreement && accel_error <= kAgreement; }
};

// All peers this build has, and the generic engine, against the generated code of the tree.
std::vector<PeerAgreement> check_chain(const TreeShape& shape);

// Checks every tree of tree_shapes(), prints one line per comparison; true when all agree.
bool check_all_chains(std::ostream& out);

}  // namespace kanegen::bench
