// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: kane_beam
// Model content hash (SHA-256): ca83ad7f541b13a7e43b2843afda21dcdf9ce3f6f08f50e2d122fbb507168c7b
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 3 (before CSE 5), dynamics 347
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

#include "kane_beam/kinematics.hpp"

#include "kanegen/engine/membrane.hpp"

namespace kanegen::generated::kane_beam {

namespace evaluate_steps {

// Body 1 (hub) on the way out: M_k and gen_k into the workspace, its energies, stiffness,
// membrane and damping forces into out. 0 operations for acc, v_B, w_B.
template <class T>
void outward0([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
              [[maybe_unused]] const EvalOptions& opt, DynamicsT<T>& out, [[maybe_unused]] const int k,
              [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk, Eigen::Matrix<T, 6, 1>& gen,
              [[maybe_unused]] const double* pk) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto w0_2 = kin.w_WB[0][2];
  const BodyModel& bm = mb_.bodies[0];
  [[maybe_unused]] const BodyInvariants& inv = *bm.invariants;  // what is not in pk (M_k's constant entries)
  const T wB0_2_0 = w0_2;
  const Vec3T w_B(0, 0, wB0_2_0);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 0 operations.
  const double i0_Js_2_2 = pk[0];  // inv.J_slab(2, 2)
  const T J_22 = i0_Js_2_2;
  // gen_k = -h_k - M_k acc over the non-zero entries of M_k and acc (+ gravity).
  gen[0] = 0;
  gen[1] = 0;
  gen[2] = 0;
  gen[3] = 0;
  gen[4] = 0;
  gen[5] = 0;
  Mk(5, 5) = J_22;
  if (opt.kinetic_energy) {
    const T nu5 = wB0_2_0;
    out.kinetic += 0.5 * (J_22*(nu5)*(nu5));
  }
}

// Body 2 (beam) on the way out: M_k and gen_k into the workspace, its energies, stiffness,
// membrane and damping forces into out. 0 operations for acc, v_B, w_B.
template <class T>
void outward1([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
              [[maybe_unused]] const EvalOptions& opt, DynamicsT<T>& out, [[maybe_unused]] const int k,
              [[maybe_unused]] Eigen::Matrix<T, 14, 14>& Mk, Eigen::Matrix<T, 14, 1>& gen,
              [[maybe_unused]] const int modal_coord, [[maybe_unused]] const int modal_speed,
              [[maybe_unused]] const double* pk) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto w1_2 = kin.w_WB[1][2];
  const BodyModel& bm = mb_.bodies[1];
  [[maybe_unused]] const BodyInvariants& inv = *bm.invariants;  // what is not in pk (M_k's constant entries)
  const T wB1_2_0 = w1_2;
  const Vec3T w_B(0, 0, wB1_2_0);
  const Eigen::Map<const Eigen::Matrix<T, 8, 1>> eta(q + 0);
  const Eigen::Matrix<T, 8, 1> etad = kin.u.template segment<8>(1);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 138 operations.
  const T e_0 = eta[0];
  const T e_1 = eta[1];
  const T e_2 = eta[2];
  const T e_3 = eta[3];
  const T e_4 = eta[4];
  const T e_5 = eta[5];
  const T e_6 = eta[6];
  const T e_7 = eta[7];
  const T ed_0 = etad[0];
  const T ed_1 = etad[1];
  const T ed_2 = etad[2];
  const T ed_3 = etad[3];
  const T ed_4 = etad[4];
  const T ed_5 = etad[5];
  const T ed_6 = etad[6];
  const T ed_7 = etad[7];
  const T wB_2 = w_B[2];
  const double i1_G0_2_2 = pk[0];  // inv.Gamma0(2, 2)
  const double i1_G0_2_3 = pk[1];  // inv.Gamma0(2, 3)
  const double i1_G0_2_4 = pk[2];  // inv.Gamma0(2, 4)
  const double i1_G1_0_2_2 = pk[3];  // inv.Gamma1[0](2, 2)
  const double i1_G1_0_2_3 = pk[4];  // inv.Gamma1[0](2, 3)
  const double i1_G1_0_2_4 = pk[5];  // inv.Gamma1[0](2, 4)
  const double i1_G1_1_2_2 = pk[6];  // inv.Gamma1[1](2, 2)
  const double i1_G1_1_2_3 = pk[7];  // inv.Gamma1[1](2, 3)
  const double i1_G1_1_2_4 = pk[8];  // inv.Gamma1[1](2, 4)
  const double i1_G1_2_2_0 = pk[9];  // inv.Gamma1[2](2, 0)
  const double i1_G1_2_2_1 = pk[10];  // inv.Gamma1[2](2, 1)
  const double i1_G1_3_2_0 = pk[11];  // inv.Gamma1[3](2, 0)
  const double i1_G1_3_2_1 = pk[12];  // inv.Gamma1[3](2, 1)
  const double i1_G1_4_2_0 = pk[13];  // inv.Gamma1[4](2, 0)
  const double i1_G1_4_2_1 = pk[14];  // inv.Gamma1[4](2, 1)
  const double i1_Jpsi_2_2 = pk[15];  // inv.Jpsi(2, 2)
  const double i1_Jpsi_2_3 = pk[16];  // inv.Jpsi(2, 3)
  const double i1_Jpsi_2_4 = pk[17];  // inv.Jpsi(2, 4)
  const double i1_Js_2_2 = pk[18];  // inv.J_slab(2, 2)
  const double i1_X0_0_0 = pk[19];  // inv.X0(0, 0)
  const double i1_X1_0_0_0 = pk[20];  // inv.X1[0](0, 0)
  const double i1_X1_1_0_0 = pk[21];  // inv.X1[1](0, 0)
  const double i1_X2_0_0_0 = pk[22];  // inv.X2[0](0, 0)
  const double i1_X2_18_1_1 = pk[23];  // inv.X2[18](1, 1)
  const double i1_X2_19_1_1 = pk[24];  // inv.X2[19](1, 1)
  const double i1_X2_20_1_1 = pk[25];  // inv.X2[20](1, 1)
  const double i1_X2_26_1_1 = pk[26];  // inv.X2[26](1, 1)
  const double i1_X2_27_1_1 = pk[27];  // inv.X2[27](1, 1)
  const double i1_X2_28_1_1 = pk[28];  // inv.X2[28](1, 1)
  const double i1_X2_34_1_1 = pk[29];  // inv.X2[34](1, 1)
  const double i1_X2_35_1_1 = pk[30];  // inv.X2[35](1, 1)
  const double i1_X2_36_1_1 = pk[31];  // inv.X2[36](1, 1)
  const double i1_X2_45_2_2 = pk[32];  // inv.X2[45](2, 2)
  const double i1_X2_46_2_2 = pk[33];  // inv.X2[46](2, 2)
  const double i1_X2_47_2_2 = pk[34];  // inv.X2[47](2, 2)
  const double i1_X2_53_2_2 = pk[35];  // inv.X2[53](2, 2)
  const double i1_X2_54_2_2 = pk[36];  // inv.X2[54](2, 2)
  const double i1_X2_55_2_2 = pk[37];  // inv.X2[55](2, 2)
  const double i1_X2_61_2_2 = pk[38];  // inv.X2[61](2, 2)
  const double i1_X2_62_2_2 = pk[39];  // inv.X2[62](2, 2)
  const double i1_X2_63_2_2 = pk[40];  // inv.X2[63](2, 2)
  const double i1_X2_9_0_0 = pk[41];  // inv.X2[9](0, 0)
  const double i1_cw_10_2_0 = pk[42];  // inv.w[10][2]
  const double i1_cw_11_2_0 = pk[43];  // inv.w[11][2]
  const double i1_cw_12_2_0 = pk[44];  // inv.w[12][2]
  const double i1_cw_16_2_0 = pk[45];  // inv.w[16][2]
  const double i1_cw_17_2_0 = pk[46];  // inv.w[17][2]
  const double i1_cw_24_2_0 = pk[47];  // inv.w[24][2]
  const double i1_cw_25_2_0 = pk[48];  // inv.w[25][2]
  const double i1_cw_2_2_0 = pk[49];  // inv.w[2][2]
  const double i1_cw_32_2_0 = pk[50];  // inv.w[32][2]
  const double i1_cw_33_2_0 = pk[51];  // inv.w[33][2]
  const double i1_cw_3_2_0 = pk[52];  // inv.w[3][2]
  const double i1_cw_4_2_0 = pk[53];  // inv.w[4][2]
  const T tm1_0 = e_2*i1_X2_18_1_1 + e_3*i1_X2_19_1_1 + e_4*i1_X2_20_1_1;
  const T tm1_1 = e_2*i1_X2_26_1_1 + e_3*i1_X2_27_1_1 + e_4*i1_X2_28_1_1;
  const T tm1_2 = e_2*i1_X2_34_1_1 + e_3*i1_X2_35_1_1 + e_4*i1_X2_36_1_1;
  const T tm1_3 = ed_5*(e_5*i1_X2_45_2_2 + e_6*i1_X2_46_2_2 + e_7*i1_X2_47_2_2) + ed_6*(e_5*i1_X2_53_2_2 + e_6*i1_X2_54_2_2 + e_7*i1_X2_55_2_2) + ed_7*(e_5*i1_X2_61_2_2 + e_6*i1_X2_62_2_2 + e_7*i1_X2_63_2_2);
  const T tm1_4 = e_0*i1_X2_0_0_0 + i1_X1_0_0_0;
  const T tm1_5 = e_1*i1_X2_9_0_0 + i1_X1_1_0_0;
  const T tm1_6 = (wB_2)*(wB_2);
  const T J_22 = (e_0)*(e_0)*i1_X2_0_0_0 + 2.0*e_0*i1_X1_0_0_0 + (e_1)*(e_1)*i1_X2_9_0_0 + 2.0*e_1*i1_X1_1_0_0 + e_2*tm1_0 + e_3*tm1_1 + e_4*tm1_2 + i1_Js_2_2 + i1_X0_0_0;
  const T G_2_0 = e_2*i1_G1_2_2_0 + e_3*i1_G1_3_2_0 + e_4*i1_G1_4_2_0;
  const T G_2_1 = e_2*i1_G1_2_2_1 + e_3*i1_G1_3_2_1 + e_4*i1_G1_4_2_1;
  const T G_2_2 = e_0*i1_G1_0_2_2 + e_1*i1_G1_1_2_2 + i1_G0_2_2 + i1_Jpsi_2_2;
  const T G_2_3 = e_0*i1_G1_0_2_3 + e_1*i1_G1_1_2_3 + i1_G0_2_3 + i1_Jpsi_2_3;
  const T G_2_4 = e_0*i1_G1_0_2_4 + e_1*i1_G1_1_2_4 + i1_G0_2_4 + i1_Jpsi_2_4;
  const T h_5 = -2.0*tm1_3*wB_2 + 2.0*wB_2*(ed_0*tm1_4 + ed_1*tm1_5 + ed_2*tm1_0 + ed_3*tm1_1 + ed_4*tm1_2 + tm1_3);
  const T h_6 = -tm1_4*tm1_6 + 2.0*wB_2*(ed_2*i1_cw_16_2_0 + ed_3*i1_cw_24_2_0 + ed_4*i1_cw_32_2_0);
  const T h_7 = -tm1_5*tm1_6 + 2.0*wB_2*(ed_2*i1_cw_17_2_0 + ed_3*i1_cw_25_2_0 + ed_4*i1_cw_33_2_0);
  const T h_8 = -tm1_0*tm1_6 + 2.0*wB_2*(ed_0*i1_cw_2_2_0 + ed_1*i1_cw_10_2_0);
  const T h_9 = -tm1_1*tm1_6 + 2.0*wB_2*(ed_0*i1_cw_3_2_0 + ed_1*i1_cw_11_2_0);
  const T h_10 = -tm1_2*tm1_6 + 2.0*wB_2*(ed_0*i1_cw_4_2_0 + ed_1*i1_cw_12_2_0);
  // gen_k = -h_k - M_k acc over the non-zero entries of M_k and acc (+ gravity).
  gen[0] = 0;
  gen[1] = 0;
  gen[2] = 0;
  gen[3] = 0;
  gen[4] = 0;
  gen[5] = -h_5;
  gen[6] = -h_6;
  gen[7] = -h_7;
  gen[8] = -h_8;
  gen[9] = -h_9;
  gen[10] = -h_10;
  gen[11] = 0;
  gen[12] = 0;
  gen[13] = 0;
  Mk(5, 5) = J_22;
  Mk(5, 6) = G_2_0;
  Mk(5, 7) = G_2_1;
  Mk(5, 8) = G_2_2;
  Mk(5, 9) = G_2_3;
  Mk(5, 10) = G_2_4;
  Mk(6, 6) = inv.Me(0, 0);
  Mk(7, 7) = inv.Me(1, 1);
  Mk(8, 8) = inv.Me(2, 2);
  Mk(9, 9) = inv.Me(3, 3);
  Mk(10, 10) = inv.Me(4, 4);
  Mk(11, 11) = inv.Me(5, 5);
  Mk(12, 12) = inv.Me(6, 6);
  Mk(13, 13) = inv.Me(7, 7);
  if (opt.kinetic_energy) {
    const T nu5 = wB1_2_0;
    const T nu6 = etad[0];
    const T nu7 = etad[1];
    const T nu8 = etad[2];
    const T nu9 = etad[3];
    const T nu10 = etad[4];
    const T nu11 = etad[5];
    const T nu12 = etad[6];
    const T nu13 = etad[7];
    out.kinetic += 0.5 * (2.0*G_2_0*nu5*nu6 + 2.0*G_2_1*nu5*nu7 + 2.0*G_2_2*nu5*nu8 + 2.0*G_2_3*nu5*nu9 + 2.0*G_2_4*nu10*nu5 + J_22*(nu5)*(nu5) + inv.Me(0, 0)*(nu6)*(nu6) + inv.Me(1, 1)*(nu7)*(nu7) + inv.Me(2, 2)*(nu8)*(nu8) + inv.Me(3, 3)*(nu9)*(nu9) + inv.Me(4, 4)*(nu10)*(nu10) + inv.Me(5, 5)*(nu11)*(nu11) + inv.Me(6, 6)*(nu12)*(nu12) + inv.Me(7, 7)*(nu13)*(nu13));
  }

  // Stiffness, geometric stiffening (gradient of the membrane energy), damping: numeric model data.
  const BeamModalData& md = *bm.modal;
  Eigen::Matrix<T, 8, 1> g;
  g[0] = eta[0]*md.K(0, 0);
  g[1] = eta[1]*md.K(1, 1);
  g[2] = eta[2]*md.K(2, 2);
  g[3] = eta[3]*md.K(3, 3);
  g[4] = eta[4]*md.K(4, 4);
  g[5] = eta[5]*md.K(5, 5);
  g[6] = eta[6]*md.K(6, 6);
  g[7] = eta[7]*md.K(7, 7);
  out.strain += 0.5 * eta.dot(g);
  if (opt.geometric_stiffening && mb_.geometric_stiffening) {
    if (opt.membrane == MembraneEnergy::Condensed) {
      {  // axial mode 0: q = eta^T G_a eta, N = k eta_a + q / 2
        const Eigen::MatrixXd& Ga = md.G_axial[0];
        const T ge2 = Ga(2, 2)*eta[2] + Ga(2, 3)*eta[3] + Ga(2, 4)*eta[4];
        const T ge3 = Ga(3, 2)*eta[2] + Ga(3, 3)*eta[3] + Ga(3, 4)*eta[4];
        const T ge4 = Ga(4, 2)*eta[2] + Ga(4, 3)*eta[3] + Ga(4, 4)*eta[4];
        const T ge5 = Ga(5, 5)*eta[5] + Ga(5, 6)*eta[6] + Ga(5, 7)*eta[7];
        const T ge6 = Ga(6, 5)*eta[5] + Ga(6, 6)*eta[6] + Ga(6, 7)*eta[7];
        const T ge7 = Ga(7, 5)*eta[5] + Ga(7, 6)*eta[6] + Ga(7, 7)*eta[7];
        const T qa = eta[2]*ge2 + eta[3]*ge3 + eta[4]*ge4 + eta[5]*ge5 + eta[6]*ge6 + eta[7]*ge7;
        const double ka_inv = md.axial_compliance[0];
        const T Nk = eta[0] + 0.5*ka_inv*qa;  // N / k
        g[0] += 0.5 * qa;
        g[2] += Nk * ge2;
        g[3] += Nk * ge3;
        g[4] += Nk * ge4;
        g[5] += Nk * ge5;
        g[6] += Nk * ge6;
        g[7] += Nk * ge7;
        out.strain += 0.5*eta[0]*qa + 0.125*ka_inv*(qa)*(qa);
      }
      {  // axial mode 1: q = eta^T G_a eta, N = k eta_a + q / 2
        const Eigen::MatrixXd& Ga = md.G_axial[1];
        const T ge2 = Ga(2, 2)*eta[2] + Ga(2, 3)*eta[3] + Ga(2, 4)*eta[4];
        const T ge3 = Ga(3, 2)*eta[2] + Ga(3, 3)*eta[3] + Ga(3, 4)*eta[4];
        const T ge4 = Ga(4, 2)*eta[2] + Ga(4, 3)*eta[3] + Ga(4, 4)*eta[4];
        const T ge5 = Ga(5, 5)*eta[5] + Ga(5, 6)*eta[6] + Ga(5, 7)*eta[7];
        const T ge6 = Ga(6, 5)*eta[5] + Ga(6, 6)*eta[6] + Ga(6, 7)*eta[7];
        const T ge7 = Ga(7, 5)*eta[5] + Ga(7, 6)*eta[6] + Ga(7, 7)*eta[7];
        const T qa = eta[2]*ge2 + eta[3]*ge3 + eta[4]*ge4 + eta[5]*ge5 + eta[6]*ge6 + eta[7]*ge7;
        const double ka_inv = md.axial_compliance[1];
        const T Nk = eta[1] + 0.5*ka_inv*qa;  // N / k
        g[1] += 0.5 * qa;
        g[2] += Nk * ge2;
        g[3] += Nk * ge3;
        g[4] += Nk * ge4;
        g[5] += Nk * ge5;
        g[6] += Nk * ge6;
        g[7] += Nk * ge7;
        out.strain += 0.5*eta[1]*qa + 0.125*ka_inv*(qa)*(qa);
      }
    } else {
      Eigen::Matrix<T, 8, 1> scratch;
      add_membrane_forces(bm, opt.membrane, eta, g, out.strain, scratch);
    }
  }
  out.F.template segment<8>(1) -= g;
}

// Body 2 (beam), composite recursion: 10 operations.
template <class T>
void inward1(DynamicsT<T>& out, [[maybe_unused]] const int k, [[maybe_unused]] Eigen::Matrix<T, 14, 14>& Mk,
            [[maybe_unused]] Eigen::Matrix<T, 14, 1>& gen, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mkp,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& genp, [[maybe_unused]] const std::array<int, 8>& s) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const T mc1_5_5 = Mk(5, 5);
  const T mc1_5_6 = Mk(5, 6);
  const T mc1_5_7 = Mk(5, 7);
  const T mc1_5_8 = Mk(5, 8);
  const T mc1_5_9 = Mk(5, 9);
  const T mc1_5_10 = Mk(5, 10);
  const T mc1_6_6 = Mk(6, 6);
  const T mc1_7_7 = Mk(7, 7);
  const T mc1_8_8 = Mk(8, 8);
  const T mc1_9_9 = Mk(9, 9);
  const T mc1_10_10 = Mk(10, 10);
  const T mc1_11_11 = Mk(11, 11);
  const T mc1_12_12 = Mk(12, 12);
  const T mc1_13_13 = Mk(13, 13);
  const T fc1_5 = gen[5];
  const T fc1_6 = gen[6];
  const T fc1_7 = gen[7];
  const T fc1_8 = gen[8];
  const T fc1_9 = gen[9];
  const T fc1_10 = gen[10];
  const T fc1_11 = gen[11];
  const T fc1_12 = gen[12];
  const T fc1_13 = gen[13];
  out.B(1, 1) = mc1_6_6;
  out.B(0, 1) = mc1_5_6;
  out.B(2, 2) = mc1_7_7;
  out.B(0, 2) = mc1_5_7;
  out.B(3, 3) = mc1_8_8;
  out.B(0, 3) = mc1_5_8;
  out.B(4, 4) = mc1_9_9;
  out.B(0, 4) = mc1_5_9;
  out.B(5, 5) = mc1_10_10;
  out.B(0, 5) = mc1_5_10;
  out.B(6, 6) = mc1_11_11;
  out.B(7, 7) = mc1_12_12;
  out.B(8, 8) = mc1_13_13;
  out.F[1] += fc1_6;
  out.F[2] += fc1_7;
  out.F[3] += fc1_8;
  out.F[4] += fc1_9;
  out.F[5] += fc1_10;
  out.F[6] += fc1_11;
  out.F[7] += fc1_12;
  out.F[8] += fc1_13;
  Mkp(5, 5) += mc1_5_5;
  genp[5] += fc1_5;
}

// Body 1 (hub), composite recursion: 1 operations.
template <class T>
void inward0(DynamicsT<T>& out, [[maybe_unused]] const int k, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& gen, [[maybe_unused]] const std::array<int, 1>& s) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const T mc0_5_5 = Mk(5, 5);
  const T fc0_5 = gen[5];
  out.B(0, 0) = mc0_5_5;
  out.F[0] += fc0_5;
}

}  // namespace evaluate_steps

template <class T>
void GeneratedModel::evaluate(double t, const T* q, const T* y, const EvalOptions& opt, DynamicsT<T>& out) const {
  kinematics(t, q, y, out.kin);
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  [[maybe_unused]] CompositeT<T>& ws = out.composite;
  out.F.setZero();  // accumulated; B is assigned (DynamicsT's constructor)
  out.kinetic = out.strain = out.potential = out.power_damping = out.power_loads = 0.0;
  evaluate_steps::outward0(mb_, q, opt, out, 0, ws.Mk0, ws.gen0, inertia_pack_.data() + 0);
  evaluate_steps::outward1(mb_, q, opt, out, 1, ws.Mk1, ws.gen1, 0, 1, inertia_pack_.data() + 1);
  evaluate_steps::inward1(out, 1, ws.Mk1, ws.gen1, ws.Mk0, ws.gen0, {{1, 2, 3, 4, 5, 6, 7, 8}});
  evaluate_steps::inward0(out, 0, ws.Mk0, ws.gen0, {{0}});

  // B's lower triangle and b over the entries the recursion writes (5 and 8); the others are zero
  // from DynamicsT's constructor on.
  out.B(1, 0) = out.B(0, 1);
  out.B(2, 0) = out.B(0, 2);
  out.B(3, 0) = out.B(0, 3);
  out.B(4, 0) = out.B(0, 4);
  out.B(5, 0) = out.B(0, 5);

  // Reduced system: b y' = f with the prescribed accelerations on the right-hand side.
  out.b(0, 0) = out.B(1, 1);
  out.b(1, 1) = out.B(2, 2);
  out.b(2, 2) = out.B(3, 3);
  out.b(3, 3) = out.B(4, 4);
  out.b(4, 4) = out.B(5, 5);
  out.b(5, 5) = out.B(6, 6);
  out.b(6, 6) = out.B(7, 7);
  out.b(7, 7) = out.B(8, 8);
  out.f.template segment<8>(0) = out.F.template segment<8>(1);
  out.f.template segment<8>(0).noalias() -= out.B.template block<8, 1>(1, 0) * kin.ud_p.template segment<1>(0);
}

}  // namespace kanegen::generated::kane_beam
