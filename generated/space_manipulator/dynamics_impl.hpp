// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: space_manipulator
// Model content hash (SHA-256): 2b1b0102d19b054fe57209066b386e14f2c62da25f58afd9661d88124fd39995
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 100 (before CSE 169), dynamics 1532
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

#include "space_manipulator/kinematics.hpp"

#include "kanegen/engine/membrane.hpp"

namespace kanegen::generated::space_manipulator {

namespace evaluate_steps {

// Body 1 (link1) on the way out: M_k and gen_k into the workspace, its energies, stiffness,
// membrane and damping forces into out. 0 operations for acc, v_B, w_B.
template <class T>
void outward0([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
              [[maybe_unused]] const EvalOptions& opt, DynamicsT<T>& out, [[maybe_unused]] const int k,
              [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk, Eigen::Matrix<T, 6, 1>& gen,
              [[maybe_unused]] const double* pk) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto w0_1 = kin.w_WB[0][1];
  const BodyModel& bm = mb_.bodies[0];
  [[maybe_unused]] const BodyInvariants& inv = *bm.invariants;  // what is not in pk (M_k's constant entries)
  const T wB0_1_0 = w0_1;
  const Vec3T w_B(0, wB0_1_0, 0);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 1 operations.
  const double i0_Js_1_1 = pk[0];  // inv.J_slab(1, 1)
  const double i0_X0_0_0 = pk[1];  // inv.X0(0, 0)
  const T J_11 = i0_Js_1_1 + i0_X0_0_0;
  // gen_k = -h_k - M_k acc over the non-zero entries of M_k and acc (+ gravity).
  gen[0] = 0;
  gen[1] = 0;
  gen[2] = 0;
  gen[3] = 0;
  gen[4] = 0;
  gen[5] = 0;
  Mk(4, 4) = J_11;
  if (opt.kinetic_energy) {
    const T nu4 = wB0_1_0;
    out.kinetic += 0.5 * (J_11*(nu4)*(nu4));
  }
}

// Body 2 (link2) on the way out: M_k and gen_k into the workspace, its energies, stiffness,
// membrane and damping forces into out. 37 operations for acc, v_B, w_B.
template <class T>
void outward1([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
              [[maybe_unused]] const EvalOptions& opt, DynamicsT<T>& out, [[maybe_unused]] const int k,
              [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk, Eigen::Matrix<T, 6, 1>& gen,
              [[maybe_unused]] const double* pk) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto R1_00 = kin.R_WB[1](0, 0);
  const auto R1_01 = kin.R_WB[1](0, 1);
  const auto R1_02 = kin.R_WB[1](0, 2);
  const auto R1_10 = kin.R_WB[1](1, 0);
  const auto R1_11 = kin.R_WB[1](1, 1);
  const auto R1_20 = kin.R_WB[1](2, 0);
  const auto R1_21 = kin.R_WB[1](2, 1);
  const auto R1_22 = kin.R_WB[1](2, 2);
  const auto a1_0 = kin.a_bias[1][0];
  const auto a1_2 = kin.a_bias[1][2];
  const auto al1_0 = kin.alpha_bias[1][0];
  const auto al1_2 = kin.alpha_bias[1][2];
  const auto v1_0 = kin.v_WBo[1][0];
  const auto v1_2 = kin.v_WBo[1][2];
  const auto w1_0 = kin.w_WB[1][0];
  const auto w1_1 = kin.w_WB[1][1];
  const auto w1_2 = kin.w_WB[1][2];
  const BodyModel& bm = mb_.bodies[1];
  [[maybe_unused]] const BodyInvariants& inv = *bm.invariants;  // what is not in pk (M_k's constant entries)
  const T acc1_1_0 = R1_01*a1_0 + R1_21*a1_2;
  const T acc1_2_0 = R1_02*a1_0 + R1_22*a1_2;
  const T acc1_3_0 = R1_00*al1_0 + R1_20*al1_2;
  const T acc1_4_0 = R1_01*al1_0 + R1_21*al1_2;
  const T acc1_5_0 = R1_02*al1_0 + R1_22*al1_2;
  const T vB1_0_0 = R1_00*v1_0 + R1_20*v1_2;
  const T vB1_1_0 = R1_01*v1_0 + R1_21*v1_2;
  const T vB1_2_0 = R1_02*v1_0 + R1_22*v1_2;
  const T wB1_0_0 = R1_00*w1_0 + R1_10*w1_1 + R1_20*w1_2;
  const T wB1_1_0 = R1_01*w1_0 + R1_11*w1_1 + R1_21*w1_2;
  const T wB1_2_0 = R1_02*w1_0 + R1_22*w1_2;
  const Vec3T w_B(wB1_0_0, wB1_1_0, wB1_2_0);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 17 operations.
  const T wB_0 = w_B[0];
  const T wB_1 = w_B[1];
  const T wB_2 = w_B[2];
  const double i1_Js_0_0 = pk[0];  // inv.J_slab(0, 0)
  const double i1_Js_1_1 = pk[1];  // inv.J_slab(1, 1)
  const double i1_Js_2_2 = pk[2];  // inv.J_slab(2, 2)
  const double i1_X0_0_0 = pk[3];  // inv.X0(0, 0)
  const double i1_c0_0_0 = pk[4];  // inv.c0[0]
  const T tm1_0 = i1_Js_1_1 + i1_X0_0_0;
  const T tm1_1 = i1_Js_2_2 + i1_X0_0_0;
  const T tm1_2 = wB_0*wB_2;
  const T c_0 = i1_c0_0_0;
  const T J_00 = i1_Js_0_0;
  const T J_11 = tm1_0;
  const T J_22 = tm1_1;
  const T h_2 = i1_c0_0_0*tm1_2;
  const T h_3 = -tm1_0*wB_1*wB_2 + tm1_1*wB_1*wB_2;
  const T h_4 = i1_Js_0_0*tm1_2 - tm1_1*tm1_2;
  const T h_5 = -i1_Js_0_0*wB_0*wB_1 + tm1_0*wB_0*wB_1;
  // gen_k = -h_k - M_k acc over the non-zero entries of M_k and acc (+ gravity).
  const T a1 = acc1_1_0;
  const T a2 = acc1_2_0;
  const T a3 = acc1_3_0;
  const T a4 = acc1_4_0;
  const T a5 = acc1_5_0;
  gen[0] = 0;
  gen[1] = 0;
  gen[2] = -a2*inv.mass + a4*c_0 - h_2;
  gen[3] = -J_00*a3 - h_3;
  gen[4] = -J_11*a4 + a2*c_0 - h_4;
  gen[5] = -J_22*a5 - a1*c_0 - h_5;
  Mk(2, 2) = inv.mass;
  Mk(2, 4) = -c_0;
  Mk(3, 3) = J_00;
  Mk(4, 4) = J_11;
  Mk(5, 5) = J_22;
  if (opt.kinetic_energy) {
    const T nu0 = vB1_0_0;
    const T nu1 = vB1_1_0;
    const T nu2 = vB1_2_0;
    const T nu3 = wB1_0_0;
    const T nu4 = wB1_1_0;
    const T nu5 = wB1_2_0;
    out.kinetic += 0.5 * (J_00*(nu3)*(nu3) + J_11*(nu4)*(nu4) + J_22*(nu5)*(nu5) + 2.0*c_0*nu1*nu5 - 2.0*c_0*nu2*nu4 + inv.mass*(nu0)*(nu0) + inv.mass*(nu1)*(nu1) + inv.mass*(nu2)*(nu2));
  }
}

// Body 3 (flex) on the way out: M_k and gen_k into the workspace, its energies, stiffness,
// membrane and damping forces into out. 52 operations for acc, v_B, w_B.
template <class T>
void outward2([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
              [[maybe_unused]] const EvalOptions& opt, DynamicsT<T>& out, [[maybe_unused]] const int k,
              [[maybe_unused]] Eigen::Matrix<T, 15, 15>& Mk, Eigen::Matrix<T, 15, 1>& gen,
              [[maybe_unused]] const int modal_coord, [[maybe_unused]] const int modal_speed,
              [[maybe_unused]] const double* pk) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto R2_00 = kin.R_WB[2](0, 0);
  const auto R2_01 = kin.R_WB[2](0, 1);
  const auto R2_02 = kin.R_WB[2](0, 2);
  const auto R2_10 = kin.R_WB[2](1, 0);
  const auto R2_11 = kin.R_WB[2](1, 1);
  const auto R2_20 = kin.R_WB[2](2, 0);
  const auto R2_21 = kin.R_WB[2](2, 1);
  const auto R2_22 = kin.R_WB[2](2, 2);
  const auto a2_0 = kin.a_bias[2][0];
  const auto a2_1 = kin.a_bias[2][1];
  const auto a2_2 = kin.a_bias[2][2];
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
  const T acc2_0_0 = R2_00*a2_0 + R2_10*a2_1 + R2_20*a2_2;
  const T acc2_1_0 = R2_01*a2_0 + R2_11*a2_1 + R2_21*a2_2;
  const T acc2_2_0 = R2_02*a2_0 + R2_22*a2_2;
  const T acc2_3_0 = R2_00*al2_0 + R2_10*al2_1 + R2_20*al2_2;
  const T acc2_4_0 = R2_01*al2_0 + R2_11*al2_1 + R2_21*al2_2;
  const T acc2_5_0 = R2_02*al2_0 + R2_22*al2_2;
  const T vB2_0_0 = R2_00*v2_0 + R2_10*v2_1 + R2_20*v2_2;
  const T vB2_1_0 = R2_01*v2_0 + R2_11*v2_1 + R2_21*v2_2;
  const T vB2_2_0 = R2_02*v2_0 + R2_22*v2_2;
  const T wB2_0_0 = R2_00*w2_0 + R2_10*w2_1 + R2_20*w2_2;
  const T wB2_1_0 = R2_01*w2_0 + R2_11*w2_1 + R2_21*w2_2;
  const T wB2_2_0 = R2_02*w2_0 + R2_22*w2_2;
  const Vec3T w_B(wB2_0_0, wB2_1_0, wB2_2_0);
  const Eigen::Map<const Eigen::Matrix<T, 9, 1>> eta(q + 0);
  const Eigen::Matrix<T, 9, 1> etad = kin.u.template segment<9>(3);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 721 operations.
  const T e_0 = eta[0];
  const T e_1 = eta[1];
  const T e_3 = eta[3];
  const T e_4 = eta[4];
  const T e_5 = eta[5];
  const T e_6 = eta[6];
  const T e_7 = eta[7];
  const T e_8 = eta[8];
  const T ed_0 = etad[0];
  const T ed_1 = etad[1];
  const T ed_2 = etad[2];
  const T ed_3 = etad[3];
  const T ed_4 = etad[4];
  const T ed_5 = etad[5];
  const T ed_6 = etad[6];
  const T ed_7 = etad[7];
  const T ed_8 = etad[8];
  const T wB_0 = w_B[0];
  const T wB_1 = w_B[1];
  const T wB_2 = w_B[2];
  const double i2_A_2_1_2 = pk[0];  // inv.A[2](1, 2)
  const double i2_A_2_2_1 = pk[1];  // inv.A[2](2, 1)
  const double i2_A_3_0_1 = pk[2];  // inv.A[3](0, 1)
  const double i2_A_3_1_0 = pk[3];  // inv.A[3](1, 0)
  const double i2_A_4_0_1 = pk[4];  // inv.A[4](0, 1)
  const double i2_A_4_1_0 = pk[5];  // inv.A[4](1, 0)
  const double i2_A_5_0_1 = pk[6];  // inv.A[5](0, 1)
  const double i2_A_5_1_0 = pk[7];  // inv.A[5](1, 0)
  const double i2_A_6_0_2 = pk[8];  // inv.A[6](0, 2)
  const double i2_A_6_2_0 = pk[9];  // inv.A[6](2, 0)
  const double i2_A_7_0_2 = pk[10];  // inv.A[7](0, 2)
  const double i2_A_7_2_0 = pk[11];  // inv.A[7](2, 0)
  const double i2_A_8_0_2 = pk[12];  // inv.A[8](0, 2)
  const double i2_A_8_2_0 = pk[13];  // inv.A[8](2, 0)
  const double i2_C1_0_0 = pk[14];  // inv.C1(0, 0)
  const double i2_C1_0_1 = pk[15];  // inv.C1(0, 1)
  const double i2_C1_1_3 = pk[16];  // inv.C1(1, 3)
  const double i2_C1_1_4 = pk[17];  // inv.C1(1, 4)
  const double i2_C1_1_5 = pk[18];  // inv.C1(1, 5)
  const double i2_C1_2_6 = pk[19];  // inv.C1(2, 6)
  const double i2_C1_2_7 = pk[20];  // inv.C1(2, 7)
  const double i2_C1_2_8 = pk[21];  // inv.C1(2, 8)
  const double i2_G0_1_6 = pk[22];  // inv.Gamma0(1, 6)
  const double i2_G0_1_7 = pk[23];  // inv.Gamma0(1, 7)
  const double i2_G0_1_8 = pk[24];  // inv.Gamma0(1, 8)
  const double i2_G0_2_3 = pk[25];  // inv.Gamma0(2, 3)
  const double i2_G0_2_4 = pk[26];  // inv.Gamma0(2, 4)
  const double i2_G0_2_5 = pk[27];  // inv.Gamma0(2, 5)
  const double i2_G1_0_1_6 = pk[28];  // inv.Gamma1[0](1, 6)
  const double i2_G1_0_1_7 = pk[29];  // inv.Gamma1[0](1, 7)
  const double i2_G1_0_1_8 = pk[30];  // inv.Gamma1[0](1, 8)
  const double i2_G1_0_2_3 = pk[31];  // inv.Gamma1[0](2, 3)
  const double i2_G1_0_2_4 = pk[32];  // inv.Gamma1[0](2, 4)
  const double i2_G1_0_2_5 = pk[33];  // inv.Gamma1[0](2, 5)
  const double i2_G1_1_1_6 = pk[34];  // inv.Gamma1[1](1, 6)
  const double i2_G1_1_1_7 = pk[35];  // inv.Gamma1[1](1, 7)
  const double i2_G1_1_1_8 = pk[36];  // inv.Gamma1[1](1, 8)
  const double i2_G1_1_2_3 = pk[37];  // inv.Gamma1[1](2, 3)
  const double i2_G1_1_2_4 = pk[38];  // inv.Gamma1[1](2, 4)
  const double i2_G1_1_2_5 = pk[39];  // inv.Gamma1[1](2, 5)
  const double i2_G1_3_0_6 = pk[40];  // inv.Gamma1[3](0, 6)
  const double i2_G1_3_0_7 = pk[41];  // inv.Gamma1[3](0, 7)
  const double i2_G1_3_0_8 = pk[42];  // inv.Gamma1[3](0, 8)
  const double i2_G1_3_2_0 = pk[43];  // inv.Gamma1[3](2, 0)
  const double i2_G1_3_2_1 = pk[44];  // inv.Gamma1[3](2, 1)
  const double i2_G1_4_0_6 = pk[45];  // inv.Gamma1[4](0, 6)
  const double i2_G1_4_0_7 = pk[46];  // inv.Gamma1[4](0, 7)
  const double i2_G1_4_0_8 = pk[47];  // inv.Gamma1[4](0, 8)
  const double i2_G1_4_2_0 = pk[48];  // inv.Gamma1[4](2, 0)
  const double i2_G1_4_2_1 = pk[49];  // inv.Gamma1[4](2, 1)
  const double i2_G1_5_0_6 = pk[50];  // inv.Gamma1[5](0, 6)
  const double i2_G1_5_0_7 = pk[51];  // inv.Gamma1[5](0, 7)
  const double i2_G1_5_0_8 = pk[52];  // inv.Gamma1[5](0, 8)
  const double i2_G1_5_2_0 = pk[53];  // inv.Gamma1[5](2, 0)
  const double i2_G1_5_2_1 = pk[54];  // inv.Gamma1[5](2, 1)
  const double i2_G1_6_0_3 = pk[55];  // inv.Gamma1[6](0, 3)
  const double i2_G1_6_0_4 = pk[56];  // inv.Gamma1[6](0, 4)
  const double i2_G1_6_0_5 = pk[57];  // inv.Gamma1[6](0, 5)
  const double i2_G1_6_1_0 = pk[58];  // inv.Gamma1[6](1, 0)
  const double i2_G1_6_1_1 = pk[59];  // inv.Gamma1[6](1, 1)
  const double i2_G1_7_0_3 = pk[60];  // inv.Gamma1[7](0, 3)
  const double i2_G1_7_0_4 = pk[61];  // inv.Gamma1[7](0, 4)
  const double i2_G1_7_0_5 = pk[62];  // inv.Gamma1[7](0, 5)
  const double i2_G1_7_1_0 = pk[63];  // inv.Gamma1[7](1, 0)
  const double i2_G1_7_1_1 = pk[64];  // inv.Gamma1[7](1, 1)
  const double i2_G1_8_0_3 = pk[65];  // inv.Gamma1[8](0, 3)
  const double i2_G1_8_0_4 = pk[66];  // inv.Gamma1[8](0, 4)
  const double i2_G1_8_0_5 = pk[67];  // inv.Gamma1[8](0, 5)
  const double i2_G1_8_1_0 = pk[68];  // inv.Gamma1[8](1, 0)
  const double i2_G1_8_1_1 = pk[69];  // inv.Gamma1[8](1, 1)
  const double i2_Jpsi_0_2 = pk[70];  // inv.Jpsi(0, 2)
  const double i2_Jpsi_1_6 = pk[71];  // inv.Jpsi(1, 6)
  const double i2_Jpsi_1_7 = pk[72];  // inv.Jpsi(1, 7)
  const double i2_Jpsi_1_8 = pk[73];  // inv.Jpsi(1, 8)
  const double i2_Jpsi_2_3 = pk[74];  // inv.Jpsi(2, 3)
  const double i2_Jpsi_2_4 = pk[75];  // inv.Jpsi(2, 4)
  const double i2_Jpsi_2_5 = pk[76];  // inv.Jpsi(2, 5)
  const double i2_Js_0_0 = pk[77];  // inv.J_slab(0, 0)
  const double i2_Js_1_1 = pk[78];  // inv.J_slab(1, 1)
  const double i2_Js_2_2 = pk[79];  // inv.J_slab(2, 2)
  const double i2_X0_0_0 = pk[80];  // inv.X0(0, 0)
  const double i2_X1_0_0_0 = pk[81];  // inv.X1[0](0, 0)
  const double i2_X1_1_0_0 = pk[82];  // inv.X1[1](0, 0)
  const double i2_X1_3_0_1 = pk[83];  // inv.X1[3](0, 1)
  const double i2_X1_4_0_1 = pk[84];  // inv.X1[4](0, 1)
  const double i2_X1_5_0_1 = pk[85];  // inv.X1[5](0, 1)
  const double i2_X1_6_0_2 = pk[86];  // inv.X1[6](0, 2)
  const double i2_X1_7_0_2 = pk[87];  // inv.X1[7](0, 2)
  const double i2_X1_8_0_2 = pk[88];  // inv.X1[8](0, 2)
  const double i2_X2_0_0_0 = pk[89];  // inv.X2[0](0, 0)
  const double i2_X2_10_0_0 = pk[90];  // inv.X2[10](0, 0)
  const double i2_X2_12_0_1 = pk[91];  // inv.X2[12](0, 1)
  const double i2_X2_13_0_1 = pk[92];  // inv.X2[13](0, 1)
  const double i2_X2_14_0_1 = pk[93];  // inv.X2[14](0, 1)
  const double i2_X2_15_0_2 = pk[94];  // inv.X2[15](0, 2)
  const double i2_X2_16_0_2 = pk[95];  // inv.X2[16](0, 2)
  const double i2_X2_17_0_2 = pk[96];  // inv.X2[17](0, 2)
  const double i2_X2_27_1_0 = pk[97];  // inv.X2[27](1, 0)
  const double i2_X2_28_1_0 = pk[98];  // inv.X2[28](1, 0)
  const double i2_X2_30_1_1 = pk[99];  // inv.X2[30](1, 1)
  const double i2_X2_31_1_1 = pk[100];  // inv.X2[31](1, 1)
  const double i2_X2_32_1_1 = pk[101];  // inv.X2[32](1, 1)
  const double i2_X2_33_1_2 = pk[102];  // inv.X2[33](1, 2)
  const double i2_X2_34_1_2 = pk[103];  // inv.X2[34](1, 2)
  const double i2_X2_35_1_2 = pk[104];  // inv.X2[35](1, 2)
  const double i2_X2_36_1_0 = pk[105];  // inv.X2[36](1, 0)
  const double i2_X2_37_1_0 = pk[106];  // inv.X2[37](1, 0)
  const double i2_X2_39_1_1 = pk[107];  // inv.X2[39](1, 1)
  const double i2_X2_3_0_1 = pk[108];  // inv.X2[3](0, 1)
  const double i2_X2_40_1_1 = pk[109];  // inv.X2[40](1, 1)
  const double i2_X2_41_1_1 = pk[110];  // inv.X2[41](1, 1)
  const double i2_X2_42_1_2 = pk[111];  // inv.X2[42](1, 2)
  const double i2_X2_43_1_2 = pk[112];  // inv.X2[43](1, 2)
  const double i2_X2_44_1_2 = pk[113];  // inv.X2[44](1, 2)
  const double i2_X2_45_1_0 = pk[114];  // inv.X2[45](1, 0)
  const double i2_X2_46_1_0 = pk[115];  // inv.X2[46](1, 0)
  const double i2_X2_48_1_1 = pk[116];  // inv.X2[48](1, 1)
  const double i2_X2_49_1_1 = pk[117];  // inv.X2[49](1, 1)
  const double i2_X2_4_0_1 = pk[118];  // inv.X2[4](0, 1)
  const double i2_X2_50_1_1 = pk[119];  // inv.X2[50](1, 1)
  const double i2_X2_51_1_2 = pk[120];  // inv.X2[51](1, 2)
  const double i2_X2_52_1_2 = pk[121];  // inv.X2[52](1, 2)
  const double i2_X2_53_1_2 = pk[122];  // inv.X2[53](1, 2)
  const double i2_X2_54_2_0 = pk[123];  // inv.X2[54](2, 0)
  const double i2_X2_55_2_0 = pk[124];  // inv.X2[55](2, 0)
  const double i2_X2_57_2_1 = pk[125];  // inv.X2[57](2, 1)
  const double i2_X2_58_2_1 = pk[126];  // inv.X2[58](2, 1)
  const double i2_X2_59_2_1 = pk[127];  // inv.X2[59](2, 1)
  const double i2_X2_5_0_1 = pk[128];  // inv.X2[5](0, 1)
  const double i2_X2_60_2_2 = pk[129];  // inv.X2[60](2, 2)
  const double i2_X2_61_2_2 = pk[130];  // inv.X2[61](2, 2)
  const double i2_X2_62_2_2 = pk[131];  // inv.X2[62](2, 2)
  const double i2_X2_63_2_0 = pk[132];  // inv.X2[63](2, 0)
  const double i2_X2_64_2_0 = pk[133];  // inv.X2[64](2, 0)
  const double i2_X2_66_2_1 = pk[134];  // inv.X2[66](2, 1)
  const double i2_X2_67_2_1 = pk[135];  // inv.X2[67](2, 1)
  const double i2_X2_68_2_1 = pk[136];  // inv.X2[68](2, 1)
  const double i2_X2_69_2_2 = pk[137];  // inv.X2[69](2, 2)
  const double i2_X2_6_0_2 = pk[138];  // inv.X2[6](0, 2)
  const double i2_X2_70_2_2 = pk[139];  // inv.X2[70](2, 2)
  const double i2_X2_71_2_2 = pk[140];  // inv.X2[71](2, 2)
  const double i2_X2_72_2_0 = pk[141];  // inv.X2[72](2, 0)
  const double i2_X2_73_2_0 = pk[142];  // inv.X2[73](2, 0)
  const double i2_X2_75_2_1 = pk[143];  // inv.X2[75](2, 1)
  const double i2_X2_76_2_1 = pk[144];  // inv.X2[76](2, 1)
  const double i2_X2_77_2_1 = pk[145];  // inv.X2[77](2, 1)
  const double i2_X2_78_2_2 = pk[146];  // inv.X2[78](2, 2)
  const double i2_X2_79_2_2 = pk[147];  // inv.X2[79](2, 2)
  const double i2_X2_7_0_2 = pk[148];  // inv.X2[7](0, 2)
  const double i2_X2_80_2_2 = pk[149];  // inv.X2[80](2, 2)
  const double i2_X2_8_0_2 = pk[150];  // inv.X2[8](0, 2)
  const double i2_be_21_1_0 = pk[151];  // inv.beta[21][1]
  const double i2_be_22_1_0 = pk[152];  // inv.beta[22][1]
  const double i2_be_23_1_0 = pk[153];  // inv.beta[23][1]
  const double i2_be_24_2_0 = pk[154];  // inv.beta[24][2]
  const double i2_be_25_2_0 = pk[155];  // inv.beta[25][2]
  const double i2_be_26_2_0 = pk[156];  // inv.beta[26][2]
  const double i2_be_29_1_0 = pk[157];  // inv.beta[29][1]
  const double i2_be_33_0_0 = pk[158];  // inv.beta[33][0]
  const double i2_be_34_0_0 = pk[159];  // inv.beta[34][0]
  const double i2_be_35_0_0 = pk[160];  // inv.beta[35][0]
  const double i2_be_38_1_0 = pk[161];  // inv.beta[38][1]
  const double i2_be_42_0_0 = pk[162];  // inv.beta[42][0]
  const double i2_be_43_0_0 = pk[163];  // inv.beta[43][0]
  const double i2_be_44_0_0 = pk[164];  // inv.beta[44][0]
  const double i2_be_47_1_0 = pk[165];  // inv.beta[47][1]
  const double i2_be_51_0_0 = pk[166];  // inv.beta[51][0]
  const double i2_be_52_0_0 = pk[167];  // inv.beta[52][0]
  const double i2_be_53_0_0 = pk[168];  // inv.beta[53][0]
  const double i2_be_56_2_0 = pk[169];  // inv.beta[56][2]
  const double i2_be_57_0_0 = pk[170];  // inv.beta[57][0]
  const double i2_be_58_0_0 = pk[171];  // inv.beta[58][0]
  const double i2_be_59_0_0 = pk[172];  // inv.beta[59][0]
  const double i2_be_65_2_0 = pk[173];  // inv.beta[65][2]
  const double i2_be_66_0_0 = pk[174];  // inv.beta[66][0]
  const double i2_be_67_0_0 = pk[175];  // inv.beta[67][0]
  const double i2_be_68_0_0 = pk[176];  // inv.beta[68][0]
  const double i2_be_74_2_0 = pk[177];  // inv.beta[74][2]
  const double i2_be_75_0_0 = pk[178];  // inv.beta[75][0]
  const double i2_be_76_0_0 = pk[179];  // inv.beta[76][0]
  const double i2_be_77_0_0 = pk[180];  // inv.beta[77][0]
  const double i2_c0_0_0 = pk[181];  // inv.c0[0]
  const double i2_cw_12_2_0 = pk[182];  // inv.w[12][2]
  const double i2_cw_13_2_0 = pk[183];  // inv.w[13][2]
  const double i2_cw_14_2_0 = pk[184];  // inv.w[14][2]
  const double i2_cw_15_1_0 = pk[185];  // inv.w[15][1]
  const double i2_cw_16_1_0 = pk[186];  // inv.w[16][1]
  const double i2_cw_17_1_0 = pk[187];  // inv.w[17][1]
  const double i2_cw_27_2_0 = pk[188];  // inv.w[27][2]
  const double i2_cw_28_2_0 = pk[189];  // inv.w[28][2]
  const double i2_cw_33_0_0 = pk[190];  // inv.w[33][0]
  const double i2_cw_34_0_0 = pk[191];  // inv.w[34][0]
  const double i2_cw_35_0_0 = pk[192];  // inv.w[35][0]
  const double i2_cw_36_2_0 = pk[193];  // inv.w[36][2]
  const double i2_cw_37_2_0 = pk[194];  // inv.w[37][2]
  const double i2_cw_3_2_0 = pk[195];  // inv.w[3][2]
  const double i2_cw_42_0_0 = pk[196];  // inv.w[42][0]
  const double i2_cw_43_0_0 = pk[197];  // inv.w[43][0]
  const double i2_cw_44_0_0 = pk[198];  // inv.w[44][0]
  const double i2_cw_45_2_0 = pk[199];  // inv.w[45][2]
  const double i2_cw_46_2_0 = pk[200];  // inv.w[46][2]
  const double i2_cw_4_2_0 = pk[201];  // inv.w[4][2]
  const double i2_cw_51_0_0 = pk[202];  // inv.w[51][0]
  const double i2_cw_52_0_0 = pk[203];  // inv.w[52][0]
  const double i2_cw_53_0_0 = pk[204];  // inv.w[53][0]
  const double i2_cw_54_1_0 = pk[205];  // inv.w[54][1]
  const double i2_cw_55_1_0 = pk[206];  // inv.w[55][1]
  const double i2_cw_57_0_0 = pk[207];  // inv.w[57][0]
  const double i2_cw_58_0_0 = pk[208];  // inv.w[58][0]
  const double i2_cw_59_0_0 = pk[209];  // inv.w[59][0]
  const double i2_cw_5_2_0 = pk[210];  // inv.w[5][2]
  const double i2_cw_63_1_0 = pk[211];  // inv.w[63][1]
  const double i2_cw_64_1_0 = pk[212];  // inv.w[64][1]
  const double i2_cw_66_0_0 = pk[213];  // inv.w[66][0]
  const double i2_cw_67_0_0 = pk[214];  // inv.w[67][0]
  const double i2_cw_68_0_0 = pk[215];  // inv.w[68][0]
  const double i2_cw_6_1_0 = pk[216];  // inv.w[6][1]
  const double i2_cw_72_1_0 = pk[217];  // inv.w[72][1]
  const double i2_cw_73_1_0 = pk[218];  // inv.w[73][1]
  const double i2_cw_75_0_0 = pk[219];  // inv.w[75][0]
  const double i2_cw_76_0_0 = pk[220];  // inv.w[76][0]
  const double i2_cw_77_0_0 = pk[221];  // inv.w[77][0]
  const double i2_cw_7_1_0 = pk[222];  // inv.w[7][1]
  const double i2_cw_8_1_0 = pk[223];  // inv.w[8][1]
  const T tm2_0 = e_0*i2_C1_0_0 + e_1*i2_C1_0_1 + i2_c0_0_0;
  const T tm2_1 = e_3*i2_C1_1_3 + e_4*i2_C1_1_4 + e_5*i2_C1_1_5;
  const T tm2_2 = e_6*i2_C1_2_6 + e_7*i2_C1_2_7 + e_8*i2_C1_2_8;
  const T tm2_3 = e_6*i2_X2_60_2_2 + e_7*i2_X2_61_2_2 + e_8*i2_X2_62_2_2;
  const T tm2_4 = e_6*i2_X2_69_2_2 + e_7*i2_X2_70_2_2 + e_8*i2_X2_71_2_2;
  const T tm2_5 = e_6*i2_X2_78_2_2 + e_7*i2_X2_79_2_2 + e_8*i2_X2_80_2_2;
  const T tm2_6 = e_6*tm2_3 + e_7*tm2_4 + e_8*tm2_5;
  const T tm2_7 = e_3*i2_X2_30_1_1 + e_4*i2_X2_31_1_1 + e_5*i2_X2_32_1_1;
  const T tm2_8 = e_3*i2_X2_39_1_1 + e_4*i2_X2_40_1_1 + e_5*i2_X2_41_1_1;
  const T tm2_9 = e_3*i2_X2_48_1_1 + e_4*i2_X2_49_1_1 + e_5*i2_X2_50_1_1;
  const T tm2_10 = e_3*tm2_7 + e_4*tm2_8 + e_5*tm2_9;
  const T tm2_11 = i2_Js_0_0 + tm2_10 + tm2_6;
  const T tm2_12 = e_3*i2_X2_3_0_1 + e_4*i2_X2_4_0_1 + e_5*i2_X2_5_0_1;
  const T tm2_13 = e_3*i2_X2_12_0_1 + e_4*i2_X2_13_0_1 + e_5*i2_X2_14_0_1;
  const T tm2_14 = e_3*i2_X1_3_0_1 + e_4*i2_X1_4_0_1 + e_5*i2_X1_5_0_1;
  const T tm2_15 = -e_0*tm2_12 - e_1*tm2_13 - tm2_14;
  const T tm2_16 = e_6*i2_X2_6_0_2 + e_7*i2_X2_7_0_2 + e_8*i2_X2_8_0_2;
  const T tm2_17 = e_6*i2_X2_15_0_2 + e_7*i2_X2_16_0_2 + e_8*i2_X2_17_0_2;
  const T tm2_18 = e_6*i2_X1_6_0_2 + e_7*i2_X1_7_0_2 + e_8*i2_X1_8_0_2;
  const T tm2_19 = -e_0*tm2_16 - e_1*tm2_17 - tm2_18;
  const T tm2_20 = (e_0)*(e_0)*i2_X2_0_0_0 + 2.0*e_0*i2_X1_0_0_0 + (e_1)*(e_1)*i2_X2_10_0_0 + 2.0*e_1*i2_X1_1_0_0 + i2_X0_0_0;
  const T tm2_21 = i2_Js_1_1 + tm2_20 + tm2_6;
  const T tm2_22 = e_6*i2_X2_33_1_2 + e_7*i2_X2_34_1_2 + e_8*i2_X2_35_1_2;
  const T tm2_23 = e_6*i2_X2_42_1_2 + e_7*i2_X2_43_1_2 + e_8*i2_X2_44_1_2;
  const T tm2_24 = e_6*i2_X2_51_1_2 + e_7*i2_X2_52_1_2 + e_8*i2_X2_53_1_2;
  const T tm2_25 = -e_3*tm2_22 - e_4*tm2_23 - e_5*tm2_24;
  const T tm2_26 = i2_Js_2_2 + tm2_10 + tm2_20;
  const T tm2_27 = 2.0*ed_6*i2_C1_2_6 + 2.0*ed_7*i2_C1_2_7 + 2.0*ed_8*i2_C1_2_8;
  const T tm2_28 = ed_3*i2_C1_1_3 + ed_4*i2_C1_1_4 + ed_5*i2_C1_1_5;
  const T tm2_29 = 2.0*wB_2;
  const T tm2_30 = -tm2_0*wB_1 + tm2_1*wB_0;
  const T tm2_31 = tm2_0*wB_2 - tm2_2*wB_0;
  const T tm2_32 = ed_0*i2_C1_0_0 + ed_1*i2_C1_0_1;
  const T tm2_33 = -tm2_1*wB_2 + tm2_2*wB_1;
  const T tm2_34 = 2.0*wB_1;
  const T tm2_35 = 2.0*wB_0;
  const T tm2_36 = i2_A_3_0_1*wB_1;
  const T tm2_37 = i2_A_4_0_1*wB_1;
  const T tm2_38 = i2_A_5_0_1*wB_1;
  const T tm2_39 = i2_A_6_0_2*wB_2;
  const T tm2_40 = i2_A_7_0_2*wB_2;
  const T tm2_41 = i2_A_8_0_2*wB_2;
  const T tm2_42 = e_0*i2_X2_0_0_0 + i2_X1_0_0_0;
  const T tm2_43 = e_1*i2_X2_10_0_0 + i2_X1_1_0_0;
  const T tm2_44 = ed_0*tm2_42 + ed_1*tm2_43;
  const T tm2_45 = ed_3*tm2_7 + ed_4*tm2_8 + ed_5*tm2_9;
  const T tm2_46 = ed_6*tm2_3 + ed_7*tm2_4 + ed_8*tm2_5;
  const T tm2_47 = tm2_44 + tm2_45 + tm2_46;
  const T tm2_48 = e_0*i2_X2_27_1_0 + e_1*i2_X2_28_1_0;
  const T tm2_49 = e_0*i2_X2_36_1_0 + e_1*i2_X2_37_1_0;
  const T tm2_50 = e_0*i2_X2_45_1_0 + e_1*i2_X2_46_1_0;
  const T tm2_51 = tm2_21*wB_1 + tm2_25*wB_2 + wB_0*(-e_3*tm2_48 - e_4*tm2_49 - e_5*tm2_50 - tm2_14);
  const T tm2_52 = e_3*i2_X2_57_2_1 + e_4*i2_X2_58_2_1 + e_5*i2_X2_59_2_1;
  const T tm2_53 = e_3*i2_X2_66_2_1 + e_4*i2_X2_67_2_1 + e_5*i2_X2_68_2_1;
  const T tm2_54 = e_3*i2_X2_75_2_1 + e_4*i2_X2_76_2_1 + e_5*i2_X2_77_2_1;
  const T tm2_55 = e_0*i2_X2_54_2_0 + e_1*i2_X2_55_2_0;
  const T tm2_56 = e_0*i2_X2_63_2_0 + e_1*i2_X2_64_2_0;
  const T tm2_57 = e_0*i2_X2_72_2_0 + e_1*i2_X2_73_2_0;
  const T tm2_58 = tm2_26*wB_2 + wB_0*(-e_6*tm2_55 - e_7*tm2_56 - e_8*tm2_57 - tm2_18) + wB_1*(-e_6*tm2_52 - e_7*tm2_53 - e_8*tm2_54);
  const T tm2_59 = i2_A_2_1_2*wB_2;
  const T tm2_60 = i2_A_3_1_0*wB_0;
  const T tm2_61 = i2_A_4_1_0*wB_0;
  const T tm2_62 = i2_A_5_1_0*wB_0;
  const T tm2_63 = i2_X1_3_0_1 + tm2_48;
  const T tm2_64 = i2_X1_4_0_1 + tm2_49;
  const T tm2_65 = i2_X1_5_0_1 + tm2_50;
  const T tm2_66 = tm2_11*wB_0 + tm2_15*wB_1 + tm2_19*wB_2;
  const T tm2_67 = i2_A_2_2_1*wB_1;
  const T tm2_68 = i2_A_6_2_0*wB_0;
  const T tm2_69 = i2_A_7_2_0*wB_0;
  const T tm2_70 = i2_A_8_2_0*wB_0;
  const T tm2_71 = i2_X1_6_0_2 + tm2_55;
  const T tm2_72 = i2_X1_7_0_2 + tm2_56;
  const T tm2_73 = i2_X1_8_0_2 + tm2_57;
  const T tm2_74 = (wB_0)*(wB_0);
  const T tm2_75 = wB_0*wB_1;
  const T tm2_76 = wB_0*wB_2;
  const T tm2_77 = (wB_1)*(wB_1);
  const T tm2_78 = (wB_2)*(wB_2);
  const T tm2_79 = tm2_74 + tm2_77 + tm2_78;
  const T tm2_80 = ed_2*wB_1;
  const T tm2_81 = wB_1*wB_2;
  const T tm2_82 = ed_2*wB_2;
  const T c_0 = tm2_0;
  const T c_1 = tm2_1;
  const T c_2 = tm2_2;
  const T J_00 = tm2_11;
  const T J_01 = tm2_15;
  const T J_02 = tm2_19;
  const T J_11 = tm2_21;
  const T J_12 = tm2_25;
  const T J_22 = tm2_26;
  const T G_1_0 = e_6*i2_G1_6_1_0 + e_7*i2_G1_7_1_0 + e_8*i2_G1_8_1_0;
  const T G_2_0 = e_3*i2_G1_3_2_0 + e_4*i2_G1_4_2_0 + e_5*i2_G1_5_2_0;
  const T G_1_1 = e_6*i2_G1_6_1_1 + e_7*i2_G1_7_1_1 + e_8*i2_G1_8_1_1;
  const T G_2_1 = e_3*i2_G1_3_2_1 + e_4*i2_G1_4_2_1 + e_5*i2_G1_5_2_1;
  const T G_0_2 = i2_Jpsi_0_2;
  const T G_0_3 = e_6*i2_G1_6_0_3 + e_7*i2_G1_7_0_3 + e_8*i2_G1_8_0_3;
  const T G_2_3 = e_0*i2_G1_0_2_3 + e_1*i2_G1_1_2_3 + i2_G0_2_3 + i2_Jpsi_2_3;
  const T G_0_4 = e_6*i2_G1_6_0_4 + e_7*i2_G1_7_0_4 + e_8*i2_G1_8_0_4;
  const T G_2_4 = e_0*i2_G1_0_2_4 + e_1*i2_G1_1_2_4 + i2_G0_2_4 + i2_Jpsi_2_4;
  const T G_0_5 = e_6*i2_G1_6_0_5 + e_7*i2_G1_7_0_5 + e_8*i2_G1_8_0_5;
  const T G_2_5 = e_0*i2_G1_0_2_5 + e_1*i2_G1_1_2_5 + i2_G0_2_5 + i2_Jpsi_2_5;
  const T G_0_6 = e_3*i2_G1_3_0_6 + e_4*i2_G1_4_0_6 + e_5*i2_G1_5_0_6;
  const T G_1_6 = e_0*i2_G1_0_1_6 + e_1*i2_G1_1_1_6 + i2_G0_1_6 + i2_Jpsi_1_6;
  const T G_0_7 = e_3*i2_G1_3_0_7 + e_4*i2_G1_4_0_7 + e_5*i2_G1_5_0_7;
  const T G_1_7 = e_0*i2_G1_0_1_7 + e_1*i2_G1_1_1_7 + i2_G0_1_7 + i2_Jpsi_1_7;
  const T G_0_8 = e_3*i2_G1_3_0_8 + e_4*i2_G1_4_0_8 + e_5*i2_G1_5_0_8;
  const T G_1_8 = e_0*i2_G1_0_1_8 + e_1*i2_G1_1_1_8 + i2_G0_1_8 + i2_Jpsi_1_8;
  const T h_0 = tm2_27*wB_1 - tm2_28*tm2_29 + tm2_30*wB_1 - tm2_31*wB_2;
  const T h_1 = -tm2_27*wB_0 - tm2_30*wB_0 + 2.0*tm2_32*wB_2 + tm2_33*wB_2;
  const T h_2 = tm2_28*tm2_35 + tm2_31*wB_0 - tm2_32*tm2_34 - tm2_33*wB_1;
  const T h_3 = -ed_3*tm2_36 - ed_4*tm2_37 - ed_5*tm2_38 - ed_6*tm2_39 - ed_7*tm2_40 - ed_8*tm2_41 - tm2_29*(ed_0*tm2_16 + ed_1*tm2_17) - tm2_34*(ed_0*tm2_12 + ed_1*tm2_13) - tm2_35*tm2_44 + 2.0*tm2_47*wB_0 - tm2_51*wB_2 + tm2_58*wB_1;
  const T h_4 = -ed_2*tm2_59 - ed_3*tm2_60 - ed_4*tm2_61 - ed_5*tm2_62 - tm2_29*(ed_3*tm2_22 + ed_4*tm2_23 + ed_5*tm2_24) - tm2_34*tm2_45 - tm2_35*(ed_3*tm2_63 + ed_4*tm2_64 + ed_5*tm2_65) + 2.0*tm2_47*wB_1 - tm2_58*wB_0 + tm2_66*wB_2;
  const T h_5 = -ed_2*tm2_67 - ed_6*tm2_68 - ed_7*tm2_69 - ed_8*tm2_70 - tm2_29*tm2_46 - tm2_34*(ed_6*tm2_52 + ed_7*tm2_53 + ed_8*tm2_54) - tm2_35*(ed_6*tm2_71 + ed_7*tm2_72 + ed_8*tm2_73) + 2.0*tm2_47*wB_2 + tm2_51*wB_0 - tm2_66*wB_1;
  const T h_6 = tm2_12*tm2_75 + tm2_16*tm2_76 + tm2_29*(ed_3*i2_cw_27_2_0 + ed_4*i2_cw_36_2_0 + ed_5*i2_cw_45_2_0) + tm2_34*(ed_6*i2_cw_54_1_0 + ed_7*i2_cw_63_1_0 + ed_8*i2_cw_72_1_0) + tm2_42*tm2_74 - tm2_42*tm2_79;
  const T h_7 = tm2_13*tm2_75 + tm2_17*tm2_76 + tm2_29*(ed_3*i2_cw_28_2_0 + ed_4*i2_cw_37_2_0 + ed_5*i2_cw_46_2_0) + tm2_34*(ed_6*i2_cw_55_1_0 + ed_7*i2_cw_64_1_0 + ed_8*i2_cw_73_1_0) + tm2_43*tm2_74 - tm2_43*tm2_79;
  const T h_8 = tm2_59*wB_1 + tm2_67*wB_2 + wB_1*(ed_3*i2_be_21_1_0 + ed_4*i2_be_22_1_0 + ed_5*i2_be_23_1_0) + wB_2*(ed_6*i2_be_24_2_0 + ed_7*i2_be_25_2_0 + ed_8*i2_be_26_2_0);
  const T h_9 = i2_be_29_1_0*tm2_80 + tm2_22*tm2_81 + tm2_29*(ed_0*i2_cw_3_2_0 + ed_1*i2_cw_12_2_0) + tm2_35*(ed_6*i2_cw_57_0_0 + ed_7*i2_cw_66_0_0 + ed_8*i2_cw_75_0_0) + tm2_36*wB_0 + tm2_60*wB_1 + tm2_63*tm2_75 + tm2_7*tm2_77 - tm2_7*tm2_79 + wB_0*(ed_6*i2_be_33_0_0 + ed_7*i2_be_34_0_0 + ed_8*i2_be_35_0_0);
  const T h_10 = i2_be_38_1_0*tm2_80 + tm2_23*tm2_81 + tm2_29*(ed_0*i2_cw_4_2_0 + ed_1*i2_cw_13_2_0) + tm2_35*(ed_6*i2_cw_58_0_0 + ed_7*i2_cw_67_0_0 + ed_8*i2_cw_76_0_0) + tm2_37*wB_0 + tm2_61*wB_1 + tm2_64*tm2_75 + tm2_77*tm2_8 - tm2_79*tm2_8 + wB_0*(ed_6*i2_be_42_0_0 + ed_7*i2_be_43_0_0 + ed_8*i2_be_44_0_0);
  const T h_11 = i2_be_47_1_0*tm2_80 + tm2_24*tm2_81 + tm2_29*(ed_0*i2_cw_5_2_0 + ed_1*i2_cw_14_2_0) + tm2_35*(ed_6*i2_cw_59_0_0 + ed_7*i2_cw_68_0_0 + ed_8*i2_cw_77_0_0) + tm2_38*wB_0 + tm2_62*wB_1 + tm2_65*tm2_75 + tm2_77*tm2_9 - tm2_79*tm2_9 + wB_0*(ed_6*i2_be_51_0_0 + ed_7*i2_be_52_0_0 + ed_8*i2_be_53_0_0);
  const T h_12 = i2_be_56_2_0*tm2_82 + tm2_3*tm2_78 - tm2_3*tm2_79 + tm2_34*(ed_0*i2_cw_6_1_0 + ed_1*i2_cw_15_1_0) + tm2_35*(ed_3*i2_cw_33_0_0 + ed_4*i2_cw_42_0_0 + ed_5*i2_cw_51_0_0) + tm2_39*wB_0 + tm2_52*tm2_81 + tm2_68*wB_2 + tm2_71*tm2_76 + wB_0*(ed_3*i2_be_57_0_0 + ed_4*i2_be_58_0_0 + ed_5*i2_be_59_0_0);
  const T h_13 = i2_be_65_2_0*tm2_82 + tm2_34*(ed_0*i2_cw_7_1_0 + ed_1*i2_cw_16_1_0) + tm2_35*(ed_3*i2_cw_34_0_0 + ed_4*i2_cw_43_0_0 + ed_5*i2_cw_52_0_0) + tm2_4*tm2_78 - tm2_4*tm2_79 + tm2_40*wB_0 + tm2_53*tm2_81 + tm2_69*wB_2 + tm2_72*tm2_76 + wB_0*(ed_3*i2_be_66_0_0 + ed_4*i2_be_67_0_0 + ed_5*i2_be_68_0_0);
  const T h_14 = i2_be_74_2_0*tm2_82 + tm2_34*(ed_0*i2_cw_8_1_0 + ed_1*i2_cw_17_1_0) + tm2_35*(ed_3*i2_cw_35_0_0 + ed_4*i2_cw_44_0_0 + ed_5*i2_cw_53_0_0) + tm2_41*wB_0 + tm2_5*tm2_78 - tm2_5*tm2_79 + tm2_54*tm2_81 + tm2_70*wB_2 + tm2_73*tm2_76 + wB_0*(ed_3*i2_be_75_0_0 + ed_4*i2_be_76_0_0 + ed_5*i2_be_77_0_0);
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
  gen[7] = -G_1_1*a4 - G_2_1*a5 - a0*inv.C1(0, 1) - h_7;
  gen[8] = -G_0_2*a3 - h_8;
  gen[9] = -G_0_3*a3 - G_2_3*a5 - a1*inv.C1(1, 3) - h_9;
  gen[10] = -G_0_4*a3 - G_2_4*a5 - a1*inv.C1(1, 4) - h_10;
  gen[11] = -G_0_5*a3 - G_2_5*a5 - a1*inv.C1(1, 5) - h_11;
  gen[12] = -G_0_6*a3 - G_1_6*a4 - a2*inv.C1(2, 6) - h_12;
  gen[13] = -G_0_7*a3 - G_1_7*a4 - a2*inv.C1(2, 7) - h_13;
  gen[14] = -G_0_8*a3 - G_1_8*a4 - a2*inv.C1(2, 8) - h_14;
  Mk(0, 0) = inv.mass;
  Mk(0, 4) = c_2;
  Mk(0, 5) = -c_1;
  Mk(0, 6) = inv.C1(0, 0);
  Mk(0, 7) = inv.C1(0, 1);
  Mk(1, 1) = inv.mass;
  Mk(1, 3) = -c_2;
  Mk(1, 5) = c_0;
  Mk(1, 9) = inv.C1(1, 3);
  Mk(1, 10) = inv.C1(1, 4);
  Mk(1, 11) = inv.C1(1, 5);
  Mk(2, 2) = inv.mass;
  Mk(2, 3) = c_1;
  Mk(2, 4) = -c_0;
  Mk(2, 12) = inv.C1(2, 6);
  Mk(2, 13) = inv.C1(2, 7);
  Mk(2, 14) = inv.C1(2, 8);
  Mk(3, 3) = J_00;
  Mk(3, 4) = J_01;
  Mk(3, 5) = J_02;
  Mk(3, 8) = G_0_2;
  Mk(3, 9) = G_0_3;
  Mk(3, 10) = G_0_4;
  Mk(3, 11) = G_0_5;
  Mk(3, 12) = G_0_6;
  Mk(3, 13) = G_0_7;
  Mk(3, 14) = G_0_8;
  Mk(4, 4) = J_11;
  Mk(4, 5) = J_12;
  Mk(4, 6) = G_1_0;
  Mk(4, 7) = G_1_1;
  Mk(4, 12) = G_1_6;
  Mk(4, 13) = G_1_7;
  Mk(4, 14) = G_1_8;
  Mk(5, 5) = J_22;
  Mk(5, 6) = G_2_0;
  Mk(5, 7) = G_2_1;
  Mk(5, 9) = G_2_3;
  Mk(5, 10) = G_2_4;
  Mk(5, 11) = G_2_5;
  Mk(6, 6) = inv.Me(0, 0);
  Mk(7, 7) = inv.Me(1, 1);
  Mk(8, 8) = inv.Me(2, 2);
  Mk(9, 9) = inv.Me(3, 3);
  Mk(10, 10) = inv.Me(4, 4);
  Mk(11, 11) = inv.Me(5, 5);
  Mk(12, 12) = inv.Me(6, 6);
  Mk(13, 13) = inv.Me(7, 7);
  Mk(14, 14) = inv.Me(8, 8);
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
    const T nu12 = etad[6];
    const T nu13 = etad[7];
    const T nu14 = etad[8];
    out.kinetic += 0.5 * (2.0*G_0_2*nu3*nu8 + 2.0*G_0_3*nu3*nu9 + 2.0*G_0_4*nu10*nu3 + 2.0*G_0_5*nu11*nu3 + 2.0*G_0_6*nu12*nu3 + 2.0*G_0_7*nu13*nu3 + 2.0*G_0_8*nu14*nu3 + 2.0*G_1_0*nu4*nu6 + 2.0*G_1_1*nu4*nu7 + 2.0*G_1_6*nu12*nu4 + 2.0*G_1_7*nu13*nu4 + 2.0*G_1_8*nu14*nu4 + 2.0*G_2_0*nu5*nu6 + 2.0*G_2_1*nu5*nu7 + 2.0*G_2_3*nu5*nu9 + 2.0*G_2_4*nu10*nu5 + 2.0*G_2_5*nu11*nu5 + J_00*(nu3)*(nu3) + 2.0*J_01*nu3*nu4 + 2.0*J_02*nu3*nu5 + J_11*(nu4)*(nu4) + 2.0*J_12*nu4*nu5 + J_22*(nu5)*(nu5) + 2.0*c_0*nu1*nu5 - 2.0*c_0*nu2*nu4 - 2.0*c_1*nu0*nu5 + 2.0*c_1*nu2*nu3 + 2.0*c_2*nu0*nu4 - 2.0*c_2*nu1*nu3 + 2.0*inv.C1(0, 0)*nu0*nu6 + 2.0*inv.C1(0, 1)*nu0*nu7 + 2.0*inv.C1(1, 3)*nu1*nu9 + 2.0*inv.C1(1, 4)*nu1*nu10 + 2.0*inv.C1(1, 5)*nu1*nu11 + 2.0*inv.C1(2, 6)*nu12*nu2 + 2.0*inv.C1(2, 7)*nu13*nu2 + 2.0*inv.C1(2, 8)*nu14*nu2 + inv.Me(0, 0)*(nu6)*(nu6) + inv.Me(1, 1)*(nu7)*(nu7) + inv.Me(2, 2)*(nu8)*(nu8) + inv.Me(3, 3)*(nu9)*(nu9) + inv.Me(4, 4)*(nu10)*(nu10) + inv.Me(5, 5)*(nu11)*(nu11) + inv.Me(6, 6)*(nu12)*(nu12) + inv.Me(7, 7)*(nu13)*(nu13) + inv.Me(8, 8)*(nu14)*(nu14) + inv.mass*(nu0)*(nu0) + inv.mass*(nu1)*(nu1) + inv.mass*(nu2)*(nu2));
  }

  // Stiffness, geometric stiffening (gradient of the membrane energy), damping: numeric model data.
  const BeamModalData& md = *bm.modal;
  Eigen::Matrix<T, 9, 1> g;
  g[0] = eta[0]*md.K(0, 0);
  g[1] = eta[1]*md.K(1, 1);
  g[2] = eta[2]*md.K(2, 2);
  g[3] = eta[3]*md.K(3, 3);
  g[4] = eta[4]*md.K(4, 4);
  g[5] = eta[5]*md.K(5, 5);
  g[6] = eta[6]*md.K(6, 6);
  g[7] = eta[7]*md.K(7, 7);
  g[8] = eta[8]*md.K(8, 8);
  out.strain += 0.5 * eta.dot(g);
  if (opt.geometric_stiffening && mb_.geometric_stiffening) {
    if (opt.membrane == MembraneEnergy::Condensed) {
      {  // axial mode 0: q = eta^T G_a eta, N = k eta_a + q / 2
        const Eigen::MatrixXd& Ga = md.G_axial[0];
        const T ge3 = Ga(3, 3)*eta[3] + Ga(3, 4)*eta[4] + Ga(3, 5)*eta[5];
        const T ge4 = Ga(4, 3)*eta[3] + Ga(4, 4)*eta[4] + Ga(4, 5)*eta[5];
        const T ge5 = Ga(5, 3)*eta[3] + Ga(5, 4)*eta[4] + Ga(5, 5)*eta[5];
        const T ge6 = Ga(6, 6)*eta[6] + Ga(6, 7)*eta[7] + Ga(6, 8)*eta[8];
        const T ge7 = Ga(7, 6)*eta[6] + Ga(7, 7)*eta[7] + Ga(7, 8)*eta[8];
        const T ge8 = Ga(8, 6)*eta[6] + Ga(8, 7)*eta[7] + Ga(8, 8)*eta[8];
        const T qa = eta[3]*ge3 + eta[4]*ge4 + eta[5]*ge5 + eta[6]*ge6 + eta[7]*ge7 + eta[8]*ge8;
        const double ka_inv = md.axial_compliance[0];
        const T Nk = eta[0] + 0.5*ka_inv*qa;  // N / k
        g[0] += 0.5 * qa;
        g[3] += Nk * ge3;
        g[4] += Nk * ge4;
        g[5] += Nk * ge5;
        g[6] += Nk * ge6;
        g[7] += Nk * ge7;
        g[8] += Nk * ge8;
        out.strain += 0.5*eta[0]*qa + 0.125*ka_inv*(qa)*(qa);
      }
      {  // axial mode 1: q = eta^T G_a eta, N = k eta_a + q / 2
        const Eigen::MatrixXd& Ga = md.G_axial[1];
        const T ge3 = Ga(3, 3)*eta[3] + Ga(3, 4)*eta[4] + Ga(3, 5)*eta[5];
        const T ge4 = Ga(4, 3)*eta[3] + Ga(4, 4)*eta[4] + Ga(4, 5)*eta[5];
        const T ge5 = Ga(5, 3)*eta[3] + Ga(5, 4)*eta[4] + Ga(5, 5)*eta[5];
        const T ge6 = Ga(6, 6)*eta[6] + Ga(6, 7)*eta[7] + Ga(6, 8)*eta[8];
        const T ge7 = Ga(7, 6)*eta[6] + Ga(7, 7)*eta[7] + Ga(7, 8)*eta[8];
        const T ge8 = Ga(8, 6)*eta[6] + Ga(8, 7)*eta[7] + Ga(8, 8)*eta[8];
        const T qa = eta[3]*ge3 + eta[4]*ge4 + eta[5]*ge5 + eta[6]*ge6 + eta[7]*ge7 + eta[8]*ge8;
        const double ka_inv = md.axial_compliance[1];
        const T Nk = eta[1] + 0.5*ka_inv*qa;  // N / k
        g[1] += 0.5 * qa;
        g[3] += Nk * ge3;
        g[4] += Nk * ge4;
        g[5] += Nk * ge5;
        g[6] += Nk * ge6;
        g[7] += Nk * ge7;
        g[8] += Nk * ge8;
        out.strain += 0.5*eta[1]*qa + 0.125*ka_inv*(qa)*(qa);
      }
    } else {
      Eigen::Matrix<T, 9, 1> scratch;
      add_membrane_forces(bm, opt.membrane, eta, g, out.strain, scratch);
    }
  }
  out.F.template segment<9>(3) -= g;
}

// Body 3 (flex), composite recursion: 195 operations.
template <class T>
void inward2(DynamicsT<T>& out, [[maybe_unused]] const int k, [[maybe_unused]] Eigen::Matrix<T, 15, 15>& Mk,
            [[maybe_unused]] Eigen::Matrix<T, 15, 1>& gen, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mkp,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& genp, [[maybe_unused]] const std::array<int, 10>& s) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto RBP1_0_1 = kin.R_BP[1](0, 1);
  const auto RBP1_1_1 = kin.R_BP[1](1, 1);
  const auto RBP2_0_0 = kin.R_BP[2](0, 0);
  const auto RBP2_0_1 = kin.R_BP[2](0, 1);
  const auto RBP2_1_0 = kin.R_BP[2](1, 0);
  const auto RBP2_1_1 = kin.R_BP[2](1, 1);
  const T mc2_0_0 = Mk(0, 0);
  const T mc2_0_4 = Mk(0, 4);
  const T mc2_0_5 = Mk(0, 5);
  const T mc2_0_6 = Mk(0, 6);
  const T mc2_0_7 = Mk(0, 7);
  const T mc2_1_1 = Mk(1, 1);
  const T mc2_1_3 = Mk(1, 3);
  const T mc2_1_5 = Mk(1, 5);
  const T mc2_1_9 = Mk(1, 9);
  const T mc2_1_10 = Mk(1, 10);
  const T mc2_1_11 = Mk(1, 11);
  const T mc2_2_2 = Mk(2, 2);
  const T mc2_2_3 = Mk(2, 3);
  const T mc2_2_4 = Mk(2, 4);
  const T mc2_2_12 = Mk(2, 12);
  const T mc2_2_13 = Mk(2, 13);
  const T mc2_2_14 = Mk(2, 14);
  const T mc2_3_3 = Mk(3, 3);
  const T mc2_3_4 = Mk(3, 4);
  const T mc2_3_5 = Mk(3, 5);
  const T mc2_3_8 = Mk(3, 8);
  const T mc2_3_9 = Mk(3, 9);
  const T mc2_3_10 = Mk(3, 10);
  const T mc2_3_11 = Mk(3, 11);
  const T mc2_3_12 = Mk(3, 12);
  const T mc2_3_13 = Mk(3, 13);
  const T mc2_3_14 = Mk(3, 14);
  const T mc2_4_4 = Mk(4, 4);
  const T mc2_4_5 = Mk(4, 5);
  const T mc2_4_6 = Mk(4, 6);
  const T mc2_4_7 = Mk(4, 7);
  const T mc2_4_12 = Mk(4, 12);
  const T mc2_4_13 = Mk(4, 13);
  const T mc2_4_14 = Mk(4, 14);
  const T mc2_5_5 = Mk(5, 5);
  const T mc2_5_6 = Mk(5, 6);
  const T mc2_5_7 = Mk(5, 7);
  const T mc2_5_9 = Mk(5, 9);
  const T mc2_5_10 = Mk(5, 10);
  const T mc2_5_11 = Mk(5, 11);
  const T mc2_6_6 = Mk(6, 6);
  const T mc2_7_7 = Mk(7, 7);
  const T mc2_8_8 = Mk(8, 8);
  const T mc2_9_9 = Mk(9, 9);
  const T mc2_10_10 = Mk(10, 10);
  const T mc2_11_11 = Mk(11, 11);
  const T mc2_12_12 = Mk(12, 12);
  const T mc2_13_13 = Mk(13, 13);
  const T mc2_14_14 = Mk(14, 14);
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
  const T fc2_12 = gen[12];
  const T fc2_13 = gen[13];
  const T fc2_14 = gen[14];
  out.B(2, 2) = mc2_5_5;
  const T cw2_0_1v1 = RBP2_0_1*mc2_0_5 + RBP2_1_1*mc2_1_5;
  const T cw2_0_1w0 = RBP2_0_0*mc2_3_5 + RBP2_1_0*mc2_4_5;
  const T cw2_0_1w1 = RBP2_0_1*mc2_3_5 + RBP2_1_1*mc2_4_5;
  const T cw2_0_1w2 = 8.0*cw2_0_1v1 + mc2_5_5;
  out.B(1, 2) = cw2_0_1w2;
  const T cw2_0_0w1 = RBP1_0_1*cw2_0_1w0 + RBP1_1_1*cw2_0_1w1;
  out.B(0, 2) = cw2_0_0w1;
  out.B(2, 3) = mc2_5_6;
  out.B(3, 3) = mc2_6_6;
  const T cw2_1_1v1 = RBP2_0_1*mc2_0_6;
  const T cw2_1_1w0 = RBP2_1_0*mc2_4_6;
  const T cw2_1_1w1 = RBP2_1_1*mc2_4_6;
  const T cw2_1_1w2 = 8.0*cw2_1_1v1 + mc2_5_6;
  out.B(1, 3) = cw2_1_1w2;
  const T cw2_1_0w1 = RBP1_0_1*cw2_1_1w0 + RBP1_1_1*cw2_1_1w1;
  out.B(0, 3) = cw2_1_0w1;
  out.B(2, 4) = mc2_5_7;
  out.B(4, 4) = mc2_7_7;
  const T cw2_2_1v1 = RBP2_0_1*mc2_0_7;
  const T cw2_2_1w0 = RBP2_1_0*mc2_4_7;
  const T cw2_2_1w1 = RBP2_1_1*mc2_4_7;
  const T cw2_2_1w2 = 8.0*cw2_2_1v1 + mc2_5_7;
  out.B(1, 4) = cw2_2_1w2;
  const T cw2_2_0w1 = RBP1_0_1*cw2_2_1w0 + RBP1_1_1*cw2_2_1w1;
  out.B(0, 4) = cw2_2_0w1;
  out.B(5, 5) = mc2_8_8;
  const T cw2_3_1w0 = RBP2_0_0*mc2_3_8;
  const T cw2_3_1w1 = RBP2_0_1*mc2_3_8;
  const T cw2_3_0w1 = RBP1_0_1*cw2_3_1w0 + RBP1_1_1*cw2_3_1w1;
  out.B(0, 5) = cw2_3_0w1;
  out.B(2, 6) = mc2_5_9;
  out.B(6, 6) = mc2_9_9;
  const T cw2_4_1v1 = RBP2_1_1*mc2_1_9;
  const T cw2_4_1w0 = RBP2_0_0*mc2_3_9;
  const T cw2_4_1w1 = RBP2_0_1*mc2_3_9;
  const T cw2_4_1w2 = 8.0*cw2_4_1v1 + mc2_5_9;
  out.B(1, 6) = cw2_4_1w2;
  const T cw2_4_0w1 = RBP1_0_1*cw2_4_1w0 + RBP1_1_1*cw2_4_1w1;
  out.B(0, 6) = cw2_4_0w1;
  out.B(2, 7) = mc2_5_10;
  out.B(7, 7) = mc2_10_10;
  const T cw2_5_1v1 = RBP2_1_1*mc2_1_10;
  const T cw2_5_1w0 = RBP2_0_0*mc2_3_10;
  const T cw2_5_1w1 = RBP2_0_1*mc2_3_10;
  const T cw2_5_1w2 = 8.0*cw2_5_1v1 + mc2_5_10;
  out.B(1, 7) = cw2_5_1w2;
  const T cw2_5_0w1 = RBP1_0_1*cw2_5_1w0 + RBP1_1_1*cw2_5_1w1;
  out.B(0, 7) = cw2_5_0w1;
  out.B(2, 8) = mc2_5_11;
  out.B(8, 8) = mc2_11_11;
  const T cw2_6_1v1 = RBP2_1_1*mc2_1_11;
  const T cw2_6_1w0 = RBP2_0_0*mc2_3_11;
  const T cw2_6_1w1 = RBP2_0_1*mc2_3_11;
  const T cw2_6_1w2 = 8.0*cw2_6_1v1 + mc2_5_11;
  out.B(1, 8) = cw2_6_1w2;
  const T cw2_6_0w1 = RBP1_0_1*cw2_6_1w0 + RBP1_1_1*cw2_6_1w1;
  out.B(0, 8) = cw2_6_0w1;
  out.B(9, 9) = mc2_12_12;
  const T cw2_7_1w0 = RBP2_0_0*mc2_3_12 + RBP2_1_0*mc2_4_12;
  const T cw2_7_1w1 = RBP2_0_1*mc2_3_12 + RBP2_1_1*mc2_4_12 - 8.0*mc2_2_12;
  const T cw2_7_0w1 = RBP1_0_1*cw2_7_1w0 + RBP1_1_1*cw2_7_1w1 - 8.0*mc2_2_12;
  out.B(0, 9) = cw2_7_0w1;
  out.B(10, 10) = mc2_13_13;
  const T cw2_8_1w0 = RBP2_0_0*mc2_3_13 + RBP2_1_0*mc2_4_13;
  const T cw2_8_1w1 = RBP2_0_1*mc2_3_13 + RBP2_1_1*mc2_4_13 - 8.0*mc2_2_13;
  const T cw2_8_0w1 = RBP1_0_1*cw2_8_1w0 + RBP1_1_1*cw2_8_1w1 - 8.0*mc2_2_13;
  out.B(0, 10) = cw2_8_0w1;
  out.B(11, 11) = mc2_14_14;
  const T cw2_9_1w0 = RBP2_0_0*mc2_3_14 + RBP2_1_0*mc2_4_14;
  const T cw2_9_1w1 = RBP2_0_1*mc2_3_14 + RBP2_1_1*mc2_4_14 - 8.0*mc2_2_14;
  const T cw2_9_0w1 = RBP1_0_1*cw2_9_1w0 + RBP1_1_1*cw2_9_1w1 - 8.0*mc2_2_14;
  out.B(0, 11) = cw2_9_0w1;
  out.F[2] += fc2_5;
  out.F[3] += fc2_6;
  out.F[4] += fc2_7;
  out.F[5] += fc2_8;
  out.F[6] += fc2_9;
  out.F[7] += fc2_10;
  out.F[8] += fc2_11;
  out.F[9] += fc2_12;
  out.F[10] += fc2_13;
  out.F[11] += fc2_14;
  const T x2_0_5 = 8.0*RBP2_0_1*mc2_0_0 + mc2_0_5;
  const T x2_1_5 = 8.0*RBP2_1_1*mc2_1_1 + mc2_1_5;
  const T x2_2_3 = RBP2_0_0*mc2_2_3 + RBP2_1_0*mc2_2_4;
  const T x2_2_4 = RBP2_0_1*mc2_2_3 + RBP2_1_1*mc2_2_4 - 8.0*mc2_2_2;
  const T x2_3_3 = RBP2_0_0*mc2_3_3 + RBP2_1_0*mc2_3_4;
  const T x2_3_4 = RBP2_0_1*mc2_3_3 + RBP2_1_1*mc2_3_4 - 8.0*mc2_2_3;
  const T x2_3_5 = 8.0*RBP2_1_1*mc2_1_3 + mc2_3_5;
  const T x2_4_3 = RBP2_0_0*mc2_3_4 + RBP2_1_0*mc2_4_4;
  const T x2_4_4 = RBP2_0_1*mc2_3_4 + RBP2_1_1*mc2_4_4 - 8.0*mc2_2_4;
  const T x2_4_5 = 8.0*RBP2_0_1*mc2_0_4 + mc2_4_5;
  const T x2_5_5 = 8.0*RBP2_0_1*mc2_0_5 + 8.0*RBP2_1_1*mc2_1_5 + mc2_5_5;
  Mkp(2, 2) += mc2_2_2;
  Mkp(2, 3) = x2_2_3;
  Mkp(2, 4) += x2_2_4;
  Mkp(3, 3) += RBP2_0_0*x2_3_3 + RBP2_1_0*x2_4_3;
  Mkp(3, 4) = RBP2_0_0*x2_3_4 + RBP2_1_0*x2_4_4;
  Mkp(3, 5) = RBP2_0_0*x2_3_5 + RBP2_1_0*x2_4_5;
  Mkp(4, 4) += RBP2_0_1*x2_3_4 + RBP2_1_1*x2_4_4 - 8.0*x2_2_4;
  Mkp(4, 5) = RBP2_0_1*x2_3_5 + RBP2_1_1*x2_4_5;
  Mkp(5, 5) += 8.0*RBP2_0_1*x2_0_5 + 8.0*RBP2_1_1*x2_1_5 + x2_5_5;
  const T ft2_v1 = RBP2_0_1*fc2_0 + RBP2_1_1*fc2_1;
  const T ft2_w0 = RBP2_0_0*fc2_3 + RBP2_1_0*fc2_4;
  const T ft2_w1 = RBP2_0_1*fc2_3 + RBP2_1_1*fc2_4 - 8.0*fc2_2;
  const T ft2_w2 = fc2_5 + 8.0*ft2_v1;
  genp[2] += fc2_2;
  genp[3] += ft2_w0;
  genp[4] += ft2_w1;
  genp[5] += ft2_w2;
}

// Body 2 (link2), composite recursion: 31 operations.
template <class T>
void inward1(DynamicsT<T>& out, [[maybe_unused]] const int k, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& gen, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mkp,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& genp, [[maybe_unused]] const std::array<int, 1>& s) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto RBP1_0_1 = kin.R_BP[1](0, 1);
  const auto RBP1_1_1 = kin.R_BP[1](1, 1);
  const T mc1_2_2 = Mk(2, 2);
  const T mc1_2_3 = Mk(2, 3);
  const T mc1_2_4 = Mk(2, 4);
  const T mc1_3_3 = Mk(3, 3);
  const T mc1_3_4 = Mk(3, 4);
  const T mc1_3_5 = Mk(3, 5);
  const T mc1_4_4 = Mk(4, 4);
  const T mc1_4_5 = Mk(4, 5);
  const T mc1_5_5 = Mk(5, 5);
  const T fc1_2 = gen[2];
  const T fc1_3 = gen[3];
  const T fc1_4 = gen[4];
  const T fc1_5 = gen[5];
  out.B(1, 1) = mc1_5_5;
  const T cw1_0_0w1 = RBP1_0_1*mc1_3_5 + RBP1_1_1*mc1_4_5;
  out.B(0, 1) = cw1_0_0w1;
  out.F[1] += fc1_5;
  const T x1_2_4 = RBP1_0_1*mc1_2_3 + RBP1_1_1*mc1_2_4 - 8.0*mc1_2_2;
  const T x1_3_4 = RBP1_0_1*mc1_3_3 + RBP1_1_1*mc1_3_4 - 8.0*mc1_2_3;
  const T x1_4_4 = RBP1_0_1*mc1_3_4 + RBP1_1_1*mc1_4_4 - 8.0*mc1_2_4;
  Mkp(4, 4) += RBP1_0_1*x1_3_4 + RBP1_1_1*x1_4_4 - 8.0*x1_2_4;
  const T ft1_w1 = RBP1_0_1*fc1_3 + RBP1_1_1*fc1_4 - 8.0*fc1_2;
  genp[4] += ft1_w1;
}

// Body 1 (link1), composite recursion: 1 operations.
template <class T>
void inward0(DynamicsT<T>& out, [[maybe_unused]] const int k, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& gen, [[maybe_unused]] const std::array<int, 1>& s) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const T mc0_4_4 = Mk(4, 4);
  const T fc0_4 = gen[4];
  out.B(0, 0) = mc0_4_4;
  out.F[0] += fc0_4;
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
  evaluate_steps::outward1(mb_, q, opt, out, 1, ws.Mk1, ws.gen1, inertia_pack_.data() + 2);
  evaluate_steps::outward2(mb_, q, opt, out, 2, ws.Mk2, ws.gen2, 0, 3, inertia_pack_.data() + 7);
  evaluate_steps::inward2(out, 2, ws.Mk2, ws.gen2, ws.Mk1, ws.gen1, {{2, 3, 4, 5, 6, 7, 8, 9, 10, 11}});
  evaluate_steps::inward1(out, 1, ws.Mk1, ws.gen1, ws.Mk0, ws.gen0, {{1}});
  evaluate_steps::inward0(out, 0, ws.Mk0, ws.gen0, {{0}});

  // B's lower triangle and b over the entries the recursion writes (22 and 9); the others are zero
  // from DynamicsT's constructor on.
  out.B(1, 0) = out.B(0, 1);
  out.B(2, 0) = out.B(0, 2);
  out.B(3, 0) = out.B(0, 3);
  out.B(4, 0) = out.B(0, 4);
  out.B(5, 0) = out.B(0, 5);
  out.B(6, 0) = out.B(0, 6);
  out.B(7, 0) = out.B(0, 7);
  out.B(8, 0) = out.B(0, 8);
  out.B(9, 0) = out.B(0, 9);
  out.B(10, 0) = out.B(0, 10);
  out.B(11, 0) = out.B(0, 11);
  out.B(2, 1) = out.B(1, 2);
  out.B(3, 1) = out.B(1, 3);
  out.B(4, 1) = out.B(1, 4);
  out.B(6, 1) = out.B(1, 6);
  out.B(7, 1) = out.B(1, 7);
  out.B(8, 1) = out.B(1, 8);
  out.B(3, 2) = out.B(2, 3);
  out.B(4, 2) = out.B(2, 4);
  out.B(6, 2) = out.B(2, 6);
  out.B(7, 2) = out.B(2, 7);
  out.B(8, 2) = out.B(2, 8);

  // Reduced system: b y' = f with the prescribed accelerations on the right-hand side.
  out.b(0, 0) = out.B(3, 3);
  out.b(1, 1) = out.B(4, 4);
  out.b(2, 2) = out.B(5, 5);
  out.b(3, 3) = out.B(6, 6);
  out.b(4, 4) = out.B(7, 7);
  out.b(5, 5) = out.B(8, 8);
  out.b(6, 6) = out.B(9, 9);
  out.b(7, 7) = out.B(10, 10);
  out.b(8, 8) = out.B(11, 11);
  out.f.template segment<9>(0) = out.F.template segment<9>(3);
  out.f.template segment<9>(0).noalias() -= out.B.template block<9, 3>(3, 0) * kin.ud_p.template segment<3>(0);
}

}  // namespace kanegen::generated::space_manipulator
