// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: space_manipulator
// Model content hash (SHA-256): 2b1b0102d19b054fe57209066b386e14f2c62da25f58afd9661d88124fd39995
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 107 (before CSE 176), dynamics 128
//
// Kane's equations by body (invariants method of runtime/src/engine/multibody_eval.cpp): P_k (body
// frame partials on the columns that can be non-zero), acc_k, w_B, g_B unrolled; M_k(eta), h_k from
// the runtime's body_inertia(); stiffness, membrane and damping from the model's numeric data.
#include "space_manipulator/kinematics.hpp"

#include <cmath>

#include "kanegen/engine/membrane.hpp"

namespace kanegen::generated::space_manipulator {

Dynamics::Dynamics(const GeneratedModel& model) {
  for (const BodyModel& bm : model.model().bodies) terms.emplace_back(bm.n_modes);
}

void GeneratedModel::evaluate(double t, const double* q, const double* y, const EvalOptions& opt, Dynamics& out) const {
  kinematics(t, q, y, out.kin);
  const Kinematics& kin = out.kin;
  out.B.setZero();
  out.F.setZero();
  out.kinetic = out.strain = out.potential = out.power_damping = out.power_loads = 0.0;
  const Eigen::Map<const Eigen::VectorXd> no_modes(nullptr, 0);
  (void)opt;
  (void)no_modes;
  const double R1_00 = kin.R_WB[1](0, 0);
  const double R1_01 = kin.R_WB[1](0, 1);
  const double R1_02 = kin.R_WB[1](0, 2);
  const double R1_10 = kin.R_WB[1](1, 0);
  const double R1_11 = kin.R_WB[1](1, 1);
  const double R1_20 = kin.R_WB[1](2, 0);
  const double R1_21 = kin.R_WB[1](2, 1);
  const double R1_22 = kin.R_WB[1](2, 2);
  const double R2_00 = kin.R_WB[2](0, 0);
  const double R2_01 = kin.R_WB[2](0, 1);
  const double R2_02 = kin.R_WB[2](0, 2);
  const double R2_10 = kin.R_WB[2](1, 0);
  const double R2_11 = kin.R_WB[2](1, 1);
  const double R2_20 = kin.R_WB[2](2, 0);
  const double R2_21 = kin.R_WB[2](2, 1);
  const double R2_22 = kin.R_WB[2](2, 2);
  const double V1_0_0 = kin.V[1](0, 0);
  const double V1_0_2 = kin.V[1](2, 0);
  const double V2_0_0 = kin.V[2](0, 0);
  const double V2_0_2 = kin.V[2](2, 0);
  const double V2_1_0 = kin.V[2](0, 1);
  const double V2_1_1 = kin.V[2](1, 1);
  const double V2_1_2 = kin.V[2](2, 1);
  const double W1_1_0 = kin.W[1](0, 1);
  const double W1_1_2 = kin.W[1](2, 1);
  const double W2_1_0 = kin.W[2](0, 1);
  const double W2_1_2 = kin.W[2](2, 1);
  const double W2_2_0 = kin.W[2](0, 2);
  const double W2_2_2 = kin.W[2](2, 2);
  const double a1_0 = kin.a_bias[1][0];
  const double a1_2 = kin.a_bias[1][2];
  const double a2_0 = kin.a_bias[2][0];
  const double a2_1 = kin.a_bias[2][1];
  const double a2_2 = kin.a_bias[2][2];
  const double al1_0 = kin.alpha_bias[1][0];
  const double al1_2 = kin.alpha_bias[1][2];
  const double al2_0 = kin.alpha_bias[2][0];
  const double al2_1 = kin.alpha_bias[2][1];
  const double al2_2 = kin.alpha_bias[2][2];
  const double w0_1 = kin.w_WB[0][1];
  const double w1_0 = kin.w_WB[1][0];
  const double w1_1 = kin.w_WB[1][1];
  const double w1_2 = kin.w_WB[1][2];
  const double w2_0 = kin.w_WB[2][0];
  const double w2_1 = kin.w_WB[2][1];
  const double w2_2 = kin.w_WB[2][2];

  {  // Body 1 (link1): 0 operations for P, acc, w_B.
    constexpr int kCols[1] = {0};
    const BodyModel& bm = mb_.bodies[0];
    const BodyInvariants& inv = *bm.invariants;
    const double wB0_1_0 = w0_1;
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
  }

  {  // Body 2 (link2): 49 operations for P, acc, w_B.
    constexpr int kCols[2] = {0, 1};
    const BodyModel& bm = mb_.bodies[1];
    const BodyInvariants& inv = *bm.invariants;
    const double P1_0_0 = R1_00*V1_0_0 + R1_20*V1_0_2;
    const double P1_1_0 = R1_01*V1_0_0 + R1_21*V1_0_2;
    const double P1_2_0 = R1_02*V1_0_0 + R1_22*V1_0_2;
    const double P1_3_0 = R1_10;
    const double P1_3_1 = R1_00*W1_1_0 + R1_20*W1_1_2;
    const double P1_4_0 = R1_11;
    const double P1_4_1 = R1_01*W1_1_0 + R1_21*W1_1_2;
    const double P1_5_1 = R1_02*W1_1_0 + R1_22*W1_1_2;
    const double acc1_0_0 = R1_00*a1_0 + R1_20*a1_2;
    const double acc1_1_0 = R1_01*a1_0 + R1_21*a1_2;
    const double acc1_2_0 = R1_02*a1_0 + R1_22*a1_2;
    const double acc1_3_0 = R1_00*al1_0 + R1_20*al1_2;
    const double acc1_4_0 = R1_01*al1_0 + R1_21*al1_2;
    const double acc1_5_0 = R1_02*al1_0 + R1_22*al1_2;
    const double wB1_0_0 = R1_00*w1_0 + R1_10*w1_1 + R1_20*w1_2;
    const double wB1_1_0 = R1_01*w1_0 + R1_11*w1_1 + R1_21*w1_2;
    const double wB1_2_0 = R1_02*w1_0 + R1_22*w1_2;
    Eigen::Matrix<double, 6, 2> P;
    P.setZero();
    Eigen::Matrix<double, 6, 1> acc;
    acc.setZero();
    P(0, 0) = P1_0_0;
    P(1, 0) = P1_1_0;
    P(2, 0) = P1_2_0;
    P(3, 0) = P1_3_0;
    P(3, 1) = P1_3_1;
    P(4, 0) = P1_4_0;
    P(4, 1) = P1_4_1;
    P(5, 1) = P1_5_1;
    acc[0] = acc1_0_0;
    acc[1] = acc1_1_0;
    acc[2] = acc1_2_0;
    acc[3] = acc1_3_0;
    acc[4] = acc1_4_0;
    acc[5] = acc1_5_0;
    const Vec3 w_B(wB1_0_0, wB1_1_0, wB1_2_0);
    BodyInertiaTerms& bt = out.terms[1];
    body_inertia(inv, no_modes, no_modes, w_B, bt);
    const Eigen::Map<const Eigen::Matrix<double, 6, 6>> Mk(bt.M.data());
    Eigen::Matrix<double, 6, 1> gen = -Eigen::Map<const Eigen::Matrix<double, 6, 1>>(bt.h.data());
    gen.noalias() -= Mk * acc;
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
  }

  {  // Body 3 (flex): 79 operations for P, acc, w_B.
    constexpr int kCols[12] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
    const BodyModel& bm = mb_.bodies[2];
    const BodyInvariants& inv = *bm.invariants;
    const double P2_0_0 = R2_00*V2_0_0 + R2_20*V2_0_2;
    const double P2_0_1 = R2_00*V2_1_0 + R2_10*V2_1_1 + R2_20*V2_1_2;
    const double P2_1_0 = R2_01*V2_0_0 + R2_21*V2_0_2;
    const double P2_1_1 = R2_01*V2_1_0 + R2_11*V2_1_1 + R2_21*V2_1_2;
    const double P2_2_0 = R2_02*V2_0_0 + R2_22*V2_0_2;
    const double P2_2_1 = R2_02*V2_1_0 + R2_22*V2_1_2;
    const double P2_3_0 = R2_10;
    const double P2_3_1 = R2_00*W2_1_0 + R2_20*W2_1_2;
    const double P2_3_2 = R2_00*W2_2_0 + R2_20*W2_2_2;
    const double P2_4_0 = R2_11;
    const double P2_4_1 = R2_01*W2_1_0 + R2_21*W2_1_2;
    const double P2_4_2 = R2_01*W2_2_0 + R2_21*W2_2_2;
    const double P2_5_1 = R2_02*W2_1_0 + R2_22*W2_1_2;
    const double P2_5_2 = R2_02*W2_2_0 + R2_22*W2_2_2;
    const double acc2_0_0 = R2_00*a2_0 + R2_10*a2_1 + R2_20*a2_2;
    const double acc2_1_0 = R2_01*a2_0 + R2_11*a2_1 + R2_21*a2_2;
    const double acc2_2_0 = R2_02*a2_0 + R2_22*a2_2;
    const double acc2_3_0 = R2_00*al2_0 + R2_10*al2_1 + R2_20*al2_2;
    const double acc2_4_0 = R2_01*al2_0 + R2_11*al2_1 + R2_21*al2_2;
    const double acc2_5_0 = R2_02*al2_0 + R2_22*al2_2;
    const double wB2_0_0 = R2_00*w2_0 + R2_10*w2_1 + R2_20*w2_2;
    const double wB2_1_0 = R2_01*w2_0 + R2_11*w2_1 + R2_21*w2_2;
    const double wB2_2_0 = R2_02*w2_0 + R2_22*w2_2;
    Eigen::Matrix<double, 15, 12> P;
    P.setZero();
    Eigen::Matrix<double, 15, 1> acc;
    acc.setZero();
    P(0, 0) = P2_0_0;
    P(0, 1) = P2_0_1;
    P(1, 0) = P2_1_0;
    P(1, 1) = P2_1_1;
    P(2, 0) = P2_2_0;
    P(2, 1) = P2_2_1;
    P(3, 0) = P2_3_0;
    P(3, 1) = P2_3_1;
    P(3, 2) = P2_3_2;
    P(4, 0) = P2_4_0;
    P(4, 1) = P2_4_1;
    P(4, 2) = P2_4_2;
    P(5, 1) = P2_5_1;
    P(5, 2) = P2_5_2;
    P(6, 3) = 1.0;
    P(7, 4) = 1.0;
    P(8, 5) = 1.0;
    P(9, 6) = 1.0;
    P(10, 7) = 1.0;
    P(11, 8) = 1.0;
    P(12, 9) = 1.0;
    P(13, 10) = 1.0;
    P(14, 11) = 1.0;
    acc[0] = acc2_0_0;
    acc[1] = acc2_1_0;
    acc[2] = acc2_2_0;
    acc[3] = acc2_3_0;
    acc[4] = acc2_4_0;
    acc[5] = acc2_5_0;
    const Vec3 w_B(wB2_0_0, wB2_1_0, wB2_2_0);
    const Eigen::Map<const Eigen::Matrix<double, 9, 1>> eta(q + 0);
    const Eigen::Matrix<double, 9, 1> etad = kin.u.segment<9>(3);
    BodyInertiaTerms& bt = out.terms[2];
    body_inertia(inv, eta, etad, w_B, bt);
    const Eigen::Map<const Eigen::Matrix<double, 15, 15>> Mk(bt.M.data());
    Eigen::Matrix<double, 15, 1> gen = -Eigen::Map<const Eigen::Matrix<double, 15, 1>>(bt.h.data());
    gen.noalias() -= Mk * acc;
    const Eigen::Matrix<double, 12, 15> PtM = P.transpose() * Mk;
    const Eigen::Matrix<double, 12, 12> Bk = PtM * P;
    const Eigen::Matrix<double, 12, 1> Fk = P.transpose() * gen;
    Eigen::Matrix<double, 12, 1> u_cols;
    for (int a = 0; a < 12; ++a) {
      u_cols[a] = kin.u[kCols[a]];
      out.F[kCols[a]] += Fk[a];
      for (int c = 0; c < 12; ++c) out.B(kCols[a], kCols[c]) += Bk(a, c);
    }
    const Eigen::Matrix<double, 15, 1> nu = P * u_cols;
    out.kinetic += 0.5 * nu.dot(Mk * nu);

    // Stiffness, geometric stiffening (gradient of the membrane energy), damping: numeric model data.
    const BeamModalData& md = *bm.modal;
    Eigen::Matrix<double, 9, 1> g = Eigen::Map<const Eigen::Matrix<double, 9, 9>>(md.K.data()) * eta;
    out.strain += 0.5 * eta.dot(g);
    if (opt.geometric_stiffening) {
      Eigen::Matrix<double, 9, 1> scratch;
      add_membrane_forces(bm, opt.membrane, eta, g, out.strain, scratch);
    }
    out.F.segment<9>(3) -= g;
    for (int r = 0; r < 9; ++r) {
      const double damp = md.damping[r] * etad[r];
      out.F[3 + r] -= damp;
      out.power_damping -= damp * etad[r];
    }
  }

  // Reduced system: b y' = f with the prescribed accelerations on the right-hand side.
  out.f[0] = out.F[3] - out.B(3, 0) * kin.ud_p[0] - out.B(3, 1) * kin.ud_p[1] - out.B(3, 2) * kin.ud_p[2];
  out.b(0, 0) = out.B(3, 3);
  out.b(0, 1) = out.B(3, 4);
  out.b(0, 2) = out.B(3, 5);
  out.b(0, 3) = out.B(3, 6);
  out.b(0, 4) = out.B(3, 7);
  out.b(0, 5) = out.B(3, 8);
  out.b(0, 6) = out.B(3, 9);
  out.b(0, 7) = out.B(3, 10);
  out.b(0, 8) = out.B(3, 11);
  out.f[1] = out.F[4] - out.B(4, 0) * kin.ud_p[0] - out.B(4, 1) * kin.ud_p[1] - out.B(4, 2) * kin.ud_p[2];
  out.b(1, 0) = out.B(4, 3);
  out.b(1, 1) = out.B(4, 4);
  out.b(1, 2) = out.B(4, 5);
  out.b(1, 3) = out.B(4, 6);
  out.b(1, 4) = out.B(4, 7);
  out.b(1, 5) = out.B(4, 8);
  out.b(1, 6) = out.B(4, 9);
  out.b(1, 7) = out.B(4, 10);
  out.b(1, 8) = out.B(4, 11);
  out.f[2] = out.F[5] - out.B(5, 0) * kin.ud_p[0] - out.B(5, 1) * kin.ud_p[1] - out.B(5, 2) * kin.ud_p[2];
  out.b(2, 0) = out.B(5, 3);
  out.b(2, 1) = out.B(5, 4);
  out.b(2, 2) = out.B(5, 5);
  out.b(2, 3) = out.B(5, 6);
  out.b(2, 4) = out.B(5, 7);
  out.b(2, 5) = out.B(5, 8);
  out.b(2, 6) = out.B(5, 9);
  out.b(2, 7) = out.B(5, 10);
  out.b(2, 8) = out.B(5, 11);
  out.f[3] = out.F[6] - out.B(6, 0) * kin.ud_p[0] - out.B(6, 1) * kin.ud_p[1] - out.B(6, 2) * kin.ud_p[2];
  out.b(3, 0) = out.B(6, 3);
  out.b(3, 1) = out.B(6, 4);
  out.b(3, 2) = out.B(6, 5);
  out.b(3, 3) = out.B(6, 6);
  out.b(3, 4) = out.B(6, 7);
  out.b(3, 5) = out.B(6, 8);
  out.b(3, 6) = out.B(6, 9);
  out.b(3, 7) = out.B(6, 10);
  out.b(3, 8) = out.B(6, 11);
  out.f[4] = out.F[7] - out.B(7, 0) * kin.ud_p[0] - out.B(7, 1) * kin.ud_p[1] - out.B(7, 2) * kin.ud_p[2];
  out.b(4, 0) = out.B(7, 3);
  out.b(4, 1) = out.B(7, 4);
  out.b(4, 2) = out.B(7, 5);
  out.b(4, 3) = out.B(7, 6);
  out.b(4, 4) = out.B(7, 7);
  out.b(4, 5) = out.B(7, 8);
  out.b(4, 6) = out.B(7, 9);
  out.b(4, 7) = out.B(7, 10);
  out.b(4, 8) = out.B(7, 11);
  out.f[5] = out.F[8] - out.B(8, 0) * kin.ud_p[0] - out.B(8, 1) * kin.ud_p[1] - out.B(8, 2) * kin.ud_p[2];
  out.b(5, 0) = out.B(8, 3);
  out.b(5, 1) = out.B(8, 4);
  out.b(5, 2) = out.B(8, 5);
  out.b(5, 3) = out.B(8, 6);
  out.b(5, 4) = out.B(8, 7);
  out.b(5, 5) = out.B(8, 8);
  out.b(5, 6) = out.B(8, 9);
  out.b(5, 7) = out.B(8, 10);
  out.b(5, 8) = out.B(8, 11);
  out.f[6] = out.F[9] - out.B(9, 0) * kin.ud_p[0] - out.B(9, 1) * kin.ud_p[1] - out.B(9, 2) * kin.ud_p[2];
  out.b(6, 0) = out.B(9, 3);
  out.b(6, 1) = out.B(9, 4);
  out.b(6, 2) = out.B(9, 5);
  out.b(6, 3) = out.B(9, 6);
  out.b(6, 4) = out.B(9, 7);
  out.b(6, 5) = out.B(9, 8);
  out.b(6, 6) = out.B(9, 9);
  out.b(6, 7) = out.B(9, 10);
  out.b(6, 8) = out.B(9, 11);
  out.f[7] = out.F[10] - out.B(10, 0) * kin.ud_p[0] - out.B(10, 1) * kin.ud_p[1] - out.B(10, 2) * kin.ud_p[2];
  out.b(7, 0) = out.B(10, 3);
  out.b(7, 1) = out.B(10, 4);
  out.b(7, 2) = out.B(10, 5);
  out.b(7, 3) = out.B(10, 6);
  out.b(7, 4) = out.B(10, 7);
  out.b(7, 5) = out.B(10, 8);
  out.b(7, 6) = out.B(10, 9);
  out.b(7, 7) = out.B(10, 10);
  out.b(7, 8) = out.B(10, 11);
  out.f[8] = out.F[11] - out.B(11, 0) * kin.ud_p[0] - out.B(11, 1) * kin.ud_p[1] - out.B(11, 2) * kin.ud_p[2];
  out.b(8, 0) = out.B(11, 3);
  out.b(8, 1) = out.B(11, 4);
  out.b(8, 2) = out.B(11, 5);
  out.b(8, 3) = out.B(11, 6);
  out.b(8, 4) = out.B(11, 7);
  out.b(8, 5) = out.B(11, 8);
  out.b(8, 6) = out.B(11, 9);
  out.b(8, 7) = out.B(11, 10);
  out.b(8, 8) = out.B(11, 11);
}

}  // namespace kanegen::generated::space_manipulator
