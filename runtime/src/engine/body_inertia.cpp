// Inertia invariants of a body and its generalized mass and velocity terms (see body_inertia.hpp;
// the derivation is in docs/formulation.md, "Per-body inertia invariants").
#include "kanegen/engine/body_inertia.hpp"

#include <string>
#include <utility>

#include "kanegen/engine/zero_pattern.hpp"
#include "kanegen/numeric/orthogonality.hpp"
#include "rotations.hpp"

namespace kanegen {

using detail::skew;

BodyInvariants zero_invariants(int M) {
  BodyInvariants inv;
  inv.M = M;
  inv.C1.setZero(3, M);
  inv.X1.assign(M, Mat3::Zero());
  inv.X2.assign(M * M, Mat3::Zero());
  inv.Jpsi.setZero(3, M);
  inv.Gamma0.setZero(3, M);
  inv.Gamma1.assign(M, Matrix3X::Zero(3, M));
  inv.Me.setZero(M, M);
  inv.w.assign(M * M, Vec3::Zero());
  inv.A.assign(M, Mat3::Zero());
  inv.beta.assign(M * M, Vec3::Zero());
  return inv;
}

BodyInvariants compute_invariants(const std::vector<MassPoint>& points, const std::vector<Mat3>& Q) {
  const int M = points.empty() ? 0 : static_cast<int>(points[0].phi.cols());
  BodyInvariants inv = zero_invariants(M);
  for (size_t ip = 0; ip < points.size(); ++ip) {
    const MassPoint& p = points[ip];
    const double m = p.mass;
    inv.mass += m;
    inv.c0 += m * p.r;
    inv.X0 += m * p.r * p.r.transpose();
    inv.J_slab += p.inertia;
    if (M == 0) continue;
    inv.C1 += m * p.phi;
    inv.Jpsi += p.inertia * p.psi;
    inv.Gamma0 += m * skew(p.r) * p.phi;
    inv.Me += m * p.phi.transpose() * p.phi + p.psi.transpose() * p.inertia * p.psi;
    for (int r = 0; r < M; ++r) {
      const Vec3 phr = p.phi.col(r), psr = p.psi.col(r);
      inv.X1[r] += m * p.r * phr.transpose();
      inv.Gamma1[r] += m * skew(phr) * p.phi;
      inv.A[r] += skew(psr) * Q[ip];
      for (int s = 0; s < M; ++s) {
        const Vec3 phs = p.phi.col(s), pss = p.psi.col(s);
        if (s >= r) inv.X2[r * M + s] += m * phr * phs.transpose();
        inv.w[s * M + r] += m * phs.cross(phr);
        inv.beta[r * M + s] += Q[ip] * pss.cross(psr);
      }
    }
  }
  // The modal mass and the second moments of two modes orthogonal by construction (orthogonality.hpp): Me's
  // off-diagonal, and X2_rs's components whose mass-weighted inner product of phi_r and phi_s is noise (two
  // axial modes' X2_rs(0, 0) is their modal mass).
  detail::zero_orthogonal_to_rounding(inv.Me);
  for (int r = 0; r < M; ++r)
    for (int s = r; s < M; ++s)
      for (int c = 0; c < 3; ++c)
        for (int d = 0; d < 3; ++d)
          if ((r != s || c != d) &&
              detail::orthogonal_to_rounding(inv.X2[r * M + s](c, d), inv.X2[r * M + r](c, c), inv.X2[s * M + s](d, d)))
            inv.X2[r * M + s](c, d) = 0.0;
  // X2_sr = X2_rs^T by definition; formed as a transpose it is so to the bit, which the generated code relies on
  // (it forms Y's sum_s eta_s X2_sr as the transpose of X's sum_s eta_s X2_rs: second_moments_symmetric()).
  for (int r = 0; r < M; ++r)
    for (int s = 0; s < r; ++s) inv.X2[r * M + s] = inv.X2[s * M + r].transpose();
  return inv;
}

bool second_moments_symmetric(const BodyInvariants& inv) {
  const int M = inv.M;
  if (static_cast<int>(inv.X2.size()) != M * M) return false;
  for (int r = 0; r < M; ++r)
    for (int s = 0; s < r; ++s)
      if (inv.X2[r * M + s] != inv.X2[s * M + r].transpose()) return false;
  return true;
}

BodyInertiaTerms::BodyInertiaTerms(int n_modes)
    : M(Eigen::MatrixXd::Zero(6 + n_modes, 6 + n_modes)), h(Eigen::VectorXd::Zero(6 + n_modes)) {}

void body_inertia(const BodyInvariants& inv, const Eigen::Ref<const Eigen::VectorXd>& eta,
                  const Eigen::Ref<const Eigen::VectorXd>& etad, const Vec3& w, BodyInertiaTerms& t) {
  const int M = inv.M;
  // First and second moments at eta: c = c0 + C1 eta, X = sum m x x^T, Y = sum m x u'^T.
  Vec3 c = inv.c0;
  Vec3 C1etad = Vec3::Zero();
  Mat3 X = inv.X0;
  Mat3 Y = Mat3::Zero();
  if (M > 0) {
    c.noalias() += inv.C1 * eta;
    C1etad.noalias() = inv.C1 * etad;
    for (int r = 0; r < M; ++r) {
      const Mat3 S = inv.X1[r] + inv.X1[r].transpose();
      X += eta[r] * S;
      Mat3 Yr = inv.X1[r];
      for (int s = 0; s < M; ++s) {
        X += (eta[r] * eta[s]) * inv.X2[r * M + s];
        Yr += eta[s] * inv.X2[s * M + r];
      }
      Y += etad[r] * Yr;
    }
  }
  t.c = c;
  t.X = X;
  t.Y = Y;
  const Mat3 J = X.trace() * Mat3::Identity() - X + inv.J_slab;
  const Mat3 cx = skew(c);

  // Generalized mass.
  auto& B = t.M;
  B.topLeftCorner<3, 3>() = inv.mass * Mat3::Identity();
  B.block<3, 3>(0, 3) = -cx;
  B.block<3, 3>(3, 0) = cx;
  B.block<3, 3>(3, 3) = J;
  // Velocity-dependent terms.
  t.h.head<3>() = w.cross(w.cross(c)) + 2.0 * w.cross(C1etad);
  Vec3 hw = w.cross(J * w) + 2.0 * (Y.trace() * w - Y.transpose() * w);
  if (M > 0) {
    B.block(0, 6, 3, M) = inv.C1;
    B.block(6, 0, M, 3) = inv.C1.transpose();
    // Gamma(eta) + sum J_p psi_p couples rotation and modes.
    auto G = B.block(3, 6, 3, M);
    G = inv.Gamma0 + inv.Jpsi;
    for (int r = 0; r < M; ++r) G += eta[r] * inv.Gamma1[r];
    B.block(6, 3, M, 3) = G.transpose();
    B.bottomRightCorner(M, M) = inv.Me;
    const double w2 = w.squaredNorm();
    for (int r = 0; r < M; ++r) {
      hw -= etad[r] * (inv.A[r] * w);
      // Z_r = sum m Phi_r x^T = X1_r^T + sum_s eta_s X2_rs
      Mat3 Z = inv.X1[r].transpose();
      Vec3 cor = Vec3::Zero();
      Vec3 slab = Vec3::Zero();
      for (int s = 0; s < M; ++s) {
        Z += eta[s] * inv.X2[r * M + s];
        cor += etad[s] * inv.w[s * M + r];
        slab += etad[s] * inv.beta[r * M + s];
      }
      t.h[6 + r] = w.dot(Z * w) - w2 * Z.trace() + 2.0 * w.dot(cor) + w.dot(inv.A[r] * w) + slab.dot(w);
    }
  }
  t.h.segment<3>(3) = hw;
}

namespace {

// Every block of the invariants with its name, in the pattern's order: the single place that
// fixes the layout (invariant_pattern() and invariant_layout() both walk it).
template <class Visit>
void visit_blocks(const BodyInvariants& inv, Visit&& visit) {
  const auto each = [&](const char* name, const auto& blocks) {
    for (size_t k = 0; k < blocks.size(); ++k) visit(std::string(name) + "[" + std::to_string(k) + "]", blocks[k]);
  };
  visit("c0", inv.c0);
  visit("C1", inv.C1);
  visit("X0", inv.X0);
  each("X1", inv.X1);
  each("X2", inv.X2);
  visit("J_slab", inv.J_slab);
  visit("Jpsi", inv.Jpsi);
  visit("Gamma0", inv.Gamma0);
  each("Gamma1", inv.Gamma1);
  visit("Me", inv.Me);
  each("w", inv.w);
  each("A", inv.A);
  each("beta", inv.beta);
}

}  // namespace

std::vector<InvariantBlock> invariant_layout(int n_modes) {
  std::vector<InvariantBlock> layout;
  int offset = 0;
  visit_blocks(zero_invariants(n_modes), [&](std::string name, const auto& m) {
    const int rows = static_cast<int>(m.rows()), cols = static_cast<int>(m.cols());
    layout.push_back({std::move(name), rows, cols, offset});
    offset += rows * cols;
  });
  return layout;
}

std::string invariant_pattern(const BodyInvariants& inv) {
  std::string p;
  visit_blocks(inv, [&](const std::string&, const auto& m) {
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) p += m(i, j) != 0.0 ? '1' : '0';
  });
  return p;
}

bool invariant_pattern_within(const BodyInvariants& inv, const char* pattern) {
  return pattern_within(invariant_pattern(inv), pattern);
}

}  // namespace kanegen
