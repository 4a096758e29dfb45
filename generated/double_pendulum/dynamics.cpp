// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: double_pendulum
// Model content hash (SHA-256): 939673d6fce1e2d09117d64f92e59cddd914e2ab4e516b67e42ec8a723055430
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 27 (before CSE 36), dynamics 20
//
// Kane's equations by body (invariants method of runtime/src/engine/multibody_eval.cpp): P_k (body
// frame partials on the columns that can be non-zero), acc_k, w_B, g_B unrolled; M_k(eta), h_k from
// the runtime's body_inertia(); stiffness, membrane and damping from the model's numeric data.
#include "double_pendulum/kinematics.hpp"

#include <cmath>

#include "kanegen/engine/membrane.hpp"

namespace kanegen::generated::double_pendulum {

Dynamics::Dynamics(const GeneratedModel& model) {
  for (const BodyModel& bm : model.model().bodies) terms.emplace_back(bm.n_modes);
}

void GeneratedModel::evaluate(double t, const double* q, const double* y, const EvalOptions& opt, Dynamics& out) const {
  kinematics(t, q, y, out.kin);
  const Kinematics& kin = out.kin;
  out.B.setZero();
  out.F.setZero();
  out.kinetic = out.strain = out.potential = out.power_damping = out.power_loads = 0.0;
  const Vec3 gravity(0.0, 0.0, -9.81);
  const Eigen::Map<const Eigen::VectorXd> no_modes(nullptr, 0);
  (void)opt;
  (void)no_modes;
  const double R0_20 = kin.R_WB[0](2, 0);
  const double R0_22 = kin.R_WB[0](2, 2);
  const double R1_00 = kin.R_WB[1](0, 0);
  const double R1_02 = kin.R_WB[1](0, 2);
  const double R1_20 = kin.R_WB[1](2, 0);
  const double R1_22 = kin.R_WB[1](2, 2);
  const double V1_0_0 = kin.V[1](0, 0);
  const double V1_0_2 = kin.V[1](2, 0);
  const double a1_0 = kin.a_bias[1][0];
  const double a1_2 = kin.a_bias[1][2];
  const double w0_1 = kin.w_WB[0][1];
  const double w1_1 = kin.w_WB[1][1];

  {  // Body 1 (link1): 4 operations for P, acc, w_B, g_B.
    constexpr int kCols[1] = {0};
    const BodyModel& bm = mb_.bodies[0];
    const BodyInvariants& inv = *bm.invariants;
    const double wB0_1_0 = w0_1;
    const double gB0_0_0 = -9.81*R0_20;
    const double gB0_2_0 = -9.81*R0_22;
    Eigen::Matrix<double, 6, 1> P;
    P.setZero();
    Eigen::Matrix<double, 6, 1> acc;
    acc.setZero();
    P(4, 0) = 1.0;
    const Vec3 w_B(0, wB0_1_0, 0);
    BodyInertiaTerms& bt = out.terms[0];
    body_inertia(inv, no_modes, no_modes, w_B, bt);
    const Eigen::Map<const Eigen::Matrix<double, 6, 6>> Mk(bt.M.data());
    Eigen::Matrix<double, 6, 1> gen = -Eigen::Map<const Eigen::Matrix<double, 6, 1>>(bt.h.data());
    gen.noalias() -= Mk * acc;
    const Vec3 g_B(gB0_0_0, 0, gB0_2_0);
    gen.head<3>() += inv.mass * g_B;
    gen.segment<3>(3) += bt.c.cross(g_B);
    const Eigen::Matrix<double, 1, 6> PtM = P.transpose() * Mk;
    const Eigen::Matrix<double, 1, 1> Bk = PtM * P;
    const Eigen::Matrix<double, 1, 1> Fk = P.transpose() * gen;
    Eigen::Matrix<double, 1, 1> u_cols;
    for (int a = 0; a < 1; ++a) {
      u_cols[a] = kin.u[kCols[a]];
      out.F[kCols[a]] += Fk[a];
      for (int c = 0; c < 1; ++c) out.B(kCols[a], kCols[c]) += Bk(a, c);
    }
    const Eigen::Matrix<double, 6, 1> nu = P * u_cols;
    out.kinetic += 0.5 * nu.dot(Mk * nu);
    out.potential -= gravity.dot(inv.mass * kin.p_WBo[0] + kin.R_WB[0] * bt.c);
  }

  {  // Body 2 (link2): 16 operations for P, acc, w_B, g_B.
    constexpr int kCols[2] = {0, 1};
    const BodyModel& bm = mb_.bodies[1];
    const BodyInvariants& inv = *bm.invariants;
    const double P1_0_0 = R1_00*V1_0_0 + R1_20*V1_0_2;
    const double P1_2_0 = R1_02*V1_0_0 + R1_22*V1_0_2;
    const double acc1_0_0 = R1_00*a1_0 + R1_20*a1_2;
    const double acc1_2_0 = R1_02*a1_0 + R1_22*a1_2;
    const double wB1_1_0 = w1_1;
    const double gB1_0_0 = -9.81*R1_20;
    const double gB1_2_0 = -9.81*R1_22;
    Eigen::Matrix<double, 6, 2> P;
    P.setZero();
    Eigen::Matrix<double, 6, 1> acc;
    acc.setZero();
    P(0, 0) = P1_0_0;
    P(2, 0) = P1_2_0;
    P(4, 0) = 1.0;
    P(4, 1) = 1.0;
    acc[0] = acc1_0_0;
    acc[2] = acc1_2_0;
    const Vec3 w_B(0, wB1_1_0, 0);
    BodyInertiaTerms& bt = out.terms[1];
    body_inertia(inv, no_modes, no_modes, w_B, bt);
    const Eigen::Map<const Eigen::Matrix<double, 6, 6>> Mk(bt.M.data());
    Eigen::Matrix<double, 6, 1> gen = -Eigen::Map<const Eigen::Matrix<double, 6, 1>>(bt.h.data());
    gen.noalias() -= Mk * acc;
    const Vec3 g_B(gB1_0_0, 0, gB1_2_0);
    gen.head<3>() += inv.mass * g_B;
    gen.segment<3>(3) += bt.c.cross(g_B);
    const Eigen::Matrix<double, 2, 6> PtM = P.transpose() * Mk;
    const Eigen::Matrix<double, 2, 2> Bk = PtM * P;
    const Eigen::Matrix<double, 2, 1> Fk = P.transpose() * gen;
    Eigen::Matrix<double, 2, 1> u_cols;
    for (int a = 0; a < 2; ++a) {
      u_cols[a] = kin.u[kCols[a]];
      out.F[kCols[a]] += Fk[a];
      for (int c = 0; c < 2; ++c) out.B(kCols[a], kCols[c]) += Bk(a, c);
    }
    const Eigen::Matrix<double, 6, 1> nu = P * u_cols;
    out.kinetic += 0.5 * nu.dot(Mk * nu);
    out.potential -= gravity.dot(inv.mass * kin.p_WBo[1] + kin.R_WB[1] * bt.c);
  }

  // Reduced system: b y' = f with the prescribed accelerations on the right-hand side.
  out.f[0] = out.F[0];
  out.b(0, 0) = out.B(0, 0);
  out.b(0, 1) = out.B(0, 1);
  out.f[1] = out.F[1];
  out.b(1, 0) = out.B(1, 0);
  out.b(1, 1) = out.B(1, 1);
}

}  // namespace kanegen::generated::double_pendulum
