// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: free_floating_tree_walk_loop
// Model content hash (SHA-256): 11ce701f8a8a0f50eda178ead5f59c4201b6f905a2bff71d8e0506b042a4ef74
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 477 (before CSE 1567), dynamics 2246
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

#include "free_floating_tree_walk_loop/kinematics.hpp"

#include "kanegen/engine/column_walk.hpp"

namespace kanegen::generated::free_floating_tree_walk_loop {

namespace evaluate_steps {

// The tree as the column walk's loop reads it (generator/kanegen_gen/composite.py: the form above its
// limit, or --column-walk loop): parent, first modal speed, modes, joint speeds in kin.S's column order.
constexpr detail::WalkBody kWalkBodies[kBodies] = {
    {0, 0, 0, 6, {{0, 1, 2, 7, 8, 9}}},
    {1, 0, 0, 1, {{3, 0, 0, 0, 0, 0}}},
    {2, 0, 0, 2, {{4, 5, 0, 0, 0, 0}}},
    {1, 0, 0, 1, {{6, 0, 0, 0, 0, 0}}},
};

// Body 1 (base) on the way out: M_k and gen_k into the workspace, its energies, stiffness,
// membrane and damping forces into out. 30 operations for acc, v_B, w_B.
template <class T>
void outward0([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
              [[maybe_unused]] const EvalOptions& opt, DynamicsT<T>& out, [[maybe_unused]] const int k,
              [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk, Eigen::Matrix<T, 6, 1>& gen,
              [[maybe_unused]] const double* pk) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto R0_00 = kin.R_WB[0](0, 0);
  const auto R0_01 = kin.R_WB[0](0, 1);
  const auto R0_02 = kin.R_WB[0](0, 2);
  const auto R0_10 = kin.R_WB[0](1, 0);
  const auto R0_11 = kin.R_WB[0](1, 1);
  const auto R0_12 = kin.R_WB[0](1, 2);
  const auto R0_20 = kin.R_WB[0](2, 0);
  const auto R0_21 = kin.R_WB[0](2, 1);
  const auto R0_22 = kin.R_WB[0](2, 2);
  const auto v0_0 = kin.v_WBo[0][0];
  const auto v0_1 = kin.v_WBo[0][1];
  const auto v0_2 = kin.v_WBo[0][2];
  const auto w0_0 = kin.w_WB[0][0];
  const auto w0_1 = kin.w_WB[0][1];
  const auto w0_2 = kin.w_WB[0][2];
  const BodyModel& bm = mb_.bodies[0];
  [[maybe_unused]] const BodyInvariants& inv = *bm.invariants;  // what is not in pk (M_k's constant entries)
  const T vB0_0_0 = R0_00*v0_0 + R0_10*v0_1 + R0_20*v0_2;
  const T vB0_1_0 = R0_01*v0_0 + R0_11*v0_1 + R0_21*v0_2;
  const T vB0_2_0 = R0_02*v0_0 + R0_12*v0_1 + R0_22*v0_2;
  const T wB0_0_0 = R0_00*w0_0 + R0_10*w0_1 + R0_20*w0_2;
  const T wB0_1_0 = R0_01*w0_0 + R0_11*w0_1 + R0_21*w0_2;
  const T wB0_2_0 = R0_02*w0_0 + R0_12*w0_1 + R0_22*w0_2;
  const Vec3T w_B(wB0_0_0, wB0_1_0, wB0_2_0);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 51 operations.
  const T wB_0 = w_B[0];
  const T wB_1 = w_B[1];
  const T wB_2 = w_B[2];
  const double i0_Js_0_0 = pk[0];  // inv.J_slab(0, 0)
  const double i0_Js_1_1 = pk[1];  // inv.J_slab(1, 1)
  const double i0_Js_2_2 = pk[2];  // inv.J_slab(2, 2)
  const double i0_X0_0_0 = pk[3];  // inv.X0(0, 0)
  const double i0_X0_0_1 = pk[4];  // inv.X0(0, 1)
  const double i0_X0_0_2 = pk[5];  // inv.X0(0, 2)
  const double i0_X0_1_0 = pk[6];  // inv.X0(1, 0)
  const double i0_X0_1_1 = pk[7];  // inv.X0(1, 1)
  const double i0_X0_1_2 = pk[8];  // inv.X0(1, 2)
  const double i0_X0_2_0 = pk[9];  // inv.X0(2, 0)
  const double i0_X0_2_1 = pk[10];  // inv.X0(2, 1)
  const double i0_X0_2_2 = pk[11];  // inv.X0(2, 2)
  const double i0_c0_0_0 = pk[12];  // inv.c0[0]
  const double i0_c0_1_0 = pk[13];  // inv.c0[1]
  const double i0_c0_2_0 = pk[14];  // inv.c0[2]
  const T tm0_0 = i0_Js_0_0 + i0_X0_1_1 + i0_X0_2_2;
  const T tm0_1 = i0_Js_1_1 + i0_X0_0_0 + i0_X0_2_2;
  const T tm0_2 = i0_Js_2_2 + i0_X0_0_0 + i0_X0_1_1;
  const T tm0_3 = -i0_c0_0_0*wB_1 + i0_c0_1_0*wB_0;
  const T tm0_4 = i0_c0_0_0*wB_2 - i0_c0_2_0*wB_0;
  const T tm0_5 = -i0_c0_1_0*wB_2 + i0_c0_2_0*wB_1;
  const T tm0_6 = -i0_X0_2_0*wB_0 - i0_X0_2_1*wB_1 + tm0_2*wB_2;
  const T tm0_7 = -i0_X0_1_0*wB_0 - i0_X0_1_2*wB_2 + tm0_1*wB_1;
  const T tm0_8 = -i0_X0_0_1*wB_1 - i0_X0_0_2*wB_2 + tm0_0*wB_0;
  const T c_0 = i0_c0_0_0;
  const T c_1 = i0_c0_1_0;
  const T c_2 = i0_c0_2_0;
  const T J_00 = tm0_0;
  const T J_01 = -i0_X0_0_1;
  const T J_02 = -i0_X0_0_2;
  const T J_11 = tm0_1;
  const T J_12 = -i0_X0_1_2;
  const T J_22 = tm0_2;
  const T h_0 = tm0_3*wB_1 - tm0_4*wB_2;
  const T h_1 = -tm0_3*wB_0 + tm0_5*wB_2;
  const T h_2 = tm0_4*wB_0 - tm0_5*wB_1;
  const T h_3 = tm0_6*wB_1 - tm0_7*wB_2;
  const T h_4 = -tm0_6*wB_0 + tm0_8*wB_2;
  const T h_5 = tm0_7*wB_0 - tm0_8*wB_1;
  // gen_k = -h_k - M_k acc over the non-zero entries of M_k and acc (+ gravity).
  gen[0] = -h_0;
  gen[1] = -h_1;
  gen[2] = -h_2;
  gen[3] = -h_3;
  gen[4] = -h_4;
  gen[5] = -h_5;
  Mk(0, 0) = inv.mass;
  Mk(0, 4) = c_2;
  Mk(0, 5) = -c_1;
  Mk(1, 1) = inv.mass;
  Mk(1, 3) = -c_2;
  Mk(1, 5) = c_0;
  Mk(2, 2) = inv.mass;
  Mk(2, 3) = c_1;
  Mk(2, 4) = -c_0;
  Mk(3, 3) = J_00;
  Mk(3, 4) = J_01;
  Mk(3, 5) = J_02;
  Mk(4, 4) = J_11;
  Mk(4, 5) = J_12;
  Mk(5, 5) = J_22;
  if (opt.kinetic_energy) {
    const T nu0 = vB0_0_0;
    const T nu1 = vB0_1_0;
    const T nu2 = vB0_2_0;
    const T nu3 = wB0_0_0;
    const T nu4 = wB0_1_0;
    const T nu5 = wB0_2_0;
    out.kinetic += 0.5 * (J_00*(nu3)*(nu3) + 2.0*J_01*nu3*nu4 + 2.0*J_02*nu3*nu5 + J_11*(nu4)*(nu4) + 2.0*J_12*nu4*nu5 + J_22*(nu5)*(nu5) + 2.0*c_0*nu1*nu5 - 2.0*c_0*nu2*nu4 - 2.0*c_1*nu0*nu5 + 2.0*c_1*nu2*nu3 + 2.0*c_2*nu0*nu4 - 2.0*c_2*nu1*nu3 + inv.mass*(nu0)*(nu0) + inv.mass*(nu1)*(nu1) + inv.mass*(nu2)*(nu2));
  }
}

// Body 2 (arm1) on the way out: M_k and gen_k into the workspace, its energies, stiffness,
// membrane and damping forces into out. 60 operations for acc, v_B, w_B.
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
  const auto R1_12 = kin.R_WB[1](1, 2);
  const auto R1_20 = kin.R_WB[1](2, 0);
  const auto R1_21 = kin.R_WB[1](2, 1);
  const auto R1_22 = kin.R_WB[1](2, 2);
  const auto a1_0 = kin.a_bias[1][0];
  const auto a1_1 = kin.a_bias[1][1];
  const auto a1_2 = kin.a_bias[1][2];
  const auto al1_0 = kin.alpha_bias[1][0];
  const auto al1_1 = kin.alpha_bias[1][1];
  const auto al1_2 = kin.alpha_bias[1][2];
  const auto v1_0 = kin.v_WBo[1][0];
  const auto v1_1 = kin.v_WBo[1][1];
  const auto v1_2 = kin.v_WBo[1][2];
  const auto w1_0 = kin.w_WB[1][0];
  const auto w1_1 = kin.w_WB[1][1];
  const auto w1_2 = kin.w_WB[1][2];
  const BodyModel& bm = mb_.bodies[1];
  [[maybe_unused]] const BodyInvariants& inv = *bm.invariants;  // what is not in pk (M_k's constant entries)
  const T acc1_0_0 = R1_00*a1_0 + R1_10*a1_1 + R1_20*a1_2;
  const T acc1_1_0 = R1_01*a1_0 + R1_11*a1_1 + R1_21*a1_2;
  const T acc1_2_0 = R1_02*a1_0 + R1_12*a1_1 + R1_22*a1_2;
  const T acc1_3_0 = R1_00*al1_0 + R1_10*al1_1 + R1_20*al1_2;
  const T acc1_4_0 = R1_01*al1_0 + R1_11*al1_1 + R1_21*al1_2;
  const T acc1_5_0 = R1_02*al1_0 + R1_12*al1_1 + R1_22*al1_2;
  const T vB1_0_0 = R1_00*v1_0 + R1_10*v1_1 + R1_20*v1_2;
  const T vB1_1_0 = R1_01*v1_0 + R1_11*v1_1 + R1_21*v1_2;
  const T vB1_2_0 = R1_02*v1_0 + R1_12*v1_1 + R1_22*v1_2;
  const T wB1_0_0 = R1_00*w1_0 + R1_10*w1_1 + R1_20*w1_2;
  const T wB1_1_0 = R1_01*w1_0 + R1_11*w1_1 + R1_21*w1_2;
  const T wB1_2_0 = R1_02*w1_0 + R1_12*w1_1 + R1_22*w1_2;
  const Vec3T w_B(wB1_0_0, wB1_1_0, wB1_2_0);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 25 operations.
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
  const T tm1_2 = i1_c0_0_0*wB_0;
  const T tm1_3 = wB_0*wB_2;
  const T c_0 = i1_c0_0_0;
  const T J_00 = i1_Js_0_0;
  const T J_11 = tm1_0;
  const T J_22 = tm1_1;
  const T h_0 = -i1_c0_0_0*(wB_1)*(wB_1) - i1_c0_0_0*(wB_2)*(wB_2);
  const T h_1 = tm1_2*wB_1;
  const T h_2 = tm1_2*wB_2;
  const T h_3 = -tm1_0*wB_1*wB_2 + tm1_1*wB_1*wB_2;
  const T h_4 = i1_Js_0_0*tm1_3 - tm1_1*tm1_3;
  const T h_5 = -i1_Js_0_0*wB_0*wB_1 + tm1_0*wB_0*wB_1;
  // gen_k = -h_k - M_k acc over the non-zero entries of M_k and acc (+ gravity).
  const T a0 = acc1_0_0;
  const T a1 = acc1_1_0;
  const T a2 = acc1_2_0;
  const T a3 = acc1_3_0;
  const T a4 = acc1_4_0;
  const T a5 = acc1_5_0;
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

// Body 3 (arm2) on the way out: M_k and gen_k into the workspace, its energies, stiffness,
// membrane and damping forces into out. 60 operations for acc, v_B, w_B.
template <class T>
void outward2([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
              [[maybe_unused]] const EvalOptions& opt, DynamicsT<T>& out, [[maybe_unused]] const int k,
              [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk, Eigen::Matrix<T, 6, 1>& gen,
              [[maybe_unused]] const double* pk) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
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
  const T acc2_2_0 = R2_02*a2_0 + R2_12*a2_1 + R2_22*a2_2;
  const T acc2_3_0 = R2_00*al2_0 + R2_10*al2_1 + R2_20*al2_2;
  const T acc2_4_0 = R2_01*al2_0 + R2_11*al2_1 + R2_21*al2_2;
  const T acc2_5_0 = R2_02*al2_0 + R2_12*al2_1 + R2_22*al2_2;
  const T vB2_0_0 = R2_00*v2_0 + R2_10*v2_1 + R2_20*v2_2;
  const T vB2_1_0 = R2_01*v2_0 + R2_11*v2_1 + R2_21*v2_2;
  const T vB2_2_0 = R2_02*v2_0 + R2_12*v2_1 + R2_22*v2_2;
  const T wB2_0_0 = R2_00*w2_0 + R2_10*w2_1 + R2_20*w2_2;
  const T wB2_1_0 = R2_01*w2_0 + R2_11*w2_1 + R2_21*w2_2;
  const T wB2_2_0 = R2_02*w2_0 + R2_12*w2_1 + R2_22*w2_2;
  const Vec3T w_B(wB2_0_0, wB2_1_0, wB2_2_0);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 36 operations.
  const T wB_0 = w_B[0];
  const T wB_1 = w_B[1];
  const T wB_2 = w_B[2];
  const double i2_Js_0_0 = pk[0];  // inv.J_slab(0, 0)
  const double i2_Js_1_1 = pk[1];  // inv.J_slab(1, 1)
  const double i2_Js_2_2 = pk[2];  // inv.J_slab(2, 2)
  const double i2_X0_0_0 = pk[3];  // inv.X0(0, 0)
  const double i2_X0_0_1 = pk[4];  // inv.X0(0, 1)
  const double i2_X0_1_0 = pk[5];  // inv.X0(1, 0)
  const double i2_X0_1_1 = pk[6];  // inv.X0(1, 1)
  const double i2_c0_0_0 = pk[7];  // inv.c0[0]
  const double i2_c0_1_0 = pk[8];  // inv.c0[1]
  const T tm2_0 = i2_Js_0_0 + i2_X0_1_1;
  const T tm2_1 = i2_Js_1_1 + i2_X0_0_0;
  const T tm2_2 = i2_Js_2_2 + i2_X0_0_0 + i2_X0_1_1;
  const T tm2_3 = (wB_2)*(wB_2);
  const T tm2_4 = -i2_c0_0_0*wB_1 + i2_c0_1_0*wB_0;
  const T tm2_5 = wB_0*wB_2;
  const T tm2_6 = wB_1*wB_2;
  const T tm2_7 = -i2_X0_1_0*wB_0 + tm2_1*wB_1;
  const T tm2_8 = -i2_X0_0_1*wB_1 + tm2_0*wB_0;
  const T c_0 = i2_c0_0_0;
  const T c_1 = i2_c0_1_0;
  const T J_00 = tm2_0;
  const T J_01 = -i2_X0_0_1;
  const T J_11 = tm2_1;
  const T J_22 = tm2_2;
  const T h_0 = -i2_c0_0_0*tm2_3 + tm2_4*wB_1;
  const T h_1 = -i2_c0_1_0*tm2_3 - tm2_4*wB_0;
  const T h_2 = i2_c0_0_0*tm2_5 + i2_c0_1_0*tm2_6;
  const T h_3 = tm2_2*tm2_6 - tm2_7*wB_2;
  const T h_4 = -tm2_2*tm2_5 + tm2_8*wB_2;
  const T h_5 = tm2_7*wB_0 - tm2_8*wB_1;
  // gen_k = -h_k - M_k acc over the non-zero entries of M_k and acc (+ gravity).
  const T a0 = acc2_0_0;
  const T a1 = acc2_1_0;
  const T a2 = acc2_2_0;
  const T a3 = acc2_3_0;
  const T a4 = acc2_4_0;
  const T a5 = acc2_5_0;
  gen[0] = -a0*inv.mass + a5*c_1 - h_0;
  gen[1] = -a1*inv.mass - a5*c_0 - h_1;
  gen[2] = -a2*inv.mass - a3*c_1 + a4*c_0 - h_2;
  gen[3] = -J_00*a3 - J_01*a4 - a2*c_1 - h_3;
  gen[4] = -J_01*a3 - J_11*a4 + a2*c_0 - h_4;
  gen[5] = -J_22*a5 + a0*c_1 - a1*c_0 - h_5;
  Mk(0, 0) = inv.mass;
  Mk(0, 5) = -c_1;
  Mk(1, 1) = inv.mass;
  Mk(1, 5) = c_0;
  Mk(2, 2) = inv.mass;
  Mk(2, 3) = c_1;
  Mk(2, 4) = -c_0;
  Mk(3, 3) = J_00;
  Mk(3, 4) = J_01;
  Mk(4, 4) = J_11;
  Mk(5, 5) = J_22;
  if (opt.kinetic_energy) {
    const T nu0 = vB2_0_0;
    const T nu1 = vB2_1_0;
    const T nu2 = vB2_2_0;
    const T nu3 = wB2_0_0;
    const T nu4 = wB2_1_0;
    const T nu5 = wB2_2_0;
    out.kinetic += 0.5 * (J_00*(nu3)*(nu3) + 2.0*J_01*nu3*nu4 + J_11*(nu4)*(nu4) + J_22*(nu5)*(nu5) + 2.0*c_0*nu1*nu5 - 2.0*c_0*nu2*nu4 - 2.0*c_1*nu0*nu5 + 2.0*c_1*nu2*nu3 + inv.mass*(nu0)*(nu0) + inv.mass*(nu1)*(nu1) + inv.mass*(nu2)*(nu2));
  }
}

// Body 4 (arm3) on the way out: M_k and gen_k into the workspace, its energies, stiffness,
// membrane and damping forces into out. 60 operations for acc, v_B, w_B.
template <class T>
void outward3([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
              [[maybe_unused]] const EvalOptions& opt, DynamicsT<T>& out, [[maybe_unused]] const int k,
              [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk, Eigen::Matrix<T, 6, 1>& gen,
              [[maybe_unused]] const double* pk) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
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
  const Vec3T w_B(wB3_0_0, wB3_1_0, wB3_2_0);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 36 operations.
  const T wB_0 = w_B[0];
  const T wB_1 = w_B[1];
  const T wB_2 = w_B[2];
  const double i3_Js_0_0 = pk[0];  // inv.J_slab(0, 0)
  const double i3_Js_1_1 = pk[1];  // inv.J_slab(1, 1)
  const double i3_Js_2_2 = pk[2];  // inv.J_slab(2, 2)
  const double i3_X0_0_0 = pk[3];  // inv.X0(0, 0)
  const double i3_X0_0_2 = pk[4];  // inv.X0(0, 2)
  const double i3_X0_2_0 = pk[5];  // inv.X0(2, 0)
  const double i3_X0_2_2 = pk[6];  // inv.X0(2, 2)
  const double i3_c0_0_0 = pk[7];  // inv.c0[0]
  const double i3_c0_2_0 = pk[8];  // inv.c0[2]
  const T tm3_0 = i3_Js_0_0 + i3_X0_2_2;
  const T tm3_1 = i3_Js_1_1 + i3_X0_0_0 + i3_X0_2_2;
  const T tm3_2 = i3_Js_2_2 + i3_X0_0_0;
  const T tm3_3 = (wB_1)*(wB_1);
  const T tm3_4 = i3_c0_0_0*wB_2 - i3_c0_2_0*wB_0;
  const T tm3_5 = wB_0*wB_1;
  const T tm3_6 = wB_1*wB_2;
  const T tm3_7 = -i3_X0_2_0*wB_0 + tm3_2*wB_2;
  const T tm3_8 = -i3_X0_0_2*wB_2 + tm3_0*wB_0;
  const T c_0 = i3_c0_0_0;
  const T c_2 = i3_c0_2_0;
  const T J_00 = tm3_0;
  const T J_02 = -i3_X0_0_2;
  const T J_11 = tm3_1;
  const T J_22 = tm3_2;
  const T h_0 = -i3_c0_0_0*tm3_3 - tm3_4*wB_2;
  const T h_1 = i3_c0_0_0*tm3_5 + i3_c0_2_0*tm3_6;
  const T h_2 = -i3_c0_2_0*tm3_3 + tm3_4*wB_0;
  const T h_3 = -tm3_1*tm3_6 + tm3_7*wB_1;
  const T h_4 = -tm3_7*wB_0 + tm3_8*wB_2;
  const T h_5 = tm3_1*tm3_5 - tm3_8*wB_1;
  // gen_k = -h_k - M_k acc over the non-zero entries of M_k and acc (+ gravity).
  const T a0 = acc3_0_0;
  const T a1 = acc3_1_0;
  const T a2 = acc3_2_0;
  const T a3 = acc3_3_0;
  const T a4 = acc3_4_0;
  const T a5 = acc3_5_0;
  gen[0] = -a0*inv.mass - a4*c_2 - h_0;
  gen[1] = -a1*inv.mass + a3*c_2 - a5*c_0 - h_1;
  gen[2] = -a2*inv.mass + a4*c_0 - h_2;
  gen[3] = -J_00*a3 - J_02*a5 + a1*c_2 - h_3;
  gen[4] = -J_11*a4 - a0*c_2 + a2*c_0 - h_4;
  gen[5] = -J_02*a3 - J_22*a5 - a1*c_0 - h_5;
  Mk(0, 0) = inv.mass;
  Mk(0, 4) = c_2;
  Mk(1, 1) = inv.mass;
  Mk(1, 3) = -c_2;
  Mk(1, 5) = c_0;
  Mk(2, 2) = inv.mass;
  Mk(2, 4) = -c_0;
  Mk(3, 3) = J_00;
  Mk(3, 5) = J_02;
  Mk(4, 4) = J_11;
  Mk(5, 5) = J_22;
  if (opt.kinetic_energy) {
    const T nu0 = vB3_0_0;
    const T nu1 = vB3_1_0;
    const T nu2 = vB3_2_0;
    const T nu3 = wB3_0_0;
    const T nu4 = wB3_1_0;
    const T nu5 = wB3_2_0;
    out.kinetic += 0.5 * (J_00*(nu3)*(nu3) + 2.0*J_02*nu3*nu5 + J_11*(nu4)*(nu4) + J_22*(nu5)*(nu5) + 2.0*c_0*nu1*nu5 - 2.0*c_0*nu2*nu4 + 2.0*c_2*nu0*nu4 - 2.0*c_2*nu1*nu3 + inv.mass*(nu0)*(nu0) + inv.mass*(nu1)*(nu1) + inv.mass*(nu2)*(nu2));
  }
}

// Body 4 (arm3), composite recursion: 477 operations.
template <class T>
void inward3(DynamicsT<T>& out, [[maybe_unused]] const int k, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& gen, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mkp,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& genp, [[maybe_unused]] const std::array<int, 1>& s) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto RBP3_0_0 = kin.R_BP[3](0, 0);
  const auto RBP3_0_1 = kin.R_BP[3](0, 1);
  const auto RBP3_0_2 = kin.R_BP[3](0, 2);
  const auto RBP3_2_0 = kin.R_BP[3](2, 0);
  const auto RBP3_2_1 = kin.R_BP[3](2, 1);
  const auto RBP3_2_2 = kin.R_BP[3](2, 2);
  const T mc3_0_0 = Mk(0, 0);
  const T mc3_0_4 = Mk(0, 4);
  const T mc3_1_1 = Mk(1, 1);
  const T mc3_1_3 = Mk(1, 3);
  const T mc3_1_5 = Mk(1, 5);
  const T mc3_2_2 = Mk(2, 2);
  const T mc3_2_4 = Mk(2, 4);
  const T mc3_3_3 = Mk(3, 3);
  const T mc3_3_5 = Mk(3, 5);
  const T mc3_4_4 = Mk(4, 4);
  const T mc3_5_5 = Mk(5, 5);
  const T fc3_0 = gen[0];
  const T fc3_1 = gen[1];
  const T fc3_2 = gen[2];
  const T fc3_3 = gen[3];
  const T fc3_4 = gen[4];
  const T fc3_5 = gen[5];
  const T cm3_0_0 = 0.9999999999999999*mc3_0_4;
  const T cm3_0_2 = 0.9999999999999999*mc3_2_4;
  const T cm3_0_4 = 0.9999999999999999*mc3_4_4;
  out.B(6, 6) = 0.9999999999999999*cm3_0_4;
  {  // the column of speed 6 up the ancestors
    const T wf[6] = {cm3_0_0, 0, cm3_0_2, 0, cm3_0_4, 0};
    detail::walk_column<T>(kin, kWalkBodies, 4, 6, wf, out.B);
  }
  out.F[6] += 0.9999999999999999*fc3_4;
  const T x3_0_0 = RBP3_0_0*mc3_0_0;
  const T x3_0_1 = RBP3_0_1*mc3_0_0;
  const T x3_0_2 = RBP3_0_2*mc3_0_0;
  const T x3_0_3 = mc3_0_0*(-0.04126678074548392*RBP3_0_1 + 0.3800368739058213*RBP3_0_2) + 0.18339637486817395*mc3_0_4;
  const T x3_0_4 = mc3_0_0*(0.04126678074548392*RBP3_0_0 - 0.019963126094178715*RBP3_0_2) + 0.7855160468424707*mc3_0_4;
  const T x3_0_5 = mc3_0_0*(-0.3800368739058213*RBP3_0_0 + 0.019963126094178715*RBP3_0_1) + 0.5910417158189339*mc3_0_4;
  const T x3_1_0 = 0.18339637486817395*mc3_1_1;
  const T x3_1_1 = 0.7855160468424707*mc3_1_1;
  const T x3_1_2 = 0.5910417158189339*mc3_1_1;
  const T x3_1_3 = RBP3_0_0*mc3_1_3 + RBP3_2_0*mc3_1_5 + 0.19220192755065293*mc3_1_1;
  const T x3_1_4 = RBP3_0_1*mc3_1_3 + RBP3_2_1*mc3_1_5 - 0.004230862308611607*mc3_1_1;
  const T x3_1_5 = RBP3_0_2*mc3_1_3 + RBP3_2_2*mc3_1_5 - 0.05401602909844393*mc3_1_1;
  const T x3_2_0 = RBP3_2_0*mc3_2_2;
  const T x3_2_1 = RBP3_2_1*mc3_2_2;
  const T x3_2_2 = RBP3_2_2*mc3_2_2;
  const T x3_2_3 = mc3_2_2*(-0.04126678074548392*RBP3_2_1 + 0.3800368739058213*RBP3_2_2) + 0.18339637486817395*mc3_2_4;
  const T x3_2_4 = mc3_2_2*(0.04126678074548392*RBP3_2_0 - 0.019963126094178715*RBP3_2_2) + 0.7855160468424707*mc3_2_4;
  const T x3_2_5 = mc3_2_2*(-0.3800368739058213*RBP3_2_0 + 0.019963126094178715*RBP3_2_1) + 0.5910417158189339*mc3_2_4;
  const T x3_3_3 = RBP3_0_0*mc3_3_3 + RBP3_2_0*mc3_3_5 + 0.19220192755065293*mc3_1_3;
  const T x3_3_4 = RBP3_0_1*mc3_3_3 + RBP3_2_1*mc3_3_5 - 0.004230862308611607*mc3_1_3;
  const T x3_3_5 = RBP3_0_2*mc3_3_3 + RBP3_2_2*mc3_3_5 - 0.05401602909844393*mc3_1_3;
  const T x3_4_3 = mc3_0_4*(-0.04126678074548392*RBP3_0_1 + 0.3800368739058213*RBP3_0_2) + mc3_2_4*(-0.04126678074548392*RBP3_2_1 + 0.3800368739058213*RBP3_2_2) + 0.18339637486817395*mc3_4_4;
  const T x3_4_4 = mc3_0_4*(0.04126678074548392*RBP3_0_0 - 0.019963126094178715*RBP3_0_2) + mc3_2_4*(0.04126678074548392*RBP3_2_0 - 0.019963126094178715*RBP3_2_2) + 0.7855160468424707*mc3_4_4;
  const T x3_4_5 = mc3_0_4*(-0.3800368739058213*RBP3_0_0 + 0.019963126094178715*RBP3_0_1) + mc3_2_4*(-0.3800368739058213*RBP3_2_0 + 0.019963126094178715*RBP3_2_1) + 0.5910417158189339*mc3_4_4;
  const T x3_5_3 = RBP3_0_0*mc3_3_5 + RBP3_2_0*mc3_5_5 + 0.19220192755065293*mc3_1_5;
  const T x3_5_4 = RBP3_0_1*mc3_3_5 + RBP3_2_1*mc3_5_5 - 0.004230862308611607*mc3_1_5;
  const T x3_5_5 = RBP3_0_2*mc3_3_5 + RBP3_2_2*mc3_5_5 - 0.05401602909844393*mc3_1_5;
  Mkp(0, 0) += RBP3_0_0*x3_0_0 + RBP3_2_0*x3_2_0 + 0.18339637486817395*x3_1_0;
  Mkp(0, 1) = RBP3_0_0*x3_0_1 + RBP3_2_0*x3_2_1 + 0.18339637486817395*x3_1_1;
  Mkp(0, 2) = RBP3_0_0*x3_0_2 + RBP3_2_0*x3_2_2 + 0.18339637486817395*x3_1_2;
  Mkp(0, 3) = RBP3_0_0*x3_0_3 + RBP3_2_0*x3_2_3 + 0.18339637486817395*x3_1_3;
  Mkp(0, 4) += RBP3_0_0*x3_0_4 + RBP3_2_0*x3_2_4 + 0.18339637486817395*x3_1_4;
  Mkp(0, 5) += RBP3_0_0*x3_0_5 + RBP3_2_0*x3_2_5 + 0.18339637486817395*x3_1_5;
  Mkp(1, 1) += RBP3_0_1*x3_0_1 + RBP3_2_1*x3_2_1 + 0.7855160468424707*x3_1_1;
  Mkp(1, 2) = RBP3_0_1*x3_0_2 + RBP3_2_1*x3_2_2 + 0.7855160468424707*x3_1_2;
  Mkp(1, 3) += RBP3_0_1*x3_0_3 + RBP3_2_1*x3_2_3 + 0.7855160468424707*x3_1_3;
  Mkp(1, 4) = RBP3_0_1*x3_0_4 + RBP3_2_1*x3_2_4 + 0.7855160468424707*x3_1_4;
  Mkp(1, 5) += RBP3_0_1*x3_0_5 + RBP3_2_1*x3_2_5 + 0.7855160468424707*x3_1_5;
  Mkp(2, 2) += RBP3_0_2*x3_0_2 + RBP3_2_2*x3_2_2 + 0.5910417158189339*x3_1_2;
  Mkp(2, 3) += RBP3_0_2*x3_0_3 + RBP3_2_2*x3_2_3 + 0.5910417158189339*x3_1_3;
  Mkp(2, 4) += RBP3_0_2*x3_0_4 + RBP3_2_2*x3_2_4 + 0.5910417158189339*x3_1_4;
  Mkp(2, 5) = RBP3_0_2*x3_0_5 + RBP3_2_2*x3_2_5 + 0.5910417158189339*x3_1_5;
  Mkp(3, 3) += RBP3_0_0*x3_3_3 + RBP3_2_0*x3_5_3 + x3_0_3*(-0.04126678074548392*RBP3_0_1 + 0.3800368739058213*RBP3_0_2) + 0.19220192755065293*x3_1_3 + x3_2_3*(-0.04126678074548392*RBP3_2_1 + 0.3800368739058213*RBP3_2_2) + 0.18339637486817395*x3_4_3;
  Mkp(3, 4) += RBP3_0_0*x3_3_4 + RBP3_2_0*x3_5_4 + x3_0_4*(-0.04126678074548392*RBP3_0_1 + 0.3800368739058213*RBP3_0_2) + 0.19220192755065293*x3_1_4 + x3_2_4*(-0.04126678074548392*RBP3_2_1 + 0.3800368739058213*RBP3_2_2) + 0.18339637486817395*x3_4_4;
  Mkp(3, 5) += RBP3_0_0*x3_3_5 + RBP3_2_0*x3_5_5 + x3_0_5*(-0.04126678074548392*RBP3_0_1 + 0.3800368739058213*RBP3_0_2) + 0.19220192755065293*x3_1_5 + x3_2_5*(-0.04126678074548392*RBP3_2_1 + 0.3800368739058213*RBP3_2_2) + 0.18339637486817395*x3_4_5;
  Mkp(4, 4) += RBP3_0_1*x3_3_4 + RBP3_2_1*x3_5_4 + x3_0_4*(0.04126678074548392*RBP3_0_0 - 0.019963126094178715*RBP3_0_2) - 0.004230862308611607*x3_1_4 + x3_2_4*(0.04126678074548392*RBP3_2_0 - 0.019963126094178715*RBP3_2_2) + 0.7855160468424707*x3_4_4;
  Mkp(4, 5) += RBP3_0_1*x3_3_5 + RBP3_2_1*x3_5_5 + x3_0_5*(0.04126678074548392*RBP3_0_0 - 0.019963126094178715*RBP3_0_2) - 0.004230862308611607*x3_1_5 + x3_2_5*(0.04126678074548392*RBP3_2_0 - 0.019963126094178715*RBP3_2_2) + 0.7855160468424707*x3_4_5;
  Mkp(5, 5) += RBP3_0_2*x3_3_5 + RBP3_2_2*x3_5_5 + x3_0_5*(-0.3800368739058213*RBP3_0_0 + 0.019963126094178715*RBP3_0_1) - 0.05401602909844393*x3_1_5 + x3_2_5*(-0.3800368739058213*RBP3_2_0 + 0.019963126094178715*RBP3_2_1) + 0.5910417158189339*x3_4_5;
  const T ft3_v0 = RBP3_0_0*fc3_0 + RBP3_2_0*fc3_2 + 0.18339637486817395*fc3_1;
  const T ft3_v1 = RBP3_0_1*fc3_0 + RBP3_2_1*fc3_2 + 0.7855160468424707*fc3_1;
  const T ft3_v2 = RBP3_0_2*fc3_0 + RBP3_2_2*fc3_2 + 0.5910417158189339*fc3_1;
  const T ft3_w0 = RBP3_0_0*fc3_3 + RBP3_2_0*fc3_5 + 0.18339637486817395*fc3_4 - 0.04126678074548392*ft3_v1 + 0.3800368739058213*ft3_v2;
  const T ft3_w1 = RBP3_0_1*fc3_3 + RBP3_2_1*fc3_5 + 0.7855160468424707*fc3_4 + 0.04126678074548392*ft3_v0 - 0.019963126094178715*ft3_v2;
  const T ft3_w2 = RBP3_0_2*fc3_3 + RBP3_2_2*fc3_5 + 0.5910417158189339*fc3_4 - 0.3800368739058213*ft3_v0 + 0.019963126094178715*ft3_v1;
  genp[0] += ft3_v0;
  genp[1] += ft3_v1;
  genp[2] += ft3_v2;
  genp[3] += ft3_w0;
  genp[4] += ft3_w1;
  genp[5] += ft3_w2;
}

// Body 3 (arm2), composite recursion: 579 operations.
template <class T>
void inward2(DynamicsT<T>& out, [[maybe_unused]] const int k, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& gen, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mkp,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& genp, [[maybe_unused]] const std::array<int, 2>& s) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto RBP2_0_0 = kin.R_BP[2](0, 0);
  const auto RBP2_0_1 = kin.R_BP[2](0, 1);
  const auto RBP2_0_2 = kin.R_BP[2](0, 2);
  const auto RBP2_1_1 = kin.R_BP[2](1, 1);
  const auto RBP2_1_2 = kin.R_BP[2](1, 2);
  const auto RBP2_2_0 = kin.R_BP[2](2, 0);
  const auto RBP2_2_1 = kin.R_BP[2](2, 1);
  const auto RBP2_2_2 = kin.R_BP[2](2, 2);
  const auto S2_3_0 = kin.S[2](3, 0);
  const auto S2_4_1 = kin.S[2](4, 1);
  const auto S2_5_0 = kin.S[2](5, 0);
  const T mc2_0_0 = Mk(0, 0);
  const T mc2_0_5 = Mk(0, 5);
  const T mc2_1_1 = Mk(1, 1);
  const T mc2_1_5 = Mk(1, 5);
  const T mc2_2_2 = Mk(2, 2);
  const T mc2_2_3 = Mk(2, 3);
  const T mc2_2_4 = Mk(2, 4);
  const T mc2_3_3 = Mk(3, 3);
  const T mc2_3_4 = Mk(3, 4);
  const T mc2_4_4 = Mk(4, 4);
  const T mc2_5_5 = Mk(5, 5);
  const T fc2_0 = gen[0];
  const T fc2_1 = gen[1];
  const T fc2_2 = gen[2];
  const T fc2_3 = gen[3];
  const T fc2_4 = gen[4];
  const T fc2_5 = gen[5];
  const T cm2_0_0 = S2_5_0*mc2_0_5;
  const T cm2_0_1 = S2_5_0*mc2_1_5;
  const T cm2_0_2 = S2_3_0*mc2_2_3;
  const T cm2_0_3 = S2_3_0*mc2_3_3;
  const T cm2_0_4 = S2_3_0*mc2_3_4;
  const T cm2_0_5 = S2_5_0*mc2_5_5;
  out.B(4, 4) = S2_3_0*cm2_0_3 + S2_5_0*cm2_0_5;
  {  // the column of speed 4 up the ancestors
    const T wf[6] = {cm2_0_0, cm2_0_1, cm2_0_2, cm2_0_3, cm2_0_4, cm2_0_5};
    detail::walk_column<T>(kin, kWalkBodies, 3, 4, wf, out.B);
  }
  const T cm2_1_2 = S2_4_1*mc2_2_4;
  const T cm2_1_3 = S2_4_1*mc2_3_4;
  const T cm2_1_4 = S2_4_1*mc2_4_4;
  out.B(4, 5) = S2_3_0*cm2_1_3;
  out.B(5, 5) = S2_4_1*cm2_1_4;
  {  // the column of speed 5 up the ancestors
    const T wf[6] = {0, 0, cm2_1_2, cm2_1_3, cm2_1_4, 0};
    detail::walk_column<T>(kin, kWalkBodies, 3, 5, wf, out.B);
  }
  out.F[4] += S2_3_0*fc2_3 + S2_5_0*fc2_5;
  out.F[5] += S2_4_1*fc2_4;
  const T x2_0_0 = RBP2_0_0*mc2_0_0;
  const T x2_0_1 = RBP2_0_1*mc2_0_0;
  const T x2_0_2 = RBP2_0_2*mc2_0_0;
  const T x2_0_3 = RBP2_2_0*mc2_0_5;
  const T x2_0_4 = -0.8*RBP2_0_2*mc2_0_0 + RBP2_2_1*mc2_0_5;
  const T x2_0_5 = 0.8*RBP2_0_1*mc2_0_0 + RBP2_2_2*mc2_0_5;
  const T x2_1_1 = RBP2_1_1*mc2_1_1;
  const T x2_1_2 = RBP2_1_2*mc2_1_1;
  const T x2_1_3 = RBP2_2_0*mc2_1_5;
  const T x2_1_4 = -0.8*RBP2_1_2*mc2_1_1 + RBP2_2_1*mc2_1_5;
  const T x2_1_5 = 0.8*RBP2_1_1*mc2_1_1 + RBP2_2_2*mc2_1_5;
  const T x2_2_0 = RBP2_2_0*mc2_2_2;
  const T x2_2_1 = RBP2_2_1*mc2_2_2;
  const T x2_2_2 = RBP2_2_2*mc2_2_2;
  const T x2_2_3 = RBP2_0_0*mc2_2_3;
  const T x2_2_4 = RBP2_0_1*mc2_2_3 + RBP2_1_1*mc2_2_4 - 0.8*RBP2_2_2*mc2_2_2;
  const T x2_2_5 = RBP2_0_2*mc2_2_3 + RBP2_1_2*mc2_2_4 + 0.8*RBP2_2_1*mc2_2_2;
  const T x2_3_3 = RBP2_0_0*mc2_3_3;
  const T x2_3_4 = RBP2_0_1*mc2_3_3 + RBP2_1_1*mc2_3_4 - 0.8*RBP2_2_2*mc2_2_3;
  const T x2_3_5 = RBP2_0_2*mc2_3_3 + RBP2_1_2*mc2_3_4 + 0.8*RBP2_2_1*mc2_2_3;
  const T x2_4_4 = RBP2_0_1*mc2_3_4 + RBP2_1_1*mc2_4_4 - 0.8*RBP2_2_2*mc2_2_4;
  const T x2_4_5 = RBP2_0_2*mc2_3_4 + RBP2_1_2*mc2_4_4 + 0.8*RBP2_2_1*mc2_2_4;
  const T x2_5_3 = RBP2_2_0*mc2_5_5;
  const T x2_5_4 = -0.8*RBP2_0_2*mc2_0_5 - 0.8*RBP2_1_2*mc2_1_5 + RBP2_2_1*mc2_5_5;
  const T x2_5_5 = 0.8*RBP2_0_1*mc2_0_5 + 0.8*RBP2_1_1*mc2_1_5 + RBP2_2_2*mc2_5_5;
  Mkp(0, 0) += RBP2_0_0*x2_0_0 + RBP2_2_0*x2_2_0;
  Mkp(0, 1) = RBP2_0_0*x2_0_1 + RBP2_2_0*x2_2_1;
  Mkp(0, 2) = RBP2_0_0*x2_0_2 + RBP2_2_0*x2_2_2;
  Mkp(0, 3) = RBP2_0_0*x2_0_3 + RBP2_2_0*x2_2_3;
  Mkp(0, 4) = RBP2_0_0*x2_0_4 + RBP2_2_0*x2_2_4;
  Mkp(0, 5) = RBP2_0_0*x2_0_5 + RBP2_2_0*x2_2_5;
  Mkp(1, 1) += RBP2_0_1*x2_0_1 + RBP2_1_1*x2_1_1 + RBP2_2_1*x2_2_1;
  Mkp(1, 2) = RBP2_0_1*x2_0_2 + RBP2_1_1*x2_1_2 + RBP2_2_1*x2_2_2;
  Mkp(1, 3) = RBP2_0_1*x2_0_3 + RBP2_1_1*x2_1_3 + RBP2_2_1*x2_2_3;
  Mkp(1, 4) = RBP2_0_1*x2_0_4 + RBP2_1_1*x2_1_4 + RBP2_2_1*x2_2_4;
  Mkp(1, 5) += RBP2_0_1*x2_0_5 + RBP2_1_1*x2_1_5 + RBP2_2_1*x2_2_5;
  Mkp(2, 2) += RBP2_0_2*x2_0_2 + RBP2_1_2*x2_1_2 + RBP2_2_2*x2_2_2;
  Mkp(2, 3) = RBP2_0_2*x2_0_3 + RBP2_1_2*x2_1_3 + RBP2_2_2*x2_2_3;
  Mkp(2, 4) += RBP2_0_2*x2_0_4 + RBP2_1_2*x2_1_4 + RBP2_2_2*x2_2_4;
  Mkp(2, 5) = RBP2_0_2*x2_0_5 + RBP2_1_2*x2_1_5 + RBP2_2_2*x2_2_5;
  Mkp(3, 3) += RBP2_0_0*x2_3_3 + RBP2_2_0*x2_5_3;
  Mkp(3, 4) = RBP2_0_0*x2_3_4 + RBP2_2_0*x2_5_4;
  Mkp(3, 5) = RBP2_0_0*x2_3_5 + RBP2_2_0*x2_5_5;
  Mkp(4, 4) += RBP2_0_1*x2_3_4 - 0.8*RBP2_0_2*x2_0_4 + RBP2_1_1*x2_4_4 - 0.8*RBP2_1_2*x2_1_4 + RBP2_2_1*x2_5_4 - 0.8*RBP2_2_2*x2_2_4;
  Mkp(4, 5) = RBP2_0_1*x2_3_5 - 0.8*RBP2_0_2*x2_0_5 + RBP2_1_1*x2_4_5 - 0.8*RBP2_1_2*x2_1_5 + RBP2_2_1*x2_5_5 - 0.8*RBP2_2_2*x2_2_5;
  Mkp(5, 5) += 0.8*RBP2_0_1*x2_0_5 + RBP2_0_2*x2_3_5 + 0.8*RBP2_1_1*x2_1_5 + RBP2_1_2*x2_4_5 + 0.8*RBP2_2_1*x2_2_5 + RBP2_2_2*x2_5_5;
  const T ft2_v0 = RBP2_0_0*fc2_0 + RBP2_2_0*fc2_2;
  const T ft2_v1 = RBP2_0_1*fc2_0 + RBP2_1_1*fc2_1 + RBP2_2_1*fc2_2;
  const T ft2_v2 = RBP2_0_2*fc2_0 + RBP2_1_2*fc2_1 + RBP2_2_2*fc2_2;
  const T ft2_w0 = RBP2_0_0*fc2_3 + RBP2_2_0*fc2_5;
  const T ft2_w1 = RBP2_0_1*fc2_3 + RBP2_1_1*fc2_4 + RBP2_2_1*fc2_5 - 0.8*ft2_v2;
  const T ft2_w2 = RBP2_0_2*fc2_3 + RBP2_1_2*fc2_4 + RBP2_2_2*fc2_5 + 0.8*ft2_v1;
  genp[0] += ft2_v0;
  genp[1] += ft2_v1;
  genp[2] += ft2_v2;
  genp[3] += ft2_w0;
  genp[4] += ft2_w1;
  genp[5] += ft2_w2;
}

// Body 2 (arm1), composite recursion: 298 operations.
template <class T>
void inward1(DynamicsT<T>& out, [[maybe_unused]] const int k, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& gen, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mkp,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& genp, [[maybe_unused]] const std::array<int, 1>& s) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto RBP1_0_0 = kin.R_BP[1](0, 0);
  const auto RBP1_0_1 = kin.R_BP[1](0, 1);
  const auto RBP1_1_0 = kin.R_BP[1](1, 0);
  const auto RBP1_1_1 = kin.R_BP[1](1, 1);
  const T mc1_0_0 = Mk(0, 0);
  const T mc1_0_1 = Mk(0, 1);
  const T mc1_0_2 = Mk(0, 2);
  const T mc1_0_3 = Mk(0, 3);
  const T mc1_0_4 = Mk(0, 4);
  const T mc1_0_5 = Mk(0, 5);
  const T mc1_1_1 = Mk(1, 1);
  const T mc1_1_2 = Mk(1, 2);
  const T mc1_1_3 = Mk(1, 3);
  const T mc1_1_4 = Mk(1, 4);
  const T mc1_1_5 = Mk(1, 5);
  const T mc1_2_2 = Mk(2, 2);
  const T mc1_2_3 = Mk(2, 3);
  const T mc1_2_4 = Mk(2, 4);
  const T mc1_2_5 = Mk(2, 5);
  const T mc1_3_3 = Mk(3, 3);
  const T mc1_3_4 = Mk(3, 4);
  const T mc1_3_5 = Mk(3, 5);
  const T mc1_4_4 = Mk(4, 4);
  const T mc1_4_5 = Mk(4, 5);
  const T mc1_5_5 = Mk(5, 5);
  const T fc1_0 = gen[0];
  const T fc1_1 = gen[1];
  const T fc1_2 = gen[2];
  const T fc1_3 = gen[3];
  const T fc1_4 = gen[4];
  const T fc1_5 = gen[5];
  out.B(3, 3) = mc1_5_5;
  {  // the column of speed 3 up the ancestors
    const T wf[6] = {mc1_0_5, mc1_1_5, mc1_2_5, mc1_3_5, mc1_4_5, mc1_5_5};
    detail::walk_column<T>(kin, kWalkBodies, 2, 3, wf, out.B);
  }
  out.F[3] += fc1_5;
  const T x1_0_0 = RBP1_0_0*mc1_0_0 + RBP1_1_0*mc1_0_1;
  const T x1_0_1 = RBP1_0_1*mc1_0_0 + RBP1_1_1*mc1_0_1;
  const T x1_0_3 = RBP1_0_0*mc1_0_3 + RBP1_1_0*mc1_0_4;
  const T x1_0_4 = RBP1_0_1*mc1_0_3 + RBP1_1_1*mc1_0_4 - 0.5*mc1_0_2;
  const T x1_0_5 = 0.5*RBP1_0_1*mc1_0_0 + 0.5*RBP1_1_1*mc1_0_1 + mc1_0_5;
  const T x1_1_0 = RBP1_0_0*mc1_0_1 + RBP1_1_0*mc1_1_1;
  const T x1_1_1 = RBP1_0_1*mc1_0_1 + RBP1_1_1*mc1_1_1;
  const T x1_1_3 = RBP1_0_0*mc1_1_3 + RBP1_1_0*mc1_1_4;
  const T x1_1_4 = RBP1_0_1*mc1_1_3 + RBP1_1_1*mc1_1_4 - 0.5*mc1_1_2;
  const T x1_1_5 = 0.5*RBP1_0_1*mc1_0_1 + 0.5*RBP1_1_1*mc1_1_1 + mc1_1_5;
  const T x1_2_3 = RBP1_0_0*mc1_2_3 + RBP1_1_0*mc1_2_4;
  const T x1_2_4 = RBP1_0_1*mc1_2_3 + RBP1_1_1*mc1_2_4 - 0.5*mc1_2_2;
  const T x1_2_5 = 0.5*RBP1_0_1*mc1_0_2 + 0.5*RBP1_1_1*mc1_1_2 + mc1_2_5;
  const T x1_3_3 = RBP1_0_0*mc1_3_3 + RBP1_1_0*mc1_3_4;
  const T x1_3_4 = RBP1_0_1*mc1_3_3 + RBP1_1_1*mc1_3_4 - 0.5*mc1_2_3;
  const T x1_3_5 = 0.5*RBP1_0_1*mc1_0_3 + 0.5*RBP1_1_1*mc1_1_3 + mc1_3_5;
  const T x1_4_3 = RBP1_0_0*mc1_3_4 + RBP1_1_0*mc1_4_4;
  const T x1_4_4 = RBP1_0_1*mc1_3_4 + RBP1_1_1*mc1_4_4 - 0.5*mc1_2_4;
  const T x1_4_5 = 0.5*RBP1_0_1*mc1_0_4 + 0.5*RBP1_1_1*mc1_1_4 + mc1_4_5;
  const T x1_5_5 = 0.5*RBP1_0_1*mc1_0_5 + 0.5*RBP1_1_1*mc1_1_5 + mc1_5_5;
  Mkp(0, 0) += RBP1_0_0*x1_0_0 + RBP1_1_0*x1_1_0;
  Mkp(0, 1) += RBP1_0_0*x1_0_1 + RBP1_1_0*x1_1_1;
  Mkp(0, 2) += RBP1_0_0*mc1_0_2 + RBP1_1_0*mc1_1_2;
  Mkp(0, 3) += RBP1_0_0*x1_0_3 + RBP1_1_0*x1_1_3;
  Mkp(0, 4) += RBP1_0_0*x1_0_4 + RBP1_1_0*x1_1_4;
  Mkp(0, 5) += RBP1_0_0*x1_0_5 + RBP1_1_0*x1_1_5;
  Mkp(1, 1) += RBP1_0_1*x1_0_1 + RBP1_1_1*x1_1_1;
  Mkp(1, 2) += RBP1_0_1*mc1_0_2 + RBP1_1_1*mc1_1_2;
  Mkp(1, 3) += RBP1_0_1*x1_0_3 + RBP1_1_1*x1_1_3;
  Mkp(1, 4) += RBP1_0_1*x1_0_4 + RBP1_1_1*x1_1_4;
  Mkp(1, 5) += RBP1_0_1*x1_0_5 + RBP1_1_1*x1_1_5;
  Mkp(2, 2) += mc1_2_2;
  Mkp(2, 3) += x1_2_3;
  Mkp(2, 4) += x1_2_4;
  Mkp(2, 5) += x1_2_5;
  Mkp(3, 3) += RBP1_0_0*x1_3_3 + RBP1_1_0*x1_4_3;
  Mkp(3, 4) += RBP1_0_0*x1_3_4 + RBP1_1_0*x1_4_4;
  Mkp(3, 5) += RBP1_0_0*x1_3_5 + RBP1_1_0*x1_4_5;
  Mkp(4, 4) += RBP1_0_1*x1_3_4 + RBP1_1_1*x1_4_4 - 0.5*x1_2_4;
  Mkp(4, 5) += RBP1_0_1*x1_3_5 + RBP1_1_1*x1_4_5 - 0.5*x1_2_5;
  Mkp(5, 5) += 0.5*RBP1_0_1*x1_0_5 + 0.5*RBP1_1_1*x1_1_5 + x1_5_5;
  const T ft1_v0 = RBP1_0_0*fc1_0 + RBP1_1_0*fc1_1;
  const T ft1_v1 = RBP1_0_1*fc1_0 + RBP1_1_1*fc1_1;
  const T ft1_w0 = RBP1_0_0*fc1_3 + RBP1_1_0*fc1_4;
  const T ft1_w1 = RBP1_0_1*fc1_3 + RBP1_1_1*fc1_4 - 0.5*fc1_2;
  const T ft1_w2 = fc1_5 + 0.5*ft1_v1;
  genp[0] += ft1_v0;
  genp[1] += ft1_v1;
  genp[2] += fc1_2;
  genp[3] += ft1_w0;
  genp[4] += ft1_w1;
  genp[5] += ft1_w2;
}

// Body 1 (base), composite recursion: 276 operations.
template <class T>
void inward0(DynamicsT<T>& out, [[maybe_unused]] const int k, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& gen, [[maybe_unused]] const std::array<int, 6>& s) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto S0_0_3 = kin.S[0](0, 3);
  const auto S0_0_4 = kin.S[0](0, 4);
  const auto S0_0_5 = kin.S[0](0, 5);
  const auto S0_1_3 = kin.S[0](1, 3);
  const auto S0_1_4 = kin.S[0](1, 4);
  const auto S0_1_5 = kin.S[0](1, 5);
  const auto S0_2_3 = kin.S[0](2, 3);
  const auto S0_2_4 = kin.S[0](2, 4);
  const auto S0_2_5 = kin.S[0](2, 5);
  const auto S0_3_0 = kin.S[0](3, 0);
  const auto S0_3_1 = kin.S[0](3, 1);
  const auto S0_3_2 = kin.S[0](3, 2);
  const auto S0_4_0 = kin.S[0](4, 0);
  const auto S0_4_1 = kin.S[0](4, 1);
  const auto S0_4_2 = kin.S[0](4, 2);
  const auto S0_5_0 = kin.S[0](5, 0);
  const auto S0_5_1 = kin.S[0](5, 1);
  const auto S0_5_2 = kin.S[0](5, 2);
  const T mc0_0_0 = Mk(0, 0);
  const T mc0_0_1 = Mk(0, 1);
  const T mc0_0_2 = Mk(0, 2);
  const T mc0_0_3 = Mk(0, 3);
  const T mc0_0_4 = Mk(0, 4);
  const T mc0_0_5 = Mk(0, 5);
  const T mc0_1_1 = Mk(1, 1);
  const T mc0_1_2 = Mk(1, 2);
  const T mc0_1_3 = Mk(1, 3);
  const T mc0_1_4 = Mk(1, 4);
  const T mc0_1_5 = Mk(1, 5);
  const T mc0_2_2 = Mk(2, 2);
  const T mc0_2_3 = Mk(2, 3);
  const T mc0_2_4 = Mk(2, 4);
  const T mc0_2_5 = Mk(2, 5);
  const T mc0_3_3 = Mk(3, 3);
  const T mc0_3_4 = Mk(3, 4);
  const T mc0_3_5 = Mk(3, 5);
  const T mc0_4_4 = Mk(4, 4);
  const T mc0_4_5 = Mk(4, 5);
  const T mc0_5_5 = Mk(5, 5);
  const T fc0_0 = gen[0];
  const T fc0_1 = gen[1];
  const T fc0_2 = gen[2];
  const T fc0_3 = gen[3];
  const T fc0_4 = gen[4];
  const T fc0_5 = gen[5];
  const T cm0_0_3 = S0_3_0*mc0_3_3 + S0_4_0*mc0_3_4 + S0_5_0*mc0_3_5;
  const T cm0_0_4 = S0_3_0*mc0_3_4 + S0_4_0*mc0_4_4 + S0_5_0*mc0_4_5;
  const T cm0_0_5 = S0_3_0*mc0_3_5 + S0_4_0*mc0_4_5 + S0_5_0*mc0_5_5;
  out.B(0, 0) = S0_3_0*cm0_0_3 + S0_4_0*cm0_0_4 + S0_5_0*cm0_0_5;
  const T cm0_1_3 = S0_3_1*mc0_3_3 + S0_4_1*mc0_3_4 + S0_5_1*mc0_3_5;
  const T cm0_1_4 = S0_3_1*mc0_3_4 + S0_4_1*mc0_4_4 + S0_5_1*mc0_4_5;
  const T cm0_1_5 = S0_3_1*mc0_3_5 + S0_4_1*mc0_4_5 + S0_5_1*mc0_5_5;
  out.B(0, 1) = S0_3_0*cm0_1_3 + S0_4_0*cm0_1_4 + S0_5_0*cm0_1_5;
  out.B(1, 1) = S0_3_1*cm0_1_3 + S0_4_1*cm0_1_4 + S0_5_1*cm0_1_5;
  const T cm0_2_3 = S0_3_2*mc0_3_3 + S0_4_2*mc0_3_4 + S0_5_2*mc0_3_5;
  const T cm0_2_4 = S0_3_2*mc0_3_4 + S0_4_2*mc0_4_4 + S0_5_2*mc0_4_5;
  const T cm0_2_5 = S0_3_2*mc0_3_5 + S0_4_2*mc0_4_5 + S0_5_2*mc0_5_5;
  out.B(0, 2) = S0_3_0*cm0_2_3 + S0_4_0*cm0_2_4 + S0_5_0*cm0_2_5;
  out.B(1, 2) = S0_3_1*cm0_2_3 + S0_4_1*cm0_2_4 + S0_5_1*cm0_2_5;
  out.B(2, 2) = S0_3_2*cm0_2_3 + S0_4_2*cm0_2_4 + S0_5_2*cm0_2_5;
  const T cm0_3_0 = S0_0_3*mc0_0_0 + S0_1_3*mc0_0_1 + S0_2_3*mc0_0_2;
  const T cm0_3_1 = S0_0_3*mc0_0_1 + S0_1_3*mc0_1_1 + S0_2_3*mc0_1_2;
  const T cm0_3_2 = S0_0_3*mc0_0_2 + S0_1_3*mc0_1_2 + S0_2_3*mc0_2_2;
  const T cm0_3_3 = S0_0_3*mc0_0_3 + S0_1_3*mc0_1_3 + S0_2_3*mc0_2_3;
  const T cm0_3_4 = S0_0_3*mc0_0_4 + S0_1_3*mc0_1_4 + S0_2_3*mc0_2_4;
  const T cm0_3_5 = S0_0_3*mc0_0_5 + S0_1_3*mc0_1_5 + S0_2_3*mc0_2_5;
  out.B(0, 7) = S0_3_0*cm0_3_3 + S0_4_0*cm0_3_4 + S0_5_0*cm0_3_5;
  out.B(1, 7) = S0_3_1*cm0_3_3 + S0_4_1*cm0_3_4 + S0_5_1*cm0_3_5;
  out.B(2, 7) = S0_3_2*cm0_3_3 + S0_4_2*cm0_3_4 + S0_5_2*cm0_3_5;
  out.B(7, 7) = S0_0_3*cm0_3_0 + S0_1_3*cm0_3_1 + S0_2_3*cm0_3_2;
  const T cm0_4_0 = S0_0_4*mc0_0_0 + S0_1_4*mc0_0_1 + S0_2_4*mc0_0_2;
  const T cm0_4_1 = S0_0_4*mc0_0_1 + S0_1_4*mc0_1_1 + S0_2_4*mc0_1_2;
  const T cm0_4_2 = S0_0_4*mc0_0_2 + S0_1_4*mc0_1_2 + S0_2_4*mc0_2_2;
  const T cm0_4_3 = S0_0_4*mc0_0_3 + S0_1_4*mc0_1_3 + S0_2_4*mc0_2_3;
  const T cm0_4_4 = S0_0_4*mc0_0_4 + S0_1_4*mc0_1_4 + S0_2_4*mc0_2_4;
  const T cm0_4_5 = S0_0_4*mc0_0_5 + S0_1_4*mc0_1_5 + S0_2_4*mc0_2_5;
  out.B(0, 8) = S0_3_0*cm0_4_3 + S0_4_0*cm0_4_4 + S0_5_0*cm0_4_5;
  out.B(1, 8) = S0_3_1*cm0_4_3 + S0_4_1*cm0_4_4 + S0_5_1*cm0_4_5;
  out.B(2, 8) = S0_3_2*cm0_4_3 + S0_4_2*cm0_4_4 + S0_5_2*cm0_4_5;
  out.B(7, 8) = S0_0_3*cm0_4_0 + S0_1_3*cm0_4_1 + S0_2_3*cm0_4_2;
  out.B(8, 8) = S0_0_4*cm0_4_0 + S0_1_4*cm0_4_1 + S0_2_4*cm0_4_2;
  const T cm0_5_0 = S0_0_5*mc0_0_0 + S0_1_5*mc0_0_1 + S0_2_5*mc0_0_2;
  const T cm0_5_1 = S0_0_5*mc0_0_1 + S0_1_5*mc0_1_1 + S0_2_5*mc0_1_2;
  const T cm0_5_2 = S0_0_5*mc0_0_2 + S0_1_5*mc0_1_2 + S0_2_5*mc0_2_2;
  const T cm0_5_3 = S0_0_5*mc0_0_3 + S0_1_5*mc0_1_3 + S0_2_5*mc0_2_3;
  const T cm0_5_4 = S0_0_5*mc0_0_4 + S0_1_5*mc0_1_4 + S0_2_5*mc0_2_4;
  const T cm0_5_5 = S0_0_5*mc0_0_5 + S0_1_5*mc0_1_5 + S0_2_5*mc0_2_5;
  out.B(0, 9) = S0_3_0*cm0_5_3 + S0_4_0*cm0_5_4 + S0_5_0*cm0_5_5;
  out.B(1, 9) = S0_3_1*cm0_5_3 + S0_4_1*cm0_5_4 + S0_5_1*cm0_5_5;
  out.B(2, 9) = S0_3_2*cm0_5_3 + S0_4_2*cm0_5_4 + S0_5_2*cm0_5_5;
  out.B(7, 9) = S0_0_3*cm0_5_0 + S0_1_3*cm0_5_1 + S0_2_3*cm0_5_2;
  out.B(8, 9) = S0_0_4*cm0_5_0 + S0_1_4*cm0_5_1 + S0_2_4*cm0_5_2;
  out.B(9, 9) = S0_0_5*cm0_5_0 + S0_1_5*cm0_5_1 + S0_2_5*cm0_5_2;
  out.F[0] += S0_3_0*fc0_3 + S0_4_0*fc0_4 + S0_5_0*fc0_5;
  out.F[1] += S0_3_1*fc0_3 + S0_4_1*fc0_4 + S0_5_1*fc0_5;
  out.F[2] += S0_3_2*fc0_3 + S0_4_2*fc0_4 + S0_5_2*fc0_5;
  out.F[7] += S0_0_3*fc0_0 + S0_1_3*fc0_1 + S0_2_3*fc0_2;
  out.F[8] += S0_0_4*fc0_0 + S0_1_4*fc0_1 + S0_2_4*fc0_2;
  out.F[9] += S0_0_5*fc0_0 + S0_1_5*fc0_1 + S0_2_5*fc0_2;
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
  evaluate_steps::outward1(mb_, q, opt, out, 1, ws.Mk1, ws.gen1, inertia_pack_.data() + 15);
  evaluate_steps::outward2(mb_, q, opt, out, 2, ws.Mk2, ws.gen2, inertia_pack_.data() + 20);
  evaluate_steps::outward3(mb_, q, opt, out, 3, ws.Mk3, ws.gen3, inertia_pack_.data() + 29);
  evaluate_steps::inward3(out, 3, ws.Mk3, ws.gen3, ws.Mk0, ws.gen0, {{6}});
  evaluate_steps::inward2(out, 2, ws.Mk2, ws.gen2, ws.Mk1, ws.gen1, {{4, 5}});
  evaluate_steps::inward1(out, 1, ws.Mk1, ws.gen1, ws.Mk0, ws.gen0, {{3}});
  evaluate_steps::inward0(out, 0, ws.Mk0, ws.gen0, {{0, 1, 2, 7, 8, 9}});

  out.B.template triangularView<Eigen::StrictlyLower>() = out.B.transpose();

  // Reduced system: b y' = f with the prescribed accelerations on the right-hand side.
  out.b = out.B.template bottomRightCorner<kNy, kNy>();
  out.f = out.F.template tail<kNy>();
}

}  // namespace kanegen::generated::free_floating_tree_walk_loop
