#pragma once
// The rigid trees of tools/chain/make_chain.py, as numbers every peer builds from: N uniform rods
// of 1 m and 1 kg, the mass centre at 0.5 m on the body x axis, principal moments about the mass
// centre in body axes, joint k a rotation about the parent's y axis at a point of the parent's x
// axis (joint 1 at the world origin), gravity -9.81 along world z; a serial chain or a binary tree. The inertia literals are those the
// chain tool writes, so every model holds the same doubles.
#include <cmath>
#include <string>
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

// Which tree of those rods: a serial chain of N links, or a complete binary tree of N links. The
// tree's links are numbered depth first (each parent before its children, a subtree's links
// consecutive: MuJoCo's DOF order for nested bodies, and every peer builds in this order); a first
// child hangs at its parent's tip, a second child at its parent's middle. make_chain.py --tree
// writes the same numbering.
struct TreeShape {
  int links = 0;
  bool binary = false;
  std::string name() const { return (binary ? "tree" : "chain") + std::to_string(links); }
  // parent[k] of link k = 1..links (0: the ground) and the joint's offset along the parent's x.
  std::vector<int> parents() const {
    std::vector<int> p(static_cast<size_t>(links) + 1, 0);
    if (!binary) {
      for (int k = 2; k <= links; ++k) p[static_cast<size_t>(k)] = k - 1;
      return p;
    }
    int next = 1;
    visit(1, 0, next, p);
    return p;
  }
  std::vector<double> offsets() const {
    const std::vector<int> p = parents();
    std::vector<double> x(p.size(), 0.0);
    std::vector<int> children(p.size(), 0);
    for (int k = 2; k <= links; ++k) {
      const bool first = children[static_cast<size_t>(p[static_cast<size_t>(k)])]++ == 0;
      x[static_cast<size_t>(k)] = first ? ChainSpec::kLength : 0.5 * ChainSpec::kLength;
    }
    return x;
  }

 private:
  // Heap node h (children 2h, 2h + 1) gets the next number, then its subtrees theirs.
  void visit(int h, int parent_number, int& next, std::vector<int>& p) const {
    const int k = next++;
    p[static_cast<size_t>(k)] = parent_number;
    for (int c : {2 * h, 2 * h + 1})
      if (c <= links) visit(c, k, next, p);
  }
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
