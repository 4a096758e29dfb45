// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: two_segment_beam
// Model content hash (SHA-256): 0e51961569186d3cbc34ce84d67cff7f4865f0d08ed14765f8bc5fd90b126eef
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 0 (before CSE 0), dynamics 261
//
// Kane's equations by the composite-body recursion (runtime/src/engine/composite_assembly.cpp).
// On the way out, per body: acc_k, v_B, w_B, g_B unrolled; M_k(eta), h_k over the inertia
// invariants' possibly non-zero entries (read from the model at run time, as body_inertia()
// computes them) and the body's generalized forces gen_k; stiffness, membrane and damping from the
// model's numeric data. Then the loads join gen_k, and from the last body to the first the
// composites, B's entries (a column walk up the ancestors per own speed) and F.
//
// Each body's part on the way out and on the way in is a function of its own, which only the
// workspace DynamicsT::composite connects: GCC's register allocation grows faster than linearly
// with the size of a function, and the whole recursion as one function took minutes to compile at
// 12 flexible bodies.
//
// The definition of GeneratedModel::evaluate<T>, included by dynamics.cpp (T = double) and dynamics_dual.cpp
// (T = Dual, the exact Jacobian): two translation units, compiled in parallel, and the sanitizer build instruments
// each as it needs.
#pragma once

#include "two_segment_beam/kinematics.hpp"

#include "kanegen/engine/membrane.hpp"

namespace kanegen::generated::two_segment_beam {

namespace evaluate_steps {

// Body 1 (beam) on the way out: M_k and gen_k into the workspace, its energies, stiffness,
// membrane and damping forces into out. 0 operations for acc, v_B, w_B.
template <class T>
void outward0([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
              [[maybe_unused]] const EvalOptions& opt, DynamicsT<T>& out, [[maybe_unused]] const int k,
              [[maybe_unused]] Eigen::Matrix<T, 18, 18>& Mk, Eigen::Matrix<T, 18, 1>& gen,
              [[maybe_unused]] const int modal_coord, [[maybe_unused]] const int modal_speed,
              [[maybe_unused]] const double* pk) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const BodyModel& bm = mb_.bodies[0];
  [[maybe_unused]] const BodyInvariants& inv = *bm.invariants;  // what is not in pk (M_k's constant entries)
  const Vec3T w_B(0, 0, 0);
  const Eigen::Map<const Eigen::Matrix<T, 12, 1>> eta(q + 0);
  const Eigen::Matrix<T, 12, 1> etad = kin.u.template segment<12>(0);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 0 operations.
  // gen_k = -h_k - M_k acc over the non-zero entries of M_k and acc (+ gravity).
  gen[0] = 0;
  gen[1] = 0;
  gen[2] = 0;
  gen[3] = 0;
  gen[4] = 0;
  gen[5] = 0;
  gen[6] = 0;
  gen[7] = 0;
  gen[8] = 0;
  gen[9] = 0;
  gen[10] = 0;
  gen[11] = 0;
  gen[12] = 0;
  gen[13] = 0;
  gen[14] = 0;
  gen[15] = 0;
  gen[16] = 0;
  gen[17] = 0;
  Mk(6, 6) = inv.Me(0, 0);
  Mk(7, 7) = inv.Me(1, 1);
  Mk(8, 8) = inv.Me(2, 2);
  Mk(9, 9) = inv.Me(3, 3);
  Mk(10, 10) = inv.Me(4, 4);
  Mk(11, 11) = inv.Me(5, 5);
  Mk(12, 12) = inv.Me(6, 6);
  Mk(13, 13) = inv.Me(7, 7);
  Mk(14, 14) = inv.Me(8, 8);
  Mk(15, 15) = inv.Me(9, 9);
  Mk(16, 16) = inv.Me(10, 10);
  Mk(17, 17) = inv.Me(11, 11);
  if (opt.kinetic_energy) {
    const T nu6 = etad[0];
    const T nu7 = etad[1];
    const T nu8 = etad[2];
    const T nu9 = etad[3];
    const T nu10 = etad[4];
    const T nu11 = etad[5];
    const T nu12 = etad[6];
    const T nu13 = etad[7];
    const T nu14 = etad[8];
    const T nu15 = etad[9];
    const T nu16 = etad[10];
    const T nu17 = etad[11];
    out.kinetic += 0.5 * (inv.Me(0, 0)*(nu6)*(nu6) + inv.Me(1, 1)*(nu7)*(nu7) + inv.Me(10, 10)*(nu16)*(nu16) + inv.Me(11, 11)*(nu17)*(nu17) + inv.Me(2, 2)*(nu8)*(nu8) + inv.Me(3, 3)*(nu9)*(nu9) + inv.Me(4, 4)*(nu10)*(nu10) + inv.Me(5, 5)*(nu11)*(nu11) + inv.Me(6, 6)*(nu12)*(nu12) + inv.Me(7, 7)*(nu13)*(nu13) + inv.Me(8, 8)*(nu14)*(nu14) + inv.Me(9, 9)*(nu15)*(nu15));
  }

  // Stiffness, geometric stiffening (gradient of the membrane energy), damping: numeric model data.
  const BeamModalData& md = *bm.modal;
  Eigen::Matrix<T, 12, 1> g;
  g[0] = eta[0]*md.K(0, 0);
  g[1] = eta[1]*md.K(1, 1);
  g[2] = eta[2]*md.K(2, 2);
  g[3] = eta[3]*md.K(3, 3);
  g[4] = eta[4]*md.K(4, 4);
  g[5] = eta[5]*md.K(5, 5);
  g[6] = eta[6]*md.K(6, 6);
  g[7] = eta[7]*md.K(7, 7);
  g[8] = eta[8]*md.K(8, 8);
  g[9] = eta[9]*md.K(9, 9);
  g[10] = eta[10]*md.K(10, 10);
  g[11] = eta[11]*md.K(11, 11);
  out.strain += 0.5 * eta.dot(g);
  if (opt.geometric_stiffening && mb_.geometric_stiffening) {
    if (opt.membrane == MembraneEnergy::Condensed) {
      {  // axial mode 0: q = eta^T G_a eta, N = k eta_a + q / 2
        const Eigen::MatrixXd& Ga = md.G_axial[0];
        const T ge4 = Ga(4, 4)*eta[4] + Ga(4, 5)*eta[5] + Ga(4, 6)*eta[6] + Ga(4, 7)*eta[7];
        const T ge5 = Ga(5, 4)*eta[4] + Ga(5, 5)*eta[5] + Ga(5, 6)*eta[6] + Ga(5, 7)*eta[7];
        const T ge6 = Ga(6, 4)*eta[4] + Ga(6, 5)*eta[5] + Ga(6, 6)*eta[6] + Ga(6, 7)*eta[7];
        const T ge7 = Ga(7, 4)*eta[4] + Ga(7, 5)*eta[5] + Ga(7, 6)*eta[6] + Ga(7, 7)*eta[7];
        const T ge8 = Ga(8, 10)*eta[10] + Ga(8, 11)*eta[11] + Ga(8, 8)*eta[8] + Ga(8, 9)*eta[9];
        const T ge9 = Ga(9, 10)*eta[10] + Ga(9, 11)*eta[11] + Ga(9, 8)*eta[8] + Ga(9, 9)*eta[9];
        const T ge10 = Ga(10, 10)*eta[10] + Ga(10, 11)*eta[11] + Ga(10, 8)*eta[8] + Ga(10, 9)*eta[9];
        const T ge11 = Ga(11, 10)*eta[10] + Ga(11, 11)*eta[11] + Ga(11, 8)*eta[8] + Ga(11, 9)*eta[9];
        const T qa = eta[10]*ge10 + eta[11]*ge11 + eta[4]*ge4 + eta[5]*ge5 + eta[6]*ge6 + eta[7]*ge7 + eta[8]*ge8 + eta[9]*ge9;
        const double ka_inv = md.axial_compliance[0];
        const T Nk = eta[0] + 0.5*ka_inv*qa;  // N / k
        g[0] += 0.5 * qa;
        g[4] += Nk * ge4;
        g[5] += Nk * ge5;
        g[6] += Nk * ge6;
        g[7] += Nk * ge7;
        g[8] += Nk * ge8;
        g[9] += Nk * ge9;
        g[10] += Nk * ge10;
        g[11] += Nk * ge11;
        out.strain += 0.5*eta[0]*qa + 0.125*ka_inv*(qa)*(qa);
      }
      {  // axial mode 1: q = eta^T G_a eta, N = k eta_a + q / 2
        const Eigen::MatrixXd& Ga = md.G_axial[1];
        const T ge4 = Ga(4, 4)*eta[4] + Ga(4, 5)*eta[5] + Ga(4, 6)*eta[6] + Ga(4, 7)*eta[7];
        const T ge5 = Ga(5, 4)*eta[4] + Ga(5, 5)*eta[5] + Ga(5, 6)*eta[6] + Ga(5, 7)*eta[7];
        const T ge6 = Ga(6, 4)*eta[4] + Ga(6, 5)*eta[5] + Ga(6, 6)*eta[6] + Ga(6, 7)*eta[7];
        const T ge7 = Ga(7, 4)*eta[4] + Ga(7, 5)*eta[5] + Ga(7, 6)*eta[6] + Ga(7, 7)*eta[7];
        const T ge8 = Ga(8, 10)*eta[10] + Ga(8, 11)*eta[11] + Ga(8, 8)*eta[8] + Ga(8, 9)*eta[9];
        const T ge9 = Ga(9, 10)*eta[10] + Ga(9, 11)*eta[11] + Ga(9, 8)*eta[8] + Ga(9, 9)*eta[9];
        const T ge10 = Ga(10, 10)*eta[10] + Ga(10, 11)*eta[11] + Ga(10, 8)*eta[8] + Ga(10, 9)*eta[9];
        const T ge11 = Ga(11, 10)*eta[10] + Ga(11, 11)*eta[11] + Ga(11, 8)*eta[8] + Ga(11, 9)*eta[9];
        const T qa = eta[10]*ge10 + eta[11]*ge11 + eta[4]*ge4 + eta[5]*ge5 + eta[6]*ge6 + eta[7]*ge7 + eta[8]*ge8 + eta[9]*ge9;
        const double ka_inv = md.axial_compliance[1];
        const T Nk = eta[1] + 0.5*ka_inv*qa;  // N / k
        g[1] += 0.5 * qa;
        g[4] += Nk * ge4;
        g[5] += Nk * ge5;
        g[6] += Nk * ge6;
        g[7] += Nk * ge7;
        g[8] += Nk * ge8;
        g[9] += Nk * ge9;
        g[10] += Nk * ge10;
        g[11] += Nk * ge11;
        out.strain += 0.5*eta[1]*qa + 0.125*ka_inv*(qa)*(qa);
      }
    } else {
      Eigen::Matrix<T, 12, 1> scratch;
      add_membrane_forces(bm, opt.membrane, eta, g, out.strain, scratch);
    }
  }
  out.F.template segment<12>(0) -= g;
}

// Body 1 (beam), composite recursion: 12 operations.
template <class T>
void inward0(DynamicsT<T>& out, [[maybe_unused]] const int k, [[maybe_unused]] Eigen::Matrix<T, 18, 18>& Mk,
            [[maybe_unused]] Eigen::Matrix<T, 18, 1>& gen, [[maybe_unused]] const std::array<int, 12>& s) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const T mc0_6_6 = Mk(6, 6);
  const T mc0_7_7 = Mk(7, 7);
  const T mc0_8_8 = Mk(8, 8);
  const T mc0_9_9 = Mk(9, 9);
  const T mc0_10_10 = Mk(10, 10);
  const T mc0_11_11 = Mk(11, 11);
  const T mc0_12_12 = Mk(12, 12);
  const T mc0_13_13 = Mk(13, 13);
  const T mc0_14_14 = Mk(14, 14);
  const T mc0_15_15 = Mk(15, 15);
  const T mc0_16_16 = Mk(16, 16);
  const T mc0_17_17 = Mk(17, 17);
  const T fc0_6 = gen[6];
  const T fc0_7 = gen[7];
  const T fc0_8 = gen[8];
  const T fc0_9 = gen[9];
  const T fc0_10 = gen[10];
  const T fc0_11 = gen[11];
  const T fc0_12 = gen[12];
  const T fc0_13 = gen[13];
  const T fc0_14 = gen[14];
  const T fc0_15 = gen[15];
  const T fc0_16 = gen[16];
  const T fc0_17 = gen[17];
  out.B(0, 0) = mc0_6_6;
  out.B(1, 1) = mc0_7_7;
  out.B(2, 2) = mc0_8_8;
  out.B(3, 3) = mc0_9_9;
  out.B(4, 4) = mc0_10_10;
  out.B(5, 5) = mc0_11_11;
  out.B(6, 6) = mc0_12_12;
  out.B(7, 7) = mc0_13_13;
  out.B(8, 8) = mc0_14_14;
  out.B(9, 9) = mc0_15_15;
  out.B(10, 10) = mc0_16_16;
  out.B(11, 11) = mc0_17_17;
  out.F[0] += fc0_6;
  out.F[1] += fc0_7;
  out.F[2] += fc0_8;
  out.F[3] += fc0_9;
  out.F[4] += fc0_10;
  out.F[5] += fc0_11;
  out.F[6] += fc0_12;
  out.F[7] += fc0_13;
  out.F[8] += fc0_14;
  out.F[9] += fc0_15;
  out.F[10] += fc0_16;
  out.F[11] += fc0_17;
}

}  // namespace evaluate_steps

template <class T>
void GeneratedModel::evaluate(double t, const T* q, const T* y, const EvalOptions& opt, DynamicsT<T>& out) const {
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  kinematics(t, q, y, out.kin);
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  [[maybe_unused]] CompositeT<T>& ws = out.composite;
  out.F.setZero();  // accumulated; B is assigned (DynamicsT's constructor)
  out.kinetic = out.strain = out.potential = out.power_damping = out.power_loads = 0.0;
  evaluate_steps::outward0(mb_, q, opt, out, 0, ws.Mk0, ws.gen0, 0, 0, nullptr);

  {  // Applied load 1: force on body 1 (beam), body components; its value, point and shapes are model data.
    // It joins the body's generalized forces (body components), as in the generic engine.
    const MultibodyModel::ResolvedLoad& ld = mb_.loads[0];
    const Eigen::Matrix<T, 3, 3>& R = kin.R_WB[0];
    const Vec3T value_W = Vec3T(R * ld.value) * kanegen::evaluate(*ld.profile, t).q;
    const Vec3T value_B = R.transpose() * value_W;
    const Eigen::Matrix<T, 12, 1> etad = kin.u.template segment<12>(0);
    Vec3T x_B = ld.point.template cast<T>();
    const Eigen::Map<const Eigen::Matrix<T, 12, 1>> eta(q + 0);
    const Eigen::Map<const Eigen::Matrix<double, 3, 12>> phi(ld.shape.phi.data());
    x_B.noalias() += phi * eta;
    out.power_loads += value_W.dot(kin.v_WBo[0] + kin.w_WB[0].cross(R * x_B) + R * (phi * etad));
    ws.gen0.template tail<12>().noalias() += phi.transpose() * value_B;
    ws.gen0.template head<3>() += value_B;
    ws.gen0.template segment<3>(3) += x_B.cross(value_B);
  }
  evaluate_steps::inward0(out, 0, ws.Mk0, ws.gen0, {{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}});

  // B's lower triangle and b over the entries the recursion writes (0 and 12); the others are zero
  // from DynamicsT's constructor on.

  // Reduced system: b y' = f with the prescribed accelerations on the right-hand side.
  out.b(0, 0) = out.B(0, 0);
  out.b(1, 1) = out.B(1, 1);
  out.b(2, 2) = out.B(2, 2);
  out.b(3, 3) = out.B(3, 3);
  out.b(4, 4) = out.B(4, 4);
  out.b(5, 5) = out.B(5, 5);
  out.b(6, 6) = out.B(6, 6);
  out.b(7, 7) = out.B(7, 7);
  out.b(8, 8) = out.B(8, 8);
  out.b(9, 9) = out.B(9, 9);
  out.b(10, 10) = out.B(10, 10);
  out.b(11, 11) = out.B(11, 11);
  out.f.template segment<12>(0) = out.F.template segment<12>(0);
}

}  // namespace kanegen::generated::two_segment_beam
