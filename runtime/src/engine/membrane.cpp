// Membrane energies behind geometric stiffening (docs/formulation.md, "Geometric stiffening").
#include "kanegen/engine/membrane.hpp"

namespace kanegen {

void add_membrane_forces(const BodyModel& bm, MembraneEnergy kind, const Eigen::Ref<const Eigen::VectorXd>& eta,
                         Eigen::Ref<Eigen::VectorXd> g, double& strain, Eigen::Ref<Eigen::VectorXd> Ge) {
  if (kind == MembraneEnergy::Condensed) {
    // Axial modes not kept are stiff and follow quasi-statically: condensing them out of the exact
    // membrane energy 1/2 sum_all k_a (eta_a + c_a)^2, c_a = eta^T G_a eta / (2 k_a), leaves the
    // kept modes' terms. The stretch eta_r + c_r carries the axial force N_r = k_r eta_r + q_r/2.
    const BeamModalData& md = *bm.modal;
    const int a0 = md.family_offset[static_cast<int>(ModeFamily::Axial)];
    for (size_t j = 0; j < md.G_axial.size(); ++j) {
      const int r = a0 + static_cast<int>(j);
      const double k = md.K(r, r);
      Ge.noalias() = md.G_axial[j] * eta;
      const double q = eta.dot(Ge);
      const double N = k * eta[r] + 0.5 * q;
      g[r] += 0.5 * q;  // k eta_r is in K eta already
      g += (N / k) * Ge;
      strain += 0.5 * eta[r] * q + q * q / (8.0 * k);
    }
    return;
  }
  // Per element: the element's elongation d.eta + s/2 with s = eta^T Gbar eta; `Cubic` keeps only
  // the paper's U^G = N s / 2 (N = EA/L d.eta), `Full` the whole EA/(2L) (d.eta + s/2)^2.
  const bool full = kind == MembraneEnergy::Full;
  for (const BeamModalData::MembraneElement& me : bm.modal->membrane) {
    Ge.noalias() = me.Gbar * eta;
    const double du = me.d.dot(eta);
    const double s = eta.dot(Ge);
    const double N = me.EA_over_L * (du + (full ? 0.5 * s : 0.0));
    g += N * Ge;
    g += (0.5 * me.EA_over_L * s) * me.d;
    strain += 0.5 * me.EA_over_L * du * s + (full ? 0.125 * me.EA_over_L * s * s : 0.0);
  }
}

namespace {

// Ge = G eta and eta^T Ge over the model's double matrix G and a dual eta.
Dual product(const Eigen::MatrixXd& G, const Eigen::Ref<const DualVector>& eta, Eigen::Ref<DualVector> Ge) {
  const Eigen::Index n = eta.size();
  Dual s = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    Dual gi = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) gi += G(i, j) * eta[j];
    Ge[i] = gi;
    s += eta[i] * gi;
  }
  return s;
}

}  // namespace

void add_membrane_forces(const BodyModel& bm, MembraneEnergy kind, const Eigen::Ref<const DualVector>& eta,
                         Eigen::Ref<DualVector> g, Dual& strain, Eigen::Ref<DualVector> Ge) {
  const Eigen::Index n = eta.size();
  if (kind == MembraneEnergy::Condensed) {
    const BeamModalData& md = *bm.modal;
    const int a0 = md.family_offset[static_cast<int>(ModeFamily::Axial)];
    for (size_t j = 0; j < md.G_axial.size(); ++j) {
      const int r = a0 + static_cast<int>(j);
      const double k = md.K(r, r);
      const Dual q = product(md.G_axial[j], eta, Ge);
      const Dual N = k * eta[r] + 0.5 * q;
      g[r] += 0.5 * q;
      const Dual Nk = N / k;
      for (Eigen::Index i = 0; i < n; ++i) g[i] += Nk * Ge[i];
      strain += 0.5 * eta[r] * q + q * q / (8.0 * k);
    }
    return;
  }
  const bool full = kind == MembraneEnergy::Full;
  for (const BeamModalData::MembraneElement& me : bm.modal->membrane) {
    const Dual s = product(me.Gbar, eta, Ge);
    Dual du = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) du += me.d[i] * eta[i];
    const Dual N = me.EA_over_L * (du + (full ? 0.5 * s : Dual(0.0)));
    const Dual hs = (0.5 * me.EA_over_L) * s;
    for (Eigen::Index i = 0; i < n; ++i) g[i] += N * Ge[i] + hs * me.d[i];
    strain += 0.5 * me.EA_over_L * du * s + (full ? 0.125 * me.EA_over_L * s * s : Dual(0.0));
  }
}

}  // namespace kanegen
