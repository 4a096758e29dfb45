// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: double_pendulum
// Model content hash (SHA-256): 939673d6fce1e2d09117d64f92e59cddd914e2ab4e516b67e42ec8a723055430
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 27 (before CSE 40), dynamics 69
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

#include "double_pendulum/kinematics.hpp"

namespace kanegen::generated::double_pendulum {

namespace evaluate_steps {

// Body 1 (link1) on the way out: M_k and gen_k into the workspace, its energies, stiffness,
// membrane and damping forces into out. 4 operations for acc, v_B, w_B, g_B.
template <class T>
void outward0([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
              [[maybe_unused]] const EvalOptions& opt, DynamicsT<T>& out, [[maybe_unused]] const int k,
              [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk, Eigen::Matrix<T, 6, 1>& gen,
              [[maybe_unused]] const double* pk) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const Vec3T gravity(0.0, 0.0, -9.81);
  const auto R0_20 = kin.R_WB[0](2, 0);
  const auto R0_22 = kin.R_WB[0](2, 2);
  const auto w0_1 = kin.w_WB[0][1];
  const BodyModel& bm = mb_.bodies[0];
  [[maybe_unused]] const BodyInvariants& inv = *bm.invariants;  // what is not in pk (M_k's constant entries)
  const T wB0_1_0 = w0_1;
  const T gB0_0_0 = -9.81*R0_20;
  const T gB0_2_0 = -9.81*R0_22;
  const Vec3T w_B(0, wB0_1_0, 0);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 1 operations.
  const double i0_Js_1_1 = pk[0];  // inv.J_slab(1, 1)
  const double i0_X0_0_0 = pk[1];  // inv.X0(0, 0)
  const double i0_c0_0_0 = pk[2];  // inv.c0[0]
  const T c_0 = i0_c0_0_0;
  const T J_11 = i0_Js_1_1 + i0_X0_0_0;
  const Vec3T c_B(c_0, 0, 0);
  // gen_k = -h_k - M_k acc over the non-zero entries of M_k and acc (+ gravity).
  gen[0] = 0;
  gen[1] = 0;
  gen[2] = 0;
  gen[3] = 0;
  gen[4] = 0;
  gen[5] = 0;
  Mk(4, 4) = J_11;
  const Vec3T g_B(gB0_0_0, 0, gB0_2_0);
  gen.template head<3>() += inv.mass * g_B;
  gen.template segment<3>(3) += c_B.cross(g_B);
  if (opt.kinetic_energy) {
    const T nu4 = wB0_1_0;
    out.kinetic += 0.5 * (J_11*(nu4)*(nu4));
  }
  out.potential -= gravity.dot(inv.mass * kin.p_WBo[0] + kin.R_WB[0] * c_B);
}

// Body 2 (link2) on the way out: M_k and gen_k into the workspace, its energies, stiffness,
// membrane and damping forces into out. 16 operations for acc, v_B, w_B, g_B.
template <class T>
void outward1([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
              [[maybe_unused]] const EvalOptions& opt, DynamicsT<T>& out, [[maybe_unused]] const int k,
              [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk, Eigen::Matrix<T, 6, 1>& gen,
              [[maybe_unused]] const double* pk) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  using Vec3T = Eigen::Matrix<T, 3, 1>;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const Vec3T gravity(0.0, 0.0, -9.81);
  const auto R1_00 = kin.R_WB[1](0, 0);
  const auto R1_02 = kin.R_WB[1](0, 2);
  const auto R1_20 = kin.R_WB[1](2, 0);
  const auto R1_22 = kin.R_WB[1](2, 2);
  const auto a1_0 = kin.a_bias[1][0];
  const auto a1_2 = kin.a_bias[1][2];
  const auto v1_0 = kin.v_WBo[1][0];
  const auto v1_2 = kin.v_WBo[1][2];
  const auto w1_1 = kin.w_WB[1][1];
  const BodyModel& bm = mb_.bodies[1];
  [[maybe_unused]] const BodyInvariants& inv = *bm.invariants;  // what is not in pk (M_k's constant entries)
  const T acc1_0_0 = R1_00*a1_0 + R1_20*a1_2;
  const T acc1_2_0 = R1_02*a1_0 + R1_22*a1_2;
  const T vB1_0_0 = R1_00*v1_0 + R1_20*v1_2;
  const T vB1_2_0 = R1_02*v1_0 + R1_22*v1_2;
  const T wB1_1_0 = w1_1;
  const T gB1_0_0 = -9.81*R1_20;
  const T gB1_2_0 = -9.81*R1_22;
  const Vec3T w_B(0, wB1_1_0, 0);
  // M_k(eta) and h_k over the invariants' possibly non-zero entries: 4 operations.
  const T wB_1 = w_B[1];
  const double i1_Js_1_1 = pk[0];  // inv.J_slab(1, 1)
  const double i1_X0_0_0 = pk[1];  // inv.X0(0, 0)
  const double i1_c0_0_0 = pk[2];  // inv.c0[0]
  const T c_0 = i1_c0_0_0;
  const T J_11 = i1_Js_1_1 + i1_X0_0_0;
  const T h_0 = -i1_c0_0_0*(wB_1)*(wB_1);
  const Vec3T c_B(c_0, 0, 0);
  // gen_k = -h_k - M_k acc over the non-zero entries of M_k and acc (+ gravity).
  const T a0 = acc1_0_0;
  const T a2 = acc1_2_0;
  gen[0] = -a0*inv.mass - h_0;
  gen[1] = 0;
  gen[2] = -a2*inv.mass;
  gen[3] = 0;
  gen[4] = a2*c_0;
  gen[5] = 0;
  Mk(0, 0) = inv.mass;
  Mk(2, 2) = inv.mass;
  Mk(2, 4) = -c_0;
  Mk(4, 4) = J_11;
  const Vec3T g_B(gB1_0_0, 0, gB1_2_0);
  gen.template head<3>() += inv.mass * g_B;
  gen.template segment<3>(3) += c_B.cross(g_B);
  if (opt.kinetic_energy) {
    const T nu0 = vB1_0_0;
    const T nu2 = vB1_2_0;
    const T nu4 = wB1_1_0;
    out.kinetic += 0.5 * (J_11*(nu4)*(nu4) - 2.0*c_0*nu2*nu4 + inv.mass*(nu0)*(nu0) + inv.mass*(nu2)*(nu2));
  }
  out.potential -= gravity.dot(inv.mass * kin.p_WBo[1] + kin.R_WB[1] * c_B);
}

// Body 2 (link2), composite recursion: 19 operations.
template <class T>
void inward1(DynamicsT<T>& out, [[maybe_unused]] const int k, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mk,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& gen, [[maybe_unused]] Eigen::Matrix<T, 6, 6>& Mkp,
            [[maybe_unused]] Eigen::Matrix<T, 6, 1>& genp, [[maybe_unused]] const std::array<int, 1>& s) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out.kin;
  const auto RBP1_0_2 = kin.R_BP[1](0, 2);
  const auto RBP1_2_2 = kin.R_BP[1](2, 2);
  const T mc1_0_0 = Mk(0, 0);
  const T mc1_2_2 = Mk(2, 2);
  const T mc1_2_4 = Mk(2, 4);
  const T mc1_4_4 = Mk(4, 4);
  const T fc1_0 = gen[0];
  const T fc1_2 = gen[2];
  const T fc1_4 = gen[4];
  out.B(1, 1) = mc1_4_4;
  const T cw1_0_0v2 = RBP1_2_2*mc1_2_4;
  const T cw1_0_0w1 = -cw1_0_0v2 + mc1_4_4;
  out.B(0, 1) = cw1_0_0w1;
  out.F[1] += fc1_4;
  const T x1_0_4 = -RBP1_0_2*mc1_0_0;
  const T x1_2_4 = -RBP1_2_2*mc1_2_2 + mc1_2_4;
  const T x1_4_4 = -RBP1_2_2*mc1_2_4 + mc1_4_4;
  Mkp(4, 4) += -RBP1_0_2*x1_0_4 - RBP1_2_2*x1_2_4 + x1_4_4;
  const T ft1_v2 = RBP1_0_2*fc1_0 + RBP1_2_2*fc1_2;
  const T ft1_w1 = fc1_4 - ft1_v2;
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
  evaluate_steps::outward1(mb_, q, opt, out, 1, ws.Mk1, ws.gen1, inertia_pack_.data() + 3);
  evaluate_steps::inward1(out, 1, ws.Mk1, ws.gen1, ws.Mk0, ws.gen0, {{1}});
  evaluate_steps::inward0(out, 0, ws.Mk0, ws.gen0, {{0}});

  out.B.template triangularView<Eigen::StrictlyLower>() = out.B.transpose();

  // Reduced system: b y' = f with the prescribed accelerations on the right-hand side.
  out.b = out.B.template bottomRightCorner<kNy, kNy>();
  out.f = out.F.template tail<kNy>();
}

}  // namespace kanegen::generated::double_pendulum
