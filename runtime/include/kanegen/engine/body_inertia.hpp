#pragma once
// Per-body inertia invariants (formulation note 3.5; Shabana's invariants, the SID format's
// "Taylor expansions"): because every mass point moves as x_p = r_p + Phi_p eta in its body frame,
// Kane's sums over the elements reduce to a fixed set of integrals, and a body's generalized
// inertia costs nothing per element at run time.
//
// In body-frame components, with nu = (v, omega, eta') (origin velocity, angular velocity, modal
// rates) and acc = (a, alpha, eta'') (inertial origin acceleration and angular acceleration, in
// body components), the generalized inertia force of the body's points is M(eta) acc + h(eta, nu),
// the kinetic energy is nu^T M nu / 2, and gravity g (body components) gives the generalized
// force [m g; c x g; C1^T g] with c = c0 + C1 eta.
//
// The element rotary inertia is the pseudo-rigid slab of multibody.hpp (torque J Omega' -
// Omega x Q omega), so these terms equal the element sums exactly; tests check it to rounding.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kanegen/beam/modal_data.hpp"

namespace kanegen {

struct BodyInvariants {
  int M = 0;                     // modes
  double mass = 0;               // sum m_p
  Vec3 c0 = Vec3::Zero();        // sum m_p r_p
  Matrix3X C1;                   // sum m_p Phi_p                                    (3 x M)
  Mat3 X0 = Mat3::Zero();        // sum m_p r_p r_p^T
  std::vector<Mat3> X1;          // [r] sum m_p r_p Phi_pr^T                         (M)
  std::vector<Mat3> X2;          // [r M + s] sum m_p Phi_pr Phi_ps^T                (M x M)
  Mat3 J_slab = Mat3::Zero();    // sum J_p (rotary inertia of the element slabs)
  Matrix3X Jpsi;                 // sum J_p psi_p                                    (3 x M)
  Matrix3X Gamma0;               // sum m_p [r_p x] Phi_p                            (3 x M)
  std::vector<Matrix3X> Gamma1;  // [r] sum m_p [Phi_pr x] Phi_p                     (M of 3 x M)
  Eigen::MatrixXd Me;            // sum m_p Phi_p^T Phi_p + psi_p^T J_p psi_p        (M x M)
  std::vector<Vec3> w;           // [s M + r] sum m_p Phi_ps x Phi_pr (Coriolis)     (M x M)
  std::vector<Mat3> A;           // [r] sum [psi_pr x] Q_p (slab gyroscopic)         (M)
  std::vector<Vec3> beta;        // [r M + s] sum Q_p (psi_ps x psi_pr)              (M x M)
};

BodyInvariants compute_invariants(const std::vector<MassPoint>& points, const std::vector<Mat3>& Q);

// Workspace for one body (sized once by its invariants).
struct BodyInertiaTerms {
  explicit BodyInertiaTerms(int n_modes = 0);
  Eigen::MatrixXd M;   // (6 + M) x (6 + M)
  Eigen::VectorXd h;   // 6 + M
  Vec3 c = Vec3::Zero();  // first moment c(eta)
  Mat3 X, Y;           // second moments (scratch)
};

// Fills terms.M and terms.h at modal coordinates eta, rates etad and angular velocity omega
// (body components). Allocates nothing.
void body_inertia(const BodyInvariants& inv, const Eigen::Ref<const Eigen::VectorXd>& eta,
                  const Eigen::Ref<const Eigen::VectorXd>& etad, const Vec3& omega, BodyInertiaTerms& terms);

// The invariants of a body with `n_modes` modes, every member sized and zero.
BodyInvariants zero_invariants(int n_modes);

// One block of the invariants as invariant_pattern() lays them out: `name` is the member as C++
// reads it ("c0", "X1[2]"), its entries are pattern[offset .. offset + rows * cols), column by column.
struct InvariantBlock {
  std::string name;
  int rows = 0, cols = 0, offset = 0;
};

// The blocks in invariant_pattern()'s order (c0, C1, X0, X1[r], X2[k], J_slab, Jpsi, Gamma0,
// Gamma1[r], Me, w[k], A[r], beta[k]): the one description of the layout, which kanegen-export
// hands to the code generator so that generated code cannot read a block at another's place.
std::vector<InvariantBlock> invariant_layout(int n_modes);

// Zero pattern of the invariants, for generated code that reads only the entries that can be non-zero:
// one character per entry, '1' non-zero or '0' exactly zero, laid out as invariant_layout() says.
std::string invariant_pattern(const BodyInvariants& inv);

// True if every non-zero entry of `inv` is marked '1' in `pattern` (and the sizes agree): the check
// that generated code, which leaves out the entries marked '0', may be used with these invariants.
bool invariant_pattern_within(const BodyInvariants& inv, const char* pattern);

// True if X2_sr = X2_rs^T exactly, entry for entry (compute_invariants() forms one as the other's transpose): the
// check that generated code, which forms sum_s eta_s X2_sr as the transpose of sum_s eta_s X2_rs, may be used.
bool second_moments_symmetric(const BodyInvariants& inv);

}  // namespace kanegen
