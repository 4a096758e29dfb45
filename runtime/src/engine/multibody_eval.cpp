// Generic evaluation: kinematics along the tree, partial velocities, Kane's B u' = F over the
// extended speeds, the reduced b y' = f, energies. See multibody.hpp for the modelling choices.
#include <cmath>

#include "kanegen/engine/body_inertia.hpp"
#include "kanegen/engine/membrane.hpp"
#include "kanegen/engine/multibody.hpp"
#include "composite_assembly.hpp"
#include "rotations.hpp"

namespace kanegen {

using detail::axis_rotation;
using detail::skew;

namespace {

using Mat3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// Value, rate, acceleration of a joint coordinate that is not free.
struct Known {
  double q, qd, qdd;
};

Known known_value(DofMode mode, double locked_value, const Profile* profile, double t) {
  if (mode == DofMode::Locked) return {locked_value, 0.0, 0.0};
  const ProfileSample s = evaluate(*profile, t);
  return {s.q, s.qd, s.qdd};
}

// Angular velocity map of the small rotation Rx(t1) Ry(t2) Rz(t3) of a connection point on a beam:
// omega (parent components) = E theta', and the bias E' theta'.
void small_rotation(const Vec3& th, const Vec3& thd, Mat3& C, Mat3& E, Vec3& Ed_thd) {
  const Mat3 Rx = axis_rotation(0, th.x());
  const Mat3 Ry = axis_rotation(1, th.y());
  C = Rx * Ry * axis_rotation(2, th.z());
  const Vec3 e1 = Vec3::UnitX();
  const Vec3 a2 = Rx * Vec3::UnitY();
  const Vec3 a3 = Rx * Ry * Vec3::UnitZ();
  E.col(0) = e1;
  E.col(1) = a2;
  E.col(2) = a3;
  const Vec3 w1 = e1 * thd.x();
  const Vec3 w12 = w1 + a2 * thd.y();
  Ed_thd = w1.cross(a2) * thd.y() + w12.cross(a3) * thd.z();
}

using VecRef = Eigen::Ref<const Eigen::VectorXd>;

// The joint frame n^{k*} at O_k* on the parent: pose, velocity and bias accelerations (u' = 0).
struct JointFrame {
  Mat3 R_WJ = Mat3::Identity();
  Vec3 p_WJ = Vec3::Zero(), w_WJ = Vec3::Zero(), v_WJ = Vec3::Zero(), alpha_WJ = Vec3::Zero(), a_WJ = Vec3::Zero();
};

// Connection point O_k* and frame n^{k*}: the parent's motion carried through the rigid offset and,
// on a beam parent, the deformation at the point (paper eqs. 14, 28, 29). With `partials`, starts
// W, V of body k as the partial velocities of O_k*; else leaves the parent's modal columns of O_k*
// (phi* on top, E psi* below, parent components) in the parent map for composite_body_terms().
JointFrame connection_frame(const MultibodyModel& model, MultibodyData& d, const BodyModel& bm, int ki, const VecRef& q,
                            bool partials) {
  JointFrame j;
  Mat3X& W = d.W[ki];
  Mat3X& V = d.V[ki];
  if (bm.parent == 0) {
    j.R_WJ = bm.R_PJ;
    j.p_WJ = bm.joint_position;
    if (partials) {
      W.setZero();
      V.setZero();
    }
    return j;
  }
  const int pi = bm.parent - 1;
  const BodyModel& pm = model.bodies[pi];
  const Mat3& R_WP = d.R_WB[pi];
  const Vec3& w_P = d.w_WB[pi];
  Vec3 d_P = bm.joint_position;  // offset of O_k* from O_p in parent components
  Vec3 dd_P = Vec3::Zero();      // its rate relative to the parent frame
  Mat3 C = Mat3::Identity();
  Mat3 E = Mat3::Identity();
  Vec3 th_d = Vec3::Zero(), Ed_thd = Vec3::Zero();
  if (bm.joint_on_beam) {
    const auto eta = q.segment(pm.modal_coord, pm.n_modes);
    const auto etad = d.u.segment(pm.modal_speed, pm.n_modes);
    d_P = Vec3(bm.joint_arc_length, 0, 0) + bm.joint_shape.phi * eta;
    dd_P = bm.joint_shape.phi * etad;
    const Vec3 th = bm.joint_shape.psi * eta;
    th_d = bm.joint_shape.psi * etad;
    small_rotation(th, th_d, C, E, Ed_thd);
  }
  const Vec3 r_W = R_WP * d_P;
  const Vec3 rd_W = R_WP * dd_P;
  const Vec3 wrel_W = R_WP * (E * th_d);
  j.R_WJ = R_WP * C * bm.R_PJ;
  j.p_WJ = d.p_WBo[pi] + r_W;
  j.w_WJ = w_P + wrel_W;
  j.v_WJ = d.v_WBo[pi] + w_P.cross(r_W) + rd_W;
  j.alpha_WJ = d.alpha_bias[pi] + w_P.cross(wrel_W) + R_WP * Ed_thd;
  j.a_WJ = d.a_bias[pi] + d.alpha_bias[pi].cross(r_W) + w_P.cross(w_P.cross(r_W)) + 2.0 * w_P.cross(rd_W);
  if (!partials) {
    if (bm.joint_on_beam) {
      Eigen::Matrix<double, 6, Eigen::Dynamic>& Tm = d.parent_map[ki].Tm;
      Tm.topRows<3>() = bm.joint_shape.phi;
      Tm.bottomRows<3>().noalias() = E * bm.joint_shape.psi;
    }
    return j;
  }
  W = d.W[pi];
  V = d.V[pi];
  V.noalias() -= skew(r_W) * d.W[pi];
  if (bm.joint_on_beam) {
    W.middleCols(pm.modal_speed, pm.n_modes).noalias() += R_WP * E * bm.joint_shape.psi;
    V.middleCols(pm.modal_speed, pm.n_modes).noalias() += R_WP * bm.joint_shape.phi;
  }
  return j;
}

// Sets a prescribed DOF's extended speed and acceleration from its profile.
void set_prescribed(const MultibodyModel& model, MultibodyData& d, DofMode mode, int speed, const Known& kv) {
  if (mode != DofMode::Prescribed) return;
  d.u[speed] = kv.qd;
  d.ud_p[model.speeds[speed].index_in_set] = kv.qdd;
}

// Translation zeta^k along n^{k*} (paper eqs. 4, 5): origin O_k, its velocity and bias acceleration.
// With `partials`, V, W of body k; else the joint's own columns in joint_S (world components).
void translate(const MultibodyModel& model, MultibodyData& d, const BodyModel& bm, int ki, const JointFrame& j, double t,
               const VecRef& q, bool partials) {
  Vec3 zeta = Vec3::Zero(), zetad = Vec3::Zero();
  for (const JointTranslation& tr : bm.translations) {
    if (tr.mode == DofMode::Free) {
      zeta[tr.axis] = q[tr.coord];
      zetad[tr.axis] = d.u[tr.speed];
    } else {
      const Known kv = known_value(tr.mode, tr.locked_value, tr.profile, t);
      zeta[tr.axis] = kv.q;
      zetad[tr.axis] = kv.qd;
      set_prescribed(model, d, tr.mode, tr.speed, kv);
    }
  }
  const Vec3 rho_W = j.R_WJ * zeta;
  const Vec3 zetad_W = j.R_WJ * zetad;
  d.p_WBo[ki] = j.p_WJ + rho_W;
  d.v_WBo[ki] = j.v_WJ + j.w_WJ.cross(rho_W) + zetad_W;
  d.a_bias[ki] = j.a_WJ + j.alpha_WJ.cross(rho_W) + j.w_WJ.cross(j.w_WJ.cross(rho_W)) + 2.0 * j.w_WJ.cross(zetad_W);
  if (!partials) {
    int slot = 0;
    for (const JointTranslation& tr : bm.translations)
      if (tr.speed >= 0) d.joint_S[ki].col(slot++) << j.R_WJ.col(tr.axis), Vec3::Zero();
    return;
  }
  d.V[ki].noalias() -= skew(rho_W) * d.W[ki];
  for (const JointTranslation& tr : bm.translations)
    if (tr.speed >= 0) d.V[ki].col(tr.speed) += j.R_WJ.col(tr.axis);
}

// Rotation of n^k relative to n^{k*} (paper eq. 3): Euler parameters, or a sequence of angles
// with omega_rel = sum_j u_j theta_j', u_j the j-th axis after the earlier rotations, u_j' = omega_<j x u_j.
void rotate(const MultibodyModel& model, MultibodyData& d, const BodyModel& bm, int ki, const JointFrame& j, double t,
            const VecRef& q, bool partials) {
  Mat3X& W = d.W[ki];
  Eigen::Matrix<double, 6, Eigen::Dynamic>& S = d.joint_S[ki];
  int slot = static_cast<int>(bm.joint_speeds.size()) - (bm.quaternion ? 3 : 0);
  if (!bm.quaternion)
    for (const JointAngle& ang : bm.angles) slot -= ang.speed >= 0 ? 1 : 0;
  Mat3 R_JB = Mat3::Identity();
  Vec3 wrel_J = Vec3::Zero(), wreld_bias_J = Vec3::Zero();
  if (bm.quaternion) {
    const int c = bm.quat_coord;
    R_JB = detail::quaternion_rotation(q[c], q[c + 1], q[c + 2], q[c + 3]);
    wrel_J = d.u.segment<3>(bm.quat_speed);
    for (int a = 0; a < 3; ++a) {
      if (partials)
        W.col(bm.quat_speed + a) += j.R_WJ.col(a);
      else
        S.col(slot++) << Vec3::Zero(), j.R_WJ.col(a);
    }
  } else {
    for (const JointAngle& ang : bm.angles) {
      double th, thd;
      if (ang.mode == DofMode::Free) {
        th = q[ang.coord];
        thd = d.u[ang.speed];
      } else {
        const Known kv = known_value(ang.mode, ang.locked_value, ang.profile, t);
        th = kv.q;
        thd = kv.qd;
        set_prescribed(model, d, ang.mode, ang.speed, kv);
      }
      const Vec3 axis_J = R_JB.col(ang.axis);
      wreld_bias_J += wrel_J.cross(axis_J) * thd;
      wrel_J += axis_J * thd;
      if (ang.speed >= 0) {
        if (partials)
          W.col(ang.speed) += j.R_WJ * axis_J;
        else
          S.col(slot++) << Vec3::Zero(), j.R_WJ * axis_J;
      }
      R_JB = R_JB * axis_rotation(ang.axis, th);
    }
  }
  const Vec3 wrel_W = j.R_WJ * wrel_J;
  d.R_WB[ki] = j.R_WJ * R_JB;
  d.w_WB[ki] = j.w_WJ + wrel_W;
  d.alpha_bias[ki] = j.alpha_WJ + j.w_WJ.cross(wrel_W) + j.R_WJ * wreld_bias_J;
}

// Kane's sums over the body's mass points (paper eqs. 46-48), element by element.
void kane_sums_by_element(const MultibodyModel& model, MultibodyData& d, const BodyModel& bm, int ki, const VecRef& q,
                          bool kinetic_energy) {
  const Mat3& R = d.R_WB[ki];
  const Vec3& w = d.w_WB[ki];
  const Vec3& alpha_b = d.alpha_bias[ki];
  const int M = bm.n_modes;
  const bool flex = M > 0;
  const auto eta = q.segment(flex ? bm.modal_coord : 0, M);
  const auto etad = d.u.segment(flex ? bm.modal_speed : 0, M);
  for (size_t ip = 0; ip < bm.points.size(); ++ip) {
    const MassPoint& pt = bm.points[ip];
    Vec3 x_B = pt.r, xd_B = Vec3::Zero(), thd_B = Vec3::Zero();
    if (flex) {
      x_B.noalias() += pt.phi * eta;
      xd_B.noalias() = pt.phi * etad;
      thd_B.noalias() = pt.psi * etad;
    }
    const Vec3 x_W = R * x_B;
    const Vec3 xd_W = R * xd_B;
    const Vec3 v_p = d.v_WBo[ki] + w.cross(x_W) + xd_W;
    const Vec3 a_p = d.a_bias[ki] + alpha_b.cross(x_W) + w.cross(w.cross(x_W)) + 2.0 * w.cross(xd_W);
    d.Vp = d.V[ki];
    d.Vp.noalias() -= skew(x_W) * d.W[ki];
    d.Wp = d.W[ki];
    if (flex) {
      d.Vp.middleCols(bm.modal_speed, M).noalias() += R * pt.phi;
      d.Wp.middleCols(bm.modal_speed, M).noalias() += R * pt.psi;
    }
    const Vec3 Omega = w + R * thd_B;
    const Mat3 J_W = R * pt.inertia * R.transpose();
    const Mat3 Q_W = R * bm.point_Q[ip] * R.transpose();
    const Vec3 tau = J_W * alpha_b - Omega.cross(Q_W * w);
    const Vec3 force = pt.mass * (model.gravity - a_p);

    d.B.noalias() += pt.mass * d.Vp.transpose() * d.Vp;
    d.JWp.noalias() = J_W * d.Wp;
    d.B.noalias() += d.Wp.transpose() * d.JWp;
    d.F.noalias() += d.Vp.transpose() * force;
    d.F.noalias() -= d.Wp.transpose() * tau;
    if (kinetic_energy) d.energies.kinetic += 0.5 * pt.mass * v_p.squaredNorm() + 0.5 * Omega.dot(J_W * Omega);
    d.energies.potential -= pt.mass * model.gravity.dot(d.p_WBo[ki] + x_W);
  }
}

// M_k, h_k through the body's inertia invariants (body_inertia.hpp) and the body's generalized
// forces gen = gravity - h_k - M_k acc, in body components (v, omega, eta'); the potential energy.
void body_inertia_forces(const MultibodyModel& model, MultibodyData& d, const BodyModel& bm, int ki, const VecRef& q) {
  const Mat3& R = d.R_WB[ki];
  const int M = bm.n_modes;
  const bool flex = M > 0;
  const auto eta = q.segment(flex ? bm.modal_coord : 0, M);
  const auto etad = d.u.segment(flex ? bm.modal_speed : 0, M);
  const Mat3 Rt = R.transpose();
  BodyInertiaTerms& bt = d.body_terms[ki];
  const Vec3 w_B = Rt * d.w_WB[ki];
  body_inertia(*bm.invariants, eta, etad, w_B, bt);
  Eigen::VectorXd& acc = d.body_acc[ki];
  acc.head<3>() = Rt * d.a_bias[ki];
  acc.segment<3>(3) = Rt * d.alpha_bias[ki];
  if (flex) acc.tail(M).setZero();
  const Vec3 g_B = Rt * model.gravity;
  Eigen::VectorXd& gen = d.body_force[ki];
  gen.head<3>() = bm.invariants->mass * g_B;
  gen.segment<3>(3) = bt.c.cross(g_B);
  if (flex) gen.tail(M).noalias() = bm.invariants->C1.transpose() * g_B;
  gen -= bt.h;
  gen.noalias() -= bt.M * acc;
  d.energies.potential -= model.gravity.dot(bm.invariants->mass * d.p_WBo[ki] + R * bt.c);
}

// Kane's sums per body through the invariants: P maps u to (v, omega, eta') in body components,
// B += P^T M_k P, F += P^T gen.
void kane_sums_by_invariants(const MultibodyModel& model, MultibodyData& d, const BodyModel& bm, int ki,
                             const VecRef& q, bool kinetic_energy) {
  const int M = bm.n_modes;
  const Mat3 Rt = d.R_WB[ki].transpose();
  Eigen::MatrixXd& P = d.body_P[ki];
  P.topRows<3>().noalias() = Rt * d.V[ki];
  P.middleRows<3>(3).noalias() = Rt * d.W[ki];
  if (M > 0) P.bottomRows(M).middleCols(bm.modal_speed, M).setIdentity();
  body_inertia_forces(model, d, bm, ki, q);
  const BodyInertiaTerms& bt = d.body_terms[ki];
  const Eigen::VectorXd& gen = d.body_force[ki];
  d.body_PtM[ki].noalias() = P.transpose() * bt.M;
  d.B.noalias() += d.body_PtM[ki] * P;
  d.F.noalias() += P.transpose() * gen;
  if (!kinetic_energy) return;
  d.body_nu[ki].noalias() = P * d.u;
  d.body_acc[ki].noalias() = bt.M * d.body_nu[ki];  // reused as scratch: M nu
  d.energies.kinetic += 0.5 * d.body_nu[ki].dot(d.body_acc[ki]);
}

// The composite method's part per body, on the way out: the joint's columns and the parent map in
// body components (their layout: MultibodyData::ParentMap), M_k and gen as the start of the
// body's composite, the kinetic energy from the body's velocities.
void composite_body_terms(const MultibodyModel& model, MultibodyData& d, const BodyModel& bm, int ki,
                          const JointFrame& j, const VecRef& q, bool kinetic_energy) {
  const Mat3 Rt = d.R_WB[ki].transpose();
  Eigen::Matrix<double, 6, Eigen::Dynamic>& S = d.joint_S[ki];
  for (int c = 0; c < S.cols(); ++c) {
    S.col(c).head<3>() = Rt * Vec3(S.col(c).head<3>());
    S.col(c).tail<3>() = Rt * Vec3(S.col(c).tail<3>());
  }
  if (bm.parent > 0) {
    const int pi = bm.parent - 1;
    MultibodyData::ParentMap& pm = d.parent_map[ki];
    const Mat3 Rpt = d.R_WB[pi].transpose();
    pm.Q = Rt * d.R_WB[pi];
    pm.r_P = Rpt * (d.p_WBo[ki] - d.p_WBo[pi]);
    const Vec3 rho_P = Rpt * (d.p_WBo[ki] - j.p_WJ);  // the joint's translation
    for (int r = 0; r < pm.Tm.cols(); ++r) {
      const Vec3 phi = pm.Tm.col(r).head<3>();
      const Vec3 Epsi = pm.Tm.col(r).tail<3>();
      pm.Tm.col(r).head<3>() = pm.Q * (phi - rho_P.cross(Epsi));
      pm.Tm.col(r).tail<3>() = pm.Q * Epsi;
    }
  }
  body_inertia_forces(model, d, bm, ki, q);
  d.composite_M[ki] = d.body_terms[ki].M;
  d.composite_F[ki] = d.body_force[ki];
  if (!kinetic_energy) return;
  Eigen::VectorXd& nu = d.body_nu[ki];
  nu.head<3>() = Rt * d.v_WBo[ki];
  nu.segment<3>(3) = Rt * d.w_WB[ki];
  if (bm.n_modes > 0) nu.tail(bm.n_modes) = d.u.segment(bm.modal_speed, bm.n_modes);
  d.body_acc[ki].noalias() = d.body_terms[ki].M * nu;  // scratch: M nu
  d.energies.kinetic += 0.5 * nu.dot(d.body_acc[ki]);
}

// Stiffness, geometric stiffening (gradient of the strain energy, formulation note 3.2), damping.
void structural_forces(const MultibodyModel& model, MultibodyData& d, const BodyModel& bm, const VecRef& q,
                       const EvalOptions& opt) {
  const int M = bm.n_modes;
  const BeamModalData& md = *bm.modal;
  const auto eta = q.segment(bm.modal_coord, M);
  const auto etad = d.u.segment(bm.modal_speed, M);
  auto Fm = d.F.segment(bm.modal_speed, M);
  Eigen::VectorXd& g = d.eta_scratch;
  g.head(M).noalias() = md.K * eta;
  d.energies.strain += 0.5 * eta.dot(g.head(M));
  if (opt.geometric_stiffening && model.geometric_stiffening)
    add_membrane_forces(bm, opt.membrane, eta, g.head(M), d.energies.strain, d.gbar_eta.head(M));
  Fm -= g.head(M);
  if (md.damping.size() == M) {
    for (int r = 0; r < M; ++r) {
      const double damp = md.damping[r] * etad[r];
      Fm[r] -= damp;
      d.energies.power_damping -= damp * etad[r];
    }
  }
}

// Generalized forces and power of the applied loads (forces at a point, torques). With
// `composite`, they join the body's generalized forces (body components) instead of F.
void applied_loads(const MultibodyModel& model, MultibodyData& d, double t, const VecRef& q, bool composite) {
  for (const MultibodyModel::ResolvedLoad& l : model.loads) {
    const int ki = l.body - 1;
    const BodyModel& bm = model.bodies[ki];
    const Mat3& R = d.R_WB[ki];
    const double scale = l.profile ? evaluate(*l.profile, t).q : 1.0;
    const Vec3 value_W = (l.frame == LoadFrame::World ? l.value : Vec3(R * l.value)) * scale;
    const int M = bm.n_modes;
    if (l.kind == LoadKind::Force) {
      Vec3 x_B = l.point;
      Vec3 xd_B = Vec3::Zero();
      if (M > 0) {
        x_B.noalias() += l.shape.phi * q.segment(bm.modal_coord, M);
        xd_B.noalias() = l.shape.phi * d.u.segment(bm.modal_speed, M);
      }
      const Vec3 x_W = R * x_B;
      d.energies.power_loads += value_W.dot(d.v_WBo[ki] + d.w_WB[ki].cross(x_W) + R * xd_B);
      if (composite) {
        const Vec3 f_B = R.transpose() * value_W;
        Eigen::VectorXd& gen = d.composite_F[ki];
        gen.head<3>() += f_B;
        gen.segment<3>(3) += x_B.cross(f_B);
        if (M > 0) gen.tail(M).noalias() += l.shape.phi.transpose() * f_B;
        continue;
      }
      d.Vp = d.V[ki];
      d.Vp.noalias() -= skew(x_W) * d.W[ki];
      if (M > 0) d.Vp.middleCols(bm.modal_speed, M).noalias() += R * l.shape.phi;
      d.F.noalias() += d.Vp.transpose() * value_W;
    } else {
      Vec3 w = d.w_WB[ki];
      if (M > 0) w += R * (l.shape.psi * d.u.segment(bm.modal_speed, M));
      d.energies.power_loads += value_W.dot(w);
      if (composite) {
        const Vec3 t_B = R.transpose() * value_W;
        Eigen::VectorXd& gen = d.composite_F[ki];
        gen.segment<3>(3) += t_B;
        if (M > 0) gen.tail(M).noalias() += l.shape.psi.transpose() * t_B;
        continue;
      }
      d.Wp = d.W[ki];
      if (M > 0) d.Wp.middleCols(bm.modal_speed, M).noalias() += R * l.shape.psi;
      d.F.noalias() += d.Wp.transpose() * value_W;
    }
  }
}

// Reduced system: b y' = f with the prescribed accelerations moved to the right-hand side.
void reduce(const MultibodyModel& model, MultibodyData& d) {
  for (int i = 0; i < model.ny; ++i) {
    const int ei = model.free_speeds[i];
    double fi = d.F[ei];
    for (int j = 0; j < model.np; ++j) fi -= d.B(ei, model.prescribed_speeds[j]) * d.ud_p[j];
    d.f[i] = fi;
    for (int j = 0; j < model.ny; ++j) d.b(i, j) = d.B(ei, model.free_speeds[j]);
  }
}

}  // namespace

void evaluate(const MultibodyModel& model, MultibodyData& d, double t, const Eigen::Ref<const Eigen::VectorXd>& q,
              const Eigen::Ref<const Eigen::VectorXd>& y, const EvalOptions& opt) {
  // Extended speeds: free from y here, prescribed from their profiles along the tree walk.
  for (int i = 0; i < model.ny; ++i) d.u[model.free_speeds[i]] = y[i];
  d.B.setZero();
  d.F.setZero();
  d.energies = Energies{};
  const bool composite = opt.method == KaneMethod::Composite;
  for (int ki = 0; ki < static_cast<int>(model.bodies.size()); ++ki) {
    const BodyModel& bm = model.bodies[ki];
    const JointFrame j = connection_frame(model, d, bm, ki, q, !composite);
    translate(model, d, bm, ki, j, t, q, !composite);
    rotate(model, d, bm, ki, j, t, q, !composite);
    if (opt.method == KaneMethod::ElementSums)
      kane_sums_by_element(model, d, bm, ki, q, opt.kinetic_energy);
    else if (opt.method == KaneMethod::Invariants)
      kane_sums_by_invariants(model, d, bm, ki, q, opt.kinetic_energy);
    else
      composite_body_terms(model, d, bm, ki, j, q, opt.kinetic_energy);
    if (bm.n_modes > 0) structural_forces(model, d, bm, q, opt);
  }
  applied_loads(model, d, t, q, composite);
  if (composite) detail::composite_assembly(model, d);
  reduce(model, d);
}

Vec3 beam_deflection(const MultibodyModel& model, int body, const ShapeAt& shape, const Eigen::Ref<const Eigen::VectorXd>& q) {
  const BodyModel& bm = model.bodies[body - 1];
  // A loop over the modes rather than Eigen's product of a dynamic 3 x M by M: an output row reads it
  // twice (the small-deformation monitor and a deflection sensor), and the general product's set-up was
  // most of its cost.
  Vec3 u = Vec3::Zero();
  const double* eta = q.data() + bm.modal_coord;
  for (int r = 0; r < bm.n_modes; ++r) u += shape.phi.col(r) * eta[r];
  return u;
}

}  // namespace kanegen
