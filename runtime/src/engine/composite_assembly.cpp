// Composite-body assembly of Kane's B and F: Featherstone's composite rigid body algorithm with the
// spatial transform replaced by each body's parent map T, which also carries the parent's modal
// speeds (the connection point moves with the parent's deformation). With P_k = T_k P_parent + S_k
// (rows (v, omega, eta') of body k, S_k its own columns), B = sum_k P_k^T M_k P_k regroups into the
// composites Mc_k = M_k + sum_children T_c^T Mc_c T_c, and B(own_j, own_k) for j an ancestor of k
// is S_j^T T^T ... T^T Mc_k S_k: O((6+M)^2) per body and per ancestor level instead of O(nu^2) per
// body. Only T's first 6 rows are non-zero (a child's eta' are its own speeds), so only the
// (v, omega) part of a composite column travels up. F = sum_k P_k^T gen_k regroups the same way.
#include "composite_assembly.hpp"

#include "rotations.hpp"

namespace kanegen::detail {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using ParentMap = MultibodyData::ParentMap;

// T^T f on the (v, omega) rows: a force and moment carried to the parent's origin and components.
Vec6 to_parent(const ParentMap& pm, const Vec6& f) {
  Vec6 out;
  out.head<3>() = pm.Q.transpose() * f.head<3>();
  out.tail<3>() = pm.Q.transpose() * f.tail<3>() + pm.r_P.cross(out.head<3>());
  return out;
}

// T's columns for the parent's (v, omega).
Mat6 rigid_part(const ParentMap& pm) {
  Mat6 T = Mat6::Zero();
  T.topLeftCorner<3, 3>() = pm.Q;
  T.topRightCorner<3, 3>() = -pm.Q * skew(pm.r_P);
  T.bottomRightCorner<3, 3>() = pm.Q;
  return T;
}

// Extended speed of body b's own column c: its joint's speeds, then its modal speeds.
int own_speed(const BodyModel& b, int c) {
  const int nj = static_cast<int>(b.joint_speeds.size());
  return c < nj ? b.joint_speeds[c] : b.modal_speed + c - nj;
}

void set_symmetric(Eigen::MatrixXd& B, int r, int c, double v) {
  B(r, c) = v;
  B(c, r) = v;
}

// B's entries between own column c of body ki and the own speeds of body ki and its ancestors.
void column_up_the_tree(const MultibodyModel& model, MultibodyData& d, int ki, int c) {
  const BodyModel& bm = model.bodies[ki];
  const Eigen::Matrix<double, 6, Eigen::Dynamic>& S = d.joint_S[ki];
  const int nj = static_cast<int>(S.cols());
  auto col = d.column.head(6 + bm.n_modes);  // Mc_k s_c
  if (c < nj)
    col.noalias() = d.composite_M[ki].leftCols<6>() * S.col(c);
  else
    col = d.composite_M[ki].col(6 + c - nj);
  const int sc = own_speed(bm, c);
  for (int r = 0; r <= c; ++r)
    set_symmetric(d.B, own_speed(bm, r), sc, r < nj ? S.col(r).dot(col.head<6>()) : col[6 + r - nj]);
  Vec6 f = col.head<6>();
  for (int child = ki; model.bodies[child].parent > 0;) {
    const ParentMap& pm = d.parent_map[child];
    const int pi = model.bodies[child].parent - 1;
    const BodyModel& pb = model.bodies[pi];
    for (int r = 0; r < pb.n_modes; ++r) set_symmetric(d.B, pb.modal_speed + r, sc, pm.Tm.col(r).dot(f));
    f = to_parent(pm, f);
    const Eigen::Matrix<double, 6, Eigen::Dynamic>& Sp = d.joint_S[pi];
    for (int r = 0; r < Sp.cols(); ++r) set_symmetric(d.B, pb.joint_speeds[r], sc, Sp.col(r).dot(f));
    child = pi;
  }
}

// Mc_parent += T^T Mc_k T and the same for the forces: only Mc_k's (v, omega) block is mapped.
void add_to_parent(const MultibodyModel& model, MultibodyData& d, int ki) {
  const int pi = model.bodies[ki].parent - 1;
  const ParentMap& pm = d.parent_map[ki];
  const int Mp = static_cast<int>(pm.Tm.cols());
  const Mat6 T = rigid_part(pm);
  const Mat6 I = d.composite_M[ki].topLeftCorner<6, 6>();
  const Mat6 IT = I * T;
  Eigen::MatrixXd& Mc_p = d.composite_M[pi];
  Mc_p.topLeftCorner<6, 6>().noalias() += T.transpose() * IT;
  const Vec6 f = d.composite_F[ki].head<6>();
  d.composite_F[pi].head<6>() += to_parent(pm, f);
  if (Mp == 0) return;
  auto ITm = d.coupling.leftCols(Mp);
  ITm.noalias() = I * pm.Tm;
  Mc_p.topRightCorner(6, Mp).noalias() += T.transpose() * ITm;
  Mc_p.bottomLeftCorner(Mp, 6) = Mc_p.topRightCorner(6, Mp).transpose();
  Mc_p.bottomRightCorner(Mp, Mp).noalias() += pm.Tm.transpose() * ITm;
  d.composite_F[pi].tail(Mp).noalias() += pm.Tm.transpose() * f;
}

}  // namespace

void composite_assembly(const MultibodyModel& model, MultibodyData& d) {
  // Children have larger indices than their parents: in reverse order every composite is complete
  // when its body is reached.
  for (int ki = static_cast<int>(model.bodies.size()) - 1; ki >= 0; --ki) {
    const BodyModel& bm = model.bodies[ki];
    const int nj = static_cast<int>(bm.joint_speeds.size());
    for (int c = 0; c < nj + bm.n_modes; ++c) column_up_the_tree(model, d, ki, c);
    const Eigen::VectorXd& Fc = d.composite_F[ki];
    for (int c = 0; c < nj; ++c) d.F[bm.joint_speeds[c]] += d.joint_S[ki].col(c).dot(Fc.head<6>());
    if (bm.n_modes > 0) d.F.segment(bm.modal_speed, bm.n_modes) += Fc.tail(bm.n_modes);
    if (bm.parent > 0) add_to_parent(model, d, ki);
  }
}

}  // namespace kanegen::detail
