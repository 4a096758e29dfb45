// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: kane_beam
// Model content hash (SHA-256): ca83ad7f541b13a7e43b2843afda21dcdf9ce3f6f08f50e2d122fbb507168c7b
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 3 (before CSE 5), dynamics 1080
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
              [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk, Eigen::Matrix<T, 6, 1>& gen) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto w0_2 = kin.w_WB[0][2];
  const BodyModel& bm = mb_.bodies[0];
  const BodyInvariants& inv = *bm.invariants;
  const T wB0_2_0 = w0_2;
  const Vec3T w_B(0, 0, wB0_2_0);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 14 operations.
  const T wB_0 = w_B[0];
  const T wB_1 = w_B[1];
  const T wB_2 = w_B[2];
  const auto i0_Js_0_0 = inv.J_slab(0, 0);
  const auto i0_Js_1_1 = inv.J_slab(1, 1);
  const auto i0_Js_2_2 = inv.J_slab(2, 2);
  const T tm0_0 = wB_0*wB_2;
  const T J_00 = i0_Js_0_0;
  const T J_11 = i0_Js_1_1;
  const T J_22 = i0_Js_2_2;
  const T h_3 = -i0_Js_1_1*wB_1*wB_2 + i0_Js_2_2*wB_1*wB_2;
  const T h_4 = i0_Js_0_0*tm0_0 - i0_Js_2_2*tm0_0;
  const T h_5 = -i0_Js_0_0*wB_0*wB_1 + i0_Js_1_1*wB_0*wB_1;
  // gen_k = -h_k - M_k acc over the non-zero entries of M_k and acc (+ gravity).
  gen[0] = 0;
  gen[1] = 0;
  gen[2] = 0;
  gen[3] = -h_3;
  gen[4] = -h_4;
  gen[5] = -h_5;
  Mk(0, 0) = inv.mass;
  Mk(1, 1) = inv.mass;
  Mk(2, 2) = inv.mass;
  Mk(3, 3) = J_00;
  Mk(4, 4) = J_11;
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
              [[maybe_unused]] const int modal_coord, [[maybe_unused]] const int modal_speed) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto w1_2 = kin.w_WB[1][2];
  const BodyModel& bm = mb_.bodies[1];
  const BodyInvariants& inv = *bm.invariants;
  const T wB1_2_0 = w1_2;
  const Vec3T w_B(0, 0, wB1_2_0);
  const Eigen::Map<const Eigen::Matrix<T, 8, 1>> eta(q + 0);
  const Eigen::Matrix<T, 8, 1> etad = kin.u.template segment<8>(1);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 790 operations.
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
  const T wB_0 = w_B[0];
  const T wB_1 = w_B[1];
  const T wB_2 = w_B[2];
  const auto i1_A_2_0_1 = inv.A[2](0, 1);
  const auto i1_A_2_1_0 = inv.A[2](1, 0);
  const auto i1_A_3_0_1 = inv.A[3](0, 1);
  const auto i1_A_3_1_0 = inv.A[3](1, 0);
  const auto i1_A_4_0_1 = inv.A[4](0, 1);
  const auto i1_A_4_1_0 = inv.A[4](1, 0);
  const auto i1_A_5_0_2 = inv.A[5](0, 2);
  const auto i1_A_5_2_0 = inv.A[5](2, 0);
  const auto i1_A_6_0_2 = inv.A[6](0, 2);
  const auto i1_A_6_2_0 = inv.A[6](2, 0);
  const auto i1_A_7_0_2 = inv.A[7](0, 2);
  const auto i1_A_7_2_0 = inv.A[7](2, 0);
  const auto i1_C1_0_0 = inv.C1(0, 0);
  const auto i1_C1_0_1 = inv.C1(0, 1);
  const auto i1_C1_1_2 = inv.C1(1, 2);
  const auto i1_C1_1_3 = inv.C1(1, 3);
  const auto i1_C1_1_4 = inv.C1(1, 4);
  const auto i1_C1_2_5 = inv.C1(2, 5);
  const auto i1_C1_2_6 = inv.C1(2, 6);
  const auto i1_C1_2_7 = inv.C1(2, 7);
  const auto i1_G0_1_5 = inv.Gamma0(1, 5);
  const auto i1_G0_1_6 = inv.Gamma0(1, 6);
  const auto i1_G0_1_7 = inv.Gamma0(1, 7);
  const auto i1_G0_2_2 = inv.Gamma0(2, 2);
  const auto i1_G0_2_3 = inv.Gamma0(2, 3);
  const auto i1_G0_2_4 = inv.Gamma0(2, 4);
  const auto i1_G1_0_1_5 = inv.Gamma1[0](1, 5);
  const auto i1_G1_0_1_6 = inv.Gamma1[0](1, 6);
  const auto i1_G1_0_1_7 = inv.Gamma1[0](1, 7);
  const auto i1_G1_0_2_2 = inv.Gamma1[0](2, 2);
  const auto i1_G1_0_2_3 = inv.Gamma1[0](2, 3);
  const auto i1_G1_0_2_4 = inv.Gamma1[0](2, 4);
  const auto i1_G1_1_1_5 = inv.Gamma1[1](1, 5);
  const auto i1_G1_1_1_6 = inv.Gamma1[1](1, 6);
  const auto i1_G1_1_1_7 = inv.Gamma1[1](1, 7);
  const auto i1_G1_1_2_2 = inv.Gamma1[1](2, 2);
  const auto i1_G1_1_2_3 = inv.Gamma1[1](2, 3);
  const auto i1_G1_1_2_4 = inv.Gamma1[1](2, 4);
  const auto i1_G1_2_0_5 = inv.Gamma1[2](0, 5);
  const auto i1_G1_2_0_6 = inv.Gamma1[2](0, 6);
  const auto i1_G1_2_0_7 = inv.Gamma1[2](0, 7);
  const auto i1_G1_2_2_0 = inv.Gamma1[2](2, 0);
  const auto i1_G1_2_2_1 = inv.Gamma1[2](2, 1);
  const auto i1_G1_3_0_5 = inv.Gamma1[3](0, 5);
  const auto i1_G1_3_0_6 = inv.Gamma1[3](0, 6);
  const auto i1_G1_3_0_7 = inv.Gamma1[3](0, 7);
  const auto i1_G1_3_2_0 = inv.Gamma1[3](2, 0);
  const auto i1_G1_3_2_1 = inv.Gamma1[3](2, 1);
  const auto i1_G1_4_0_5 = inv.Gamma1[4](0, 5);
  const auto i1_G1_4_0_6 = inv.Gamma1[4](0, 6);
  const auto i1_G1_4_0_7 = inv.Gamma1[4](0, 7);
  const auto i1_G1_4_2_0 = inv.Gamma1[4](2, 0);
  const auto i1_G1_4_2_1 = inv.Gamma1[4](2, 1);
  const auto i1_G1_5_0_2 = inv.Gamma1[5](0, 2);
  const auto i1_G1_5_0_3 = inv.Gamma1[5](0, 3);
  const auto i1_G1_5_0_4 = inv.Gamma1[5](0, 4);
  const auto i1_G1_5_1_0 = inv.Gamma1[5](1, 0);
  const auto i1_G1_5_1_1 = inv.Gamma1[5](1, 1);
  const auto i1_G1_6_0_2 = inv.Gamma1[6](0, 2);
  const auto i1_G1_6_0_3 = inv.Gamma1[6](0, 3);
  const auto i1_G1_6_0_4 = inv.Gamma1[6](0, 4);
  const auto i1_G1_6_1_0 = inv.Gamma1[6](1, 0);
  const auto i1_G1_6_1_1 = inv.Gamma1[6](1, 1);
  const auto i1_G1_7_0_2 = inv.Gamma1[7](0, 2);
  const auto i1_G1_7_0_3 = inv.Gamma1[7](0, 3);
  const auto i1_G1_7_0_4 = inv.Gamma1[7](0, 4);
  const auto i1_G1_7_1_0 = inv.Gamma1[7](1, 0);
  const auto i1_G1_7_1_1 = inv.Gamma1[7](1, 1);
  const auto i1_Jpsi_1_5 = inv.Jpsi(1, 5);
  const auto i1_Jpsi_1_6 = inv.Jpsi(1, 6);
  const auto i1_Jpsi_1_7 = inv.Jpsi(1, 7);
  const auto i1_Jpsi_2_2 = inv.Jpsi(2, 2);
  const auto i1_Jpsi_2_3 = inv.Jpsi(2, 3);
  const auto i1_Jpsi_2_4 = inv.Jpsi(2, 4);
  const auto i1_Js_0_0 = inv.J_slab(0, 0);
  const auto i1_Js_1_1 = inv.J_slab(1, 1);
  const auto i1_Js_2_2 = inv.J_slab(2, 2);
  const auto i1_X0_0_0 = inv.X0(0, 0);
  const auto i1_X1_0_0_0 = inv.X1[0](0, 0);
  const auto i1_X1_1_0_0 = inv.X1[1](0, 0);
  const auto i1_X1_2_0_1 = inv.X1[2](0, 1);
  const auto i1_X1_3_0_1 = inv.X1[3](0, 1);
  const auto i1_X1_4_0_1 = inv.X1[4](0, 1);
  const auto i1_X1_5_0_2 = inv.X1[5](0, 2);
  const auto i1_X1_6_0_2 = inv.X1[6](0, 2);
  const auto i1_X1_7_0_2 = inv.X1[7](0, 2);
  const auto i1_X2_0_0_0 = inv.X2[0](0, 0);
  const auto i1_X2_10_0_1 = inv.X2[10](0, 1);
  const auto i1_X2_11_0_1 = inv.X2[11](0, 1);
  const auto i1_X2_12_0_1 = inv.X2[12](0, 1);
  const auto i1_X2_13_0_2 = inv.X2[13](0, 2);
  const auto i1_X2_14_0_2 = inv.X2[14](0, 2);
  const auto i1_X2_15_0_2 = inv.X2[15](0, 2);
  const auto i1_X2_16_1_0 = inv.X2[16](1, 0);
  const auto i1_X2_17_1_0 = inv.X2[17](1, 0);
  const auto i1_X2_18_1_1 = inv.X2[18](1, 1);
  const auto i1_X2_19_1_1 = inv.X2[19](1, 1);
  const auto i1_X2_1_0_0 = inv.X2[1](0, 0);
  const auto i1_X2_20_1_1 = inv.X2[20](1, 1);
  const auto i1_X2_21_1_2 = inv.X2[21](1, 2);
  const auto i1_X2_22_1_2 = inv.X2[22](1, 2);
  const auto i1_X2_23_1_2 = inv.X2[23](1, 2);
  const auto i1_X2_24_1_0 = inv.X2[24](1, 0);
  const auto i1_X2_25_1_0 = inv.X2[25](1, 0);
  const auto i1_X2_26_1_1 = inv.X2[26](1, 1);
  const auto i1_X2_27_1_1 = inv.X2[27](1, 1);
  const auto i1_X2_28_1_1 = inv.X2[28](1, 1);
  const auto i1_X2_29_1_2 = inv.X2[29](1, 2);
  const auto i1_X2_2_0_1 = inv.X2[2](0, 1);
  const auto i1_X2_30_1_2 = inv.X2[30](1, 2);
  const auto i1_X2_31_1_2 = inv.X2[31](1, 2);
  const auto i1_X2_32_1_0 = inv.X2[32](1, 0);
  const auto i1_X2_33_1_0 = inv.X2[33](1, 0);
  const auto i1_X2_34_1_1 = inv.X2[34](1, 1);
  const auto i1_X2_35_1_1 = inv.X2[35](1, 1);
  const auto i1_X2_36_1_1 = inv.X2[36](1, 1);
  const auto i1_X2_37_1_2 = inv.X2[37](1, 2);
  const auto i1_X2_38_1_2 = inv.X2[38](1, 2);
  const auto i1_X2_39_1_2 = inv.X2[39](1, 2);
  const auto i1_X2_3_0_1 = inv.X2[3](0, 1);
  const auto i1_X2_40_2_0 = inv.X2[40](2, 0);
  const auto i1_X2_41_2_0 = inv.X2[41](2, 0);
  const auto i1_X2_42_2_1 = inv.X2[42](2, 1);
  const auto i1_X2_43_2_1 = inv.X2[43](2, 1);
  const auto i1_X2_44_2_1 = inv.X2[44](2, 1);
  const auto i1_X2_45_2_2 = inv.X2[45](2, 2);
  const auto i1_X2_46_2_2 = inv.X2[46](2, 2);
  const auto i1_X2_47_2_2 = inv.X2[47](2, 2);
  const auto i1_X2_48_2_0 = inv.X2[48](2, 0);
  const auto i1_X2_49_2_0 = inv.X2[49](2, 0);
  const auto i1_X2_4_0_1 = inv.X2[4](0, 1);
  const auto i1_X2_50_2_1 = inv.X2[50](2, 1);
  const auto i1_X2_51_2_1 = inv.X2[51](2, 1);
  const auto i1_X2_52_2_1 = inv.X2[52](2, 1);
  const auto i1_X2_53_2_2 = inv.X2[53](2, 2);
  const auto i1_X2_54_2_2 = inv.X2[54](2, 2);
  const auto i1_X2_55_2_2 = inv.X2[55](2, 2);
  const auto i1_X2_56_2_0 = inv.X2[56](2, 0);
  const auto i1_X2_57_2_0 = inv.X2[57](2, 0);
  const auto i1_X2_58_2_1 = inv.X2[58](2, 1);
  const auto i1_X2_59_2_1 = inv.X2[59](2, 1);
  const auto i1_X2_5_0_2 = inv.X2[5](0, 2);
  const auto i1_X2_60_2_1 = inv.X2[60](2, 1);
  const auto i1_X2_61_2_2 = inv.X2[61](2, 2);
  const auto i1_X2_62_2_2 = inv.X2[62](2, 2);
  const auto i1_X2_63_2_2 = inv.X2[63](2, 2);
  const auto i1_X2_6_0_2 = inv.X2[6](0, 2);
  const auto i1_X2_7_0_2 = inv.X2[7](0, 2);
  const auto i1_X2_8_0_0 = inv.X2[8](0, 0);
  const auto i1_X2_9_0_0 = inv.X2[9](0, 0);
  const auto i1_be_21_0_0 = inv.beta[21][0];
  const auto i1_be_22_0_0 = inv.beta[22][0];
  const auto i1_be_23_0_0 = inv.beta[23][0];
  const auto i1_be_29_0_0 = inv.beta[29][0];
  const auto i1_be_30_0_0 = inv.beta[30][0];
  const auto i1_be_31_0_0 = inv.beta[31][0];
  const auto i1_be_37_0_0 = inv.beta[37][0];
  const auto i1_be_38_0_0 = inv.beta[38][0];
  const auto i1_be_39_0_0 = inv.beta[39][0];
  const auto i1_be_42_0_0 = inv.beta[42][0];
  const auto i1_be_43_0_0 = inv.beta[43][0];
  const auto i1_be_44_0_0 = inv.beta[44][0];
  const auto i1_be_50_0_0 = inv.beta[50][0];
  const auto i1_be_51_0_0 = inv.beta[51][0];
  const auto i1_be_52_0_0 = inv.beta[52][0];
  const auto i1_be_58_0_0 = inv.beta[58][0];
  const auto i1_be_59_0_0 = inv.beta[59][0];
  const auto i1_be_60_0_0 = inv.beta[60][0];
  const auto i1_c0_0_0 = inv.c0[0];
  const auto i1_cw_10_2_0 = inv.w[10][2];
  const auto i1_cw_11_2_0 = inv.w[11][2];
  const auto i1_cw_12_2_0 = inv.w[12][2];
  const auto i1_cw_13_1_0 = inv.w[13][1];
  const auto i1_cw_14_1_0 = inv.w[14][1];
  const auto i1_cw_15_1_0 = inv.w[15][1];
  const auto i1_cw_16_2_0 = inv.w[16][2];
  const auto i1_cw_17_2_0 = inv.w[17][2];
  const auto i1_cw_21_0_0 = inv.w[21][0];
  const auto i1_cw_22_0_0 = inv.w[22][0];
  const auto i1_cw_23_0_0 = inv.w[23][0];
  const auto i1_cw_24_2_0 = inv.w[24][2];
  const auto i1_cw_25_2_0 = inv.w[25][2];
  const auto i1_cw_29_0_0 = inv.w[29][0];
  const auto i1_cw_2_2_0 = inv.w[2][2];
  const auto i1_cw_30_0_0 = inv.w[30][0];
  const auto i1_cw_31_0_0 = inv.w[31][0];
  const auto i1_cw_32_2_0 = inv.w[32][2];
  const auto i1_cw_33_2_0 = inv.w[33][2];
  const auto i1_cw_37_0_0 = inv.w[37][0];
  const auto i1_cw_38_0_0 = inv.w[38][0];
  const auto i1_cw_39_0_0 = inv.w[39][0];
  const auto i1_cw_3_2_0 = inv.w[3][2];
  const auto i1_cw_40_1_0 = inv.w[40][1];
  const auto i1_cw_41_1_0 = inv.w[41][1];
  const auto i1_cw_42_0_0 = inv.w[42][0];
  const auto i1_cw_43_0_0 = inv.w[43][0];
  const auto i1_cw_44_0_0 = inv.w[44][0];
  const auto i1_cw_48_1_0 = inv.w[48][1];
  const auto i1_cw_49_1_0 = inv.w[49][1];
  const auto i1_cw_4_2_0 = inv.w[4][2];
  const auto i1_cw_50_0_0 = inv.w[50][0];
  const auto i1_cw_51_0_0 = inv.w[51][0];
  const auto i1_cw_52_0_0 = inv.w[52][0];
  const auto i1_cw_56_1_0 = inv.w[56][1];
  const auto i1_cw_57_1_0 = inv.w[57][1];
  const auto i1_cw_58_0_0 = inv.w[58][0];
  const auto i1_cw_59_0_0 = inv.w[59][0];
  const auto i1_cw_5_1_0 = inv.w[5][1];
  const auto i1_cw_60_0_0 = inv.w[60][0];
  const auto i1_cw_6_1_0 = inv.w[6][1];
  const auto i1_cw_7_1_0 = inv.w[7][1];
  const T tm1_0 = e_0*i1_C1_0_0 + e_1*i1_C1_0_1 + i1_c0_0_0;
  const T tm1_1 = e_2*i1_C1_1_2 + e_3*i1_C1_1_3 + e_4*i1_C1_1_4;
  const T tm1_2 = e_5*i1_C1_2_5 + e_6*i1_C1_2_6 + e_7*i1_C1_2_7;
  const T tm1_3 = e_5*i1_X2_45_2_2;
  const T tm1_4 = e_6*i1_X2_46_2_2 + e_7*i1_X2_47_2_2 + tm1_3;
  const T tm1_5 = e_6*i1_X2_54_2_2;
  const T tm1_6 = e_5*i1_X2_53_2_2 + e_7*i1_X2_55_2_2 + tm1_5;
  const T tm1_7 = e_7*i1_X2_63_2_2;
  const T tm1_8 = e_5*i1_X2_61_2_2 + e_6*i1_X2_62_2_2 + tm1_7;
  const T tm1_9 = e_5*tm1_4 + e_6*tm1_6 + e_7*tm1_8;
  const T tm1_10 = e_2*i1_X2_18_1_1;
  const T tm1_11 = e_3*i1_X2_19_1_1 + e_4*i1_X2_20_1_1 + tm1_10;
  const T tm1_12 = e_3*i1_X2_27_1_1;
  const T tm1_13 = e_2*i1_X2_26_1_1 + e_4*i1_X2_28_1_1 + tm1_12;
  const T tm1_14 = e_4*i1_X2_36_1_1;
  const T tm1_15 = e_2*i1_X2_34_1_1 + e_3*i1_X2_35_1_1 + tm1_14;
  const T tm1_16 = e_2*tm1_11 + e_3*tm1_13 + e_4*tm1_15;
  const T tm1_17 = i1_Js_0_0 + tm1_16 + tm1_9;
  const T tm1_18 = e_2*i1_X2_2_0_1 + e_3*i1_X2_3_0_1 + e_4*i1_X2_4_0_1;
  const T tm1_19 = e_2*i1_X2_10_0_1 + e_3*i1_X2_11_0_1 + e_4*i1_X2_12_0_1;
  const T tm1_20 = e_2*i1_X1_2_0_1 + e_3*i1_X1_3_0_1 + e_4*i1_X1_4_0_1;
  const T tm1_21 = -e_0*tm1_18 - e_1*tm1_19 - tm1_20;
  const T tm1_22 = e_5*i1_X2_5_0_2 + e_6*i1_X2_6_0_2 + e_7*i1_X2_7_0_2;
  const T tm1_23 = e_5*i1_X2_13_0_2 + e_6*i1_X2_14_0_2 + e_7*i1_X2_15_0_2;
  const T tm1_24 = e_5*i1_X1_5_0_2 + e_6*i1_X1_6_0_2 + e_7*i1_X1_7_0_2;
  const T tm1_25 = -e_0*tm1_22 - e_1*tm1_23 - tm1_24;
  const T tm1_26 = e_0*i1_X2_0_0_0;
  const T tm1_27 = e_1*i1_X2_1_0_0 + tm1_26;
  const T tm1_28 = e_1*i1_X2_9_0_0;
  const T tm1_29 = e_0*i1_X2_8_0_0 + tm1_28;
  const T tm1_30 = 2.0*e_0*i1_X1_0_0_0 + e_0*tm1_27 + 2.0*e_1*i1_X1_1_0_0 + e_1*tm1_29 + i1_X0_0_0;
  const T tm1_31 = i1_Js_1_1 + tm1_30 + tm1_9;
  const T tm1_32 = e_5*i1_X2_21_1_2 + e_6*i1_X2_22_1_2 + e_7*i1_X2_23_1_2;
  const T tm1_33 = e_5*i1_X2_29_1_2 + e_6*i1_X2_30_1_2 + e_7*i1_X2_31_1_2;
  const T tm1_34 = e_5*i1_X2_37_1_2 + e_6*i1_X2_38_1_2 + e_7*i1_X2_39_1_2;
  const T tm1_35 = -e_2*tm1_32 - e_3*tm1_33 - e_4*tm1_34;
  const T tm1_36 = i1_Js_2_2 + tm1_16 + tm1_30;
  const T tm1_37 = 2.0*ed_5*i1_C1_2_5 + 2.0*ed_6*i1_C1_2_6 + 2.0*ed_7*i1_C1_2_7;
  const T tm1_38 = ed_2*i1_C1_1_2 + ed_3*i1_C1_1_3 + ed_4*i1_C1_1_4;
  const T tm1_39 = 2.0*wB_2;
  const T tm1_40 = -tm1_0*wB_1 + tm1_1*wB_0;
  const T tm1_41 = tm1_0*wB_2 - tm1_2*wB_0;
  const T tm1_42 = ed_0*i1_C1_0_0 + ed_1*i1_C1_0_1;
  const T tm1_43 = -tm1_1*wB_2 + tm1_2*wB_1;
  const T tm1_44 = 2.0*wB_1;
  const T tm1_45 = 2.0*wB_0;
  const T tm1_46 = i1_A_2_0_1*wB_1;
  const T tm1_47 = i1_A_3_0_1*wB_1;
  const T tm1_48 = i1_A_4_0_1*wB_1;
  const T tm1_49 = i1_A_5_0_2*wB_2;
  const T tm1_50 = i1_A_6_0_2*wB_2;
  const T tm1_51 = i1_A_7_0_2*wB_2;
  const T tm1_52 = ed_0*(e_1*i1_X2_8_0_0 + i1_X1_0_0_0 + tm1_26) + ed_1*(e_0*i1_X2_1_0_0 + i1_X1_1_0_0 + tm1_28);
  const T tm1_53 = ed_2*(e_3*i1_X2_26_1_1 + e_4*i1_X2_34_1_1 + tm1_10) + ed_3*(e_2*i1_X2_19_1_1 + e_4*i1_X2_35_1_1 + tm1_12) + ed_4*(e_2*i1_X2_20_1_1 + e_3*i1_X2_28_1_1 + tm1_14);
  const T tm1_54 = ed_5*(e_6*i1_X2_53_2_2 + e_7*i1_X2_61_2_2 + tm1_3) + ed_6*(e_5*i1_X2_46_2_2 + e_7*i1_X2_62_2_2 + tm1_5) + ed_7*(e_5*i1_X2_47_2_2 + e_6*i1_X2_55_2_2 + tm1_7);
  const T tm1_55 = tm1_52 + tm1_53 + tm1_54;
  const T tm1_56 = e_0*i1_X2_16_1_0 + e_1*i1_X2_17_1_0;
  const T tm1_57 = e_0*i1_X2_24_1_0 + e_1*i1_X2_25_1_0;
  const T tm1_58 = e_0*i1_X2_32_1_0 + e_1*i1_X2_33_1_0;
  const T tm1_59 = tm1_31*wB_1 + tm1_35*wB_2 + wB_0*(-e_2*tm1_56 - e_3*tm1_57 - e_4*tm1_58 - tm1_20);
  const T tm1_60 = e_2*i1_X2_42_2_1 + e_3*i1_X2_43_2_1 + e_4*i1_X2_44_2_1;
  const T tm1_61 = e_2*i1_X2_50_2_1 + e_3*i1_X2_51_2_1 + e_4*i1_X2_52_2_1;
  const T tm1_62 = e_2*i1_X2_58_2_1 + e_3*i1_X2_59_2_1 + e_4*i1_X2_60_2_1;
  const T tm1_63 = e_0*i1_X2_40_2_0 + e_1*i1_X2_41_2_0;
  const T tm1_64 = e_0*i1_X2_48_2_0 + e_1*i1_X2_49_2_0;
  const T tm1_65 = e_0*i1_X2_56_2_0 + e_1*i1_X2_57_2_0;
  const T tm1_66 = tm1_36*wB_2 + wB_0*(-e_5*tm1_63 - e_6*tm1_64 - e_7*tm1_65 - tm1_24) + wB_1*(-e_5*tm1_60 - e_6*tm1_61 - e_7*tm1_62);
  const T tm1_67 = i1_A_2_1_0*wB_0;
  const T tm1_68 = i1_A_3_1_0*wB_0;
  const T tm1_69 = i1_A_4_1_0*wB_0;
  const T tm1_70 = tm1_17*wB_0 + tm1_21*wB_1 + tm1_25*wB_2;
  const T tm1_71 = i1_A_5_2_0*wB_0;
  const T tm1_72 = i1_A_6_2_0*wB_0;
  const T tm1_73 = i1_A_7_2_0*wB_0;
  const T tm1_74 = (wB_0)*(wB_0);
  const T tm1_75 = i1_X1_0_0_0 + tm1_27;
  const T tm1_76 = wB_0*wB_1;
  const T tm1_77 = wB_0*wB_2;
  const T tm1_78 = (wB_1)*(wB_1);
  const T tm1_79 = (wB_2)*(wB_2);
  const T tm1_80 = tm1_74 + tm1_78 + tm1_79;
  const T tm1_81 = i1_X1_1_0_0 + tm1_29;
  const T tm1_82 = wB_1*wB_2;
  const T c_0 = tm1_0;
  const T c_1 = tm1_1;
  const T c_2 = tm1_2;
  const T J_00 = tm1_17;
  const T J_01 = tm1_21;
  const T J_02 = tm1_25;
  const T J_11 = tm1_31;
  const T J_12 = tm1_35;
  const T J_22 = tm1_36;
  const T G_1_0 = e_5*i1_G1_5_1_0 + e_6*i1_G1_6_1_0 + e_7*i1_G1_7_1_0;
  const T G_2_0 = e_2*i1_G1_2_2_0 + e_3*i1_G1_3_2_0 + e_4*i1_G1_4_2_0;
  const T G_1_1 = e_5*i1_G1_5_1_1 + e_6*i1_G1_6_1_1 + e_7*i1_G1_7_1_1;
  const T G_2_1 = e_2*i1_G1_2_2_1 + e_3*i1_G1_3_2_1 + e_4*i1_G1_4_2_1;
  const T G_0_2 = e_5*i1_G1_5_0_2 + e_6*i1_G1_6_0_2 + e_7*i1_G1_7_0_2;
  const T G_2_2 = e_0*i1_G1_0_2_2 + e_1*i1_G1_1_2_2 + i1_G0_2_2 + i1_Jpsi_2_2;
  const T G_0_3 = e_5*i1_G1_5_0_3 + e_6*i1_G1_6_0_3 + e_7*i1_G1_7_0_3;
  const T G_2_3 = e_0*i1_G1_0_2_3 + e_1*i1_G1_1_2_3 + i1_G0_2_3 + i1_Jpsi_2_3;
  const T G_0_4 = e_5*i1_G1_5_0_4 + e_6*i1_G1_6_0_4 + e_7*i1_G1_7_0_4;
  const T G_2_4 = e_0*i1_G1_0_2_4 + e_1*i1_G1_1_2_4 + i1_G0_2_4 + i1_Jpsi_2_4;
  const T G_0_5 = e_2*i1_G1_2_0_5 + e_3*i1_G1_3_0_5 + e_4*i1_G1_4_0_5;
  const T G_1_5 = e_0*i1_G1_0_1_5 + e_1*i1_G1_1_1_5 + i1_G0_1_5 + i1_Jpsi_1_5;
  const T G_0_6 = e_2*i1_G1_2_0_6 + e_3*i1_G1_3_0_6 + e_4*i1_G1_4_0_6;
  const T G_1_6 = e_0*i1_G1_0_1_6 + e_1*i1_G1_1_1_6 + i1_G0_1_6 + i1_Jpsi_1_6;
  const T G_0_7 = e_2*i1_G1_2_0_7 + e_3*i1_G1_3_0_7 + e_4*i1_G1_4_0_7;
  const T G_1_7 = e_0*i1_G1_0_1_7 + e_1*i1_G1_1_1_7 + i1_G0_1_7 + i1_Jpsi_1_7;
  const T h_0 = tm1_37*wB_1 - tm1_38*tm1_39 + tm1_40*wB_1 - tm1_41*wB_2;
  const T h_1 = -tm1_37*wB_0 - tm1_40*wB_0 + 2.0*tm1_42*wB_2 + tm1_43*wB_2;
  const T h_2 = tm1_38*tm1_45 + tm1_41*wB_0 - tm1_42*tm1_44 - tm1_43*wB_1;
  const T h_3 = -ed_2*tm1_46 - ed_3*tm1_47 - ed_4*tm1_48 - ed_5*tm1_49 - ed_6*tm1_50 - ed_7*tm1_51 - tm1_39*(ed_0*(e_5*i1_X2_40_2_0 + e_6*i1_X2_48_2_0 + e_7*i1_X2_56_2_0) + ed_1*(e_5*i1_X2_41_2_0 + e_6*i1_X2_49_2_0 + e_7*i1_X2_57_2_0)) - tm1_44*(ed_0*(e_2*i1_X2_16_1_0 + e_3*i1_X2_24_1_0 + e_4*i1_X2_32_1_0) + ed_1*(e_2*i1_X2_17_1_0 + e_3*i1_X2_25_1_0 + e_4*i1_X2_33_1_0)) - tm1_45*tm1_52 + 2.0*tm1_55*wB_0 - tm1_59*wB_2 + tm1_66*wB_1;
  const T h_4 = -ed_2*tm1_67 - ed_3*tm1_68 - ed_4*tm1_69 - tm1_39*(ed_2*(e_5*i1_X2_42_2_1 + e_6*i1_X2_50_2_1 + e_7*i1_X2_58_2_1) + ed_3*(e_5*i1_X2_43_2_1 + e_6*i1_X2_51_2_1 + e_7*i1_X2_59_2_1) + ed_4*(e_5*i1_X2_44_2_1 + e_6*i1_X2_52_2_1 + e_7*i1_X2_60_2_1)) - tm1_44*tm1_53 - tm1_45*(ed_2*(e_0*i1_X2_2_0_1 + e_1*i1_X2_10_0_1 + i1_X1_2_0_1) + ed_3*(e_0*i1_X2_3_0_1 + e_1*i1_X2_11_0_1 + i1_X1_3_0_1) + ed_4*(e_0*i1_X2_4_0_1 + e_1*i1_X2_12_0_1 + i1_X1_4_0_1)) + 2.0*tm1_55*wB_1 - tm1_66*wB_0 + tm1_70*wB_2;
  const T h_5 = -ed_5*tm1_71 - ed_6*tm1_72 - ed_7*tm1_73 - tm1_39*tm1_54 - tm1_44*(ed_5*(e_2*i1_X2_21_1_2 + e_3*i1_X2_29_1_2 + e_4*i1_X2_37_1_2) + ed_6*(e_2*i1_X2_22_1_2 + e_3*i1_X2_30_1_2 + e_4*i1_X2_38_1_2) + ed_7*(e_2*i1_X2_23_1_2 + e_3*i1_X2_31_1_2 + e_4*i1_X2_39_1_2)) - tm1_45*(ed_5*(e_0*i1_X2_5_0_2 + e_1*i1_X2_13_0_2 + i1_X1_5_0_2) + ed_6*(e_0*i1_X2_6_0_2 + e_1*i1_X2_14_0_2 + i1_X1_6_0_2) + ed_7*(e_0*i1_X2_7_0_2 + e_1*i1_X2_15_0_2 + i1_X1_7_0_2)) + 2.0*tm1_55*wB_2 + tm1_59*wB_0 - tm1_70*wB_1;
  const T h_6 = tm1_18*tm1_76 + tm1_22*tm1_77 + tm1_39*(ed_2*i1_cw_16_2_0 + ed_3*i1_cw_24_2_0 + ed_4*i1_cw_32_2_0) + tm1_44*(ed_5*i1_cw_40_1_0 + ed_6*i1_cw_48_1_0 + ed_7*i1_cw_56_1_0) + tm1_74*tm1_75 - tm1_75*tm1_80;
  const T h_7 = tm1_19*tm1_76 + tm1_23*tm1_77 + tm1_39*(ed_2*i1_cw_17_2_0 + ed_3*i1_cw_25_2_0 + ed_4*i1_cw_33_2_0) + tm1_44*(ed_5*i1_cw_41_1_0 + ed_6*i1_cw_49_1_0 + ed_7*i1_cw_57_1_0) + tm1_74*tm1_81 - tm1_80*tm1_81;
  const T h_8 = tm1_11*tm1_78 - tm1_11*tm1_80 + tm1_32*tm1_82 + tm1_39*(ed_0*i1_cw_2_2_0 + ed_1*i1_cw_10_2_0) + tm1_45*(ed_5*i1_cw_42_0_0 + ed_6*i1_cw_50_0_0 + ed_7*i1_cw_58_0_0) + tm1_46*wB_0 + tm1_67*wB_1 + tm1_76*(i1_X1_2_0_1 + tm1_56) + wB_0*(ed_5*i1_be_21_0_0 + ed_6*i1_be_22_0_0 + ed_7*i1_be_23_0_0);
  const T h_9 = tm1_13*tm1_78 - tm1_13*tm1_80 + tm1_33*tm1_82 + tm1_39*(ed_0*i1_cw_3_2_0 + ed_1*i1_cw_11_2_0) + tm1_45*(ed_5*i1_cw_43_0_0 + ed_6*i1_cw_51_0_0 + ed_7*i1_cw_59_0_0) + tm1_47*wB_0 + tm1_68*wB_1 + tm1_76*(i1_X1_3_0_1 + tm1_57) + wB_0*(ed_5*i1_be_29_0_0 + ed_6*i1_be_30_0_0 + ed_7*i1_be_31_0_0);
  const T h_10 = tm1_15*tm1_78 - tm1_15*tm1_80 + tm1_34*tm1_82 + tm1_39*(ed_0*i1_cw_4_2_0 + ed_1*i1_cw_12_2_0) + tm1_45*(ed_5*i1_cw_44_0_0 + ed_6*i1_cw_52_0_0 + ed_7*i1_cw_60_0_0) + tm1_48*wB_0 + tm1_69*wB_1 + tm1_76*(i1_X1_4_0_1 + tm1_58) + wB_0*(ed_5*i1_be_37_0_0 + ed_6*i1_be_38_0_0 + ed_7*i1_be_39_0_0);
  const T h_11 = tm1_4*tm1_79 - tm1_4*tm1_80 + tm1_44*(ed_0*i1_cw_5_1_0 + ed_1*i1_cw_13_1_0) + tm1_45*(ed_2*i1_cw_21_0_0 + ed_3*i1_cw_29_0_0 + ed_4*i1_cw_37_0_0) + tm1_49*wB_0 + tm1_60*tm1_82 + tm1_71*wB_2 + tm1_77*(i1_X1_5_0_2 + tm1_63) + wB_0*(ed_2*i1_be_42_0_0 + ed_3*i1_be_43_0_0 + ed_4*i1_be_44_0_0);
  const T h_12 = tm1_44*(ed_0*i1_cw_6_1_0 + ed_1*i1_cw_14_1_0) + tm1_45*(ed_2*i1_cw_22_0_0 + ed_3*i1_cw_30_0_0 + ed_4*i1_cw_38_0_0) + tm1_50*wB_0 + tm1_6*tm1_79 - tm1_6*tm1_80 + tm1_61*tm1_82 + tm1_72*wB_2 + tm1_77*(i1_X1_6_0_2 + tm1_64) + wB_0*(ed_2*i1_be_50_0_0 + ed_3*i1_be_51_0_0 + ed_4*i1_be_52_0_0);
  const T h_13 = tm1_44*(ed_0*i1_cw_7_1_0 + ed_1*i1_cw_15_1_0) + tm1_45*(ed_2*i1_cw_23_0_0 + ed_3*i1_cw_31_0_0 + ed_4*i1_cw_39_0_0) + tm1_51*wB_0 + tm1_62*tm1_82 + tm1_73*wB_2 + tm1_77*(i1_X1_7_0_2 + tm1_65) + tm1_79*tm1_8 - tm1_8*tm1_80 + wB_0*(ed_2*i1_be_58_0_0 + ed_3*i1_be_59_0_0 + ed_4*i1_be_60_0_0);
  // gen_k = -h_k - M_k acc over the non-zero entries of M_k and acc (+ gravity).
  gen[0] = -h_0;
  gen[1] = -h_1;
  gen[2] = -h_2;
  gen[3] = -h_3;
  gen[4] = -h_4;
  gen[5] = -h_5;
  gen[6] = -h_6;
  gen[7] = -h_7;
  gen[8] = -h_8;
  gen[9] = -h_9;
  gen[10] = -h_10;
  gen[11] = -h_11;
  gen[12] = -h_12;
  gen[13] = -h_13;
  Mk(0, 0) = inv.mass;
  Mk(0, 4) = c_2;
  Mk(0, 5) = -c_1;
  Mk(0, 6) = inv.C1(0, 0);
  Mk(0, 7) = inv.C1(0, 1);
  Mk(1, 1) = inv.mass;
  Mk(1, 3) = -c_2;
  Mk(1, 5) = c_0;
  Mk(1, 8) = inv.C1(1, 2);
  Mk(1, 9) = inv.C1(1, 3);
  Mk(1, 10) = inv.C1(1, 4);
  Mk(2, 2) = inv.mass;
  Mk(2, 3) = c_1;
  Mk(2, 4) = -c_0;
  Mk(2, 11) = inv.C1(2, 5);
  Mk(2, 12) = inv.C1(2, 6);
  Mk(2, 13) = inv.C1(2, 7);
  Mk(3, 3) = J_00;
  Mk(3, 4) = J_01;
  Mk(3, 5) = J_02;
  Mk(3, 8) = G_0_2;
  Mk(3, 9) = G_0_3;
  Mk(3, 10) = G_0_4;
  Mk(3, 11) = G_0_5;
  Mk(3, 12) = G_0_6;
  Mk(3, 13) = G_0_7;
  Mk(4, 4) = J_11;
  Mk(4, 5) = J_12;
  Mk(4, 6) = G_1_0;
  Mk(4, 7) = G_1_1;
  Mk(4, 11) = G_1_5;
  Mk(4, 12) = G_1_6;
  Mk(4, 13) = G_1_7;
  Mk(5, 5) = J_22;
  Mk(5, 6) = G_2_0;
  Mk(5, 7) = G_2_1;
  Mk(5, 8) = G_2_2;
  Mk(5, 9) = G_2_3;
  Mk(5, 10) = G_2_4;
  Mk(6, 6) = inv.Me(0, 0);
  Mk(6, 7) = inv.Me(0, 1);
  Mk(7, 7) = inv.Me(1, 1);
  Mk(8, 8) = inv.Me(2, 2);
  Mk(8, 9) = inv.Me(2, 3);
  Mk(8, 10) = inv.Me(2, 4);
  Mk(9, 9) = inv.Me(3, 3);
  Mk(9, 10) = inv.Me(3, 4);
  Mk(10, 10) = inv.Me(4, 4);
  Mk(11, 11) = inv.Me(5, 5);
  Mk(11, 12) = inv.Me(5, 6);
  Mk(11, 13) = inv.Me(5, 7);
  Mk(12, 12) = inv.Me(6, 6);
  Mk(12, 13) = inv.Me(6, 7);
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
    out.kinetic += 0.5 * (2.0*G_2_0*nu5*nu6 + 2.0*G_2_1*nu5*nu7 + 2.0*G_2_2*nu5*nu8 + 2.0*G_2_3*nu5*nu9 + 2.0*G_2_4*nu10*nu5 + J_22*(nu5)*(nu5) + inv.Me(0, 0)*(nu6)*(nu6) + 2.0*inv.Me(0, 1)*nu6*nu7 + inv.Me(1, 1)*(nu7)*(nu7) + inv.Me(2, 2)*(nu8)*(nu8) + 2.0*inv.Me(2, 3)*nu8*nu9 + 2.0*inv.Me(2, 4)*nu10*nu8 + inv.Me(3, 3)*(nu9)*(nu9) + 2.0*inv.Me(3, 4)*nu10*nu9 + inv.Me(4, 4)*(nu10)*(nu10) + inv.Me(5, 5)*(nu11)*(nu11) + 2.0*inv.Me(5, 6)*nu11*nu12 + 2.0*inv.Me(5, 7)*nu11*nu13 + inv.Me(6, 6)*(nu12)*(nu12) + 2.0*inv.Me(6, 7)*nu12*nu13 + inv.Me(7, 7)*(nu13)*(nu13));
  }

  // Stiffness, geometric stiffening (gradient of the membrane energy), damping: numeric model data.
  const BeamModalData& md = *bm.modal;
  Eigen::Matrix<T, 8, 1> g;
  g[0] = eta[0]*md.K(0, 0) + eta[1]*md.K(0, 1);
  g[1] = eta[0]*md.K(1, 0) + eta[1]*md.K(1, 1);
  g[2] = eta[2]*md.K(2, 2) + eta[3]*md.K(2, 3) + eta[4]*md.K(2, 4);
  g[3] = eta[2]*md.K(3, 2) + eta[3]*md.K(3, 3) + eta[4]*md.K(3, 4);
  g[4] = eta[2]*md.K(4, 2) + eta[3]*md.K(4, 3) + eta[4]*md.K(4, 4);
  g[5] = eta[5]*md.K(5, 5) + eta[6]*md.K(5, 6) + eta[7]*md.K(5, 7);
  g[6] = eta[5]*md.K(6, 5) + eta[6]*md.K(6, 6) + eta[7]*md.K(6, 7);
  g[7] = eta[5]*md.K(7, 5) + eta[6]*md.K(7, 6) + eta[7]*md.K(7, 7);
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
  for (int r = 0; r < 8; ++r) {
    const T damp = md.damping[r] * etad[r];
    out.F[1 + r] -= damp;
    out.power_damping -= damp * etad[r];
  }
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
  const T mc1_6_7 = Mk(6, 7);
  const T mc1_7_7 = Mk(7, 7);
  const T mc1_8_8 = Mk(8, 8);
  const T mc1_8_9 = Mk(8, 9);
  const T mc1_8_10 = Mk(8, 10);
  const T mc1_9_9 = Mk(9, 9);
  const T mc1_9_10 = Mk(9, 10);
  const T mc1_10_10 = Mk(10, 10);
  const T mc1_11_11 = Mk(11, 11);
  const T mc1_11_12 = Mk(11, 12);
  const T mc1_11_13 = Mk(11, 13);
  const T mc1_12_12 = Mk(12, 12);
  const T mc1_12_13 = Mk(12, 13);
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
  out.B(1, 2) = mc1_6_7;
  out.B(2, 2) = mc1_7_7;
  out.B(0, 2) = mc1_5_7;
  out.B(3, 3) = mc1_8_8;
  out.B(0, 3) = mc1_5_8;
  out.B(3, 4) = mc1_8_9;
  out.B(4, 4) = mc1_9_9;
  out.B(0, 4) = mc1_5_9;
  out.B(3, 5) = mc1_8_10;
  out.B(4, 5) = mc1_9_10;
  out.B(5, 5) = mc1_10_10;
  out.B(0, 5) = mc1_5_10;
  out.B(6, 6) = mc1_11_11;
  out.B(6, 7) = mc1_11_12;
  out.B(7, 7) = mc1_12_12;
  out.B(6, 8) = mc1_11_13;
  out.B(7, 8) = mc1_12_13;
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
  evaluate_steps::outward0(mb_, q, opt, out, 0, ws.Mk0, ws.gen0);
  evaluate_steps::outward1(mb_, q, opt, out, 1, ws.Mk1, ws.gen1, 0, 1);
  evaluate_steps::inward1(out, 1, ws.Mk1, ws.gen1, ws.Mk0, ws.gen0, {{1, 2, 3, 4, 5, 6, 7, 8}});
  evaluate_steps::inward0(out, 0, ws.Mk0, ws.gen0, {{0}});

  out.B.template triangularView<Eigen::StrictlyLower>() = out.B.transpose();

  // Reduced system: b y' = f with the prescribed accelerations on the right-hand side.
  out.b = out.B.template bottomRightCorner<kNy, kNy>();
  out.f = out.F.template tail<kNy>();
  out.f.template segment<8>(0).noalias() -= out.B.template block<8, 1>(1, 0) * kin.ud_p.template segment<1>(0);
}

}  // namespace kanegen::generated::kane_beam
