// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: double_pendulum
// Model content hash (SHA-256): 939673d6fce1e2d09117d64f92e59cddd914e2ab4e516b67e42ec8a723055430
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 27 (before CSE 36), dynamics 128
//
// Kane's equations by body (invariants method of runtime/src/engine/multibody_eval.cpp): P_k (body
// frame partials on the columns that can be non-zero), acc_k, w_B, g_B unrolled; M_k(eta), h_k
// unrolled over the inertia invariants' possibly non-zero entries (read from the model at run time,
// as body_inertia() computes them); stiffness, membrane and damping from the model's numeric data.
//
// The definition of GeneratedModel::evaluate<T>, included by dynamics.cpp (T = double) and dynamics_dual.cpp
// (T = Dual, the exact Jacobian): two translation units, compiled in parallel, and the sanitizer build instruments
// each as it needs.
#pragma once

#include "double_pendulum/kinematics.hpp"

namespace kanegen::generated::double_pendulum {

template <class T>
void GeneratedModel::evaluate(double t, const T* q, const T* y, const EvalOptions&, DynamicsT<T>& out) const {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  kinematics(t, q, y, out.kin);
  const KinematicsT<T>& kin = out.kin;
  out.B.setZero();
  out.F.setZero();
  out.kinetic = out.strain = out.potential = out.power_damping = out.power_loads = 0.0;
  const Vec3T gravity(0.0, 0.0, -9.81);
  const auto R0_20 = kin.R_WB[0](2, 0);
  const auto R0_22 = kin.R_WB[0](2, 2);
  const auto R1_00 = kin.R_WB[1](0, 0);
  const auto R1_02 = kin.R_WB[1](0, 2);
  const auto R1_20 = kin.R_WB[1](2, 0);
  const auto R1_22 = kin.R_WB[1](2, 2);
  const auto V1_0_0 = kin.V[1](0, 0);
  const auto V1_0_2 = kin.V[1](2, 0);
  const auto a1_0 = kin.a_bias[1][0];
  const auto a1_2 = kin.a_bias[1][2];
  const auto w0_1 = kin.w_WB[0][1];
  const auto w1_1 = kin.w_WB[1][1];

  {  // Body 1 (link1): 4 operations for P, acc, w_B, g_B.
    const BodyModel& bm = mb_.bodies[0];
    const BodyInvariants& inv = *bm.invariants;
    const T wB0_1_0 = w0_1;
    const T gB0_0_0 = -9.81*R0_20;
    const T gB0_2_0 = -9.81*R0_22;
    const Vec3T w_B(0, wB0_1_0, 0);
    // M_k(eta) and h_k over the invariants' possibly non-zero entries: 25 operations.
    const T wB_0 = w_B[0];
    const T wB_1 = w_B[1];
    const T wB_2 = w_B[2];
    const auto i0_Js_0_0 = inv.J_slab(0, 0);
    const auto i0_Js_1_1 = inv.J_slab(1, 1);
    const auto i0_Js_2_2 = inv.J_slab(2, 2);
    const auto i0_X0_0_0 = inv.X0(0, 0);
    const auto i0_c0_0_0 = inv.c0[0];
    const T tm0_0 = i0_Js_1_1 + i0_X0_0_0;
    const T tm0_1 = i0_c0_0_0*wB_0;
    const T tm0_2 = i0_Js_2_2 + i0_X0_0_0;
    const T tm0_3 = wB_0*wB_2;
    const T c_0 = i0_c0_0_0;
    const T J_11 = tm0_0;
    const T h_0 = -i0_c0_0_0*(wB_1)*(wB_1) - i0_c0_0_0*(wB_2)*(wB_2);
    const T h_1 = tm0_1*wB_1;
    const T h_2 = tm0_1*wB_2;
    const T h_3 = -tm0_0*wB_1*wB_2 + tm0_2*wB_1*wB_2;
    const T h_4 = i0_Js_0_0*tm0_3 - tm0_2*tm0_3;
    const T h_5 = -i0_Js_0_0*wB_0*wB_1 + tm0_0*wB_0*wB_1;
    const Vec3T c_B(c_0, 0, 0);
    // Kane's sums over the non-zero entries of P (the body's path speeds to (v, omega, eta') in body
    // components), M_k and acc only; B gets its upper triangle here.
    Eigen::Matrix<T, 6, 1> gen;
    gen[0] = -h_0;
    gen[1] = -h_1;
    gen[2] = -h_2;
    gen[3] = -h_3;
    gen[4] = -h_4;
    gen[5] = -h_5;
    const T ptm0_4 = J_11;
    out.B(0, 0) += ptm0_4;
    const Vec3T g_B(gB0_0_0, 0, gB0_2_0);
    gen.template head<3>() += inv.mass * g_B;
    gen.template segment<3>(3) += c_B.cross(g_B);
    out.F[0] += gen[4];
    const T nu4 = kin.u[0];
    out.kinetic += 0.5 * (J_11*(nu4)*(nu4));
    out.potential -= gravity.dot(inv.mass * kin.p_WBo[0] + kin.R_WB[0] * c_B);
  }

  {  // Body 2 (link2): 16 operations for P, acc, w_B, g_B.
    const BodyModel& bm = mb_.bodies[1];
    const BodyInvariants& inv = *bm.invariants;
    const T P1_0_0 = R1_00*V1_0_0 + R1_20*V1_0_2;
    const T P1_2_0 = R1_02*V1_0_0 + R1_22*V1_0_2;
    const T acc1_0_0 = R1_00*a1_0 + R1_20*a1_2;
    const T acc1_2_0 = R1_02*a1_0 + R1_22*a1_2;
    const T wB1_1_0 = w1_1;
    const T gB1_0_0 = -9.81*R1_20;
    const T gB1_2_0 = -9.81*R1_22;
    const Vec3T w_B(0, wB1_1_0, 0);
    // M_k(eta) and h_k over the invariants' possibly non-zero entries: 25 operations.
    const T wB_0 = w_B[0];
    const T wB_1 = w_B[1];
    const T wB_2 = w_B[2];
    const auto i1_Js_0_0 = inv.J_slab(0, 0);
    const auto i1_Js_1_1 = inv.J_slab(1, 1);
    const auto i1_Js_2_2 = inv.J_slab(2, 2);
    const auto i1_X0_0_0 = inv.X0(0, 0);
    const auto i1_c0_0_0 = inv.c0[0];
    const T tm1_0 = i1_Js_1_1 + i1_X0_0_0;
    const T tm1_1 = i1_c0_0_0*wB_0;
    const T tm1_2 = i1_Js_2_2 + i1_X0_0_0;
    const T tm1_3 = wB_0*wB_2;
    const T c_0 = i1_c0_0_0;
    const T J_11 = tm1_0;
    const T h_0 = -i1_c0_0_0*(wB_1)*(wB_1) - i1_c0_0_0*(wB_2)*(wB_2);
    const T h_1 = tm1_1*wB_1;
    const T h_2 = tm1_1*wB_2;
    const T h_3 = -tm1_0*wB_1*wB_2 + tm1_2*wB_1*wB_2;
    const T h_4 = i1_Js_0_0*tm1_3 - tm1_2*tm1_3;
    const T h_5 = -i1_Js_0_0*wB_0*wB_1 + tm1_0*wB_0*wB_1;
    const Vec3T c_B(c_0, 0, 0);
    // Kane's sums over the non-zero entries of P (the body's path speeds to (v, omega, eta') in body
    // components), M_k and acc only; B gets its upper triangle here.
    const T p0_0 = P1_0_0;
    const T p2_0 = P1_2_0;
    const T a0 = acc1_0_0;
    const T a2 = acc1_2_0;
    Eigen::Matrix<T, 6, 1> gen;
    gen[0] = -a0*inv.mass - h_0;
    gen[1] = -h_1;
    gen[2] = -a2*inv.mass - h_2;
    gen[3] = -h_3;
    gen[4] = a2*c_0 - h_4;
    gen[5] = -h_5;
    const T ptm0_0 = inv.mass*p0_0;
    const T ptm0_2 = -c_0 + inv.mass*p2_0;
    const T ptm0_4 = J_11 - c_0*p2_0;
    const T ptm1_4 = J_11;
    out.B(0, 0) += p0_0*ptm0_0 + p2_0*ptm0_2 + ptm0_4;
    out.B(0, 1) += ptm0_4;
    out.B(1, 1) += ptm1_4;
    const Vec3T g_B(gB1_0_0, 0, gB1_2_0);
    gen.template head<3>() += inv.mass * g_B;
    gen.template segment<3>(3) += c_B.cross(g_B);
    out.F[0] += gen[0]*p0_0 + gen[2]*p2_0 + gen[4];
    out.F[1] += gen[4];
    const T nu0 = kin.u[0]*p0_0;
    const T nu2 = kin.u[0]*p2_0;
    const T nu4 = kin.u[0] + kin.u[1];
    out.kinetic += 0.5 * (J_11*(nu4)*(nu4) - 2.0*c_0*nu2*nu4 + inv.mass*(nu0)*(nu0) + inv.mass*(nu2)*(nu2));
    out.potential -= gravity.dot(inv.mass * kin.p_WBo[1] + kin.R_WB[1] * c_B);
  }

  out.B.template triangularView<Eigen::StrictlyLower>() = out.B.transpose();

  // Reduced system: b y' = f with the prescribed accelerations on the right-hand side.
  out.b = out.B.template bottomRightCorner<kNy, kNy>();
  out.f = out.F.template tail<kNy>();
}

}  // namespace kanegen::generated::double_pendulum
