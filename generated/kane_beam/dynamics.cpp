// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: kane_beam
// Model content hash (SHA-256): ca83ad7f541b13a7e43b2843afda21dcdf9ce3f6f08f50e2d122fbb507168c7b
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 3 (before CSE 5), dynamics 0
//
// Kane's equations by body (invariants method of runtime/src/engine/multibody_eval.cpp): P_k (body
// frame partials on the columns that can be non-zero), acc_k, w_B, g_B unrolled; M_k(eta), h_k from
// the runtime's body_inertia(); stiffness, membrane and damping from the model's numeric data.
#include "kane_beam/kinematics.hpp"

#include <cmath>

#include "kanegen/engine/membrane.hpp"

namespace kanegen::generated::kane_beam {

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
  const double w0_2 = kin.w_WB[0][2];
  const double w1_2 = kin.w_WB[1][2];

  {  // Body 1 (hub): 0 operations for P, acc, w_B.
    constexpr int kCols[1] = {0};
    const BodyModel& bm = mb_.bodies[0];
    const BodyInvariants& inv = *bm.invariants;
    const double wB0_2_0 = w0_2;
    Eigen::Matrix<double, 6, 1> P;
    P.setZero();
    Eigen::Matrix<double, 6, 1> acc;
    acc.setZero();
    P(5, 0) = 1.0;
    const Vec3 w_B(0, 0, wB0_2_0);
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

  {  // Body 2 (beam): 0 operations for P, acc, w_B.
    constexpr int kCols[9] = {0, 1, 2, 3, 4, 5, 6, 7, 8};
    const BodyModel& bm = mb_.bodies[1];
    const BodyInvariants& inv = *bm.invariants;
    const double wB1_2_0 = w1_2;
    Eigen::Matrix<double, 14, 9> P;
    P.setZero();
    Eigen::Matrix<double, 14, 1> acc;
    acc.setZero();
    P(5, 0) = 1.0;
    P(6, 1) = 1.0;
    P(7, 2) = 1.0;
    P(8, 3) = 1.0;
    P(9, 4) = 1.0;
    P(10, 5) = 1.0;
    P(11, 6) = 1.0;
    P(12, 7) = 1.0;
    P(13, 8) = 1.0;
    const Vec3 w_B(0, 0, wB1_2_0);
    const Eigen::Map<const Eigen::Matrix<double, 8, 1>> eta(q + 0);
    const Eigen::Matrix<double, 8, 1> etad = kin.u.segment<8>(1);
    BodyInertiaTerms& bt = out.terms[1];
    body_inertia(inv, eta, etad, w_B, bt);
    const Eigen::Map<const Eigen::Matrix<double, 14, 14>> Mk(bt.M.data());
    Eigen::Matrix<double, 14, 1> gen = -Eigen::Map<const Eigen::Matrix<double, 14, 1>>(bt.h.data());
    gen.noalias() -= Mk * acc;
    const Eigen::Matrix<double, 9, 14> PtM = P.transpose() * Mk;
    const Eigen::Matrix<double, 9, 9> Bk = PtM * P;
    const Eigen::Matrix<double, 9, 1> Fk = P.transpose() * gen;
    Eigen::Matrix<double, 9, 1> u_cols;
    for (int a = 0; a < 9; ++a) {
      u_cols[a] = kin.u[kCols[a]];
      out.F[kCols[a]] += Fk[a];
      for (int c = 0; c < 9; ++c) out.B(kCols[a], kCols[c]) += Bk(a, c);
    }
    const Eigen::Matrix<double, 14, 1> nu = P * u_cols;
    out.kinetic += 0.5 * nu.dot(Mk * nu);

    // Stiffness, geometric stiffening (gradient of the membrane energy), damping: numeric model data.
    const BeamModalData& md = *bm.modal;
    Eigen::Matrix<double, 8, 1> g = Eigen::Map<const Eigen::Matrix<double, 8, 8>>(md.K.data()) * eta;
    out.strain += 0.5 * eta.dot(g);
    if (opt.geometric_stiffening) {
      Eigen::Matrix<double, 8, 1> scratch;
      add_membrane_forces(bm, opt.membrane, eta, g, out.strain, scratch);
    }
    out.F.segment<8>(1) -= g;
    for (int r = 0; r < 8; ++r) {
      const double damp = md.damping[r] * etad[r];
      out.F[1 + r] -= damp;
      out.power_damping -= damp * etad[r];
    }
  }

  // Reduced system: b y' = f with the prescribed accelerations on the right-hand side.
  out.f[0] = out.F[1] - out.B(1, 0) * kin.ud_p[0];
  out.b(0, 0) = out.B(1, 1);
  out.b(0, 1) = out.B(1, 2);
  out.b(0, 2) = out.B(1, 3);
  out.b(0, 3) = out.B(1, 4);
  out.b(0, 4) = out.B(1, 5);
  out.b(0, 5) = out.B(1, 6);
  out.b(0, 6) = out.B(1, 7);
  out.b(0, 7) = out.B(1, 8);
  out.f[1] = out.F[2] - out.B(2, 0) * kin.ud_p[0];
  out.b(1, 0) = out.B(2, 1);
  out.b(1, 1) = out.B(2, 2);
  out.b(1, 2) = out.B(2, 3);
  out.b(1, 3) = out.B(2, 4);
  out.b(1, 4) = out.B(2, 5);
  out.b(1, 5) = out.B(2, 6);
  out.b(1, 6) = out.B(2, 7);
  out.b(1, 7) = out.B(2, 8);
  out.f[2] = out.F[3] - out.B(3, 0) * kin.ud_p[0];
  out.b(2, 0) = out.B(3, 1);
  out.b(2, 1) = out.B(3, 2);
  out.b(2, 2) = out.B(3, 3);
  out.b(2, 3) = out.B(3, 4);
  out.b(2, 4) = out.B(3, 5);
  out.b(2, 5) = out.B(3, 6);
  out.b(2, 6) = out.B(3, 7);
  out.b(2, 7) = out.B(3, 8);
  out.f[3] = out.F[4] - out.B(4, 0) * kin.ud_p[0];
  out.b(3, 0) = out.B(4, 1);
  out.b(3, 1) = out.B(4, 2);
  out.b(3, 2) = out.B(4, 3);
  out.b(3, 3) = out.B(4, 4);
  out.b(3, 4) = out.B(4, 5);
  out.b(3, 5) = out.B(4, 6);
  out.b(3, 6) = out.B(4, 7);
  out.b(3, 7) = out.B(4, 8);
  out.f[4] = out.F[5] - out.B(5, 0) * kin.ud_p[0];
  out.b(4, 0) = out.B(5, 1);
  out.b(4, 1) = out.B(5, 2);
  out.b(4, 2) = out.B(5, 3);
  out.b(4, 3) = out.B(5, 4);
  out.b(4, 4) = out.B(5, 5);
  out.b(4, 5) = out.B(5, 6);
  out.b(4, 6) = out.B(5, 7);
  out.b(4, 7) = out.B(5, 8);
  out.f[5] = out.F[6] - out.B(6, 0) * kin.ud_p[0];
  out.b(5, 0) = out.B(6, 1);
  out.b(5, 1) = out.B(6, 2);
  out.b(5, 2) = out.B(6, 3);
  out.b(5, 3) = out.B(6, 4);
  out.b(5, 4) = out.B(6, 5);
  out.b(5, 5) = out.B(6, 6);
  out.b(5, 6) = out.B(6, 7);
  out.b(5, 7) = out.B(6, 8);
  out.f[6] = out.F[7] - out.B(7, 0) * kin.ud_p[0];
  out.b(6, 0) = out.B(7, 1);
  out.b(6, 1) = out.B(7, 2);
  out.b(6, 2) = out.B(7, 3);
  out.b(6, 3) = out.B(7, 4);
  out.b(6, 4) = out.B(7, 5);
  out.b(6, 5) = out.B(7, 6);
  out.b(6, 6) = out.B(7, 7);
  out.b(6, 7) = out.B(7, 8);
  out.f[7] = out.F[8] - out.B(8, 0) * kin.ud_p[0];
  out.b(7, 0) = out.B(8, 1);
  out.b(7, 1) = out.B(8, 2);
  out.b(7, 2) = out.B(8, 3);
  out.b(7, 3) = out.B(8, 4);
  out.b(7, 4) = out.B(8, 5);
  out.b(7, 5) = out.B(8, 6);
  out.b(7, 6) = out.B(8, 7);
  out.b(7, 7) = out.B(8, 8);
}

}  // namespace kanegen::generated::kane_beam
