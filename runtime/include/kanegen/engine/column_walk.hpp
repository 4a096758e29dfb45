#pragma once
// The column walk of the composite recursion as a loop over the ancestors, for generated code whose
// unrolled walk would be too large to compile in reasonable time (generator/kanegen_gen/composite.py,
// WALK_UNROLL_LIMIT). One column of body k's own speed sc: f = (Mc_k s)'s (v, omega) rows, a force
// and moment at k's origin in k's components. Through each ancestor p of k, entered from its child c:
//   B(modal speed r of p, sc) = Tm_c[:, r] . f       (the child's connection columns on p)
//   f := T_c^T f: fv = R_BP^T f_v, fw = R_BP^T f_w + r_P x fv   (carried to p's origin, p's components)
//   B(joint speed j of p, sc) = S_p[:, j] . f
// the same arithmetic as the unrolled form, with every entry of S, Tm, R_BP and p_PoBo_P read from
// the kinematics (which stores them whole, zeros included) instead of folded at generation time.
// Straight-line code per body stays for the rest of the recursion; only this O(depth) loop per
// column leaves it.
#include <algorithm>
#include <array>

namespace kanegen::detail {

// A body of the generated tree as the walk sees it (index k-1 in the table; parent 0 = ground).
struct WalkBody {
  int parent;       // 1-based, 0 for a root
  int modal_speed;  // first modal speed in B
  int n_modes;
  int n_joint_speeds;
  std::array<int, 6> joint_speed;  // in the order of the columns of kin.S
};

// Writes B's entries between body k's own speed sc and every speed of k's ancestors (upper
// triangle). `f0`: the column's (v, omega) rows. Kin: the generated KinematicsT<T>; BMat: its B.
template <class T, class Kin, class BMat>
void walk_column(const Kin& kin, const WalkBody* bodies, int k, int sc, const T* f0, BMat& B) {
  T f[6];
  for (int i = 0; i < 6; ++i) f[i] = f0[i];
  auto entry = [&](int r, const T& value) { B(std::min(r, sc), std::max(r, sc)) = value; };
  for (int child = k; bodies[child - 1].parent; child = bodies[child - 1].parent) {
    const int ci = child - 1;
    const WalkBody& p = bodies[bodies[ci].parent - 1];
    const auto& Tm = kin.Tm[ci];
    for (int r = 0; r < p.n_modes; ++r) {
      T s = Tm(0, r) * f[0];
      for (int i = 1; i < 6; ++i) s += Tm(i, r) * f[i];
      entry(p.modal_speed + r, s);
    }
    const auto& R = kin.R_BP[ci];
    const auto& rp = kin.p_PoBo_P[ci];
    T fv[3], fw[3];
    for (int i = 0; i < 3; ++i) {
      fv[i] = R(0, i) * f[0] + R(1, i) * f[1] + R(2, i) * f[2];
      fw[i] = R(0, i) * f[3] + R(1, i) * f[4] + R(2, i) * f[5];
    }
    f[0] = fv[0];
    f[1] = fv[1];
    f[2] = fv[2];
    f[3] = fw[0] + (rp[1] * fv[2] - rp[2] * fv[1]);
    f[4] = fw[1] + (rp[2] * fv[0] - rp[0] * fv[2]);
    f[5] = fw[2] + (rp[0] * fv[1] - rp[1] * fv[0]);
    const auto& S = kin.S[bodies[ci].parent - 1];
    for (int j = 0; j < p.n_joint_speeds; ++j) {
      T s = S(0, j) * f[0];
      for (int i = 1; i < 6; ++i) s += S(i, j) * f[i];
      entry(p.joint_speed[j], s);
    }
  }
}

}  // namespace kanegen::detail
