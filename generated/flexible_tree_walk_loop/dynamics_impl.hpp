// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: flexible_tree_walk_loop
// Model content hash (SHA-256): cd9fe336818937b7a41ef5e3508b7beafcffffc9d3e2d9a4a551f1f705feb64a
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 724 (before CSE 6286), dynamics 5585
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

#include "flexible_tree_walk_loop/kinematics.hpp"

#include "kanegen/engine/membrane.hpp"

#include "kanegen/engine/column_walk.hpp"

namespace kanegen::generated::flexible_tree_walk_loop {

namespace evaluate_steps {

// The tree as the column walk's loop reads it (generator/kanegen_gen/composite.py: the form above its
// limit, or --column-walk loop): parent, first modal speed, modes, joint speeds in kin.S's column order.
constexpr detail::WalkBody kWalkBodies[kBodies] = {
    {0, 0, 0, 2, {{0, 2, 0, 0, 0, 0}}},
    {1, 3, 6, 0, {{0, 0, 0, 0, 0, 0}}},
    {2, 9, 6, 1, {{1, 0, 0, 0, 0, 0}}},
    {3, 0, 0, 0, {{0, 0, 0, 0, 0, 0}}},
};

// Body 1 (hub) on the way out: M_k and gen_k into the workspace, its energies, stiffness,
// membrane and damping forces into out. 2 operations for acc, v_B, w_B, g_B.
template <class T>
void outward0([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
              [[maybe_unused]] const EvalOptions& opt, DynamicsT<T>& out, [[maybe_unused]] const int k,
              [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk, Eigen::Matrix<T, 6, 1>& gen,
              [[maybe_unused]] const double* pk) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const Vec3T gravity(0.0, 0.0, -9.81);
  const auto R0_10 = kin.R_WB[0](1, 0);
  const auto R0_11 = kin.R_WB[0](1, 1);
  const auto v0_1 = kin.v_WBo[0][1];
  const auto w0_2 = kin.w_WB[0][2];
  const BodyModel& bm = mb_.bodies[0];
  [[maybe_unused]] const BodyInvariants& inv = *bm.invariants;  // what is not in pk (M_k's constant entries)
  const T vB0_0_0 = R0_10*v0_1;
  const T vB0_1_0 = R0_11*v0_1;
  const T wB0_2_0 = w0_2;
  const Vec3T w_B(0, 0, wB0_2_0);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 0 operations.
  const double i0_Js_2_2 = pk[0];  // inv.J_slab(2, 2)
  const double i0_c0_2_0 = pk[1];  // inv.c0[2]
  const T c_2 = i0_c0_2_0;
  const T J_22 = i0_Js_2_2;
  const Vec3T c_B(0, 0, c_2);
  // gen_k = -h_k - M_k acc over the non-zero entries of M_k and acc (+ gravity).
  gen[0] = 0;
  gen[1] = 0;
  gen[2] = 0;
  gen[3] = 0;
  gen[4] = 0;
  gen[5] = 0;
  Mk(0, 0) = inv.mass;
  Mk(1, 1) = inv.mass;
  Mk(5, 5) = J_22;
  const Vec3T g_B(0, 0, -9.81);
  gen.template head<3>() += inv.mass * g_B;
  gen.template segment<3>(3) += c_B.cross(g_B);
  if (opt.kinetic_energy) {
    const T nu0 = vB0_0_0;
    const T nu1 = vB0_1_0;
    const T nu5 = wB0_2_0;
    out.kinetic += 0.5 * (J_22*(nu5)*(nu5) + inv.mass*(nu0)*(nu0) + inv.mass*(nu1)*(nu1));
  }
  out.potential -= gravity.dot(inv.mass * kin.p_WBo[0] + kin.R_WB[0] * c_B);
}

// Body 2 (beam1) on the way out: M_k and gen_k into the workspace, its energies, stiffness,
// membrane and damping forces into out. 21 operations for acc, v_B, w_B, g_B.
template <class T>
void outward1([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
              [[maybe_unused]] const EvalOptions& opt, DynamicsT<T>& out, [[maybe_unused]] const int k,
              [[maybe_unused]] Eigen::Matrix<T, 12, 12>& Mk, Eigen::Matrix<T, 12, 1>& gen,
              [[maybe_unused]] const int modal_coord, [[maybe_unused]] const int modal_speed,
              [[maybe_unused]] const double* pk) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const Vec3T gravity(0.0, 0.0, -9.81);
  const auto R1_00 = kin.R_WB[1](0, 0);
  const auto R1_01 = kin.R_WB[1](0, 1);
  const auto R1_02 = kin.R_WB[1](0, 2);
  const auto R1_10 = kin.R_WB[1](1, 0);
  const auto R1_11 = kin.R_WB[1](1, 1);
  const auto R1_12 = kin.R_WB[1](1, 2);
  const auto a1_0 = kin.a_bias[1][0];
  const auto a1_1 = kin.a_bias[1][1];
  const auto v1_0 = kin.v_WBo[1][0];
  const auto v1_1 = kin.v_WBo[1][1];
  const auto w1_2 = kin.w_WB[1][2];
  const BodyModel& bm = mb_.bodies[1];
  [[maybe_unused]] const BodyInvariants& inv = *bm.invariants;  // what is not in pk (M_k's constant entries)
  const T acc1_0_0 = R1_00*a1_0 + R1_10*a1_1;
  const T acc1_1_0 = R1_01*a1_0 + R1_11*a1_1;
  const T acc1_2_0 = R1_02*a1_0 + R1_12*a1_1;
  const T vB1_0_0 = R1_00*v1_0 + R1_10*v1_1;
  const T vB1_1_0 = R1_01*v1_0 + R1_11*v1_1;
  const T vB1_2_0 = R1_02*v1_0 + R1_12*v1_1;
  const T wB1_0_0 = -0.29552020666133955*w1_2;
  const T wB1_2_0 = 0.955336489125606*w1_2;
  const Vec3T w_B(wB1_0_0, 0, wB1_2_0);
  const Eigen::Map<const Eigen::Matrix<T, 6, 1>> eta(q + 2);
  const Eigen::Matrix<T, 6, 1> etad = kin.u.template segment<6>(3);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 261 operations.
  const T e_0 = eta[0];
  const T e_2 = eta[2];
  const T e_3 = eta[3];
  const T e_4 = eta[4];
  const T e_5 = eta[5];
  const T ed_0 = etad[0];
  const T ed_1 = etad[1];
  const T ed_2 = etad[2];
  const T ed_3 = etad[3];
  const T ed_4 = etad[4];
  const T ed_5 = etad[5];
  const T wB_0 = w_B[0];
  const T wB_2 = w_B[2];
  const double i1_A_4_0_2 = pk[0];  // inv.A[4](0, 2)
  const double i1_A_4_2_0 = pk[1];  // inv.A[4](2, 0)
  const double i1_A_5_0_2 = pk[2];  // inv.A[5](0, 2)
  const double i1_A_5_2_0 = pk[3];  // inv.A[5](2, 0)
  const double i1_C1_0_0 = pk[4];  // inv.C1(0, 0)
  const double i1_C1_1_2 = pk[5];  // inv.C1(1, 2)
  const double i1_C1_1_3 = pk[6];  // inv.C1(1, 3)
  const double i1_C1_2_4 = pk[7];  // inv.C1(2, 4)
  const double i1_C1_2_5 = pk[8];  // inv.C1(2, 5)
  const double i1_G0_1_4 = pk[9];  // inv.Gamma0(1, 4)
  const double i1_G0_1_5 = pk[10];  // inv.Gamma0(1, 5)
  const double i1_G0_2_2 = pk[11];  // inv.Gamma0(2, 2)
  const double i1_G0_2_3 = pk[12];  // inv.Gamma0(2, 3)
  const double i1_G1_0_1_4 = pk[13];  // inv.Gamma1[0](1, 4)
  const double i1_G1_0_1_5 = pk[14];  // inv.Gamma1[0](1, 5)
  const double i1_G1_0_2_2 = pk[15];  // inv.Gamma1[0](2, 2)
  const double i1_G1_0_2_3 = pk[16];  // inv.Gamma1[0](2, 3)
  const double i1_G1_2_0_4 = pk[17];  // inv.Gamma1[2](0, 4)
  const double i1_G1_2_0_5 = pk[18];  // inv.Gamma1[2](0, 5)
  const double i1_G1_2_2_0 = pk[19];  // inv.Gamma1[2](2, 0)
  const double i1_G1_3_0_4 = pk[20];  // inv.Gamma1[3](0, 4)
  const double i1_G1_3_0_5 = pk[21];  // inv.Gamma1[3](0, 5)
  const double i1_G1_3_2_0 = pk[22];  // inv.Gamma1[3](2, 0)
  const double i1_G1_4_0_2 = pk[23];  // inv.Gamma1[4](0, 2)
  const double i1_G1_4_0_3 = pk[24];  // inv.Gamma1[4](0, 3)
  const double i1_G1_4_1_0 = pk[25];  // inv.Gamma1[4](1, 0)
  const double i1_G1_5_0_2 = pk[26];  // inv.Gamma1[5](0, 2)
  const double i1_G1_5_0_3 = pk[27];  // inv.Gamma1[5](0, 3)
  const double i1_G1_5_1_0 = pk[28];  // inv.Gamma1[5](1, 0)
  const double i1_Jpsi_0_1 = pk[29];  // inv.Jpsi(0, 1)
  const double i1_Jpsi_1_4 = pk[30];  // inv.Jpsi(1, 4)
  const double i1_Jpsi_1_5 = pk[31];  // inv.Jpsi(1, 5)
  const double i1_Jpsi_2_2 = pk[32];  // inv.Jpsi(2, 2)
  const double i1_Jpsi_2_3 = pk[33];  // inv.Jpsi(2, 3)
  const double i1_Js_0_0 = pk[34];  // inv.J_slab(0, 0)
  const double i1_Js_2_2 = pk[35];  // inv.J_slab(2, 2)
  const double i1_X0_0_0 = pk[36];  // inv.X0(0, 0)
  const double i1_X1_0_0_0 = pk[37];  // inv.X1[0](0, 0)
  const double i1_X1_2_0_1 = pk[38];  // inv.X1[2](0, 1)
  const double i1_X1_3_0_1 = pk[39];  // inv.X1[3](0, 1)
  const double i1_X1_4_0_2 = pk[40];  // inv.X1[4](0, 2)
  const double i1_X1_5_0_2 = pk[41];  // inv.X1[5](0, 2)
  const double i1_X2_0_0_0 = pk[42];  // inv.X2[0](0, 0)
  const double i1_X2_12_1_0 = pk[43];  // inv.X2[12](1, 0)
  const double i1_X2_14_1_1 = pk[44];  // inv.X2[14](1, 1)
  const double i1_X2_15_1_1 = pk[45];  // inv.X2[15](1, 1)
  const double i1_X2_16_1_2 = pk[46];  // inv.X2[16](1, 2)
  const double i1_X2_17_1_2 = pk[47];  // inv.X2[17](1, 2)
  const double i1_X2_18_1_0 = pk[48];  // inv.X2[18](1, 0)
  const double i1_X2_20_1_1 = pk[49];  // inv.X2[20](1, 1)
  const double i1_X2_21_1_1 = pk[50];  // inv.X2[21](1, 1)
  const double i1_X2_22_1_2 = pk[51];  // inv.X2[22](1, 2)
  const double i1_X2_23_1_2 = pk[52];  // inv.X2[23](1, 2)
  const double i1_X2_24_2_0 = pk[53];  // inv.X2[24](2, 0)
  const double i1_X2_28_2_2 = pk[54];  // inv.X2[28](2, 2)
  const double i1_X2_29_2_2 = pk[55];  // inv.X2[29](2, 2)
  const double i1_X2_30_2_0 = pk[56];  // inv.X2[30](2, 0)
  const double i1_X2_34_2_2 = pk[57];  // inv.X2[34](2, 2)
  const double i1_X2_35_2_2 = pk[58];  // inv.X2[35](2, 2)
  const double i1_X2_4_0_2 = pk[59];  // inv.X2[4](0, 2)
  const double i1_X2_5_0_2 = pk[60];  // inv.X2[5](0, 2)
  const double i1_be_10_2_0 = pk[61];  // inv.beta[10][2]
  const double i1_be_11_2_0 = pk[62];  // inv.beta[11][2]
  const double i1_be_16_0_0 = pk[63];  // inv.beta[16][0]
  const double i1_be_17_0_0 = pk[64];  // inv.beta[17][0]
  const double i1_be_22_0_0 = pk[65];  // inv.beta[22][0]
  const double i1_be_23_0_0 = pk[66];  // inv.beta[23][0]
  const double i1_be_25_2_0 = pk[67];  // inv.beta[25][2]
  const double i1_be_26_0_0 = pk[68];  // inv.beta[26][0]
  const double i1_be_27_0_0 = pk[69];  // inv.beta[27][0]
  const double i1_be_31_2_0 = pk[70];  // inv.beta[31][2]
  const double i1_be_32_0_0 = pk[71];  // inv.beta[32][0]
  const double i1_be_33_0_0 = pk[72];  // inv.beta[33][0]
  const double i1_c0_0_0 = pk[73];  // inv.c0[0]
  const double i1_cw_12_2_0 = pk[74];  // inv.w[12][2]
  const double i1_cw_16_0_0 = pk[75];  // inv.w[16][0]
  const double i1_cw_17_0_0 = pk[76];  // inv.w[17][0]
  const double i1_cw_18_2_0 = pk[77];  // inv.w[18][2]
  const double i1_cw_22_0_0 = pk[78];  // inv.w[22][0]
  const double i1_cw_23_0_0 = pk[79];  // inv.w[23][0]
  const double i1_cw_26_0_0 = pk[80];  // inv.w[26][0]
  const double i1_cw_27_0_0 = pk[81];  // inv.w[27][0]
  const double i1_cw_2_2_0 = pk[82];  // inv.w[2][2]
  const double i1_cw_32_0_0 = pk[83];  // inv.w[32][0]
  const double i1_cw_33_0_0 = pk[84];  // inv.w[33][0]
  const double i1_cw_3_2_0 = pk[85];  // inv.w[3][2]
  const T tm1_0 = e_0*i1_C1_0_0 + i1_c0_0_0;
  const T tm1_1 = e_2*i1_C1_1_2 + e_3*i1_C1_1_3;
  const T tm1_2 = e_4*i1_C1_2_4 + e_5*i1_C1_2_5;
  const T tm1_3 = e_4*i1_X2_28_2_2 + e_5*i1_X2_29_2_2;
  const T tm1_4 = e_4*i1_X2_34_2_2 + e_5*i1_X2_35_2_2;
  const T tm1_5 = e_2*i1_X2_14_1_1 + e_3*i1_X2_15_1_1;
  const T tm1_6 = e_2*i1_X2_20_1_1 + e_3*i1_X2_21_1_1;
  const T tm1_7 = e_2*tm1_5 + e_3*tm1_6;
  const T tm1_8 = e_4*i1_X2_4_0_2 + e_5*i1_X2_5_0_2;
  const T tm1_9 = 2.0*ed_2*i1_C1_1_2 + 2.0*ed_3*i1_C1_1_3;
  const T tm1_10 = tm1_0*wB_2 - tm1_2*wB_0;
  const T tm1_11 = 2.0*wB_0;
  const T tm1_12 = (wB_0)*(wB_0);
  const T tm1_13 = (wB_2)*(wB_2);
  const T tm1_14 = i1_A_4_0_2*wB_2;
  const T tm1_15 = i1_A_5_0_2*wB_2;
  const T tm1_16 = e_0*i1_X2_0_0_0 + i1_X1_0_0_0;
  const T tm1_17 = ed_0*tm1_16;
  const T tm1_18 = 2.0*wB_2;
  const T tm1_19 = ed_0*tm1_18;
  const T tm1_20 = ed_4*tm1_3 + ed_5*tm1_4;
  const T tm1_21 = ed_2*tm1_5 + ed_3*tm1_6 + tm1_17 + tm1_20;
  const T tm1_22 = wB_0*(-e_0*e_2*i1_X2_12_1_0 - e_0*e_3*i1_X2_18_1_0 - e_2*i1_X1_2_0_1 - e_3*i1_X1_3_0_1) + wB_2*(-e_2*(e_4*i1_X2_16_1_2 + e_5*i1_X2_17_1_2) - e_3*(e_4*i1_X2_22_1_2 + e_5*i1_X2_23_1_2));
  const T tm1_23 = i1_A_4_2_0*wB_0;
  const T tm1_24 = i1_A_5_2_0*wB_0;
  const T tm1_25 = e_0*i1_X2_24_2_0 + i1_X1_4_0_2;
  const T tm1_26 = e_0*i1_X2_30_2_0 + i1_X1_5_0_2;
  const T tm1_27 = wB_0*wB_2;
  const T tm1_28 = tm1_12 + tm1_13;
  const T tm1_29 = ed_1*wB_2;
  const T c_0 = tm1_0;
  const T c_1 = tm1_1;
  const T c_2 = tm1_2;
  const T J_00 = e_4*tm1_3 + e_5*tm1_4 + i1_Js_0_0 + tm1_7;
  const T J_02 = -e_0*tm1_8 - e_4*i1_X1_4_0_2 - e_5*i1_X1_5_0_2;
  const T J_22 = (e_0)*(e_0)*i1_X2_0_0_0 + 2.0*e_0*i1_X1_0_0_0 + i1_Js_2_2 + i1_X0_0_0 + tm1_7;
  const T G_1_0 = e_4*i1_G1_4_1_0 + e_5*i1_G1_5_1_0;
  const T G_2_0 = e_2*i1_G1_2_2_0 + e_3*i1_G1_3_2_0;
  const T G_0_1 = i1_Jpsi_0_1;
  const T G_0_2 = e_4*i1_G1_4_0_2 + e_5*i1_G1_5_0_2;
  const T G_2_2 = e_0*i1_G1_0_2_2 + i1_G0_2_2 + i1_Jpsi_2_2;
  const T G_0_3 = e_4*i1_G1_4_0_3 + e_5*i1_G1_5_0_3;
  const T G_2_3 = e_0*i1_G1_0_2_3 + i1_G0_2_3 + i1_Jpsi_2_3;
  const T G_0_4 = e_2*i1_G1_2_0_4 + e_3*i1_G1_3_0_4;
  const T G_1_4 = e_0*i1_G1_0_1_4 + i1_G0_1_4 + i1_Jpsi_1_4;
  const T G_0_5 = e_2*i1_G1_2_0_5 + e_3*i1_G1_3_0_5;
  const T G_1_5 = e_0*i1_G1_0_1_5 + i1_G0_1_5 + i1_Jpsi_1_5;
  const T h_0 = -tm1_10*wB_2 - tm1_9*wB_2;
  const T h_1 = 2.0*ed_0*i1_C1_0_0*wB_2 - tm1_1*tm1_12 - tm1_1*tm1_13 - tm1_11*(ed_4*i1_C1_2_4 + ed_5*i1_C1_2_5);
  const T h_2 = tm1_10*wB_0 + tm1_9*wB_0;
  const T h_3 = -ed_4*tm1_14 - ed_5*tm1_15 - tm1_11*tm1_17 - tm1_19*tm1_8 + 2.0*tm1_21*wB_0 - tm1_22*wB_2;
  const T h_5 = -ed_4*tm1_23 - ed_5*tm1_24 - tm1_11*(ed_4*tm1_25 + ed_5*tm1_26) - tm1_18*tm1_20 + 2.0*tm1_21*wB_2 + tm1_22*wB_0;
  const T h_6 = tm1_12*tm1_16 - tm1_16*tm1_28 + tm1_18*(ed_2*i1_cw_12_2_0 + ed_3*i1_cw_18_2_0) + tm1_27*tm1_8;
  const T h_7 = wB_2*(ed_4*i1_be_10_2_0 + ed_5*i1_be_11_2_0);
  const T h_8 = i1_cw_2_2_0*tm1_19 + tm1_11*(ed_4*i1_cw_26_0_0 + ed_5*i1_cw_32_0_0) - tm1_28*tm1_5 + wB_0*(ed_4*i1_be_16_0_0 + ed_5*i1_be_17_0_0);
  const T h_9 = i1_cw_3_2_0*tm1_19 + tm1_11*(ed_4*i1_cw_27_0_0 + ed_5*i1_cw_33_0_0) - tm1_28*tm1_6 + wB_0*(ed_4*i1_be_22_0_0 + ed_5*i1_be_23_0_0);
  const T h_10 = i1_be_25_2_0*tm1_29 + tm1_11*(ed_2*i1_cw_16_0_0 + ed_3*i1_cw_22_0_0) + tm1_13*tm1_3 + tm1_14*wB_0 + tm1_23*wB_2 + tm1_25*tm1_27 - tm1_28*tm1_3 + wB_0*(ed_2*i1_be_26_0_0 + ed_3*i1_be_27_0_0);
  const T h_11 = i1_be_31_2_0*tm1_29 + tm1_11*(ed_2*i1_cw_17_0_0 + ed_3*i1_cw_23_0_0) + tm1_13*tm1_4 + tm1_15*wB_0 + tm1_24*wB_2 + tm1_26*tm1_27 - tm1_28*tm1_4 + wB_0*(ed_2*i1_be_32_0_0 + ed_3*i1_be_33_0_0);
  const Vec3T c_B(c_0, c_1, c_2);
  // gen_k = -h_k - M_k acc over the non-zero entries of M_k and acc (+ gravity).
  const T a0 = acc1_0_0;
  const T a1 = acc1_1_0;
  const T a2 = acc1_2_0;
  gen[0] = -a0*inv.mass - h_0;
  gen[1] = -a1*inv.mass - h_1;
  gen[2] = -a2*inv.mass - h_2;
  gen[3] = a1*c_2 - a2*c_1 - h_3;
  gen[4] = 0;
  gen[5] = a0*c_1 - a1*c_0 - h_5;
  gen[6] = -a0*inv.C1(0, 0) - h_6;
  gen[7] = -h_7;
  gen[8] = -a1*inv.C1(1, 2) - h_8;
  gen[9] = -a1*inv.C1(1, 3) - h_9;
  gen[10] = -a2*inv.C1(2, 4) - h_10;
  gen[11] = -a2*inv.C1(2, 5) - h_11;
  Mk(0, 0) = inv.mass;
  Mk(0, 5) = -c_1;
  Mk(0, 6) = inv.C1(0, 0);
  Mk(1, 1) = inv.mass;
  Mk(1, 3) = -c_2;
  Mk(1, 5) = c_0;
  Mk(1, 8) = inv.C1(1, 2);
  Mk(1, 9) = inv.C1(1, 3);
  Mk(2, 2) = inv.mass;
  Mk(2, 3) = c_1;
  Mk(2, 10) = inv.C1(2, 4);
  Mk(2, 11) = inv.C1(2, 5);
  Mk(3, 3) = J_00;
  Mk(3, 5) = J_02;
  Mk(3, 7) = G_0_1;
  Mk(3, 8) = G_0_2;
  Mk(3, 9) = G_0_3;
  Mk(3, 10) = G_0_4;
  Mk(3, 11) = G_0_5;
  Mk(4, 6) = G_1_0;
  Mk(4, 10) = G_1_4;
  Mk(4, 11) = G_1_5;
  Mk(5, 5) = J_22;
  Mk(5, 6) = G_2_0;
  Mk(5, 8) = G_2_2;
  Mk(5, 9) = G_2_3;
  Mk(6, 6) = inv.Me(0, 0);
  Mk(7, 7) = inv.Me(1, 1);
  Mk(8, 8) = inv.Me(2, 2);
  Mk(9, 9) = inv.Me(3, 3);
  Mk(10, 10) = inv.Me(4, 4);
  Mk(11, 11) = inv.Me(5, 5);
  const Vec3T g_B(2.899053227347741, 0, -9.371850958322195);
  gen.template head<3>() += inv.mass * g_B;
  gen.template segment<3>(3) += c_B.cross(g_B);
  gen.template tail<6>().noalias() += Eigen::Map<const Eigen::Matrix<double, 3, 6>>(inv.C1.data()).transpose() * g_B;
  if (opt.kinetic_energy) {
    const T nu0 = vB1_0_0;
    const T nu1 = vB1_1_0;
    const T nu2 = vB1_2_0;
    const T nu3 = wB1_0_0;
    const T nu5 = wB1_2_0;
    const T nu6 = etad[0];
    const T nu7 = etad[1];
    const T nu8 = etad[2];
    const T nu9 = etad[3];
    const T nu10 = etad[4];
    const T nu11 = etad[5];
    out.kinetic += 0.5 * (2.0*G_0_1*nu3*nu7 + 2.0*G_0_2*nu3*nu8 + 2.0*G_0_3*nu3*nu9 + 2.0*G_0_4*nu10*nu3 + 2.0*G_0_5*nu11*nu3 + 2.0*G_2_0*nu5*nu6 + 2.0*G_2_2*nu5*nu8 + 2.0*G_2_3*nu5*nu9 + J_00*(nu3)*(nu3) + 2.0*J_02*nu3*nu5 + J_22*(nu5)*(nu5) + 2.0*c_0*nu1*nu5 - 2.0*c_1*nu0*nu5 + 2.0*c_1*nu2*nu3 - 2.0*c_2*nu1*nu3 + 2.0*inv.C1(0, 0)*nu0*nu6 + 2.0*inv.C1(1, 2)*nu1*nu8 + 2.0*inv.C1(1, 3)*nu1*nu9 + 2.0*inv.C1(2, 4)*nu10*nu2 + 2.0*inv.C1(2, 5)*nu11*nu2 + inv.Me(0, 0)*(nu6)*(nu6) + inv.Me(1, 1)*(nu7)*(nu7) + inv.Me(2, 2)*(nu8)*(nu8) + inv.Me(3, 3)*(nu9)*(nu9) + inv.Me(4, 4)*(nu10)*(nu10) + inv.Me(5, 5)*(nu11)*(nu11) + inv.mass*(nu0)*(nu0) + inv.mass*(nu1)*(nu1) + inv.mass*(nu2)*(nu2));
  }
  out.potential -= gravity.dot(inv.mass * kin.p_WBo[1] + kin.R_WB[1] * c_B);

  // Stiffness, geometric stiffening (gradient of the membrane energy), damping: numeric model data.
  const BeamModalData& md = *bm.modal;
  Eigen::Matrix<T, 6, 1> g;
  g[0] = eta[0]*md.K(0, 0);
  g[1] = eta[1]*md.K(1, 1);
  g[2] = eta[2]*md.K(2, 2);
  g[3] = eta[3]*md.K(3, 3);
  g[4] = eta[4]*md.K(4, 4);
  g[5] = eta[5]*md.K(5, 5);
  out.strain += 0.5 * eta.dot(g);
  if (opt.geometric_stiffening && mb_.geometric_stiffening) {
    if (opt.membrane == MembraneEnergy::Condensed) {
      {  // axial mode 0: q = eta^T G_a eta, N = k eta_a + q / 2
        const Eigen::MatrixXd& Ga = md.G_axial[0];
        const T ge2 = Ga(2, 2)*eta[2] + Ga(2, 3)*eta[3];
        const T ge3 = Ga(3, 2)*eta[2] + Ga(3, 3)*eta[3];
        const T ge4 = Ga(4, 4)*eta[4] + Ga(4, 5)*eta[5];
        const T ge5 = Ga(5, 4)*eta[4] + Ga(5, 5)*eta[5];
        const T qa = eta[2]*ge2 + eta[3]*ge3 + eta[4]*ge4 + eta[5]*ge5;
        const double ka_inv = md.axial_compliance[0];
        const T Nk = eta[0] + 0.5*ka_inv*qa;  // N / k
        g[0] += 0.5 * qa;
        g[2] += Nk * ge2;
        g[3] += Nk * ge3;
        g[4] += Nk * ge4;
        g[5] += Nk * ge5;
        out.strain += 0.5*eta[0]*qa + 0.125*ka_inv*(qa)*(qa);
      }
    } else {
      Eigen::Matrix<T, 6, 1> scratch;
      add_membrane_forces(bm, opt.membrane, eta, g, out.strain, scratch);
    }
  }
  out.F.template segment<6>(3) -= g;
}

// Body 3 (beam2) on the way out: M_k and gen_k into the workspace, its energies, stiffness,
// membrane and damping forces into out. 60 operations for acc, v_B, w_B, g_B.
template <class T>
void outward2([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
              [[maybe_unused]] const EvalOptions& opt, DynamicsT<T>& out, [[maybe_unused]] const int k,
              [[maybe_unused]] Eigen::Matrix<T, 12, 12>& Mk, Eigen::Matrix<T, 12, 1>& gen,
              [[maybe_unused]] const int modal_coord, [[maybe_unused]] const int modal_speed,
              [[maybe_unused]] const double* pk) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const Vec3T gravity(0.0, 0.0, -9.81);
  const auto R2_00 = kin.R_WB[2](0, 0);
  const auto R2_01 = kin.R_WB[2](0, 1);
  const auto R2_02 = kin.R_WB[2](0, 2);
  const auto R2_10 = kin.R_WB[2](1, 0);
  const auto R2_11 = kin.R_WB[2](1, 1);
  const auto R2_12 = kin.R_WB[2](1, 2);
  const auto R2_20 = kin.R_WB[2](2, 0);
  const auto R2_21 = kin.R_WB[2](2, 1);
  const auto R2_22 = kin.R_WB[2](2, 2);
  const auto a2_0 = kin.a_bias[2][0];
  const auto a2_1 = kin.a_bias[2][1];
  const auto al2_0 = kin.alpha_bias[2][0];
  const auto al2_1 = kin.alpha_bias[2][1];
  const auto al2_2 = kin.alpha_bias[2][2];
  const auto v2_0 = kin.v_WBo[2][0];
  const auto v2_1 = kin.v_WBo[2][1];
  const auto v2_2 = kin.v_WBo[2][2];
  const auto w2_0 = kin.w_WB[2][0];
  const auto w2_1 = kin.w_WB[2][1];
  const auto w2_2 = kin.w_WB[2][2];
  const BodyModel& bm = mb_.bodies[2];
  [[maybe_unused]] const BodyInvariants& inv = *bm.invariants;  // what is not in pk (M_k's constant entries)
  const T acc2_0_0 = R2_00*a2_0 + R2_10*a2_1;
  const T acc2_1_0 = R2_01*a2_0 + R2_11*a2_1;
  const T acc2_2_0 = R2_02*a2_0 + R2_12*a2_1;
  const T acc2_3_0 = R2_00*al2_0 + R2_10*al2_1 + R2_20*al2_2;
  const T acc2_4_0 = R2_01*al2_0 + R2_11*al2_1 + R2_21*al2_2;
  const T acc2_5_0 = R2_02*al2_0 + R2_12*al2_1 + R2_22*al2_2;
  const T vB2_0_0 = R2_00*v2_0 + R2_10*v2_1 + R2_20*v2_2;
  const T vB2_1_0 = R2_01*v2_0 + R2_11*v2_1 + R2_21*v2_2;
  const T vB2_2_0 = R2_02*v2_0 + R2_12*v2_1 + R2_22*v2_2;
  const T wB2_0_0 = R2_00*w2_0 + R2_10*w2_1 + R2_20*w2_2;
  const T wB2_1_0 = R2_01*w2_0 + R2_11*w2_1 + R2_21*w2_2;
  const T wB2_2_0 = R2_02*w2_0 + R2_12*w2_1 + R2_22*w2_2;
  const T gB2_0_0 = -9.81*R2_20;
  const T gB2_1_0 = -9.81*R2_21;
  const T gB2_2_0 = -9.81*R2_22;
  const Vec3T w_B(wB2_0_0, wB2_1_0, wB2_2_0);
  const Eigen::Map<const Eigen::Matrix<T, 6, 1>> eta(q + 8);
  const Eigen::Matrix<T, 6, 1> etad = kin.u.template segment<6>(9);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 414 operations.
  const T e_0 = eta[0];
  const T e_2 = eta[2];
  const T e_3 = eta[3];
  const T e_4 = eta[4];
  const T e_5 = eta[5];
  const T ed_0 = etad[0];
  const T ed_1 = etad[1];
  const T ed_2 = etad[2];
  const T ed_3 = etad[3];
  const T ed_4 = etad[4];
  const T ed_5 = etad[5];
  const T wB_0 = w_B[0];
  const T wB_1 = w_B[1];
  const T wB_2 = w_B[2];
  const double i2_A_1_1_2 = pk[0];  // inv.A[1](1, 2)
  const double i2_A_1_2_1 = pk[1];  // inv.A[1](2, 1)
  const double i2_A_2_0_1 = pk[2];  // inv.A[2](0, 1)
  const double i2_A_2_1_0 = pk[3];  // inv.A[2](1, 0)
  const double i2_A_3_0_1 = pk[4];  // inv.A[3](0, 1)
  const double i2_A_3_1_0 = pk[5];  // inv.A[3](1, 0)
  const double i2_A_4_0_2 = pk[6];  // inv.A[4](0, 2)
  const double i2_A_4_2_0 = pk[7];  // inv.A[4](2, 0)
  const double i2_A_5_0_2 = pk[8];  // inv.A[5](0, 2)
  const double i2_A_5_2_0 = pk[9];  // inv.A[5](2, 0)
  const double i2_C1_0_0 = pk[10];  // inv.C1(0, 0)
  const double i2_C1_1_2 = pk[11];  // inv.C1(1, 2)
  const double i2_C1_1_3 = pk[12];  // inv.C1(1, 3)
  const double i2_C1_2_4 = pk[13];  // inv.C1(2, 4)
  const double i2_C1_2_5 = pk[14];  // inv.C1(2, 5)
  const double i2_G0_1_4 = pk[15];  // inv.Gamma0(1, 4)
  const double i2_G0_1_5 = pk[16];  // inv.Gamma0(1, 5)
  const double i2_G0_2_2 = pk[17];  // inv.Gamma0(2, 2)
  const double i2_G0_2_3 = pk[18];  // inv.Gamma0(2, 3)
  const double i2_G1_0_1_4 = pk[19];  // inv.Gamma1[0](1, 4)
  const double i2_G1_0_1_5 = pk[20];  // inv.Gamma1[0](1, 5)
  const double i2_G1_0_2_2 = pk[21];  // inv.Gamma1[0](2, 2)
  const double i2_G1_0_2_3 = pk[22];  // inv.Gamma1[0](2, 3)
  const double i2_G1_2_0_4 = pk[23];  // inv.Gamma1[2](0, 4)
  const double i2_G1_2_0_5 = pk[24];  // inv.Gamma1[2](0, 5)
  const double i2_G1_2_2_0 = pk[25];  // inv.Gamma1[2](2, 0)
  const double i2_G1_3_0_4 = pk[26];  // inv.Gamma1[3](0, 4)
  const double i2_G1_3_0_5 = pk[27];  // inv.Gamma1[3](0, 5)
  const double i2_G1_3_2_0 = pk[28];  // inv.Gamma1[3](2, 0)
  const double i2_G1_4_0_2 = pk[29];  // inv.Gamma1[4](0, 2)
  const double i2_G1_4_0_3 = pk[30];  // inv.Gamma1[4](0, 3)
  const double i2_G1_4_1_0 = pk[31];  // inv.Gamma1[4](1, 0)
  const double i2_G1_5_0_2 = pk[32];  // inv.Gamma1[5](0, 2)
  const double i2_G1_5_0_3 = pk[33];  // inv.Gamma1[5](0, 3)
  const double i2_G1_5_1_0 = pk[34];  // inv.Gamma1[5](1, 0)
  const double i2_Jpsi_0_1 = pk[35];  // inv.Jpsi(0, 1)
  const double i2_Jpsi_1_4 = pk[36];  // inv.Jpsi(1, 4)
  const double i2_Jpsi_1_5 = pk[37];  // inv.Jpsi(1, 5)
  const double i2_Jpsi_2_2 = pk[38];  // inv.Jpsi(2, 2)
  const double i2_Jpsi_2_3 = pk[39];  // inv.Jpsi(2, 3)
  const double i2_Js_0_0 = pk[40];  // inv.J_slab(0, 0)
  const double i2_Js_1_1 = pk[41];  // inv.J_slab(1, 1)
  const double i2_Js_2_2 = pk[42];  // inv.J_slab(2, 2)
  const double i2_X0_0_0 = pk[43];  // inv.X0(0, 0)
  const double i2_X1_0_0_0 = pk[44];  // inv.X1[0](0, 0)
  const double i2_X1_2_0_1 = pk[45];  // inv.X1[2](0, 1)
  const double i2_X1_3_0_1 = pk[46];  // inv.X1[3](0, 1)
  const double i2_X1_4_0_2 = pk[47];  // inv.X1[4](0, 2)
  const double i2_X1_5_0_2 = pk[48];  // inv.X1[5](0, 2)
  const double i2_X2_0_0_0 = pk[49];  // inv.X2[0](0, 0)
  const double i2_X2_12_1_0 = pk[50];  // inv.X2[12](1, 0)
  const double i2_X2_14_1_1 = pk[51];  // inv.X2[14](1, 1)
  const double i2_X2_15_1_1 = pk[52];  // inv.X2[15](1, 1)
  const double i2_X2_16_1_2 = pk[53];  // inv.X2[16](1, 2)
  const double i2_X2_17_1_2 = pk[54];  // inv.X2[17](1, 2)
  const double i2_X2_18_1_0 = pk[55];  // inv.X2[18](1, 0)
  const double i2_X2_20_1_1 = pk[56];  // inv.X2[20](1, 1)
  const double i2_X2_21_1_1 = pk[57];  // inv.X2[21](1, 1)
  const double i2_X2_22_1_2 = pk[58];  // inv.X2[22](1, 2)
  const double i2_X2_23_1_2 = pk[59];  // inv.X2[23](1, 2)
  const double i2_X2_24_2_0 = pk[60];  // inv.X2[24](2, 0)
  const double i2_X2_26_2_1 = pk[61];  // inv.X2[26](2, 1)
  const double i2_X2_27_2_1 = pk[62];  // inv.X2[27](2, 1)
  const double i2_X2_28_2_2 = pk[63];  // inv.X2[28](2, 2)
  const double i2_X2_29_2_2 = pk[64];  // inv.X2[29](2, 2)
  const double i2_X2_2_0_1 = pk[65];  // inv.X2[2](0, 1)
  const double i2_X2_30_2_0 = pk[66];  // inv.X2[30](2, 0)
  const double i2_X2_32_2_1 = pk[67];  // inv.X2[32](2, 1)
  const double i2_X2_33_2_1 = pk[68];  // inv.X2[33](2, 1)
  const double i2_X2_34_2_2 = pk[69];  // inv.X2[34](2, 2)
  const double i2_X2_35_2_2 = pk[70];  // inv.X2[35](2, 2)
  const double i2_X2_3_0_1 = pk[71];  // inv.X2[3](0, 1)
  const double i2_X2_4_0_2 = pk[72];  // inv.X2[4](0, 2)
  const double i2_X2_5_0_2 = pk[73];  // inv.X2[5](0, 2)
  const double i2_be_10_2_0 = pk[74];  // inv.beta[10][2]
  const double i2_be_11_2_0 = pk[75];  // inv.beta[11][2]
  const double i2_be_13_1_0 = pk[76];  // inv.beta[13][1]
  const double i2_be_16_0_0 = pk[77];  // inv.beta[16][0]
  const double i2_be_17_0_0 = pk[78];  // inv.beta[17][0]
  const double i2_be_19_1_0 = pk[79];  // inv.beta[19][1]
  const double i2_be_22_0_0 = pk[80];  // inv.beta[22][0]
  const double i2_be_23_0_0 = pk[81];  // inv.beta[23][0]
  const double i2_be_25_2_0 = pk[82];  // inv.beta[25][2]
  const double i2_be_26_0_0 = pk[83];  // inv.beta[26][0]
  const double i2_be_27_0_0 = pk[84];  // inv.beta[27][0]
  const double i2_be_31_2_0 = pk[85];  // inv.beta[31][2]
  const double i2_be_32_0_0 = pk[86];  // inv.beta[32][0]
  const double i2_be_33_0_0 = pk[87];  // inv.beta[33][0]
  const double i2_be_8_1_0 = pk[88];  // inv.beta[8][1]
  const double i2_be_9_1_0 = pk[89];  // inv.beta[9][1]
  const double i2_c0_0_0 = pk[90];  // inv.c0[0]
  const double i2_cw_12_2_0 = pk[91];  // inv.w[12][2]
  const double i2_cw_16_0_0 = pk[92];  // inv.w[16][0]
  const double i2_cw_17_0_0 = pk[93];  // inv.w[17][0]
  const double i2_cw_18_2_0 = pk[94];  // inv.w[18][2]
  const double i2_cw_22_0_0 = pk[95];  // inv.w[22][0]
  const double i2_cw_23_0_0 = pk[96];  // inv.w[23][0]
  const double i2_cw_24_1_0 = pk[97];  // inv.w[24][1]
  const double i2_cw_26_0_0 = pk[98];  // inv.w[26][0]
  const double i2_cw_27_0_0 = pk[99];  // inv.w[27][0]
  const double i2_cw_2_2_0 = pk[100];  // inv.w[2][2]
  const double i2_cw_30_1_0 = pk[101];  // inv.w[30][1]
  const double i2_cw_32_0_0 = pk[102];  // inv.w[32][0]
  const double i2_cw_33_0_0 = pk[103];  // inv.w[33][0]
  const double i2_cw_3_2_0 = pk[104];  // inv.w[3][2]
  const double i2_cw_4_1_0 = pk[105];  // inv.w[4][1]
  const double i2_cw_5_1_0 = pk[106];  // inv.w[5][1]
  const T tm2_0 = e_0*i2_C1_0_0 + i2_c0_0_0;
  const T tm2_1 = e_2*i2_C1_1_2 + e_3*i2_C1_1_3;
  const T tm2_2 = e_4*i2_C1_2_4 + e_5*i2_C1_2_5;
  const T tm2_3 = e_4*i2_X2_28_2_2 + e_5*i2_X2_29_2_2;
  const T tm2_4 = e_4*i2_X2_34_2_2 + e_5*i2_X2_35_2_2;
  const T tm2_5 = e_4*tm2_3 + e_5*tm2_4;
  const T tm2_6 = e_2*i2_X2_14_1_1 + e_3*i2_X2_15_1_1;
  const T tm2_7 = e_2*i2_X2_20_1_1 + e_3*i2_X2_21_1_1;
  const T tm2_8 = e_2*tm2_6 + e_3*tm2_7;
  const T tm2_9 = i2_Js_0_0 + tm2_5 + tm2_8;
  const T tm2_10 = e_2*i2_X2_2_0_1 + e_3*i2_X2_3_0_1;
  const T tm2_11 = e_2*i2_X1_2_0_1 + e_3*i2_X1_3_0_1;
  const T tm2_12 = -e_0*tm2_10 - tm2_11;
  const T tm2_13 = e_4*i2_X2_4_0_2 + e_5*i2_X2_5_0_2;
  const T tm2_14 = e_4*i2_X1_4_0_2 + e_5*i2_X1_5_0_2;
  const T tm2_15 = -e_0*tm2_13 - tm2_14;
  const T tm2_16 = (e_0)*(e_0)*i2_X2_0_0_0 + 2.0*e_0*i2_X1_0_0_0 + i2_X0_0_0;
  const T tm2_17 = i2_Js_1_1 + tm2_16 + tm2_5;
  const T tm2_18 = e_4*i2_X2_16_1_2 + e_5*i2_X2_17_1_2;
  const T tm2_19 = e_4*i2_X2_22_1_2 + e_5*i2_X2_23_1_2;
  const T tm2_20 = -e_2*tm2_18 - e_3*tm2_19;
  const T tm2_21 = i2_Js_2_2 + tm2_16 + tm2_8;
  const T tm2_22 = 2.0*ed_4*i2_C1_2_4 + 2.0*ed_5*i2_C1_2_5;
  const T tm2_23 = ed_2*i2_C1_1_2 + ed_3*i2_C1_1_3;
  const T tm2_24 = -tm2_0*wB_1 + tm2_1*wB_0;
  const T tm2_25 = tm2_0*wB_2 - tm2_2*wB_0;
  const T tm2_26 = 2.0*wB_2;
  const T tm2_27 = ed_0*i2_C1_0_0;
  const T tm2_28 = -tm2_1*wB_2 + tm2_2*wB_1;
  const T tm2_29 = 2.0*wB_1;
  const T tm2_30 = i2_A_2_0_1*wB_1;
  const T tm2_31 = i2_A_3_0_1*wB_1;
  const T tm2_32 = i2_A_4_0_2*wB_2;
  const T tm2_33 = i2_A_5_0_2*wB_2;
  const T tm2_34 = e_0*i2_X2_0_0_0 + i2_X1_0_0_0;
  const T tm2_35 = ed_0*tm2_34;
  const T tm2_36 = 2.0*wB_0;
  const T tm2_37 = ed_0*tm2_29;
  const T tm2_38 = ed_0*tm2_26;
  const T tm2_39 = ed_2*tm2_6 + ed_3*tm2_7;
  const T tm2_40 = ed_4*tm2_3 + ed_5*tm2_4;
  const T tm2_41 = tm2_35 + tm2_39 + tm2_40;
  const T tm2_42 = e_0*i2_X2_12_1_0;
  const T tm2_43 = e_0*i2_X2_18_1_0;
  const T tm2_44 = tm2_17*wB_1 + tm2_20*wB_2 + wB_0*(-e_2*tm2_42 - e_3*tm2_43 - tm2_11);
  const T tm2_45 = e_0*i2_X2_24_2_0;
  const T tm2_46 = e_0*i2_X2_30_2_0;
  const T tm2_47 = e_2*i2_X2_26_2_1 + e_3*i2_X2_27_2_1;
  const T tm2_48 = e_2*i2_X2_32_2_1 + e_3*i2_X2_33_2_1;
  const T tm2_49 = tm2_21*wB_2 + wB_0*(-e_4*tm2_45 - e_5*tm2_46 - tm2_14) + wB_1*(-e_4*tm2_47 - e_5*tm2_48);
  const T tm2_50 = i2_A_1_1_2*wB_2;
  const T tm2_51 = i2_A_2_1_0*wB_0;
  const T tm2_52 = i2_A_3_1_0*wB_0;
  const T tm2_53 = i2_X1_2_0_1 + tm2_42;
  const T tm2_54 = i2_X1_3_0_1 + tm2_43;
  const T tm2_55 = tm2_12*wB_1 + tm2_15*wB_2 + tm2_9*wB_0;
  const T tm2_56 = i2_A_1_2_1*wB_1;
  const T tm2_57 = i2_A_4_2_0*wB_0;
  const T tm2_58 = i2_A_5_2_0*wB_0;
  const T tm2_59 = i2_X1_4_0_2 + tm2_45;
  const T tm2_60 = i2_X1_5_0_2 + tm2_46;
  const T tm2_61 = (wB_0)*(wB_0);
  const T tm2_62 = wB_0*wB_1;
  const T tm2_63 = wB_0*wB_2;
  const T tm2_64 = (wB_1)*(wB_1);
  const T tm2_65 = (wB_2)*(wB_2);
  const T tm2_66 = tm2_61 + tm2_64 + tm2_65;
  const T tm2_67 = ed_1*wB_1;
  const T tm2_68 = wB_1*wB_2;
  const T tm2_69 = ed_1*wB_2;
  const T c_0 = tm2_0;
  const T c_1 = tm2_1;
  const T c_2 = tm2_2;
  const T J_00 = tm2_9;
  const T J_01 = tm2_12;
  const T J_02 = tm2_15;
  const T J_11 = tm2_17;
  const T J_12 = tm2_20;
  const T J_22 = tm2_21;
  const T G_1_0 = e_4*i2_G1_4_1_0 + e_5*i2_G1_5_1_0;
  const T G_2_0 = e_2*i2_G1_2_2_0 + e_3*i2_G1_3_2_0;
  const T G_0_1 = i2_Jpsi_0_1;
  const T G_0_2 = e_4*i2_G1_4_0_2 + e_5*i2_G1_5_0_2;
  const T G_2_2 = e_0*i2_G1_0_2_2 + i2_G0_2_2 + i2_Jpsi_2_2;
  const T G_0_3 = e_4*i2_G1_4_0_3 + e_5*i2_G1_5_0_3;
  const T G_2_3 = e_0*i2_G1_0_2_3 + i2_G0_2_3 + i2_Jpsi_2_3;
  const T G_0_4 = e_2*i2_G1_2_0_4 + e_3*i2_G1_3_0_4;
  const T G_1_4 = e_0*i2_G1_0_1_4 + i2_G0_1_4 + i2_Jpsi_1_4;
  const T G_0_5 = e_2*i2_G1_2_0_5 + e_3*i2_G1_3_0_5;
  const T G_1_5 = e_0*i2_G1_0_1_5 + i2_G0_1_5 + i2_Jpsi_1_5;
  const T h_0 = tm2_22*wB_1 - 2.0*tm2_23*wB_2 + tm2_24*wB_1 - tm2_25*wB_2;
  const T h_1 = -tm2_22*wB_0 - tm2_24*wB_0 + tm2_26*tm2_27 + tm2_28*wB_2;
  const T h_2 = 2.0*tm2_23*wB_0 + tm2_25*wB_0 - tm2_27*tm2_29 - tm2_28*wB_1;
  const T h_3 = -ed_2*tm2_30 - ed_3*tm2_31 - ed_4*tm2_32 - ed_5*tm2_33 - tm2_10*tm2_37 - tm2_13*tm2_38 - tm2_35*tm2_36 + 2.0*tm2_41*wB_0 - tm2_44*wB_2 + tm2_49*wB_1;
  const T h_4 = -ed_1*tm2_50 - ed_2*tm2_51 - ed_3*tm2_52 - tm2_26*(ed_2*tm2_18 + ed_3*tm2_19) - tm2_29*tm2_39 - tm2_36*(ed_2*tm2_53 + ed_3*tm2_54) + 2.0*tm2_41*wB_1 - tm2_49*wB_0 + tm2_55*wB_2;
  const T h_5 = -ed_1*tm2_56 - ed_4*tm2_57 - ed_5*tm2_58 - tm2_26*tm2_40 - tm2_29*(ed_4*tm2_47 + ed_5*tm2_48) - tm2_36*(ed_4*tm2_59 + ed_5*tm2_60) + 2.0*tm2_41*wB_2 + tm2_44*wB_0 - tm2_55*wB_1;
  const T h_6 = tm2_10*tm2_62 + tm2_13*tm2_63 + tm2_26*(ed_2*i2_cw_12_2_0 + ed_3*i2_cw_18_2_0) + tm2_29*(ed_4*i2_cw_24_1_0 + ed_5*i2_cw_30_1_0) + tm2_34*tm2_61 - tm2_34*tm2_66;
  const T h_7 = tm2_50*wB_1 + tm2_56*wB_2 + wB_1*(ed_2*i2_be_8_1_0 + ed_3*i2_be_9_1_0) + wB_2*(ed_4*i2_be_10_2_0 + ed_5*i2_be_11_2_0);
  const T h_8 = i2_be_13_1_0*tm2_67 + i2_cw_2_2_0*tm2_38 + tm2_18*tm2_68 + tm2_30*wB_0 + tm2_36*(ed_4*i2_cw_26_0_0 + ed_5*i2_cw_32_0_0) + tm2_51*wB_1 + tm2_53*tm2_62 + tm2_6*tm2_64 - tm2_6*tm2_66 + wB_0*(ed_4*i2_be_16_0_0 + ed_5*i2_be_17_0_0);
  const T h_9 = i2_be_19_1_0*tm2_67 + i2_cw_3_2_0*tm2_38 + tm2_19*tm2_68 + tm2_31*wB_0 + tm2_36*(ed_4*i2_cw_27_0_0 + ed_5*i2_cw_33_0_0) + tm2_52*wB_1 + tm2_54*tm2_62 + tm2_64*tm2_7 - tm2_66*tm2_7 + wB_0*(ed_4*i2_be_22_0_0 + ed_5*i2_be_23_0_0);
  const T h_10 = i2_be_25_2_0*tm2_69 + i2_cw_4_1_0*tm2_37 + tm2_3*tm2_65 - tm2_3*tm2_66 + tm2_32*wB_0 + tm2_36*(ed_2*i2_cw_16_0_0 + ed_3*i2_cw_22_0_0) + tm2_47*tm2_68 + tm2_57*wB_2 + tm2_59*tm2_63 + wB_0*(ed_2*i2_be_26_0_0 + ed_3*i2_be_27_0_0);
  const T h_11 = i2_be_31_2_0*tm2_69 + i2_cw_5_1_0*tm2_37 + tm2_33*wB_0 + tm2_36*(ed_2*i2_cw_17_0_0 + ed_3*i2_cw_23_0_0) + tm2_4*tm2_65 - tm2_4*tm2_66 + tm2_48*tm2_68 + tm2_58*wB_2 + tm2_60*tm2_63 + wB_0*(ed_2*i2_be_32_0_0 + ed_3*i2_be_33_0_0);
  const Vec3T c_B(c_0, c_1, c_2);
  // gen_k = -h_k - M_k acc over the non-zero entries of M_k and acc (+ gravity).
  const T a0 = acc2_0_0;
  const T a1 = acc2_1_0;
  const T a2 = acc2_2_0;
  const T a3 = acc2_3_0;
  const T a4 = acc2_4_0;
  const T a5 = acc2_5_0;
  gen[0] = -a0*inv.mass - a4*c_2 + a5*c_1 - h_0;
  gen[1] = -a1*inv.mass + a3*c_2 - a5*c_0 - h_1;
  gen[2] = -a2*inv.mass - a3*c_1 + a4*c_0 - h_2;
  gen[3] = -J_00*a3 - J_01*a4 - J_02*a5 + a1*c_2 - a2*c_1 - h_3;
  gen[4] = -J_01*a3 - J_11*a4 - J_12*a5 - a0*c_2 + a2*c_0 - h_4;
  gen[5] = -J_02*a3 - J_12*a4 - J_22*a5 + a0*c_1 - a1*c_0 - h_5;
  gen[6] = -G_1_0*a4 - G_2_0*a5 - a0*inv.C1(0, 0) - h_6;
  gen[7] = -G_0_1*a3 - h_7;
  gen[8] = -G_0_2*a3 - G_2_2*a5 - a1*inv.C1(1, 2) - h_8;
  gen[9] = -G_0_3*a3 - G_2_3*a5 - a1*inv.C1(1, 3) - h_9;
  gen[10] = -G_0_4*a3 - G_1_4*a4 - a2*inv.C1(2, 4) - h_10;
  gen[11] = -G_0_5*a3 - G_1_5*a4 - a2*inv.C1(2, 5) - h_11;
  Mk(0, 0) = inv.mass;
  Mk(0, 4) = c_2;
  Mk(0, 5) = -c_1;
  Mk(0, 6) = inv.C1(0, 0);
  Mk(1, 1) = inv.mass;
  Mk(1, 3) = -c_2;
  Mk(1, 5) = c_0;
  Mk(1, 8) = inv.C1(1, 2);
  Mk(1, 9) = inv.C1(1, 3);
  Mk(2, 2) = inv.mass;
  Mk(2, 3) = c_1;
  Mk(2, 4) = -c_0;
  Mk(2, 10) = inv.C1(2, 4);
  Mk(2, 11) = inv.C1(2, 5);
  Mk(3, 3) = J_00;
  Mk(3, 4) = J_01;
  Mk(3, 5) = J_02;
  Mk(3, 7) = G_0_1;
  Mk(3, 8) = G_0_2;
  Mk(3, 9) = G_0_3;
  Mk(3, 10) = G_0_4;
  Mk(3, 11) = G_0_5;
  Mk(4, 4) = J_11;
  Mk(4, 5) = J_12;
  Mk(4, 6) = G_1_0;
  Mk(4, 10) = G_1_4;
  Mk(4, 11) = G_1_5;
  Mk(5, 5) = J_22;
  Mk(5, 6) = G_2_0;
  Mk(5, 8) = G_2_2;
  Mk(5, 9) = G_2_3;
  Mk(6, 6) = inv.Me(0, 0);
  Mk(7, 7) = inv.Me(1, 1);
  Mk(8, 8) = inv.Me(2, 2);
  Mk(9, 9) = inv.Me(3, 3);
  Mk(10, 10) = inv.Me(4, 4);
  Mk(11, 11) = inv.Me(5, 5);
  const Vec3T g_B(gB2_0_0, gB2_1_0, gB2_2_0);
  gen.template head<3>() += inv.mass * g_B;
  gen.template segment<3>(3) += c_B.cross(g_B);
  gen.template tail<6>().noalias() += Eigen::Map<const Eigen::Matrix<double, 3, 6>>(inv.C1.data()).transpose() * g_B;
  if (opt.kinetic_energy) {
    const T nu0 = vB2_0_0;
    const T nu1 = vB2_1_0;
    const T nu2 = vB2_2_0;
    const T nu3 = wB2_0_0;
    const T nu4 = wB2_1_0;
    const T nu5 = wB2_2_0;
    const T nu6 = etad[0];
    const T nu7 = etad[1];
    const T nu8 = etad[2];
    const T nu9 = etad[3];
    const T nu10 = etad[4];
    const T nu11 = etad[5];
    out.kinetic += 0.5 * (2.0*G_0_1*nu3*nu7 + 2.0*G_0_2*nu3*nu8 + 2.0*G_0_3*nu3*nu9 + 2.0*G_0_4*nu10*nu3 + 2.0*G_0_5*nu11*nu3 + 2.0*G_1_0*nu4*nu6 + 2.0*G_1_4*nu10*nu4 + 2.0*G_1_5*nu11*nu4 + 2.0*G_2_0*nu5*nu6 + 2.0*G_2_2*nu5*nu8 + 2.0*G_2_3*nu5*nu9 + J_00*(nu3)*(nu3) + 2.0*J_01*nu3*nu4 + 2.0*J_02*nu3*nu5 + J_11*(nu4)*(nu4) + 2.0*J_12*nu4*nu5 + J_22*(nu5)*(nu5) + 2.0*c_0*nu1*nu5 - 2.0*c_0*nu2*nu4 - 2.0*c_1*nu0*nu5 + 2.0*c_1*nu2*nu3 + 2.0*c_2*nu0*nu4 - 2.0*c_2*nu1*nu3 + 2.0*inv.C1(0, 0)*nu0*nu6 + 2.0*inv.C1(1, 2)*nu1*nu8 + 2.0*inv.C1(1, 3)*nu1*nu9 + 2.0*inv.C1(2, 4)*nu10*nu2 + 2.0*inv.C1(2, 5)*nu11*nu2 + inv.Me(0, 0)*(nu6)*(nu6) + inv.Me(1, 1)*(nu7)*(nu7) + inv.Me(2, 2)*(nu8)*(nu8) + inv.Me(3, 3)*(nu9)*(nu9) + inv.Me(4, 4)*(nu10)*(nu10) + inv.Me(5, 5)*(nu11)*(nu11) + inv.mass*(nu0)*(nu0) + inv.mass*(nu1)*(nu1) + inv.mass*(nu2)*(nu2));
  }
  out.potential -= gravity.dot(inv.mass * kin.p_WBo[2] + kin.R_WB[2] * c_B);

  // Stiffness, geometric stiffening (gradient of the membrane energy), damping: numeric model data.
  const BeamModalData& md = *bm.modal;
  Eigen::Matrix<T, 6, 1> g;
  g[0] = eta[0]*md.K(0, 0);
  g[1] = eta[1]*md.K(1, 1);
  g[2] = eta[2]*md.K(2, 2);
  g[3] = eta[3]*md.K(3, 3);
  g[4] = eta[4]*md.K(4, 4);
  g[5] = eta[5]*md.K(5, 5);
  out.strain += 0.5 * eta.dot(g);
  if (opt.geometric_stiffening && mb_.geometric_stiffening) {
    if (opt.membrane == MembraneEnergy::Condensed) {
      {  // axial mode 0: q = eta^T G_a eta, N = k eta_a + q / 2
        const Eigen::MatrixXd& Ga = md.G_axial[0];
        const T ge2 = Ga(2, 2)*eta[2] + Ga(2, 3)*eta[3];
        const T ge3 = Ga(3, 2)*eta[2] + Ga(3, 3)*eta[3];
        const T ge4 = Ga(4, 4)*eta[4] + Ga(4, 5)*eta[5];
        const T ge5 = Ga(5, 4)*eta[4] + Ga(5, 5)*eta[5];
        const T qa = eta[2]*ge2 + eta[3]*ge3 + eta[4]*ge4 + eta[5]*ge5;
        const double ka_inv = md.axial_compliance[0];
        const T Nk = eta[0] + 0.5*ka_inv*qa;  // N / k
        g[0] += 0.5 * qa;
        g[2] += Nk * ge2;
        g[3] += Nk * ge3;
        g[4] += Nk * ge4;
        g[5] += Nk * ge5;
        out.strain += 0.5*eta[0]*qa + 0.125*ka_inv*(qa)*(qa);
      }
    } else {
      Eigen::Matrix<T, 6, 1> scratch;
      add_membrane_forces(bm, opt.membrane, eta, g, out.strain, scratch);
    }
  }
  out.F.template segment<6>(9) -= g;
}

// Body 4 (tip) on the way out: M_k and gen_k into the workspace, its energies, stiffness,
// membrane and damping forces into out. 66 operations for acc, v_B, w_B, g_B.
template <class T>
void outward3([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
              [[maybe_unused]] const EvalOptions& opt, DynamicsT<T>& out, [[maybe_unused]] const int k,
              [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk, Eigen::Matrix<T, 6, 1>& gen,
              [[maybe_unused]] const double* pk) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const Vec3T gravity(0.0, 0.0, -9.81);
  const auto R3_00 = kin.R_WB[3](0, 0);
  const auto R3_01 = kin.R_WB[3](0, 1);
  const auto R3_02 = kin.R_WB[3](0, 2);
  const auto R3_10 = kin.R_WB[3](1, 0);
  const auto R3_11 = kin.R_WB[3](1, 1);
  const auto R3_12 = kin.R_WB[3](1, 2);
  const auto R3_20 = kin.R_WB[3](2, 0);
  const auto R3_21 = kin.R_WB[3](2, 1);
  const auto R3_22 = kin.R_WB[3](2, 2);
  const auto a3_0 = kin.a_bias[3][0];
  const auto a3_1 = kin.a_bias[3][1];
  const auto a3_2 = kin.a_bias[3][2];
  const auto al3_0 = kin.alpha_bias[3][0];
  const auto al3_1 = kin.alpha_bias[3][1];
  const auto al3_2 = kin.alpha_bias[3][2];
  const auto v3_0 = kin.v_WBo[3][0];
  const auto v3_1 = kin.v_WBo[3][1];
  const auto v3_2 = kin.v_WBo[3][2];
  const auto w3_0 = kin.w_WB[3][0];
  const auto w3_1 = kin.w_WB[3][1];
  const auto w3_2 = kin.w_WB[3][2];
  const BodyModel& bm = mb_.bodies[3];
  [[maybe_unused]] const BodyInvariants& inv = *bm.invariants;  // what is not in pk (M_k's constant entries)
  const T acc3_0_0 = R3_00*a3_0 + R3_10*a3_1 + R3_20*a3_2;
  const T acc3_1_0 = R3_01*a3_0 + R3_11*a3_1 + R3_21*a3_2;
  const T acc3_2_0 = R3_02*a3_0 + R3_12*a3_1 + R3_22*a3_2;
  const T acc3_3_0 = R3_00*al3_0 + R3_10*al3_1 + R3_20*al3_2;
  const T acc3_4_0 = R3_01*al3_0 + R3_11*al3_1 + R3_21*al3_2;
  const T acc3_5_0 = R3_02*al3_0 + R3_12*al3_1 + R3_22*al3_2;
  const T vB3_0_0 = R3_00*v3_0 + R3_10*v3_1 + R3_20*v3_2;
  const T vB3_1_0 = R3_01*v3_0 + R3_11*v3_1 + R3_21*v3_2;
  const T vB3_2_0 = R3_02*v3_0 + R3_12*v3_1 + R3_22*v3_2;
  const T wB3_0_0 = R3_00*w3_0 + R3_10*w3_1 + R3_20*w3_2;
  const T wB3_1_0 = R3_01*w3_0 + R3_11*w3_1 + R3_21*w3_2;
  const T wB3_2_0 = R3_02*w3_0 + R3_12*w3_1 + R3_22*w3_2;
  const T gB3_0_0 = -9.81*R3_20;
  const T gB3_1_0 = -9.81*R3_21;
  const T gB3_2_0 = -9.81*R3_22;
  const Vec3T w_B(wB3_0_0, wB3_1_0, wB3_2_0);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 25 operations.
  const T wB_0 = w_B[0];
  const T wB_1 = w_B[1];
  const T wB_2 = w_B[2];
  const double i3_Js_0_0 = pk[0];  // inv.J_slab(0, 0)
  const double i3_Js_1_1 = pk[1];  // inv.J_slab(1, 1)
  const double i3_Js_2_2 = pk[2];  // inv.J_slab(2, 2)
  const double i3_X0_0_0 = pk[3];  // inv.X0(0, 0)
  const double i3_c0_0_0 = pk[4];  // inv.c0[0]
  const T tm3_0 = i3_Js_1_1 + i3_X0_0_0;
  const T tm3_1 = i3_Js_2_2 + i3_X0_0_0;
  const T tm3_2 = i3_c0_0_0*wB_0;
  const T tm3_3 = wB_0*wB_2;
  const T c_0 = i3_c0_0_0;
  const T J_00 = i3_Js_0_0;
  const T J_11 = tm3_0;
  const T J_22 = tm3_1;
  const T h_0 = -i3_c0_0_0*(wB_1)*(wB_1) - i3_c0_0_0*(wB_2)*(wB_2);
  const T h_1 = tm3_2*wB_1;
  const T h_2 = tm3_2*wB_2;
  const T h_3 = -tm3_0*wB_1*wB_2 + tm3_1*wB_1*wB_2;
  const T h_4 = i3_Js_0_0*tm3_3 - tm3_1*tm3_3;
  const T h_5 = -i3_Js_0_0*wB_0*wB_1 + tm3_0*wB_0*wB_1;
  const Vec3T c_B(c_0, 0, 0);
  // gen_k = -h_k - M_k acc over the non-zero entries of M_k and acc (+ gravity).
  const T a0 = acc3_0_0;
  const T a1 = acc3_1_0;
  const T a2 = acc3_2_0;
  const T a3 = acc3_3_0;
  const T a4 = acc3_4_0;
  const T a5 = acc3_5_0;
  gen[0] = -a0*inv.mass - h_0;
  gen[1] = -a1*inv.mass - a5*c_0 - h_1;
  gen[2] = -a2*inv.mass + a4*c_0 - h_2;
  gen[3] = -J_00*a3 - h_3;
  gen[4] = -J_11*a4 + a2*c_0 - h_4;
  gen[5] = -J_22*a5 - a1*c_0 - h_5;
  Mk(0, 0) = inv.mass;
  Mk(1, 1) = inv.mass;
  Mk(1, 5) = c_0;
  Mk(2, 2) = inv.mass;
  Mk(2, 4) = -c_0;
  Mk(3, 3) = J_00;
  Mk(4, 4) = J_11;
  Mk(5, 5) = J_22;
  const Vec3T g_B(gB3_0_0, gB3_1_0, gB3_2_0);
  gen.template head<3>() += inv.mass * g_B;
  gen.template segment<3>(3) += c_B.cross(g_B);
  if (opt.kinetic_energy) {
    const T nu0 = vB3_0_0;
    const T nu1 = vB3_1_0;
    const T nu2 = vB3_2_0;
    const T nu3 = wB3_0_0;
    const T nu4 = wB3_1_0;
    const T nu5 = wB3_2_0;
    out.kinetic += 0.5 * (J_00*(nu3)*(nu3) + J_11*(nu4)*(nu4) + J_22*(nu5)*(nu5) + 2.0*c_0*nu1*nu5 - 2.0*c_0*nu2*nu4 + inv.mass*(nu0)*(nu0) + inv.mass*(nu1)*(nu1) + inv.mass*(nu2)*(nu2));
  }
  out.potential -= gravity.dot(inv.mass * kin.p_WBo[3] + kin.R_WB[3] * c_B);
}

// Body 4 (tip), composite recursion: 1070 operations.
template <class T>
void inward3(DynamicsT<T>& out, [[maybe_unused]] const int k, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& gen, [[maybe_unused]] Eigen::Matrix<T, 12, 12>& Mkp,
            [[maybe_unused]] Eigen::Matrix<T, 12, 1>& genp) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto RBP3_0_0 = kin.R_BP[3](0, 0);
  const auto RBP3_0_1 = kin.R_BP[3](0, 1);
  const auto RBP3_0_2 = kin.R_BP[3](0, 2);
  const auto RBP3_1_0 = kin.R_BP[3](1, 0);
  const auto RBP3_1_1 = kin.R_BP[3](1, 1);
  const auto RBP3_1_2 = kin.R_BP[3](1, 2);
  const auto RBP3_2_0 = kin.R_BP[3](2, 0);
  const auto RBP3_2_1 = kin.R_BP[3](2, 1);
  const auto RBP3_2_2 = kin.R_BP[3](2, 2);
  const auto Tm3_0_0 = kin.Tm[3](0, 0);
  const auto Tm3_0_2 = kin.Tm[3](0, 2);
  const auto Tm3_0_3 = kin.Tm[3](0, 3);
  const auto Tm3_0_4 = kin.Tm[3](0, 4);
  const auto Tm3_0_5 = kin.Tm[3](0, 5);
  const auto Tm3_1_0 = kin.Tm[3](1, 0);
  const auto Tm3_1_2 = kin.Tm[3](1, 2);
  const auto Tm3_1_3 = kin.Tm[3](1, 3);
  const auto Tm3_1_4 = kin.Tm[3](1, 4);
  const auto Tm3_1_5 = kin.Tm[3](1, 5);
  const auto Tm3_2_0 = kin.Tm[3](2, 0);
  const auto Tm3_2_2 = kin.Tm[3](2, 2);
  const auto Tm3_2_3 = kin.Tm[3](2, 3);
  const auto Tm3_2_4 = kin.Tm[3](2, 4);
  const auto Tm3_2_5 = kin.Tm[3](2, 5);
  const auto Tm3_3_1 = kin.Tm[3](3, 1);
  const auto Tm3_3_2 = kin.Tm[3](3, 2);
  const auto Tm3_3_3 = kin.Tm[3](3, 3);
  const auto Tm3_3_4 = kin.Tm[3](3, 4);
  const auto Tm3_3_5 = kin.Tm[3](3, 5);
  const auto Tm3_4_1 = kin.Tm[3](4, 1);
  const auto Tm3_4_2 = kin.Tm[3](4, 2);
  const auto Tm3_4_3 = kin.Tm[3](4, 3);
  const auto Tm3_4_4 = kin.Tm[3](4, 4);
  const auto Tm3_4_5 = kin.Tm[3](4, 5);
  const auto Tm3_5_1 = kin.Tm[3](5, 1);
  const auto Tm3_5_2 = kin.Tm[3](5, 2);
  const auto Tm3_5_3 = kin.Tm[3](5, 3);
  const auto rP3_0_0 = kin.p_PoBo_P[3](0, 0);
  const auto rP3_1_0 = kin.p_PoBo_P[3](1, 0);
  const auto rP3_2_0 = kin.p_PoBo_P[3](2, 0);
  const T mc3_0_0 = Mk(0, 0);
  const T mc3_1_1 = Mk(1, 1);
  const T mc3_1_5 = Mk(1, 5);
  const T mc3_2_2 = Mk(2, 2);
  const T mc3_2_4 = Mk(2, 4);
  const T mc3_3_3 = Mk(3, 3);
  const T mc3_4_4 = Mk(4, 4);
  const T mc3_5_5 = Mk(5, 5);
  const T fc3_0 = gen[0];
  const T fc3_1 = gen[1];
  const T fc3_2 = gen[2];
  const T fc3_3 = gen[3];
  const T fc3_4 = gen[4];
  const T fc3_5 = gen[5];
  const T x3_0_0 = RBP3_0_0*mc3_0_0;
  const T x3_0_1 = RBP3_0_1*mc3_0_0;
  const T x3_0_2 = RBP3_0_2*mc3_0_0;
  const T x3_0_3 = mc3_0_0*(-RBP3_0_1*rP3_2_0 + RBP3_0_2*rP3_1_0);
  const T x3_0_4 = mc3_0_0*(RBP3_0_0*rP3_2_0 - RBP3_0_2*rP3_0_0);
  const T x3_0_5 = mc3_0_0*(-RBP3_0_0*rP3_1_0 + RBP3_0_1*rP3_0_0);
  const T x3_1_0 = RBP3_1_0*mc3_1_1;
  const T x3_1_1 = RBP3_1_1*mc3_1_1;
  const T x3_1_2 = RBP3_1_2*mc3_1_1;
  const T x3_1_3 = RBP3_2_0*mc3_1_5 + mc3_1_1*(-RBP3_1_1*rP3_2_0 + RBP3_1_2*rP3_1_0);
  const T x3_1_4 = RBP3_2_1*mc3_1_5 + mc3_1_1*(RBP3_1_0*rP3_2_0 - RBP3_1_2*rP3_0_0);
  const T x3_1_5 = RBP3_2_2*mc3_1_5 + mc3_1_1*(-RBP3_1_0*rP3_1_0 + RBP3_1_1*rP3_0_0);
  const T x3_2_0 = RBP3_2_0*mc3_2_2;
  const T x3_2_1 = RBP3_2_1*mc3_2_2;
  const T x3_2_2 = RBP3_2_2*mc3_2_2;
  const T x3_2_3 = RBP3_1_0*mc3_2_4 + mc3_2_2*(-RBP3_2_1*rP3_2_0 + RBP3_2_2*rP3_1_0);
  const T x3_2_4 = RBP3_1_1*mc3_2_4 + mc3_2_2*(RBP3_2_0*rP3_2_0 - RBP3_2_2*rP3_0_0);
  const T x3_2_5 = RBP3_1_2*mc3_2_4 + mc3_2_2*(-RBP3_2_0*rP3_1_0 + RBP3_2_1*rP3_0_0);
  const T x3_3_3 = RBP3_0_0*mc3_3_3;
  const T x3_3_4 = RBP3_0_1*mc3_3_3;
  const T x3_3_5 = RBP3_0_2*mc3_3_3;
  const T x3_4_3 = RBP3_1_0*mc3_4_4 + mc3_2_4*(-RBP3_2_1*rP3_2_0 + RBP3_2_2*rP3_1_0);
  const T x3_4_4 = RBP3_1_1*mc3_4_4 + mc3_2_4*(RBP3_2_0*rP3_2_0 - RBP3_2_2*rP3_0_0);
  const T x3_4_5 = RBP3_1_2*mc3_4_4 + mc3_2_4*(-RBP3_2_0*rP3_1_0 + RBP3_2_1*rP3_0_0);
  const T x3_5_3 = RBP3_2_0*mc3_5_5 + mc3_1_5*(-RBP3_1_1*rP3_2_0 + RBP3_1_2*rP3_1_0);
  const T x3_5_4 = RBP3_2_1*mc3_5_5 + mc3_1_5*(RBP3_1_0*rP3_2_0 - RBP3_1_2*rP3_0_0);
  const T x3_5_5 = RBP3_2_2*mc3_5_5 + mc3_1_5*(-RBP3_1_0*rP3_1_0 + RBP3_1_1*rP3_0_0);
  Mkp(0, 0) += RBP3_0_0*x3_0_0 + RBP3_1_0*x3_1_0 + RBP3_2_0*x3_2_0;
  Mkp(0, 1) = RBP3_0_0*x3_0_1 + RBP3_1_0*x3_1_1 + RBP3_2_0*x3_2_1;
  Mkp(0, 2) = RBP3_0_0*x3_0_2 + RBP3_1_0*x3_1_2 + RBP3_2_0*x3_2_2;
  Mkp(0, 3) = RBP3_0_0*x3_0_3 + RBP3_1_0*x3_1_3 + RBP3_2_0*x3_2_3;
  Mkp(0, 4) += RBP3_0_0*x3_0_4 + RBP3_1_0*x3_1_4 + RBP3_2_0*x3_2_4;
  Mkp(0, 5) += RBP3_0_0*x3_0_5 + RBP3_1_0*x3_1_5 + RBP3_2_0*x3_2_5;
  Mkp(1, 1) += RBP3_0_1*x3_0_1 + RBP3_1_1*x3_1_1 + RBP3_2_1*x3_2_1;
  Mkp(1, 2) = RBP3_0_1*x3_0_2 + RBP3_1_1*x3_1_2 + RBP3_2_1*x3_2_2;
  Mkp(1, 3) += RBP3_0_1*x3_0_3 + RBP3_1_1*x3_1_3 + RBP3_2_1*x3_2_3;
  Mkp(1, 4) = RBP3_0_1*x3_0_4 + RBP3_1_1*x3_1_4 + RBP3_2_1*x3_2_4;
  Mkp(1, 5) += RBP3_0_1*x3_0_5 + RBP3_1_1*x3_1_5 + RBP3_2_1*x3_2_5;
  Mkp(2, 2) += RBP3_0_2*x3_0_2 + RBP3_1_2*x3_1_2 + RBP3_2_2*x3_2_2;
  Mkp(2, 3) += RBP3_0_2*x3_0_3 + RBP3_1_2*x3_1_3 + RBP3_2_2*x3_2_3;
  Mkp(2, 4) += RBP3_0_2*x3_0_4 + RBP3_1_2*x3_1_4 + RBP3_2_2*x3_2_4;
  Mkp(2, 5) = RBP3_0_2*x3_0_5 + RBP3_1_2*x3_1_5 + RBP3_2_2*x3_2_5;
  Mkp(3, 3) += RBP3_0_0*x3_3_3 + RBP3_1_0*x3_4_3 + RBP3_2_0*x3_5_3 + x3_0_3*(-RBP3_0_1*rP3_2_0 + RBP3_0_2*rP3_1_0) + x3_1_3*(-RBP3_1_1*rP3_2_0 + RBP3_1_2*rP3_1_0) + x3_2_3*(-RBP3_2_1*rP3_2_0 + RBP3_2_2*rP3_1_0);
  Mkp(3, 4) += RBP3_0_0*x3_3_4 + RBP3_1_0*x3_4_4 + RBP3_2_0*x3_5_4 + x3_0_4*(-RBP3_0_1*rP3_2_0 + RBP3_0_2*rP3_1_0) + x3_1_4*(-RBP3_1_1*rP3_2_0 + RBP3_1_2*rP3_1_0) + x3_2_4*(-RBP3_2_1*rP3_2_0 + RBP3_2_2*rP3_1_0);
  Mkp(3, 5) += RBP3_0_0*x3_3_5 + RBP3_1_0*x3_4_5 + RBP3_2_0*x3_5_5 + x3_0_5*(-RBP3_0_1*rP3_2_0 + RBP3_0_2*rP3_1_0) + x3_1_5*(-RBP3_1_1*rP3_2_0 + RBP3_1_2*rP3_1_0) + x3_2_5*(-RBP3_2_1*rP3_2_0 + RBP3_2_2*rP3_1_0);
  Mkp(4, 4) += RBP3_0_1*x3_3_4 + RBP3_1_1*x3_4_4 + RBP3_2_1*x3_5_4 + x3_0_4*(RBP3_0_0*rP3_2_0 - RBP3_0_2*rP3_0_0) + x3_1_4*(RBP3_1_0*rP3_2_0 - RBP3_1_2*rP3_0_0) + x3_2_4*(RBP3_2_0*rP3_2_0 - RBP3_2_2*rP3_0_0);
  Mkp(4, 5) += RBP3_0_1*x3_3_5 + RBP3_1_1*x3_4_5 + RBP3_2_1*x3_5_5 + x3_0_5*(RBP3_0_0*rP3_2_0 - RBP3_0_2*rP3_0_0) + x3_1_5*(RBP3_1_0*rP3_2_0 - RBP3_1_2*rP3_0_0) + x3_2_5*(RBP3_2_0*rP3_2_0 - RBP3_2_2*rP3_0_0);
  Mkp(5, 5) += RBP3_0_2*x3_3_5 + RBP3_1_2*x3_4_5 + RBP3_2_2*x3_5_5 + x3_0_5*(-RBP3_0_0*rP3_1_0 + RBP3_0_1*rP3_0_0) + x3_1_5*(-RBP3_1_0*rP3_1_0 + RBP3_1_1*rP3_0_0) + x3_2_5*(-RBP3_2_0*rP3_1_0 + RBP3_2_1*rP3_0_0);
  const T y3_0_0 = Tm3_0_0*mc3_0_0;
  const T y3_0_2 = Tm3_0_2*mc3_0_0;
  const T y3_0_3 = Tm3_0_3*mc3_0_0;
  const T y3_0_4 = Tm3_0_4*mc3_0_0;
  const T y3_0_5 = Tm3_0_5*mc3_0_0;
  const T y3_1_0 = Tm3_1_0*mc3_1_1;
  const T y3_1_1 = Tm3_5_1*mc3_1_5;
  const T y3_1_2 = Tm3_1_2*mc3_1_1 + Tm3_5_2*mc3_1_5;
  const T y3_1_3 = Tm3_1_3*mc3_1_1 + Tm3_5_3*mc3_1_5;
  const T y3_1_4 = Tm3_1_4*mc3_1_1;
  const T y3_1_5 = Tm3_1_5*mc3_1_1;
  const T y3_2_0 = Tm3_2_0*mc3_2_2;
  const T y3_2_1 = Tm3_4_1*mc3_2_4;
  const T y3_2_2 = Tm3_2_2*mc3_2_2 + Tm3_4_2*mc3_2_4;
  const T y3_2_3 = Tm3_2_3*mc3_2_2 + Tm3_4_3*mc3_2_4;
  const T y3_2_4 = Tm3_2_4*mc3_2_2 + Tm3_4_4*mc3_2_4;
  const T y3_2_5 = Tm3_2_5*mc3_2_2 + Tm3_4_5*mc3_2_4;
  const T y3_3_1 = Tm3_3_1*mc3_3_3;
  const T y3_3_2 = Tm3_3_2*mc3_3_3;
  const T y3_3_3 = Tm3_3_3*mc3_3_3;
  const T y3_3_4 = Tm3_3_4*mc3_3_3;
  const T y3_3_5 = Tm3_3_5*mc3_3_3;
  const T y3_4_0 = Tm3_2_0*mc3_2_4;
  const T y3_4_1 = Tm3_4_1*mc3_4_4;
  const T y3_4_2 = Tm3_2_2*mc3_2_4 + Tm3_4_2*mc3_4_4;
  const T y3_4_3 = Tm3_2_3*mc3_2_4 + Tm3_4_3*mc3_4_4;
  const T y3_4_4 = Tm3_2_4*mc3_2_4 + Tm3_4_4*mc3_4_4;
  const T y3_4_5 = Tm3_2_5*mc3_2_4 + Tm3_4_5*mc3_4_4;
  const T y3_5_0 = Tm3_1_0*mc3_1_5;
  const T y3_5_1 = Tm3_5_1*mc3_5_5;
  const T y3_5_2 = Tm3_1_2*mc3_1_5 + Tm3_5_2*mc3_5_5;
  const T y3_5_3 = Tm3_1_3*mc3_1_5 + Tm3_5_3*mc3_5_5;
  const T y3_5_4 = Tm3_1_4*mc3_1_5;
  const T y3_5_5 = Tm3_1_5*mc3_1_5;
  Mkp(0, 6) += RBP3_0_0*y3_0_0 + RBP3_1_0*y3_1_0 + RBP3_2_0*y3_2_0;
  Mkp(0, 7) = RBP3_1_0*y3_1_1 + RBP3_2_0*y3_2_1;
  Mkp(0, 8) = RBP3_0_0*y3_0_2 + RBP3_1_0*y3_1_2 + RBP3_2_0*y3_2_2;
  Mkp(0, 9) = RBP3_0_0*y3_0_3 + RBP3_1_0*y3_1_3 + RBP3_2_0*y3_2_3;
  Mkp(0, 10) = RBP3_0_0*y3_0_4 + RBP3_1_0*y3_1_4 + RBP3_2_0*y3_2_4;
  Mkp(0, 11) = RBP3_0_0*y3_0_5 + RBP3_1_0*y3_1_5 + RBP3_2_0*y3_2_5;
  Mkp(1, 6) = RBP3_0_1*y3_0_0 + RBP3_1_1*y3_1_0 + RBP3_2_1*y3_2_0;
  Mkp(1, 7) = RBP3_1_1*y3_1_1 + RBP3_2_1*y3_2_1;
  Mkp(1, 8) += RBP3_0_1*y3_0_2 + RBP3_1_1*y3_1_2 + RBP3_2_1*y3_2_2;
  Mkp(1, 9) += RBP3_0_1*y3_0_3 + RBP3_1_1*y3_1_3 + RBP3_2_1*y3_2_3;
  Mkp(1, 10) = RBP3_0_1*y3_0_4 + RBP3_1_1*y3_1_4 + RBP3_2_1*y3_2_4;
  Mkp(1, 11) = RBP3_0_1*y3_0_5 + RBP3_1_1*y3_1_5 + RBP3_2_1*y3_2_5;
  Mkp(2, 6) = RBP3_0_2*y3_0_0 + RBP3_1_2*y3_1_0 + RBP3_2_2*y3_2_0;
  Mkp(2, 7) = RBP3_1_2*y3_1_1 + RBP3_2_2*y3_2_1;
  Mkp(2, 8) = RBP3_0_2*y3_0_2 + RBP3_1_2*y3_1_2 + RBP3_2_2*y3_2_2;
  Mkp(2, 9) = RBP3_0_2*y3_0_3 + RBP3_1_2*y3_1_3 + RBP3_2_2*y3_2_3;
  Mkp(2, 10) += RBP3_0_2*y3_0_4 + RBP3_1_2*y3_1_4 + RBP3_2_2*y3_2_4;
  Mkp(2, 11) += RBP3_0_2*y3_0_5 + RBP3_1_2*y3_1_5 + RBP3_2_2*y3_2_5;
  Mkp(3, 6) = RBP3_1_0*y3_4_0 + RBP3_2_0*y3_5_0 + y3_0_0*(-RBP3_0_1*rP3_2_0 + RBP3_0_2*rP3_1_0) + y3_1_0*(-RBP3_1_1*rP3_2_0 + RBP3_1_2*rP3_1_0) + y3_2_0*(-RBP3_2_1*rP3_2_0 + RBP3_2_2*rP3_1_0);
  Mkp(3, 7) += RBP3_0_0*y3_3_1 + RBP3_1_0*y3_4_1 + RBP3_2_0*y3_5_1 + y3_1_1*(-RBP3_1_1*rP3_2_0 + RBP3_1_2*rP3_1_0) + y3_2_1*(-RBP3_2_1*rP3_2_0 + RBP3_2_2*rP3_1_0);
  Mkp(3, 8) += RBP3_0_0*y3_3_2 + RBP3_1_0*y3_4_2 + RBP3_2_0*y3_5_2 + y3_0_2*(-RBP3_0_1*rP3_2_0 + RBP3_0_2*rP3_1_0) + y3_1_2*(-RBP3_1_1*rP3_2_0 + RBP3_1_2*rP3_1_0) + y3_2_2*(-RBP3_2_1*rP3_2_0 + RBP3_2_2*rP3_1_0);
  Mkp(3, 9) += RBP3_0_0*y3_3_3 + RBP3_1_0*y3_4_3 + RBP3_2_0*y3_5_3 + y3_0_3*(-RBP3_0_1*rP3_2_0 + RBP3_0_2*rP3_1_0) + y3_1_3*(-RBP3_1_1*rP3_2_0 + RBP3_1_2*rP3_1_0) + y3_2_3*(-RBP3_2_1*rP3_2_0 + RBP3_2_2*rP3_1_0);
  Mkp(3, 10) += RBP3_0_0*y3_3_4 + RBP3_1_0*y3_4_4 + RBP3_2_0*y3_5_4 + y3_0_4*(-RBP3_0_1*rP3_2_0 + RBP3_0_2*rP3_1_0) + y3_1_4*(-RBP3_1_1*rP3_2_0 + RBP3_1_2*rP3_1_0) + y3_2_4*(-RBP3_2_1*rP3_2_0 + RBP3_2_2*rP3_1_0);
  Mkp(3, 11) += RBP3_0_0*y3_3_5 + RBP3_1_0*y3_4_5 + RBP3_2_0*y3_5_5 + y3_0_5*(-RBP3_0_1*rP3_2_0 + RBP3_0_2*rP3_1_0) + y3_1_5*(-RBP3_1_1*rP3_2_0 + RBP3_1_2*rP3_1_0) + y3_2_5*(-RBP3_2_1*rP3_2_0 + RBP3_2_2*rP3_1_0);
  Mkp(4, 6) += RBP3_1_1*y3_4_0 + RBP3_2_1*y3_5_0 + y3_0_0*(RBP3_0_0*rP3_2_0 - RBP3_0_2*rP3_0_0) + y3_1_0*(RBP3_1_0*rP3_2_0 - RBP3_1_2*rP3_0_0) + y3_2_0*(RBP3_2_0*rP3_2_0 - RBP3_2_2*rP3_0_0);
  Mkp(4, 7) = RBP3_0_1*y3_3_1 + RBP3_1_1*y3_4_1 + RBP3_2_1*y3_5_1 + y3_1_1*(RBP3_1_0*rP3_2_0 - RBP3_1_2*rP3_0_0) + y3_2_1*(RBP3_2_0*rP3_2_0 - RBP3_2_2*rP3_0_0);
  Mkp(4, 8) = RBP3_0_1*y3_3_2 + RBP3_1_1*y3_4_2 + RBP3_2_1*y3_5_2 + y3_0_2*(RBP3_0_0*rP3_2_0 - RBP3_0_2*rP3_0_0) + y3_1_2*(RBP3_1_0*rP3_2_0 - RBP3_1_2*rP3_0_0) + y3_2_2*(RBP3_2_0*rP3_2_0 - RBP3_2_2*rP3_0_0);
  Mkp(4, 9) = RBP3_0_1*y3_3_3 + RBP3_1_1*y3_4_3 + RBP3_2_1*y3_5_3 + y3_0_3*(RBP3_0_0*rP3_2_0 - RBP3_0_2*rP3_0_0) + y3_1_3*(RBP3_1_0*rP3_2_0 - RBP3_1_2*rP3_0_0) + y3_2_3*(RBP3_2_0*rP3_2_0 - RBP3_2_2*rP3_0_0);
  Mkp(4, 10) += RBP3_0_1*y3_3_4 + RBP3_1_1*y3_4_4 + RBP3_2_1*y3_5_4 + y3_0_4*(RBP3_0_0*rP3_2_0 - RBP3_0_2*rP3_0_0) + y3_1_4*(RBP3_1_0*rP3_2_0 - RBP3_1_2*rP3_0_0) + y3_2_4*(RBP3_2_0*rP3_2_0 - RBP3_2_2*rP3_0_0);
  Mkp(4, 11) += RBP3_0_1*y3_3_5 + RBP3_1_1*y3_4_5 + RBP3_2_1*y3_5_5 + y3_0_5*(RBP3_0_0*rP3_2_0 - RBP3_0_2*rP3_0_0) + y3_1_5*(RBP3_1_0*rP3_2_0 - RBP3_1_2*rP3_0_0) + y3_2_5*(RBP3_2_0*rP3_2_0 - RBP3_2_2*rP3_0_0);
  Mkp(5, 6) += RBP3_1_2*y3_4_0 + RBP3_2_2*y3_5_0 + y3_0_0*(-RBP3_0_0*rP3_1_0 + RBP3_0_1*rP3_0_0) + y3_1_0*(-RBP3_1_0*rP3_1_0 + RBP3_1_1*rP3_0_0) + y3_2_0*(-RBP3_2_0*rP3_1_0 + RBP3_2_1*rP3_0_0);
  Mkp(5, 7) = RBP3_0_2*y3_3_1 + RBP3_1_2*y3_4_1 + RBP3_2_2*y3_5_1 + y3_1_1*(-RBP3_1_0*rP3_1_0 + RBP3_1_1*rP3_0_0) + y3_2_1*(-RBP3_2_0*rP3_1_0 + RBP3_2_1*rP3_0_0);
  Mkp(5, 8) += RBP3_0_2*y3_3_2 + RBP3_1_2*y3_4_2 + RBP3_2_2*y3_5_2 + y3_0_2*(-RBP3_0_0*rP3_1_0 + RBP3_0_1*rP3_0_0) + y3_1_2*(-RBP3_1_0*rP3_1_0 + RBP3_1_1*rP3_0_0) + y3_2_2*(-RBP3_2_0*rP3_1_0 + RBP3_2_1*rP3_0_0);
  Mkp(5, 9) += RBP3_0_2*y3_3_3 + RBP3_1_2*y3_4_3 + RBP3_2_2*y3_5_3 + y3_0_3*(-RBP3_0_0*rP3_1_0 + RBP3_0_1*rP3_0_0) + y3_1_3*(-RBP3_1_0*rP3_1_0 + RBP3_1_1*rP3_0_0) + y3_2_3*(-RBP3_2_0*rP3_1_0 + RBP3_2_1*rP3_0_0);
  Mkp(5, 10) = RBP3_0_2*y3_3_4 + RBP3_1_2*y3_4_4 + RBP3_2_2*y3_5_4 + y3_0_4*(-RBP3_0_0*rP3_1_0 + RBP3_0_1*rP3_0_0) + y3_1_4*(-RBP3_1_0*rP3_1_0 + RBP3_1_1*rP3_0_0) + y3_2_4*(-RBP3_2_0*rP3_1_0 + RBP3_2_1*rP3_0_0);
  Mkp(5, 11) = RBP3_0_2*y3_3_5 + RBP3_1_2*y3_4_5 + RBP3_2_2*y3_5_5 + y3_0_5*(-RBP3_0_0*rP3_1_0 + RBP3_0_1*rP3_0_0) + y3_1_5*(-RBP3_1_0*rP3_1_0 + RBP3_1_1*rP3_0_0) + y3_2_5*(-RBP3_2_0*rP3_1_0 + RBP3_2_1*rP3_0_0);
  Mkp(6, 6) += Tm3_0_0*y3_0_0 + Tm3_1_0*y3_1_0 + Tm3_2_0*y3_2_0;
  Mkp(6, 7) = Tm3_1_0*y3_1_1 + Tm3_2_0*y3_2_1;
  Mkp(6, 8) = Tm3_0_0*y3_0_2 + Tm3_1_0*y3_1_2 + Tm3_2_0*y3_2_2;
  Mkp(6, 9) = Tm3_0_0*y3_0_3 + Tm3_1_0*y3_1_3 + Tm3_2_0*y3_2_3;
  Mkp(6, 10) = Tm3_0_0*y3_0_4 + Tm3_1_0*y3_1_4 + Tm3_2_0*y3_2_4;
  Mkp(6, 11) = Tm3_0_0*y3_0_5 + Tm3_1_0*y3_1_5 + Tm3_2_0*y3_2_5;
  Mkp(7, 7) += Tm3_3_1*y3_3_1 + Tm3_4_1*y3_4_1 + Tm3_5_1*y3_5_1;
  Mkp(7, 8) = Tm3_3_1*y3_3_2 + Tm3_4_1*y3_4_2 + Tm3_5_1*y3_5_2;
  Mkp(7, 9) = Tm3_3_1*y3_3_3 + Tm3_4_1*y3_4_3 + Tm3_5_1*y3_5_3;
  Mkp(7, 10) = Tm3_3_1*y3_3_4 + Tm3_4_1*y3_4_4 + Tm3_5_1*y3_5_4;
  Mkp(7, 11) = Tm3_3_1*y3_3_5 + Tm3_4_1*y3_4_5 + Tm3_5_1*y3_5_5;
  Mkp(8, 8) += Tm3_0_2*y3_0_2 + Tm3_1_2*y3_1_2 + Tm3_2_2*y3_2_2 + Tm3_3_2*y3_3_2 + Tm3_4_2*y3_4_2 + Tm3_5_2*y3_5_2;
  Mkp(8, 9) = Tm3_0_2*y3_0_3 + Tm3_1_2*y3_1_3 + Tm3_2_2*y3_2_3 + Tm3_3_2*y3_3_3 + Tm3_4_2*y3_4_3 + Tm3_5_2*y3_5_3;
  Mkp(8, 10) = Tm3_0_2*y3_0_4 + Tm3_1_2*y3_1_4 + Tm3_2_2*y3_2_4 + Tm3_3_2*y3_3_4 + Tm3_4_2*y3_4_4 + Tm3_5_2*y3_5_4;
  Mkp(8, 11) = Tm3_0_2*y3_0_5 + Tm3_1_2*y3_1_5 + Tm3_2_2*y3_2_5 + Tm3_3_2*y3_3_5 + Tm3_4_2*y3_4_5 + Tm3_5_2*y3_5_5;
  Mkp(9, 9) += Tm3_0_3*y3_0_3 + Tm3_1_3*y3_1_3 + Tm3_2_3*y3_2_3 + Tm3_3_3*y3_3_3 + Tm3_4_3*y3_4_3 + Tm3_5_3*y3_5_3;
  Mkp(9, 10) = Tm3_0_3*y3_0_4 + Tm3_1_3*y3_1_4 + Tm3_2_3*y3_2_4 + Tm3_3_3*y3_3_4 + Tm3_4_3*y3_4_4 + Tm3_5_3*y3_5_4;
  Mkp(9, 11) = Tm3_0_3*y3_0_5 + Tm3_1_3*y3_1_5 + Tm3_2_3*y3_2_5 + Tm3_3_3*y3_3_5 + Tm3_4_3*y3_4_5 + Tm3_5_3*y3_5_5;
  Mkp(10, 10) += Tm3_0_4*y3_0_4 + Tm3_1_4*y3_1_4 + Tm3_2_4*y3_2_4 + Tm3_3_4*y3_3_4 + Tm3_4_4*y3_4_4;
  Mkp(10, 11) = Tm3_0_4*y3_0_5 + Tm3_1_4*y3_1_5 + Tm3_2_4*y3_2_5 + Tm3_3_4*y3_3_5 + Tm3_4_4*y3_4_5;
  Mkp(11, 11) += Tm3_0_5*y3_0_5 + Tm3_1_5*y3_1_5 + Tm3_2_5*y3_2_5 + Tm3_3_5*y3_3_5 + Tm3_4_5*y3_4_5;
  const T ft3_v0 = RBP3_0_0*fc3_0 + RBP3_1_0*fc3_1 + RBP3_2_0*fc3_2;
  const T ft3_v1 = RBP3_0_1*fc3_0 + RBP3_1_1*fc3_1 + RBP3_2_1*fc3_2;
  const T ft3_v2 = RBP3_0_2*fc3_0 + RBP3_1_2*fc3_1 + RBP3_2_2*fc3_2;
  const T ft3_w0 = RBP3_0_0*fc3_3 + RBP3_1_0*fc3_4 + RBP3_2_0*fc3_5 - ft3_v1*rP3_2_0 + ft3_v2*rP3_1_0;
  const T ft3_w1 = RBP3_0_1*fc3_3 + RBP3_1_1*fc3_4 + RBP3_2_1*fc3_5 + ft3_v0*rP3_2_0 - ft3_v2*rP3_0_0;
  const T ft3_w2 = RBP3_0_2*fc3_3 + RBP3_1_2*fc3_4 + RBP3_2_2*fc3_5 - ft3_v0*rP3_1_0 + ft3_v1*rP3_0_0;
  genp[0] += ft3_v0;
  genp[1] += ft3_v1;
  genp[2] += ft3_v2;
  genp[3] += ft3_w0;
  genp[4] += ft3_w1;
  genp[5] += ft3_w2;
  genp[6] += Tm3_0_0*fc3_0 + Tm3_1_0*fc3_1 + Tm3_2_0*fc3_2;
  genp[7] += Tm3_3_1*fc3_3 + Tm3_4_1*fc3_4 + Tm3_5_1*fc3_5;
  genp[8] += Tm3_0_2*fc3_0 + Tm3_1_2*fc3_1 + Tm3_2_2*fc3_2 + Tm3_3_2*fc3_3 + Tm3_4_2*fc3_4 + Tm3_5_2*fc3_5;
  genp[9] += Tm3_0_3*fc3_0 + Tm3_1_3*fc3_1 + Tm3_2_3*fc3_2 + Tm3_3_3*fc3_3 + Tm3_4_3*fc3_4 + Tm3_5_3*fc3_5;
  genp[10] += Tm3_0_4*fc3_0 + Tm3_1_4*fc3_1 + Tm3_2_4*fc3_2 + Tm3_3_4*fc3_3 + Tm3_4_4*fc3_4;
  genp[11] += Tm3_0_5*fc3_0 + Tm3_1_5*fc3_1 + Tm3_2_5*fc3_2 + Tm3_3_5*fc3_3 + Tm3_4_5*fc3_4;
}

// Body 3 (beam2), composite recursion: 2685 operations.
template <class T>
void inward2(DynamicsT<T>& out, [[maybe_unused]] const int k, [[maybe_unused]] Eigen::Matrix<T, 12, 12>& Mk,
            [[maybe_unused]] Eigen::Matrix<T, 12, 1>& gen, [[maybe_unused]] Eigen::Matrix<T, 12, 12>& Mkp,
            [[maybe_unused]] Eigen::Matrix<T, 12, 1>& genp, [[maybe_unused]] const std::array<int, 7>& s) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto RBP2_0_0 = kin.R_BP[2](0, 0);
  const auto RBP2_0_1 = kin.R_BP[2](0, 1);
  const auto RBP2_0_2 = kin.R_BP[2](0, 2);
  const auto RBP2_1_0 = kin.R_BP[2](1, 0);
  const auto RBP2_1_1 = kin.R_BP[2](1, 1);
  const auto RBP2_1_2 = kin.R_BP[2](1, 2);
  const auto RBP2_2_0 = kin.R_BP[2](2, 0);
  const auto RBP2_2_1 = kin.R_BP[2](2, 1);
  const auto RBP2_2_2 = kin.R_BP[2](2, 2);
  const auto Tm2_0_0 = kin.Tm[2](0, 0);
  const auto Tm2_0_2 = kin.Tm[2](0, 2);
  const auto Tm2_0_3 = kin.Tm[2](0, 3);
  const auto Tm2_0_4 = kin.Tm[2](0, 4);
  const auto Tm2_0_5 = kin.Tm[2](0, 5);
  const auto Tm2_1_0 = kin.Tm[2](1, 0);
  const auto Tm2_1_2 = kin.Tm[2](1, 2);
  const auto Tm2_1_3 = kin.Tm[2](1, 3);
  const auto Tm2_1_4 = kin.Tm[2](1, 4);
  const auto Tm2_1_5 = kin.Tm[2](1, 5);
  const auto Tm2_2_0 = kin.Tm[2](2, 0);
  const auto Tm2_2_2 = kin.Tm[2](2, 2);
  const auto Tm2_2_3 = kin.Tm[2](2, 3);
  const auto Tm2_2_4 = kin.Tm[2](2, 4);
  const auto Tm2_2_5 = kin.Tm[2](2, 5);
  const auto Tm2_3_1 = kin.Tm[2](3, 1);
  const auto Tm2_3_2 = kin.Tm[2](3, 2);
  const auto Tm2_3_3 = kin.Tm[2](3, 3);
  const auto Tm2_3_4 = kin.Tm[2](3, 4);
  const auto Tm2_3_5 = kin.Tm[2](3, 5);
  const auto Tm2_4_1 = kin.Tm[2](4, 1);
  const auto Tm2_4_2 = kin.Tm[2](4, 2);
  const auto Tm2_4_3 = kin.Tm[2](4, 3);
  const auto Tm2_4_4 = kin.Tm[2](4, 4);
  const auto Tm2_4_5 = kin.Tm[2](4, 5);
  const auto Tm2_5_1 = kin.Tm[2](5, 1);
  const auto Tm2_5_2 = kin.Tm[2](5, 2);
  const auto Tm2_5_3 = kin.Tm[2](5, 3);
  const auto Tm2_5_4 = kin.Tm[2](5, 4);
  const auto Tm2_5_5 = kin.Tm[2](5, 5);
  const auto rP2_0_0 = kin.p_PoBo_P[2](0, 0);
  const auto rP2_1_0 = kin.p_PoBo_P[2](1, 0);
  const auto rP2_2_0 = kin.p_PoBo_P[2](2, 0);
  const T mc2_0_0 = Mk(0, 0);
  const T mc2_0_1 = Mk(0, 1);
  const T mc2_0_2 = Mk(0, 2);
  const T mc2_0_3 = Mk(0, 3);
  const T mc2_0_4 = Mk(0, 4);
  const T mc2_0_5 = Mk(0, 5);
  const T mc2_0_6 = Mk(0, 6);
  const T mc2_0_7 = Mk(0, 7);
  const T mc2_0_8 = Mk(0, 8);
  const T mc2_0_9 = Mk(0, 9);
  const T mc2_0_10 = Mk(0, 10);
  const T mc2_0_11 = Mk(0, 11);
  const T mc2_1_1 = Mk(1, 1);
  const T mc2_1_2 = Mk(1, 2);
  const T mc2_1_3 = Mk(1, 3);
  const T mc2_1_4 = Mk(1, 4);
  const T mc2_1_5 = Mk(1, 5);
  const T mc2_1_6 = Mk(1, 6);
  const T mc2_1_7 = Mk(1, 7);
  const T mc2_1_8 = Mk(1, 8);
  const T mc2_1_9 = Mk(1, 9);
  const T mc2_1_10 = Mk(1, 10);
  const T mc2_1_11 = Mk(1, 11);
  const T mc2_2_2 = Mk(2, 2);
  const T mc2_2_3 = Mk(2, 3);
  const T mc2_2_4 = Mk(2, 4);
  const T mc2_2_5 = Mk(2, 5);
  const T mc2_2_6 = Mk(2, 6);
  const T mc2_2_7 = Mk(2, 7);
  const T mc2_2_8 = Mk(2, 8);
  const T mc2_2_9 = Mk(2, 9);
  const T mc2_2_10 = Mk(2, 10);
  const T mc2_2_11 = Mk(2, 11);
  const T mc2_3_3 = Mk(3, 3);
  const T mc2_3_4 = Mk(3, 4);
  const T mc2_3_5 = Mk(3, 5);
  const T mc2_3_6 = Mk(3, 6);
  const T mc2_3_7 = Mk(3, 7);
  const T mc2_3_8 = Mk(3, 8);
  const T mc2_3_9 = Mk(3, 9);
  const T mc2_3_10 = Mk(3, 10);
  const T mc2_3_11 = Mk(3, 11);
  const T mc2_4_4 = Mk(4, 4);
  const T mc2_4_5 = Mk(4, 5);
  const T mc2_4_6 = Mk(4, 6);
  const T mc2_4_7 = Mk(4, 7);
  const T mc2_4_8 = Mk(4, 8);
  const T mc2_4_9 = Mk(4, 9);
  const T mc2_4_10 = Mk(4, 10);
  const T mc2_4_11 = Mk(4, 11);
  const T mc2_5_5 = Mk(5, 5);
  const T mc2_5_6 = Mk(5, 6);
  const T mc2_5_7 = Mk(5, 7);
  const T mc2_5_8 = Mk(5, 8);
  const T mc2_5_9 = Mk(5, 9);
  const T mc2_5_10 = Mk(5, 10);
  const T mc2_5_11 = Mk(5, 11);
  const T mc2_6_6 = Mk(6, 6);
  const T mc2_6_7 = Mk(6, 7);
  const T mc2_6_8 = Mk(6, 8);
  const T mc2_6_9 = Mk(6, 9);
  const T mc2_6_10 = Mk(6, 10);
  const T mc2_6_11 = Mk(6, 11);
  const T mc2_7_7 = Mk(7, 7);
  const T mc2_7_8 = Mk(7, 8);
  const T mc2_7_9 = Mk(7, 9);
  const T mc2_7_10 = Mk(7, 10);
  const T mc2_7_11 = Mk(7, 11);
  const T mc2_8_8 = Mk(8, 8);
  const T mc2_8_9 = Mk(8, 9);
  const T mc2_8_10 = Mk(8, 10);
  const T mc2_8_11 = Mk(8, 11);
  const T mc2_9_9 = Mk(9, 9);
  const T mc2_9_10 = Mk(9, 10);
  const T mc2_9_11 = Mk(9, 11);
  const T mc2_10_10 = Mk(10, 10);
  const T mc2_10_11 = Mk(10, 11);
  const T mc2_11_11 = Mk(11, 11);
  const T fc2_0 = gen[0];
  const T fc2_1 = gen[1];
  const T fc2_2 = gen[2];
  const T fc2_3 = gen[3];
  const T fc2_4 = gen[4];
  const T fc2_5 = gen[5];
  const T fc2_6 = gen[6];
  const T fc2_7 = gen[7];
  const T fc2_8 = gen[8];
  const T fc2_9 = gen[9];
  const T fc2_10 = gen[10];
  const T fc2_11 = gen[11];
  out.B(1, 1) = mc2_4_4;
  {  // the column of speed 1 up the ancestors
    const T wf[6] = {mc2_0_4, mc2_1_4, mc2_2_4, mc2_3_4, mc2_4_4, mc2_4_5};
    detail::walk_column<T>(kin, kWalkBodies, 3, 1, wf, out.B);
  }
  out.B(1, 9) = mc2_4_6;
  out.B(9, 9) = mc2_6_6;
  {  // the column of speed 9 up the ancestors
    const T wf[6] = {mc2_0_6, mc2_1_6, mc2_2_6, mc2_3_6, mc2_4_6, mc2_5_6};
    detail::walk_column<T>(kin, kWalkBodies, 3, 9, wf, out.B);
  }
  out.B(1, 10) = mc2_4_7;
  out.B(9, 10) = mc2_6_7;
  out.B(10, 10) = mc2_7_7;
  {  // the column of speed 10 up the ancestors
    const T wf[6] = {mc2_0_7, mc2_1_7, mc2_2_7, mc2_3_7, mc2_4_7, mc2_5_7};
    detail::walk_column<T>(kin, kWalkBodies, 3, 10, wf, out.B);
  }
  out.B(1, 11) = mc2_4_8;
  out.B(9, 11) = mc2_6_8;
  out.B(10, 11) = mc2_7_8;
  out.B(11, 11) = mc2_8_8;
  {  // the column of speed 11 up the ancestors
    const T wf[6] = {mc2_0_8, mc2_1_8, mc2_2_8, mc2_3_8, mc2_4_8, mc2_5_8};
    detail::walk_column<T>(kin, kWalkBodies, 3, 11, wf, out.B);
  }
  out.B(1, 12) = mc2_4_9;
  out.B(9, 12) = mc2_6_9;
  out.B(10, 12) = mc2_7_9;
  out.B(11, 12) = mc2_8_9;
  out.B(12, 12) = mc2_9_9;
  {  // the column of speed 12 up the ancestors
    const T wf[6] = {mc2_0_9, mc2_1_9, mc2_2_9, mc2_3_9, mc2_4_9, mc2_5_9};
    detail::walk_column<T>(kin, kWalkBodies, 3, 12, wf, out.B);
  }
  out.B(1, 13) = mc2_4_10;
  out.B(9, 13) = mc2_6_10;
  out.B(10, 13) = mc2_7_10;
  out.B(11, 13) = mc2_8_10;
  out.B(12, 13) = mc2_9_10;
  out.B(13, 13) = mc2_10_10;
  {  // the column of speed 13 up the ancestors
    const T wf[6] = {mc2_0_10, mc2_1_10, mc2_2_10, mc2_3_10, mc2_4_10, mc2_5_10};
    detail::walk_column<T>(kin, kWalkBodies, 3, 13, wf, out.B);
  }
  out.B(1, 14) = mc2_4_11;
  out.B(9, 14) = mc2_6_11;
  out.B(10, 14) = mc2_7_11;
  out.B(11, 14) = mc2_8_11;
  out.B(12, 14) = mc2_9_11;
  out.B(13, 14) = mc2_10_11;
  out.B(14, 14) = mc2_11_11;
  {  // the column of speed 14 up the ancestors
    const T wf[6] = {mc2_0_11, mc2_1_11, mc2_2_11, mc2_3_11, mc2_4_11, mc2_5_11};
    detail::walk_column<T>(kin, kWalkBodies, 3, 14, wf, out.B);
  }
  out.F[1] += fc2_4;
  out.F[9] += fc2_6;
  out.F[10] += fc2_7;
  out.F[11] += fc2_8;
  out.F[12] += fc2_9;
  out.F[13] += fc2_10;
  out.F[14] += fc2_11;
  const T x2_0_0 = RBP2_0_0*mc2_0_0 + RBP2_1_0*mc2_0_1 + RBP2_2_0*mc2_0_2;
  const T x2_0_1 = RBP2_0_1*mc2_0_0 + RBP2_1_1*mc2_0_1 + RBP2_2_1*mc2_0_2;
  const T x2_0_2 = RBP2_0_2*mc2_0_0 + RBP2_1_2*mc2_0_1 + RBP2_2_2*mc2_0_2;
  const T x2_0_3 = RBP2_0_0*mc2_0_3 + RBP2_1_0*mc2_0_4 + RBP2_2_0*mc2_0_5 + mc2_0_0*(-RBP2_0_1*rP2_2_0 + RBP2_0_2*rP2_1_0) + mc2_0_1*(-RBP2_1_1*rP2_2_0 + RBP2_1_2*rP2_1_0) + mc2_0_2*(-RBP2_2_1*rP2_2_0 + RBP2_2_2*rP2_1_0);
  const T x2_0_5 = RBP2_0_2*mc2_0_3 + RBP2_1_2*mc2_0_4 + RBP2_2_2*mc2_0_5 + mc2_0_0*(-RBP2_0_0*rP2_1_0 + RBP2_0_1*rP2_0_0) + mc2_0_1*(-RBP2_1_0*rP2_1_0 + RBP2_1_1*rP2_0_0) + mc2_0_2*(-RBP2_2_0*rP2_1_0 + RBP2_2_1*rP2_0_0);
  const T x2_1_0 = RBP2_0_0*mc2_0_1 + RBP2_1_0*mc2_1_1 + RBP2_2_0*mc2_1_2;
  const T x2_1_1 = RBP2_0_1*mc2_0_1 + RBP2_1_1*mc2_1_1 + RBP2_2_1*mc2_1_2;
  const T x2_1_2 = RBP2_0_2*mc2_0_1 + RBP2_1_2*mc2_1_1 + RBP2_2_2*mc2_1_2;
  const T x2_1_3 = RBP2_0_0*mc2_1_3 + RBP2_1_0*mc2_1_4 + RBP2_2_0*mc2_1_5 + mc2_0_1*(-RBP2_0_1*rP2_2_0 + RBP2_0_2*rP2_1_0) + mc2_1_1*(-RBP2_1_1*rP2_2_0 + RBP2_1_2*rP2_1_0) + mc2_1_2*(-RBP2_2_1*rP2_2_0 + RBP2_2_2*rP2_1_0);
  const T x2_1_5 = RBP2_0_2*mc2_1_3 + RBP2_1_2*mc2_1_4 + RBP2_2_2*mc2_1_5 + mc2_0_1*(-RBP2_0_0*rP2_1_0 + RBP2_0_1*rP2_0_0) + mc2_1_1*(-RBP2_1_0*rP2_1_0 + RBP2_1_1*rP2_0_0) + mc2_1_2*(-RBP2_2_0*rP2_1_0 + RBP2_2_1*rP2_0_0);
  const T x2_2_0 = RBP2_0_0*mc2_0_2 + RBP2_1_0*mc2_1_2 + RBP2_2_0*mc2_2_2;
  const T x2_2_1 = RBP2_0_1*mc2_0_2 + RBP2_1_1*mc2_1_2 + RBP2_2_1*mc2_2_2;
  const T x2_2_2 = RBP2_0_2*mc2_0_2 + RBP2_1_2*mc2_1_2 + RBP2_2_2*mc2_2_2;
  const T x2_2_3 = RBP2_0_0*mc2_2_3 + RBP2_1_0*mc2_2_4 + RBP2_2_0*mc2_2_5 + mc2_0_2*(-RBP2_0_1*rP2_2_0 + RBP2_0_2*rP2_1_0) + mc2_1_2*(-RBP2_1_1*rP2_2_0 + RBP2_1_2*rP2_1_0) + mc2_2_2*(-RBP2_2_1*rP2_2_0 + RBP2_2_2*rP2_1_0);
  const T x2_2_5 = RBP2_0_2*mc2_2_3 + RBP2_1_2*mc2_2_4 + RBP2_2_2*mc2_2_5 + mc2_0_2*(-RBP2_0_0*rP2_1_0 + RBP2_0_1*rP2_0_0) + mc2_1_2*(-RBP2_1_0*rP2_1_0 + RBP2_1_1*rP2_0_0) + mc2_2_2*(-RBP2_2_0*rP2_1_0 + RBP2_2_1*rP2_0_0);
  const T x2_3_3 = RBP2_0_0*mc2_3_3 + RBP2_1_0*mc2_3_4 + RBP2_2_0*mc2_3_5 + mc2_0_3*(-RBP2_0_1*rP2_2_0 + RBP2_0_2*rP2_1_0) + mc2_1_3*(-RBP2_1_1*rP2_2_0 + RBP2_1_2*rP2_1_0) + mc2_2_3*(-RBP2_2_1*rP2_2_0 + RBP2_2_2*rP2_1_0);
  const T x2_3_5 = RBP2_0_2*mc2_3_3 + RBP2_1_2*mc2_3_4 + RBP2_2_2*mc2_3_5 + mc2_0_3*(-RBP2_0_0*rP2_1_0 + RBP2_0_1*rP2_0_0) + mc2_1_3*(-RBP2_1_0*rP2_1_0 + RBP2_1_1*rP2_0_0) + mc2_2_3*(-RBP2_2_0*rP2_1_0 + RBP2_2_1*rP2_0_0);
  const T x2_4_3 = RBP2_0_0*mc2_3_4 + RBP2_1_0*mc2_4_4 + RBP2_2_0*mc2_4_5 + mc2_0_4*(-RBP2_0_1*rP2_2_0 + RBP2_0_2*rP2_1_0) + mc2_1_4*(-RBP2_1_1*rP2_2_0 + RBP2_1_2*rP2_1_0) + mc2_2_4*(-RBP2_2_1*rP2_2_0 + RBP2_2_2*rP2_1_0);
  const T x2_4_5 = RBP2_0_2*mc2_3_4 + RBP2_1_2*mc2_4_4 + RBP2_2_2*mc2_4_5 + mc2_0_4*(-RBP2_0_0*rP2_1_0 + RBP2_0_1*rP2_0_0) + mc2_1_4*(-RBP2_1_0*rP2_1_0 + RBP2_1_1*rP2_0_0) + mc2_2_4*(-RBP2_2_0*rP2_1_0 + RBP2_2_1*rP2_0_0);
  const T x2_5_3 = RBP2_0_0*mc2_3_5 + RBP2_1_0*mc2_4_5 + RBP2_2_0*mc2_5_5 + mc2_0_5*(-RBP2_0_1*rP2_2_0 + RBP2_0_2*rP2_1_0) + mc2_1_5*(-RBP2_1_1*rP2_2_0 + RBP2_1_2*rP2_1_0) + mc2_2_5*(-RBP2_2_1*rP2_2_0 + RBP2_2_2*rP2_1_0);
  const T x2_5_5 = RBP2_0_2*mc2_3_5 + RBP2_1_2*mc2_4_5 + RBP2_2_2*mc2_5_5 + mc2_0_5*(-RBP2_0_0*rP2_1_0 + RBP2_0_1*rP2_0_0) + mc2_1_5*(-RBP2_1_0*rP2_1_0 + RBP2_1_1*rP2_0_0) + mc2_2_5*(-RBP2_2_0*rP2_1_0 + RBP2_2_1*rP2_0_0);
  Mkp(0, 0) += RBP2_0_0*x2_0_0 + RBP2_1_0*x2_1_0 + RBP2_2_0*x2_2_0;
  Mkp(0, 1) = RBP2_0_0*x2_0_1 + RBP2_1_0*x2_1_1 + RBP2_2_0*x2_2_1;
  Mkp(0, 2) = RBP2_0_0*x2_0_2 + RBP2_1_0*x2_1_2 + RBP2_2_0*x2_2_2;
  Mkp(0, 3) = RBP2_0_0*x2_0_3 + RBP2_1_0*x2_1_3 + RBP2_2_0*x2_2_3;
  Mkp(0, 5) += RBP2_0_0*x2_0_5 + RBP2_1_0*x2_1_5 + RBP2_2_0*x2_2_5;
  Mkp(1, 1) += RBP2_0_1*x2_0_1 + RBP2_1_1*x2_1_1 + RBP2_2_1*x2_2_1;
  Mkp(1, 2) = RBP2_0_1*x2_0_2 + RBP2_1_1*x2_1_2 + RBP2_2_1*x2_2_2;
  Mkp(1, 3) += RBP2_0_1*x2_0_3 + RBP2_1_1*x2_1_3 + RBP2_2_1*x2_2_3;
  Mkp(1, 5) += RBP2_0_1*x2_0_5 + RBP2_1_1*x2_1_5 + RBP2_2_1*x2_2_5;
  Mkp(2, 2) += RBP2_0_2*x2_0_2 + RBP2_1_2*x2_1_2 + RBP2_2_2*x2_2_2;
  Mkp(2, 3) += RBP2_0_2*x2_0_3 + RBP2_1_2*x2_1_3 + RBP2_2_2*x2_2_3;
  Mkp(2, 5) = RBP2_0_2*x2_0_5 + RBP2_1_2*x2_1_5 + RBP2_2_2*x2_2_5;
  Mkp(3, 3) += RBP2_0_0*x2_3_3 + RBP2_1_0*x2_4_3 + RBP2_2_0*x2_5_3 + x2_0_3*(-RBP2_0_1*rP2_2_0 + RBP2_0_2*rP2_1_0) + x2_1_3*(-RBP2_1_1*rP2_2_0 + RBP2_1_2*rP2_1_0) + x2_2_3*(-RBP2_2_1*rP2_2_0 + RBP2_2_2*rP2_1_0);
  Mkp(3, 5) += RBP2_0_0*x2_3_5 + RBP2_1_0*x2_4_5 + RBP2_2_0*x2_5_5 + x2_0_5*(-RBP2_0_1*rP2_2_0 + RBP2_0_2*rP2_1_0) + x2_1_5*(-RBP2_1_1*rP2_2_0 + RBP2_1_2*rP2_1_0) + x2_2_5*(-RBP2_2_1*rP2_2_0 + RBP2_2_2*rP2_1_0);
  Mkp(5, 5) += RBP2_0_2*x2_3_5 + RBP2_1_2*x2_4_5 + RBP2_2_2*x2_5_5 + x2_0_5*(-RBP2_0_0*rP2_1_0 + RBP2_0_1*rP2_0_0) + x2_1_5*(-RBP2_1_0*rP2_1_0 + RBP2_1_1*rP2_0_0) + x2_2_5*(-RBP2_2_0*rP2_1_0 + RBP2_2_1*rP2_0_0);
  const T y2_0_0 = Tm2_0_0*mc2_0_0 + Tm2_1_0*mc2_0_1 + Tm2_2_0*mc2_0_2;
  const T y2_0_1 = Tm2_3_1*mc2_0_3 + Tm2_4_1*mc2_0_4 + Tm2_5_1*mc2_0_5;
  const T y2_0_2 = Tm2_0_2*mc2_0_0 + Tm2_1_2*mc2_0_1 + Tm2_2_2*mc2_0_2 + Tm2_3_2*mc2_0_3 + Tm2_4_2*mc2_0_4 + Tm2_5_2*mc2_0_5;
  const T y2_0_3 = Tm2_0_3*mc2_0_0 + Tm2_1_3*mc2_0_1 + Tm2_2_3*mc2_0_2 + Tm2_3_3*mc2_0_3 + Tm2_4_3*mc2_0_4 + Tm2_5_3*mc2_0_5;
  const T y2_0_4 = Tm2_0_4*mc2_0_0 + Tm2_1_4*mc2_0_1 + Tm2_2_4*mc2_0_2 + Tm2_3_4*mc2_0_3 + Tm2_4_4*mc2_0_4 + Tm2_5_4*mc2_0_5;
  const T y2_0_5 = Tm2_0_5*mc2_0_0 + Tm2_1_5*mc2_0_1 + Tm2_2_5*mc2_0_2 + Tm2_3_5*mc2_0_3 + Tm2_4_5*mc2_0_4 + Tm2_5_5*mc2_0_5;
  const T y2_1_0 = Tm2_0_0*mc2_0_1 + Tm2_1_0*mc2_1_1 + Tm2_2_0*mc2_1_2;
  const T y2_1_1 = Tm2_3_1*mc2_1_3 + Tm2_4_1*mc2_1_4 + Tm2_5_1*mc2_1_5;
  const T y2_1_2 = Tm2_0_2*mc2_0_1 + Tm2_1_2*mc2_1_1 + Tm2_2_2*mc2_1_2 + Tm2_3_2*mc2_1_3 + Tm2_4_2*mc2_1_4 + Tm2_5_2*mc2_1_5;
  const T y2_1_3 = Tm2_0_3*mc2_0_1 + Tm2_1_3*mc2_1_1 + Tm2_2_3*mc2_1_2 + Tm2_3_3*mc2_1_3 + Tm2_4_3*mc2_1_4 + Tm2_5_3*mc2_1_5;
  const T y2_1_4 = Tm2_0_4*mc2_0_1 + Tm2_1_4*mc2_1_1 + Tm2_2_4*mc2_1_2 + Tm2_3_4*mc2_1_3 + Tm2_4_4*mc2_1_4 + Tm2_5_4*mc2_1_5;
  const T y2_1_5 = Tm2_0_5*mc2_0_1 + Tm2_1_5*mc2_1_1 + Tm2_2_5*mc2_1_2 + Tm2_3_5*mc2_1_3 + Tm2_4_5*mc2_1_4 + Tm2_5_5*mc2_1_5;
  const T y2_2_0 = Tm2_0_0*mc2_0_2 + Tm2_1_0*mc2_1_2 + Tm2_2_0*mc2_2_2;
  const T y2_2_1 = Tm2_3_1*mc2_2_3 + Tm2_4_1*mc2_2_4 + Tm2_5_1*mc2_2_5;
  const T y2_2_2 = Tm2_0_2*mc2_0_2 + Tm2_1_2*mc2_1_2 + Tm2_2_2*mc2_2_2 + Tm2_3_2*mc2_2_3 + Tm2_4_2*mc2_2_4 + Tm2_5_2*mc2_2_5;
  const T y2_2_3 = Tm2_0_3*mc2_0_2 + Tm2_1_3*mc2_1_2 + Tm2_2_3*mc2_2_2 + Tm2_3_3*mc2_2_3 + Tm2_4_3*mc2_2_4 + Tm2_5_3*mc2_2_5;
  const T y2_2_4 = Tm2_0_4*mc2_0_2 + Tm2_1_4*mc2_1_2 + Tm2_2_4*mc2_2_2 + Tm2_3_4*mc2_2_3 + Tm2_4_4*mc2_2_4 + Tm2_5_4*mc2_2_5;
  const T y2_2_5 = Tm2_0_5*mc2_0_2 + Tm2_1_5*mc2_1_2 + Tm2_2_5*mc2_2_2 + Tm2_3_5*mc2_2_3 + Tm2_4_5*mc2_2_4 + Tm2_5_5*mc2_2_5;
  const T y2_3_0 = Tm2_0_0*mc2_0_3 + Tm2_1_0*mc2_1_3 + Tm2_2_0*mc2_2_3;
  const T y2_3_1 = Tm2_3_1*mc2_3_3 + Tm2_4_1*mc2_3_4 + Tm2_5_1*mc2_3_5;
  const T y2_3_2 = Tm2_0_2*mc2_0_3 + Tm2_1_2*mc2_1_3 + Tm2_2_2*mc2_2_3 + Tm2_3_2*mc2_3_3 + Tm2_4_2*mc2_3_4 + Tm2_5_2*mc2_3_5;
  const T y2_3_3 = Tm2_0_3*mc2_0_3 + Tm2_1_3*mc2_1_3 + Tm2_2_3*mc2_2_3 + Tm2_3_3*mc2_3_3 + Tm2_4_3*mc2_3_4 + Tm2_5_3*mc2_3_5;
  const T y2_3_4 = Tm2_0_4*mc2_0_3 + Tm2_1_4*mc2_1_3 + Tm2_2_4*mc2_2_3 + Tm2_3_4*mc2_3_3 + Tm2_4_4*mc2_3_4 + Tm2_5_4*mc2_3_5;
  const T y2_3_5 = Tm2_0_5*mc2_0_3 + Tm2_1_5*mc2_1_3 + Tm2_2_5*mc2_2_3 + Tm2_3_5*mc2_3_3 + Tm2_4_5*mc2_3_4 + Tm2_5_5*mc2_3_5;
  const T y2_4_0 = Tm2_0_0*mc2_0_4 + Tm2_1_0*mc2_1_4 + Tm2_2_0*mc2_2_4;
  const T y2_4_1 = Tm2_3_1*mc2_3_4 + Tm2_4_1*mc2_4_4 + Tm2_5_1*mc2_4_5;
  const T y2_4_2 = Tm2_0_2*mc2_0_4 + Tm2_1_2*mc2_1_4 + Tm2_2_2*mc2_2_4 + Tm2_3_2*mc2_3_4 + Tm2_4_2*mc2_4_4 + Tm2_5_2*mc2_4_5;
  const T y2_4_3 = Tm2_0_3*mc2_0_4 + Tm2_1_3*mc2_1_4 + Tm2_2_3*mc2_2_4 + Tm2_3_3*mc2_3_4 + Tm2_4_3*mc2_4_4 + Tm2_5_3*mc2_4_5;
  const T y2_4_4 = Tm2_0_4*mc2_0_4 + Tm2_1_4*mc2_1_4 + Tm2_2_4*mc2_2_4 + Tm2_3_4*mc2_3_4 + Tm2_4_4*mc2_4_4 + Tm2_5_4*mc2_4_5;
  const T y2_4_5 = Tm2_0_5*mc2_0_4 + Tm2_1_5*mc2_1_4 + Tm2_2_5*mc2_2_4 + Tm2_3_5*mc2_3_4 + Tm2_4_5*mc2_4_4 + Tm2_5_5*mc2_4_5;
  const T y2_5_0 = Tm2_0_0*mc2_0_5 + Tm2_1_0*mc2_1_5 + Tm2_2_0*mc2_2_5;
  const T y2_5_1 = Tm2_3_1*mc2_3_5 + Tm2_4_1*mc2_4_5 + Tm2_5_1*mc2_5_5;
  const T y2_5_2 = Tm2_0_2*mc2_0_5 + Tm2_1_2*mc2_1_5 + Tm2_2_2*mc2_2_5 + Tm2_3_2*mc2_3_5 + Tm2_4_2*mc2_4_5 + Tm2_5_2*mc2_5_5;
  const T y2_5_3 = Tm2_0_3*mc2_0_5 + Tm2_1_3*mc2_1_5 + Tm2_2_3*mc2_2_5 + Tm2_3_3*mc2_3_5 + Tm2_4_3*mc2_4_5 + Tm2_5_3*mc2_5_5;
  const T y2_5_4 = Tm2_0_4*mc2_0_5 + Tm2_1_4*mc2_1_5 + Tm2_2_4*mc2_2_5 + Tm2_3_4*mc2_3_5 + Tm2_4_4*mc2_4_5 + Tm2_5_4*mc2_5_5;
  const T y2_5_5 = Tm2_0_5*mc2_0_5 + Tm2_1_5*mc2_1_5 + Tm2_2_5*mc2_2_5 + Tm2_3_5*mc2_3_5 + Tm2_4_5*mc2_4_5 + Tm2_5_5*mc2_5_5;
  Mkp(0, 6) += RBP2_0_0*y2_0_0 + RBP2_1_0*y2_1_0 + RBP2_2_0*y2_2_0;
  Mkp(0, 7) = RBP2_0_0*y2_0_1 + RBP2_1_0*y2_1_1 + RBP2_2_0*y2_2_1;
  Mkp(0, 8) = RBP2_0_0*y2_0_2 + RBP2_1_0*y2_1_2 + RBP2_2_0*y2_2_2;
  Mkp(0, 9) = RBP2_0_0*y2_0_3 + RBP2_1_0*y2_1_3 + RBP2_2_0*y2_2_3;
  Mkp(0, 10) = RBP2_0_0*y2_0_4 + RBP2_1_0*y2_1_4 + RBP2_2_0*y2_2_4;
  Mkp(0, 11) = RBP2_0_0*y2_0_5 + RBP2_1_0*y2_1_5 + RBP2_2_0*y2_2_5;
  Mkp(1, 6) = RBP2_0_1*y2_0_0 + RBP2_1_1*y2_1_0 + RBP2_2_1*y2_2_0;
  Mkp(1, 7) = RBP2_0_1*y2_0_1 + RBP2_1_1*y2_1_1 + RBP2_2_1*y2_2_1;
  Mkp(1, 8) += RBP2_0_1*y2_0_2 + RBP2_1_1*y2_1_2 + RBP2_2_1*y2_2_2;
  Mkp(1, 9) += RBP2_0_1*y2_0_3 + RBP2_1_1*y2_1_3 + RBP2_2_1*y2_2_3;
  Mkp(1, 10) = RBP2_0_1*y2_0_4 + RBP2_1_1*y2_1_4 + RBP2_2_1*y2_2_4;
  Mkp(1, 11) = RBP2_0_1*y2_0_5 + RBP2_1_1*y2_1_5 + RBP2_2_1*y2_2_5;
  Mkp(2, 6) = RBP2_0_2*y2_0_0 + RBP2_1_2*y2_1_0 + RBP2_2_2*y2_2_0;
  Mkp(2, 7) = RBP2_0_2*y2_0_1 + RBP2_1_2*y2_1_1 + RBP2_2_2*y2_2_1;
  Mkp(2, 8) = RBP2_0_2*y2_0_2 + RBP2_1_2*y2_1_2 + RBP2_2_2*y2_2_2;
  Mkp(2, 9) = RBP2_0_2*y2_0_3 + RBP2_1_2*y2_1_3 + RBP2_2_2*y2_2_3;
  Mkp(2, 10) += RBP2_0_2*y2_0_4 + RBP2_1_2*y2_1_4 + RBP2_2_2*y2_2_4;
  Mkp(2, 11) += RBP2_0_2*y2_0_5 + RBP2_1_2*y2_1_5 + RBP2_2_2*y2_2_5;
  Mkp(3, 6) = RBP2_0_0*y2_3_0 + RBP2_1_0*y2_4_0 + RBP2_2_0*y2_5_0 + y2_0_0*(-RBP2_0_1*rP2_2_0 + RBP2_0_2*rP2_1_0) + y2_1_0*(-RBP2_1_1*rP2_2_0 + RBP2_1_2*rP2_1_0) + y2_2_0*(-RBP2_2_1*rP2_2_0 + RBP2_2_2*rP2_1_0);
  Mkp(3, 7) += RBP2_0_0*y2_3_1 + RBP2_1_0*y2_4_1 + RBP2_2_0*y2_5_1 + y2_0_1*(-RBP2_0_1*rP2_2_0 + RBP2_0_2*rP2_1_0) + y2_1_1*(-RBP2_1_1*rP2_2_0 + RBP2_1_2*rP2_1_0) + y2_2_1*(-RBP2_2_1*rP2_2_0 + RBP2_2_2*rP2_1_0);
  Mkp(3, 8) += RBP2_0_0*y2_3_2 + RBP2_1_0*y2_4_2 + RBP2_2_0*y2_5_2 + y2_0_2*(-RBP2_0_1*rP2_2_0 + RBP2_0_2*rP2_1_0) + y2_1_2*(-RBP2_1_1*rP2_2_0 + RBP2_1_2*rP2_1_0) + y2_2_2*(-RBP2_2_1*rP2_2_0 + RBP2_2_2*rP2_1_0);
  Mkp(3, 9) += RBP2_0_0*y2_3_3 + RBP2_1_0*y2_4_3 + RBP2_2_0*y2_5_3 + y2_0_3*(-RBP2_0_1*rP2_2_0 + RBP2_0_2*rP2_1_0) + y2_1_3*(-RBP2_1_1*rP2_2_0 + RBP2_1_2*rP2_1_0) + y2_2_3*(-RBP2_2_1*rP2_2_0 + RBP2_2_2*rP2_1_0);
  Mkp(3, 10) += RBP2_0_0*y2_3_4 + RBP2_1_0*y2_4_4 + RBP2_2_0*y2_5_4 + y2_0_4*(-RBP2_0_1*rP2_2_0 + RBP2_0_2*rP2_1_0) + y2_1_4*(-RBP2_1_1*rP2_2_0 + RBP2_1_2*rP2_1_0) + y2_2_4*(-RBP2_2_1*rP2_2_0 + RBP2_2_2*rP2_1_0);
  Mkp(3, 11) += RBP2_0_0*y2_3_5 + RBP2_1_0*y2_4_5 + RBP2_2_0*y2_5_5 + y2_0_5*(-RBP2_0_1*rP2_2_0 + RBP2_0_2*rP2_1_0) + y2_1_5*(-RBP2_1_1*rP2_2_0 + RBP2_1_2*rP2_1_0) + y2_2_5*(-RBP2_2_1*rP2_2_0 + RBP2_2_2*rP2_1_0);
  Mkp(4, 6) += RBP2_0_1*y2_3_0 + RBP2_1_1*y2_4_0 + RBP2_2_1*y2_5_0 + y2_0_0*(RBP2_0_0*rP2_2_0 - RBP2_0_2*rP2_0_0) + y2_1_0*(RBP2_1_0*rP2_2_0 - RBP2_1_2*rP2_0_0) + y2_2_0*(RBP2_2_0*rP2_2_0 - RBP2_2_2*rP2_0_0);
  Mkp(4, 7) = RBP2_0_1*y2_3_1 + RBP2_1_1*y2_4_1 + RBP2_2_1*y2_5_1 + y2_0_1*(RBP2_0_0*rP2_2_0 - RBP2_0_2*rP2_0_0) + y2_1_1*(RBP2_1_0*rP2_2_0 - RBP2_1_2*rP2_0_0) + y2_2_1*(RBP2_2_0*rP2_2_0 - RBP2_2_2*rP2_0_0);
  Mkp(4, 8) = RBP2_0_1*y2_3_2 + RBP2_1_1*y2_4_2 + RBP2_2_1*y2_5_2 + y2_0_2*(RBP2_0_0*rP2_2_0 - RBP2_0_2*rP2_0_0) + y2_1_2*(RBP2_1_0*rP2_2_0 - RBP2_1_2*rP2_0_0) + y2_2_2*(RBP2_2_0*rP2_2_0 - RBP2_2_2*rP2_0_0);
  Mkp(4, 9) = RBP2_0_1*y2_3_3 + RBP2_1_1*y2_4_3 + RBP2_2_1*y2_5_3 + y2_0_3*(RBP2_0_0*rP2_2_0 - RBP2_0_2*rP2_0_0) + y2_1_3*(RBP2_1_0*rP2_2_0 - RBP2_1_2*rP2_0_0) + y2_2_3*(RBP2_2_0*rP2_2_0 - RBP2_2_2*rP2_0_0);
  Mkp(4, 10) += RBP2_0_1*y2_3_4 + RBP2_1_1*y2_4_4 + RBP2_2_1*y2_5_4 + y2_0_4*(RBP2_0_0*rP2_2_0 - RBP2_0_2*rP2_0_0) + y2_1_4*(RBP2_1_0*rP2_2_0 - RBP2_1_2*rP2_0_0) + y2_2_4*(RBP2_2_0*rP2_2_0 - RBP2_2_2*rP2_0_0);
  Mkp(4, 11) += RBP2_0_1*y2_3_5 + RBP2_1_1*y2_4_5 + RBP2_2_1*y2_5_5 + y2_0_5*(RBP2_0_0*rP2_2_0 - RBP2_0_2*rP2_0_0) + y2_1_5*(RBP2_1_0*rP2_2_0 - RBP2_1_2*rP2_0_0) + y2_2_5*(RBP2_2_0*rP2_2_0 - RBP2_2_2*rP2_0_0);
  Mkp(5, 6) += RBP2_0_2*y2_3_0 + RBP2_1_2*y2_4_0 + RBP2_2_2*y2_5_0 + y2_0_0*(-RBP2_0_0*rP2_1_0 + RBP2_0_1*rP2_0_0) + y2_1_0*(-RBP2_1_0*rP2_1_0 + RBP2_1_1*rP2_0_0) + y2_2_0*(-RBP2_2_0*rP2_1_0 + RBP2_2_1*rP2_0_0);
  Mkp(5, 7) = RBP2_0_2*y2_3_1 + RBP2_1_2*y2_4_1 + RBP2_2_2*y2_5_1 + y2_0_1*(-RBP2_0_0*rP2_1_0 + RBP2_0_1*rP2_0_0) + y2_1_1*(-RBP2_1_0*rP2_1_0 + RBP2_1_1*rP2_0_0) + y2_2_1*(-RBP2_2_0*rP2_1_0 + RBP2_2_1*rP2_0_0);
  Mkp(5, 8) += RBP2_0_2*y2_3_2 + RBP2_1_2*y2_4_2 + RBP2_2_2*y2_5_2 + y2_0_2*(-RBP2_0_0*rP2_1_0 + RBP2_0_1*rP2_0_0) + y2_1_2*(-RBP2_1_0*rP2_1_0 + RBP2_1_1*rP2_0_0) + y2_2_2*(-RBP2_2_0*rP2_1_0 + RBP2_2_1*rP2_0_0);
  Mkp(5, 9) += RBP2_0_2*y2_3_3 + RBP2_1_2*y2_4_3 + RBP2_2_2*y2_5_3 + y2_0_3*(-RBP2_0_0*rP2_1_0 + RBP2_0_1*rP2_0_0) + y2_1_3*(-RBP2_1_0*rP2_1_0 + RBP2_1_1*rP2_0_0) + y2_2_3*(-RBP2_2_0*rP2_1_0 + RBP2_2_1*rP2_0_0);
  Mkp(5, 10) = RBP2_0_2*y2_3_4 + RBP2_1_2*y2_4_4 + RBP2_2_2*y2_5_4 + y2_0_4*(-RBP2_0_0*rP2_1_0 + RBP2_0_1*rP2_0_0) + y2_1_4*(-RBP2_1_0*rP2_1_0 + RBP2_1_1*rP2_0_0) + y2_2_4*(-RBP2_2_0*rP2_1_0 + RBP2_2_1*rP2_0_0);
  Mkp(5, 11) = RBP2_0_2*y2_3_5 + RBP2_1_2*y2_4_5 + RBP2_2_2*y2_5_5 + y2_0_5*(-RBP2_0_0*rP2_1_0 + RBP2_0_1*rP2_0_0) + y2_1_5*(-RBP2_1_0*rP2_1_0 + RBP2_1_1*rP2_0_0) + y2_2_5*(-RBP2_2_0*rP2_1_0 + RBP2_2_1*rP2_0_0);
  Mkp(6, 6) += Tm2_0_0*y2_0_0 + Tm2_1_0*y2_1_0 + Tm2_2_0*y2_2_0;
  Mkp(6, 7) = Tm2_0_0*y2_0_1 + Tm2_1_0*y2_1_1 + Tm2_2_0*y2_2_1;
  Mkp(6, 8) = Tm2_0_0*y2_0_2 + Tm2_1_0*y2_1_2 + Tm2_2_0*y2_2_2;
  Mkp(6, 9) = Tm2_0_0*y2_0_3 + Tm2_1_0*y2_1_3 + Tm2_2_0*y2_2_3;
  Mkp(6, 10) = Tm2_0_0*y2_0_4 + Tm2_1_0*y2_1_4 + Tm2_2_0*y2_2_4;
  Mkp(6, 11) = Tm2_0_0*y2_0_5 + Tm2_1_0*y2_1_5 + Tm2_2_0*y2_2_5;
  Mkp(7, 7) += Tm2_3_1*y2_3_1 + Tm2_4_1*y2_4_1 + Tm2_5_1*y2_5_1;
  Mkp(7, 8) = Tm2_3_1*y2_3_2 + Tm2_4_1*y2_4_2 + Tm2_5_1*y2_5_2;
  Mkp(7, 9) = Tm2_3_1*y2_3_3 + Tm2_4_1*y2_4_3 + Tm2_5_1*y2_5_3;
  Mkp(7, 10) = Tm2_3_1*y2_3_4 + Tm2_4_1*y2_4_4 + Tm2_5_1*y2_5_4;
  Mkp(7, 11) = Tm2_3_1*y2_3_5 + Tm2_4_1*y2_4_5 + Tm2_5_1*y2_5_5;
  Mkp(8, 8) += Tm2_0_2*y2_0_2 + Tm2_1_2*y2_1_2 + Tm2_2_2*y2_2_2 + Tm2_3_2*y2_3_2 + Tm2_4_2*y2_4_2 + Tm2_5_2*y2_5_2;
  Mkp(8, 9) = Tm2_0_2*y2_0_3 + Tm2_1_2*y2_1_3 + Tm2_2_2*y2_2_3 + Tm2_3_2*y2_3_3 + Tm2_4_2*y2_4_3 + Tm2_5_2*y2_5_3;
  Mkp(8, 10) = Tm2_0_2*y2_0_4 + Tm2_1_2*y2_1_4 + Tm2_2_2*y2_2_4 + Tm2_3_2*y2_3_4 + Tm2_4_2*y2_4_4 + Tm2_5_2*y2_5_4;
  Mkp(8, 11) = Tm2_0_2*y2_0_5 + Tm2_1_2*y2_1_5 + Tm2_2_2*y2_2_5 + Tm2_3_2*y2_3_5 + Tm2_4_2*y2_4_5 + Tm2_5_2*y2_5_5;
  Mkp(9, 9) += Tm2_0_3*y2_0_3 + Tm2_1_3*y2_1_3 + Tm2_2_3*y2_2_3 + Tm2_3_3*y2_3_3 + Tm2_4_3*y2_4_3 + Tm2_5_3*y2_5_3;
  Mkp(9, 10) = Tm2_0_3*y2_0_4 + Tm2_1_3*y2_1_4 + Tm2_2_3*y2_2_4 + Tm2_3_3*y2_3_4 + Tm2_4_3*y2_4_4 + Tm2_5_3*y2_5_4;
  Mkp(9, 11) = Tm2_0_3*y2_0_5 + Tm2_1_3*y2_1_5 + Tm2_2_3*y2_2_5 + Tm2_3_3*y2_3_5 + Tm2_4_3*y2_4_5 + Tm2_5_3*y2_5_5;
  Mkp(10, 10) += Tm2_0_4*y2_0_4 + Tm2_1_4*y2_1_4 + Tm2_2_4*y2_2_4 + Tm2_3_4*y2_3_4 + Tm2_4_4*y2_4_4 + Tm2_5_4*y2_5_4;
  Mkp(10, 11) = Tm2_0_4*y2_0_5 + Tm2_1_4*y2_1_5 + Tm2_2_4*y2_2_5 + Tm2_3_4*y2_3_5 + Tm2_4_4*y2_4_5 + Tm2_5_4*y2_5_5;
  Mkp(11, 11) += Tm2_0_5*y2_0_5 + Tm2_1_5*y2_1_5 + Tm2_2_5*y2_2_5 + Tm2_3_5*y2_3_5 + Tm2_4_5*y2_4_5 + Tm2_5_5*y2_5_5;
  const T ft2_v0 = RBP2_0_0*fc2_0 + RBP2_1_0*fc2_1 + RBP2_2_0*fc2_2;
  const T ft2_v1 = RBP2_0_1*fc2_0 + RBP2_1_1*fc2_1 + RBP2_2_1*fc2_2;
  const T ft2_v2 = RBP2_0_2*fc2_0 + RBP2_1_2*fc2_1 + RBP2_2_2*fc2_2;
  const T ft2_w0 = RBP2_0_0*fc2_3 + RBP2_1_0*fc2_4 + RBP2_2_0*fc2_5 - ft2_v1*rP2_2_0 + ft2_v2*rP2_1_0;
  const T ft2_w2 = RBP2_0_2*fc2_3 + RBP2_1_2*fc2_4 + RBP2_2_2*fc2_5 - ft2_v0*rP2_1_0 + ft2_v1*rP2_0_0;
  genp[0] += ft2_v0;
  genp[1] += ft2_v1;
  genp[2] += ft2_v2;
  genp[3] += ft2_w0;
  genp[5] += ft2_w2;
  genp[6] += Tm2_0_0*fc2_0 + Tm2_1_0*fc2_1 + Tm2_2_0*fc2_2;
  genp[7] += Tm2_3_1*fc2_3 + Tm2_4_1*fc2_4 + Tm2_5_1*fc2_5;
  genp[8] += Tm2_0_2*fc2_0 + Tm2_1_2*fc2_1 + Tm2_2_2*fc2_2 + Tm2_3_2*fc2_3 + Tm2_4_2*fc2_4 + Tm2_5_2*fc2_5;
  genp[9] += Tm2_0_3*fc2_0 + Tm2_1_3*fc2_1 + Tm2_2_3*fc2_2 + Tm2_3_3*fc2_3 + Tm2_4_3*fc2_4 + Tm2_5_3*fc2_5;
  genp[10] += Tm2_0_4*fc2_0 + Tm2_1_4*fc2_1 + Tm2_2_4*fc2_2 + Tm2_3_4*fc2_3 + Tm2_4_4*fc2_4 + Tm2_5_4*fc2_5;
  genp[11] += Tm2_0_5*fc2_0 + Tm2_1_5*fc2_1 + Tm2_2_5*fc2_2 + Tm2_3_5*fc2_3 + Tm2_4_5*fc2_4 + Tm2_5_5*fc2_5;
}

// Body 2 (beam1), composite recursion: 449 operations.
template <class T>
void inward1(DynamicsT<T>& out, [[maybe_unused]] const int k, [[maybe_unused]] Eigen::Matrix<T, 12, 12>& Mk,
            [[maybe_unused]] Eigen::Matrix<T, 12, 1>& gen, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mkp,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& genp, [[maybe_unused]] const std::array<int, 6>& s) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const T mc1_0_0 = Mk(0, 0);
  const T mc1_0_1 = Mk(0, 1);
  const T mc1_0_2 = Mk(0, 2);
  const T mc1_0_3 = Mk(0, 3);
  const T mc1_0_5 = Mk(0, 5);
  const T mc1_0_6 = Mk(0, 6);
  const T mc1_0_7 = Mk(0, 7);
  const T mc1_0_8 = Mk(0, 8);
  const T mc1_0_9 = Mk(0, 9);
  const T mc1_0_10 = Mk(0, 10);
  const T mc1_0_11 = Mk(0, 11);
  const T mc1_1_1 = Mk(1, 1);
  const T mc1_1_2 = Mk(1, 2);
  const T mc1_1_3 = Mk(1, 3);
  const T mc1_1_5 = Mk(1, 5);
  const T mc1_1_6 = Mk(1, 6);
  const T mc1_1_7 = Mk(1, 7);
  const T mc1_1_8 = Mk(1, 8);
  const T mc1_1_9 = Mk(1, 9);
  const T mc1_1_10 = Mk(1, 10);
  const T mc1_1_11 = Mk(1, 11);
  const T mc1_2_2 = Mk(2, 2);
  const T mc1_2_3 = Mk(2, 3);
  const T mc1_2_5 = Mk(2, 5);
  const T mc1_2_6 = Mk(2, 6);
  const T mc1_2_7 = Mk(2, 7);
  const T mc1_2_8 = Mk(2, 8);
  const T mc1_2_9 = Mk(2, 9);
  const T mc1_2_10 = Mk(2, 10);
  const T mc1_2_11 = Mk(2, 11);
  const T mc1_3_3 = Mk(3, 3);
  const T mc1_3_5 = Mk(3, 5);
  const T mc1_3_6 = Mk(3, 6);
  const T mc1_3_7 = Mk(3, 7);
  const T mc1_3_8 = Mk(3, 8);
  const T mc1_3_9 = Mk(3, 9);
  const T mc1_3_10 = Mk(3, 10);
  const T mc1_3_11 = Mk(3, 11);
  const T mc1_4_6 = Mk(4, 6);
  const T mc1_4_7 = Mk(4, 7);
  const T mc1_4_8 = Mk(4, 8);
  const T mc1_4_9 = Mk(4, 9);
  const T mc1_4_10 = Mk(4, 10);
  const T mc1_4_11 = Mk(4, 11);
  const T mc1_5_5 = Mk(5, 5);
  const T mc1_5_6 = Mk(5, 6);
  const T mc1_5_7 = Mk(5, 7);
  const T mc1_5_8 = Mk(5, 8);
  const T mc1_5_9 = Mk(5, 9);
  const T mc1_5_10 = Mk(5, 10);
  const T mc1_5_11 = Mk(5, 11);
  const T mc1_6_6 = Mk(6, 6);
  const T mc1_6_7 = Mk(6, 7);
  const T mc1_6_8 = Mk(6, 8);
  const T mc1_6_9 = Mk(6, 9);
  const T mc1_6_10 = Mk(6, 10);
  const T mc1_6_11 = Mk(6, 11);
  const T mc1_7_7 = Mk(7, 7);
  const T mc1_7_8 = Mk(7, 8);
  const T mc1_7_9 = Mk(7, 9);
  const T mc1_7_10 = Mk(7, 10);
  const T mc1_7_11 = Mk(7, 11);
  const T mc1_8_8 = Mk(8, 8);
  const T mc1_8_9 = Mk(8, 9);
  const T mc1_8_10 = Mk(8, 10);
  const T mc1_8_11 = Mk(8, 11);
  const T mc1_9_9 = Mk(9, 9);
  const T mc1_9_10 = Mk(9, 10);
  const T mc1_9_11 = Mk(9, 11);
  const T mc1_10_10 = Mk(10, 10);
  const T mc1_10_11 = Mk(10, 11);
  const T mc1_11_11 = Mk(11, 11);
  const T fc1_0 = gen[0];
  const T fc1_1 = gen[1];
  const T fc1_2 = gen[2];
  const T fc1_3 = gen[3];
  const T fc1_5 = gen[5];
  const T fc1_6 = gen[6];
  const T fc1_7 = gen[7];
  const T fc1_8 = gen[8];
  const T fc1_9 = gen[9];
  const T fc1_10 = gen[10];
  const T fc1_11 = gen[11];
  out.B(3, 3) = mc1_6_6;
  {  // the column of speed 3 up the ancestors
    const T wf[6] = {mc1_0_6, mc1_1_6, mc1_2_6, mc1_3_6, mc1_4_6, mc1_5_6};
    detail::walk_column<T>(kin, kWalkBodies, 2, 3, wf, out.B);
  }
  out.B(3, 4) = mc1_6_7;
  out.B(4, 4) = mc1_7_7;
  {  // the column of speed 4 up the ancestors
    const T wf[6] = {mc1_0_7, mc1_1_7, mc1_2_7, mc1_3_7, mc1_4_7, mc1_5_7};
    detail::walk_column<T>(kin, kWalkBodies, 2, 4, wf, out.B);
  }
  out.B(3, 5) = mc1_6_8;
  out.B(4, 5) = mc1_7_8;
  out.B(5, 5) = mc1_8_8;
  {  // the column of speed 5 up the ancestors
    const T wf[6] = {mc1_0_8, mc1_1_8, mc1_2_8, mc1_3_8, mc1_4_8, mc1_5_8};
    detail::walk_column<T>(kin, kWalkBodies, 2, 5, wf, out.B);
  }
  out.B(3, 6) = mc1_6_9;
  out.B(4, 6) = mc1_7_9;
  out.B(5, 6) = mc1_8_9;
  out.B(6, 6) = mc1_9_9;
  {  // the column of speed 6 up the ancestors
    const T wf[6] = {mc1_0_9, mc1_1_9, mc1_2_9, mc1_3_9, mc1_4_9, mc1_5_9};
    detail::walk_column<T>(kin, kWalkBodies, 2, 6, wf, out.B);
  }
  out.B(3, 7) = mc1_6_10;
  out.B(4, 7) = mc1_7_10;
  out.B(5, 7) = mc1_8_10;
  out.B(6, 7) = mc1_9_10;
  out.B(7, 7) = mc1_10_10;
  {  // the column of speed 7 up the ancestors
    const T wf[6] = {mc1_0_10, mc1_1_10, mc1_2_10, mc1_3_10, mc1_4_10, mc1_5_10};
    detail::walk_column<T>(kin, kWalkBodies, 2, 7, wf, out.B);
  }
  out.B(3, 8) = mc1_6_11;
  out.B(4, 8) = mc1_7_11;
  out.B(5, 8) = mc1_8_11;
  out.B(6, 8) = mc1_9_11;
  out.B(7, 8) = mc1_10_11;
  out.B(8, 8) = mc1_11_11;
  {  // the column of speed 8 up the ancestors
    const T wf[6] = {mc1_0_11, mc1_1_11, mc1_2_11, mc1_3_11, mc1_4_11, mc1_5_11};
    detail::walk_column<T>(kin, kWalkBodies, 2, 8, wf, out.B);
  }
  out.F[3] += fc1_6;
  out.F[4] += fc1_7;
  out.F[5] += fc1_8;
  out.F[6] += fc1_9;
  out.F[7] += fc1_10;
  out.F[8] += fc1_11;
  const T x1_0_0 = 0.955336489125606*mc1_0_0 + 0.29552020666133955*mc1_0_2;
  const T x1_0_5 = 0.3*mc1_0_1 - 0.29552020666133955*mc1_0_3 + 0.955336489125606*mc1_0_5;
  const T x1_1_5 = 0.3*mc1_1_1 - 0.29552020666133955*mc1_1_3 + 0.955336489125606*mc1_1_5;
  const T x1_2_0 = 0.955336489125606*mc1_0_2 + 0.29552020666133955*mc1_2_2;
  const T x1_2_5 = 0.3*mc1_1_2 - 0.29552020666133955*mc1_2_3 + 0.955336489125606*mc1_2_5;
  const T x1_3_5 = 0.3*mc1_1_3 - 0.29552020666133955*mc1_3_3 + 0.955336489125606*mc1_3_5;
  const T x1_5_5 = 0.3*mc1_1_5 - 0.29552020666133955*mc1_3_5 + 0.955336489125606*mc1_5_5;
  Mkp(0, 0) += 0.955336489125606*x1_0_0 + 0.29552020666133955*x1_2_0;
  Mkp(0, 1) = 0.955336489125606*mc1_0_1 + 0.29552020666133955*mc1_1_2;
  Mkp(0, 5) = 0.955336489125606*x1_0_5 + 0.29552020666133955*x1_2_5;
  Mkp(1, 1) += mc1_1_1;
  Mkp(1, 5) = x1_1_5;
  Mkp(5, 5) += 0.3*x1_1_5 - 0.29552020666133955*x1_3_5 + 0.955336489125606*x1_5_5;
  const T ft1_v0 = 0.955336489125606*fc1_0 + 0.29552020666133955*fc1_2;
  const T ft1_w2 = 0.3*fc1_1 - 0.29552020666133955*fc1_3 + 0.955336489125606*fc1_5;
  genp[0] += ft1_v0;
  genp[1] += fc1_1;
  genp[5] += ft1_w2;
}

// Body 1 (hub), composite recursion: 17 operations.
template <class T>
void inward0(DynamicsT<T>& out, [[maybe_unused]] const int k, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& gen, [[maybe_unused]] const std::array<int, 2>& s) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto S0_0_1 = kin.S[0](0, 1);
  const auto S0_1_1 = kin.S[0](1, 1);
  const T mc0_0_0 = Mk(0, 0);
  const T mc0_0_1 = Mk(0, 1);
  const T mc0_0_5 = Mk(0, 5);
  const T mc0_1_1 = Mk(1, 1);
  const T mc0_1_5 = Mk(1, 5);
  const T mc0_5_5 = Mk(5, 5);
  const T fc0_0 = gen[0];
  const T fc0_1 = gen[1];
  const T fc0_5 = gen[5];
  out.B(0, 0) = mc0_5_5;
  const T cm0_1_0 = S0_0_1*mc0_0_0 + S0_1_1*mc0_0_1;
  const T cm0_1_1 = S0_0_1*mc0_0_1 + S0_1_1*mc0_1_1;
  const T cm0_1_5 = S0_0_1*mc0_0_5 + S0_1_1*mc0_1_5;
  out.B(0, 2) = cm0_1_5;
  out.B(2, 2) = S0_0_1*cm0_1_0 + S0_1_1*cm0_1_1;
  out.F[0] += fc0_5;
  out.F[2] += S0_0_1*fc0_0 + S0_1_1*fc0_1;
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
  evaluate_steps::outward1(mb_, q, opt, out, 1, ws.Mk1, ws.gen1, 2, 3, inertia_pack_.data() + 2);
  evaluate_steps::outward2(mb_, q, opt, out, 2, ws.Mk2, ws.gen2, 8, 9, inertia_pack_.data() + 88);
  evaluate_steps::outward3(mb_, q, opt, out, 3, ws.Mk3, ws.gen3, inertia_pack_.data() + 195);
  evaluate_steps::inward3(out, 3, ws.Mk3, ws.gen3, ws.Mk2, ws.gen2);
  evaluate_steps::inward2(out, 2, ws.Mk2, ws.gen2, ws.Mk1, ws.gen1, {{1, 9, 10, 11, 12, 13, 14}});
  evaluate_steps::inward1(out, 1, ws.Mk1, ws.gen1, ws.Mk0, ws.gen0, {{3, 4, 5, 6, 7, 8}});
  evaluate_steps::inward0(out, 0, ws.Mk0, ws.gen0, {{0, 2}});

  out.B.template triangularView<Eigen::StrictlyLower>() = out.B.transpose();

  // Reduced system: b y' = f with the prescribed accelerations on the right-hand side.
  out.b.template block<2, 2>(0, 0) = out.B.template block<2, 2>(0, 0);
  out.b.template block<2, 12>(0, 2) = out.B.template block<2, 12>(0, 3);
  out.f.template segment<2>(0) = out.F.template segment<2>(0);
  out.b.template block<12, 2>(2, 0) = out.B.template block<12, 2>(3, 0);
  out.b.template block<12, 12>(2, 2) = out.B.template block<12, 12>(3, 3);
  out.f.template segment<12>(2) = out.F.template segment<12>(3);
  out.f.template segment<2>(0).noalias() -= out.B.template block<2, 1>(0, 2) * kin.ud_p.template segment<1>(0);
  out.f.template segment<12>(2).noalias() -= out.B.template block<12, 1>(3, 2) * kin.ud_p.template segment<1>(0);
}

}  // namespace kanegen::generated::flexible_tree_walk_loop
