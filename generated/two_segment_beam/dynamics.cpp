// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: two_segment_beam
// Model content hash (SHA-256): 0e51961569186d3cbc34ce84d67cff7f4865f0d08ed14765f8bc5fd90b126eef
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 0 (before CSE 0), dynamics 0
//
// Kane's equations by body (invariants method of runtime/src/engine/multibody_eval.cpp): P_k (body
// frame partials on the columns that can be non-zero), acc_k, w_B, g_B unrolled; M_k(eta), h_k from
// the runtime's body_inertia(); stiffness, membrane and damping from the model's numeric data.
#include "two_segment_beam/kinematics.hpp"

#include <cmath>

#include "kanegen/engine/membrane.hpp"

namespace kanegen::generated::two_segment_beam {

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

  {  // Body 1 (beam): 0 operations for P, acc, w_B.
    constexpr int kCols[12] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
    const BodyModel& bm = mb_.bodies[0];
    const BodyInvariants& inv = *bm.invariants;
    Eigen::Matrix<double, 18, 12> P;
    P.setZero();
    Eigen::Matrix<double, 18, 1> acc;
    acc.setZero();
    P(6, 0) = 1.0;
    P(7, 1) = 1.0;
    P(8, 2) = 1.0;
    P(9, 3) = 1.0;
    P(10, 4) = 1.0;
    P(11, 5) = 1.0;
    P(12, 6) = 1.0;
    P(13, 7) = 1.0;
    P(14, 8) = 1.0;
    P(15, 9) = 1.0;
    P(16, 10) = 1.0;
    P(17, 11) = 1.0;
    const Vec3 w_B(0, 0, 0);
    const Eigen::Map<const Eigen::Matrix<double, 12, 1>> eta(q + 0);
    const Eigen::Matrix<double, 12, 1> etad = kin.u.segment<12>(0);
    BodyInertiaTerms& bt = out.terms[0];
    body_inertia(inv, eta, etad, w_B, bt);
    const Eigen::Map<const Eigen::Matrix<double, 18, 18>> Mk(bt.M.data());
    Eigen::Matrix<double, 18, 1> gen = -Eigen::Map<const Eigen::Matrix<double, 18, 1>>(bt.h.data());
    gen.noalias() -= Mk * acc;
    const Eigen::Matrix<double, 12, 18> PtM = P.transpose() * Mk;
    const Eigen::Matrix<double, 12, 12> Bk = PtM * P;
    const Eigen::Matrix<double, 12, 1> Fk = P.transpose() * gen;
    Eigen::Matrix<double, 12, 1> u_cols;
    for (int a = 0; a < 12; ++a) {
      u_cols[a] = kin.u[kCols[a]];
      out.F[kCols[a]] += Fk[a];
      for (int c = 0; c < 12; ++c) out.B(kCols[a], kCols[c]) += Bk(a, c);
    }
    const Eigen::Matrix<double, 18, 1> nu = P * u_cols;
    out.kinetic += 0.5 * nu.dot(Mk * nu);

    // Stiffness, geometric stiffening (gradient of the membrane energy), damping: numeric model data.
    const BeamModalData& md = *bm.modal;
    Eigen::Matrix<double, 12, 1> g = Eigen::Map<const Eigen::Matrix<double, 12, 12>>(md.K.data()) * eta;
    out.strain += 0.5 * eta.dot(g);
    if (opt.geometric_stiffening) {
      Eigen::Matrix<double, 12, 1> scratch;
      add_membrane_forces(bm, opt.membrane, eta, g, out.strain, scratch);
    }
    out.F.segment<12>(0) -= g;
    for (int r = 0; r < 12; ++r) {
      const double damp = md.damping[r] * etad[r];
      out.F[0 + r] -= damp;
      out.power_damping -= damp * etad[r];
    }
  }

  {  // Applied load 1: force on body 1 (beam), body components; its value, point and shapes are model data.
    const MultibodyModel::ResolvedLoad& ld = mb_.loads[0];
    const Mat3& R = kin.R_WB[0];
    const Vec3 value_W = Vec3(R * ld.value) * kanegen::evaluate(*ld.profile, t).q;
    Vec3 x_B = ld.point;
    const Eigen::Map<const Eigen::Matrix<double, 12, 1>> eta(q + 0);
    const Eigen::Matrix<double, 12, 1> etad = kin.u.segment<12>(0);
    const Eigen::Map<const Eigen::Matrix<double, 3, 12>> phi(ld.shape.phi.data());
    x_B.noalias() += phi * eta;
    const Vec3 x_W = R * x_B;
    // Partial velocities of the point: V + W x x_W (+ R phi on the body's own modal speeds).
    Eigen::Matrix<double, 3, kNu> Vp = kin.V[0];
    for (int j = 0; j < kNu; ++j) Vp.col(j) += kin.W[0].col(j).cross(x_W);
    Vp.middleCols<12>(0).noalias() += R * phi;
    out.power_loads += value_W.dot(kin.v_WBo[0] + kin.w_WB[0].cross(x_W) + R * (phi * etad));
    out.F.noalias() += Vp.transpose() * value_W;
  }

  // Reduced system: b y' = f with the prescribed accelerations on the right-hand side.
  out.f[0] = out.F[0];
  out.b(0, 0) = out.B(0, 0);
  out.b(0, 1) = out.B(0, 1);
  out.b(0, 2) = out.B(0, 2);
  out.b(0, 3) = out.B(0, 3);
  out.b(0, 4) = out.B(0, 4);
  out.b(0, 5) = out.B(0, 5);
  out.b(0, 6) = out.B(0, 6);
  out.b(0, 7) = out.B(0, 7);
  out.b(0, 8) = out.B(0, 8);
  out.b(0, 9) = out.B(0, 9);
  out.b(0, 10) = out.B(0, 10);
  out.b(0, 11) = out.B(0, 11);
  out.f[1] = out.F[1];
  out.b(1, 0) = out.B(1, 0);
  out.b(1, 1) = out.B(1, 1);
  out.b(1, 2) = out.B(1, 2);
  out.b(1, 3) = out.B(1, 3);
  out.b(1, 4) = out.B(1, 4);
  out.b(1, 5) = out.B(1, 5);
  out.b(1, 6) = out.B(1, 6);
  out.b(1, 7) = out.B(1, 7);
  out.b(1, 8) = out.B(1, 8);
  out.b(1, 9) = out.B(1, 9);
  out.b(1, 10) = out.B(1, 10);
  out.b(1, 11) = out.B(1, 11);
  out.f[2] = out.F[2];
  out.b(2, 0) = out.B(2, 0);
  out.b(2, 1) = out.B(2, 1);
  out.b(2, 2) = out.B(2, 2);
  out.b(2, 3) = out.B(2, 3);
  out.b(2, 4) = out.B(2, 4);
  out.b(2, 5) = out.B(2, 5);
  out.b(2, 6) = out.B(2, 6);
  out.b(2, 7) = out.B(2, 7);
  out.b(2, 8) = out.B(2, 8);
  out.b(2, 9) = out.B(2, 9);
  out.b(2, 10) = out.B(2, 10);
  out.b(2, 11) = out.B(2, 11);
  out.f[3] = out.F[3];
  out.b(3, 0) = out.B(3, 0);
  out.b(3, 1) = out.B(3, 1);
  out.b(3, 2) = out.B(3, 2);
  out.b(3, 3) = out.B(3, 3);
  out.b(3, 4) = out.B(3, 4);
  out.b(3, 5) = out.B(3, 5);
  out.b(3, 6) = out.B(3, 6);
  out.b(3, 7) = out.B(3, 7);
  out.b(3, 8) = out.B(3, 8);
  out.b(3, 9) = out.B(3, 9);
  out.b(3, 10) = out.B(3, 10);
  out.b(3, 11) = out.B(3, 11);
  out.f[4] = out.F[4];
  out.b(4, 0) = out.B(4, 0);
  out.b(4, 1) = out.B(4, 1);
  out.b(4, 2) = out.B(4, 2);
  out.b(4, 3) = out.B(4, 3);
  out.b(4, 4) = out.B(4, 4);
  out.b(4, 5) = out.B(4, 5);
  out.b(4, 6) = out.B(4, 6);
  out.b(4, 7) = out.B(4, 7);
  out.b(4, 8) = out.B(4, 8);
  out.b(4, 9) = out.B(4, 9);
  out.b(4, 10) = out.B(4, 10);
  out.b(4, 11) = out.B(4, 11);
  out.f[5] = out.F[5];
  out.b(5, 0) = out.B(5, 0);
  out.b(5, 1) = out.B(5, 1);
  out.b(5, 2) = out.B(5, 2);
  out.b(5, 3) = out.B(5, 3);
  out.b(5, 4) = out.B(5, 4);
  out.b(5, 5) = out.B(5, 5);
  out.b(5, 6) = out.B(5, 6);
  out.b(5, 7) = out.B(5, 7);
  out.b(5, 8) = out.B(5, 8);
  out.b(5, 9) = out.B(5, 9);
  out.b(5, 10) = out.B(5, 10);
  out.b(5, 11) = out.B(5, 11);
  out.f[6] = out.F[6];
  out.b(6, 0) = out.B(6, 0);
  out.b(6, 1) = out.B(6, 1);
  out.b(6, 2) = out.B(6, 2);
  out.b(6, 3) = out.B(6, 3);
  out.b(6, 4) = out.B(6, 4);
  out.b(6, 5) = out.B(6, 5);
  out.b(6, 6) = out.B(6, 6);
  out.b(6, 7) = out.B(6, 7);
  out.b(6, 8) = out.B(6, 8);
  out.b(6, 9) = out.B(6, 9);
  out.b(6, 10) = out.B(6, 10);
  out.b(6, 11) = out.B(6, 11);
  out.f[7] = out.F[7];
  out.b(7, 0) = out.B(7, 0);
  out.b(7, 1) = out.B(7, 1);
  out.b(7, 2) = out.B(7, 2);
  out.b(7, 3) = out.B(7, 3);
  out.b(7, 4) = out.B(7, 4);
  out.b(7, 5) = out.B(7, 5);
  out.b(7, 6) = out.B(7, 6);
  out.b(7, 7) = out.B(7, 7);
  out.b(7, 8) = out.B(7, 8);
  out.b(7, 9) = out.B(7, 9);
  out.b(7, 10) = out.B(7, 10);
  out.b(7, 11) = out.B(7, 11);
  out.f[8] = out.F[8];
  out.b(8, 0) = out.B(8, 0);
  out.b(8, 1) = out.B(8, 1);
  out.b(8, 2) = out.B(8, 2);
  out.b(8, 3) = out.B(8, 3);
  out.b(8, 4) = out.B(8, 4);
  out.b(8, 5) = out.B(8, 5);
  out.b(8, 6) = out.B(8, 6);
  out.b(8, 7) = out.B(8, 7);
  out.b(8, 8) = out.B(8, 8);
  out.b(8, 9) = out.B(8, 9);
  out.b(8, 10) = out.B(8, 10);
  out.b(8, 11) = out.B(8, 11);
  out.f[9] = out.F[9];
  out.b(9, 0) = out.B(9, 0);
  out.b(9, 1) = out.B(9, 1);
  out.b(9, 2) = out.B(9, 2);
  out.b(9, 3) = out.B(9, 3);
  out.b(9, 4) = out.B(9, 4);
  out.b(9, 5) = out.B(9, 5);
  out.b(9, 6) = out.B(9, 6);
  out.b(9, 7) = out.B(9, 7);
  out.b(9, 8) = out.B(9, 8);
  out.b(9, 9) = out.B(9, 9);
  out.b(9, 10) = out.B(9, 10);
  out.b(9, 11) = out.B(9, 11);
  out.f[10] = out.F[10];
  out.b(10, 0) = out.B(10, 0);
  out.b(10, 1) = out.B(10, 1);
  out.b(10, 2) = out.B(10, 2);
  out.b(10, 3) = out.B(10, 3);
  out.b(10, 4) = out.B(10, 4);
  out.b(10, 5) = out.B(10, 5);
  out.b(10, 6) = out.B(10, 6);
  out.b(10, 7) = out.B(10, 7);
  out.b(10, 8) = out.B(10, 8);
  out.b(10, 9) = out.B(10, 9);
  out.b(10, 10) = out.B(10, 10);
  out.b(10, 11) = out.B(10, 11);
  out.f[11] = out.F[11];
  out.b(11, 0) = out.B(11, 0);
  out.b(11, 1) = out.B(11, 1);
  out.b(11, 2) = out.B(11, 2);
  out.b(11, 3) = out.B(11, 3);
  out.b(11, 4) = out.B(11, 4);
  out.b(11, 5) = out.B(11, 5);
  out.b(11, 6) = out.B(11, 6);
  out.b(11, 7) = out.B(11, 7);
  out.b(11, 8) = out.B(11, 8);
  out.b(11, 9) = out.B(11, 9);
  out.b(11, 10) = out.B(11, 10);
  out.b(11, 11) = out.B(11, 11);
}

}  // namespace kanegen::generated::two_segment_beam
