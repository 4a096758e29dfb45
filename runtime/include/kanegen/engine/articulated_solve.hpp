#pragma once
// b y' = f of a tree of rigid bodies solved by the articulated-body recursion (Featherstone's ABA)
// instead of a factorisation of b: O(N) in the bodies where the LDL^T of a chain's dense b is O(N^3).
//
// Why it solves b y' = f without reading b: b = sum_k P_k^T M_k P_k, where the body's (v, omega) is
// its parent's mapped through the joint, X_k (v, omega)_parent + S_k y_k. That is the mass matrix of
// the same tree at rest, so b y' = f are the equations of motion of the tree at rest under joint
// forces f and no other load. The recursion solves those: inward, each body's articulated inertia
// (its own M_k plus what its children pass through their joints); outward, the accelerations. The
// inward pass of the inertias depends on the configuration only: it is the factorisation, and a new
// right-hand side costs two O(N) passes of 6-vectors (solve()).
//
// Pivots: the n x n joint-space inertia D_k = S_k^T IA_k S_k of every body, factorised as L D L^T.
// Together they are the pivots of an LDL^T of b in leaf-to-root order, so the engines' tests on
// pivots (positive, and their ratio below 1e15) mean the same as for the LDL^T of b itself.
//
// Only for trees of rigid bodies (a beam's modal coordinates would need the flexible generalisation):
// applicable() says whether a model qualifies. Set-up allocates; compute() and solve() do not.
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "kanegen/engine/kane_solve.hpp"
#include "kanegen/engine/multibody.hpp"

namespace kanegen {

// How an evaluator solves b y' = f. Auto: the articulated-body recursion where it applies and counts
// fewer operations than the engine's LDL^T (ArticulatedSolve::chosen()), else the LDL^T; Ldlt,
// Articulated: that one (Articulated throws std::invalid_argument for a model with beams).
enum class MassSolve { Auto, Ldlt, Articulated };

}  // namespace kanegen

namespace kanegen::detail {

// Where the recursion reads a body's joint columns and parent map: the engine's kinematics, which
// stores them whole (column-major, body components, zeros included), at addresses fixed when the
// engine's workspace is made.
struct TreeMapRefs {
  const double* S;     // 6 x (the joint's extended speeds): (v, omega) per unit joint speed
  const double* R_BP;  // 3 x 3: parent components -> body components
  const double* r_P;   // 3: parent origin -> body origin, parent components
};

// The order of a body's columns in the engine's S: the model's joint_speeds (generic engine,
// MultibodyData::joint_S) or the extended speeds ascending (generated code, kin.S).
enum class JointColumns { ModelOrder, Ascending };

class ArticulatedSolve {
 public:
  // Whether `mb` is a tree the recursion solves: every body rigid, every parent before its child.
  static bool applicable(const MultibodyModel& mb);
  // Floating-point operations of compute() plus one solve() for `mb` (applicable), as the counts
  // of the LDL^T kernels are given: what an engine compares to choose.
  static long operations(const MultibodyModel& mb);
  // Whether an evaluator asked for `how` uses the recursion (throws as MassSolve says). The rule of
  // Auto: applicable, and fewer operations than the LDL^T of b (`ldlt_operations`).
  static bool chosen(const MultibodyModel& mb, MassSolve how, long ldlt_operations);

  // `maps[k-1]`: body k's S, R_BP and r_P in the engine's workspace. Throws std::invalid_argument
  // if !applicable(mb).
  ArticulatedSolve(const MultibodyModel& mb, std::vector<TreeMapRefs> maps, JointColumns columns);

  // The articulated inertias and the joint-space factors at the engine's current kinematics.
  // False if b is not positive definite (a pivot not positive, or not a number).
  bool compute();
  // x = b^-1 f (y order, size ny). x may be f: the inward pass reads all of f before the outward
  // pass writes x. False if x is not finite.
  bool solve(const double* f, double* x) const;
  // The ny pivots (see above).
  double pivot(int j) const { return pivots_[static_cast<size_t>(j)]; }
  int size() const { return ny_; }

 private:
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  // A joint's (at most 6) columns one fixed-size 6-vector each: Eigen's products of run-time sizes
  // (even with a fixed capacity) cost more than the arithmetic at these sizes.
  using Columns = std::array<Vec6, 6>;
  struct Body {
    int parent = -1;           // index into bodies_, -1 for a root
    int n = 0;                      // free speeds (a joint has at most 6)
    std::array<int, 6> column{};    // their columns of S
    std::array<int, 6> speed{};     // and their indices in y
    int first_pivot = 0;
    int first_child = -1;      // the child the inward pass meets first (the highest-numbered), -1: a leaf
  };
  std::vector<Body> bodies_;
  std::vector<Mat6> M_;          // per body: own spatial inertia about the origin, body components
  std::vector<TreeMapRefs> maps_;
  int ny_ = 0;
  // Workspace, per body.
  std::vector<Mat6> IA_;         // articulated inertia (of bodies with children; a leaf's is M_)
  std::vector<Columns> S_;       // the free columns of S
  std::vector<Columns> U_;       // IA S
  std::vector<Columns> W_;       // U D^-1
  std::vector<Mat6> LD_;         // D = L diag L^T (top-left n x n): L below the diagonal, the pivots on it
  std::vector<double> pivots_;
  mutable std::vector<Vec6> p_;  // solve(): articulated bias forces, then accelerations
  mutable std::vector<std::array<double, 6>> u_;
};

// The recursion over generated code's kinematics (kin.S, kin.R_BP, kin.p_PoBo_P; S's columns in
// ascending speed order) where chosen() against its LDL^T of `ldlt_operations`, else nothing.
template <class Kinematics>
std::optional<ArticulatedSolve> generated_articulated_solve(const MultibodyModel& mb, const Kinematics& kin,
                                                            long ldlt_operations, MassSolve how = MassSolve::Auto) {
  if (!ArticulatedSolve::chosen(mb, how, ldlt_operations)) return std::nullopt;
  std::vector<TreeMapRefs> maps;
  for (size_t k = 0; k < mb.bodies.size(); ++k) maps.push_back({kin.S[k].data(), kin.R_BP[k].data(), kin.p_PoBo_P[k].data()});
  return std::optional<ArticulatedSolve>(std::in_place, mb, std::move(maps), JointColumns::Ascending);
}

// The generic engine's maps (MultibodyData::joint_S, parent_map: the composite method's body
// components, columns in the model's order), and the recursion over them where chosen() against the
// engine's dense LDL^T, else nothing.
std::vector<TreeMapRefs> tree_maps(const MultibodyData& d);
std::optional<ArticulatedSolve> generic_articulated_solve(const MultibodyModel& mb, const MultibodyData& d,
                                                          MassSolve how = MassSolve::Auto);

// The factorisation interface of kane_solve.hpp's cholesky_solve and ConditionEstimator. factor()
// reads the tree the engine evaluated, not b: b is what the tree's inertias assemble to.
template <class BMatrix>
bool factor(ArticulatedSolve& c, const BMatrix&) {
  return c.compute();
}
inline PivotRange factor_pivot_range(const ArticulatedSolve& c) { return ldlt_pivot_range(c, c.size()); }
template <class F, class X>
bool factor_solve(const ArticulatedSolve& c, const F& f, X& x) {
  return c.solve(f.data(), x.data());
}

}  // namespace kanegen::detail
