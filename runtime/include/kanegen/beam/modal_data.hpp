#pragma once
// Modal data of one flexible body (paper Appendix A), the shape-function data Kane's equations
// need. Built once per beam from its segments by build_modal_data() (runtime/src/beam/).
//
// Conventions (formulation note 3.3): the beam lies along n1 of its body frame n^k, root at the
// origin, clamped there. Modal coordinates eta are ordered by family, each family by ascending
// frequency: [axial..., torsion..., bending12..., bending13...]. A family's attachment modes
// (Body::attachment_modes) come after its eigenmodes, also by ascending (Ritz) frequency. Modes are mass-normalised
// (X^T M X = I) with a deterministic sign: the component of largest magnitude is positive.
// Displacements u = (u1,u2,u3), rotations theta = (theta1,theta2,theta3) in n^k; bending12 moves
// u2 and theta3 (theta3 = u2' without shear), bending13 moves u3 and theta2 (theta2 = -u3').
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kanegen/model/model.hpp"

namespace kanegen {

enum class ModeFamily { Axial = 0, Torsion = 1, Bending12 = 2, Bending13 = 3 };
const char* to_string(ModeFamily f);
int mode_count(const ModeCounts& c, ModeFamily f);  // modes kept in family f

struct ModeInfo {
  ModeFamily family = ModeFamily::Axial;
  int index_in_family = 0;  // 0-based
  double omega = 0.0;       // natural frequency, rad/s (finite elements, at rest, no stiffening)
  // An attachment mode: a Ritz vector of the static shapes under the unit loads at the beam's
  // attachment points, made M- and K-orthogonal to the eigenmodes; omega is its Ritz frequency
  // (above every kept eigenfrequency of the family). They follow the eigenmodes in each family.
  bool attachment = false;
};

using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// A mass point of the body (the paper's "grid point"): the lumped model has one per element at its
// mass centre; the consistent model one per Gauss point (4 per element) so that the sums over
// points reproduce the consistent mass matrix exactly. Rigid bodies are one point with no modes.
struct MassPoint {
  double mass = 0.0;                 // kg
  Vec3 r = Vec3::Zero();             // undeformed position in n^k (x, 0, 0) for a beam
  Mat3 inertia = Mat3::Zero();       // rotary inertia about the point, n^k components (diagonal)
  Matrix3X phi;                      // u at the point = phi * eta   (3 x M)
  Matrix3X psi;                      // theta at the point = psi * eta (3 x M)
  int element = -1;                  // finite element the point belongs to
};

// Shape data at an arbitrary arc length s (connection points of children, sensors, loads).
struct ShapeAt {
  Matrix3X phi;  // 3 x M
  Matrix3X psi;  // 3 x M
};

struct BeamModalData {
  std::string body;
  double length = 0.0;
  int n_modes = 0;                      // M_k
  std::vector<ModeInfo> modes;          // size M_k, in eta order
  int family_offset[4] = {0, 0, 0, 0};  // first eta index of each family
  int family_count[4] = {0, 0, 0, 0};   // eigenmodes + attachment modes
  int family_attachment[4] = {0, 0, 0, 0};  // of which attachment modes (the last ones)

  std::vector<MassPoint> points;        // the paper's sums over elements run over these
  Eigen::MatrixXd K;                    // modal stiffness (M x M): X^T Kbar X = diag(omega^2)
  Eigen::MatrixXd M;                    // modal mass (M x M): identity to rounding
  Eigen::VectorXd damping;              // modal damping coefficients c_r = 2 zeta omega_r (size M)
  // Geometric stiffness (Appendix B, formulation note 3.2): with U^G = 1/2 sum_r eta_r eta^T G_r eta
  // over the axial modes r, G(eta) = sum_r eta_r G_r. G_axial[j] belongs to eta index
  // family_offset[Axial] + j. Each is symmetric M x M and non-zero only in the bending blocks.
  std::vector<Eigen::MatrixXd> G_axial;
  // 1 / K(r, r) of the same axial modes: the condensed membrane energy divides by the axial stiffness
  // on every evaluation (runtime/src/engine/membrane.cpp), the generated code multiplies by this.
  std::vector<double> axial_compliance;
  // The same elements' membrane data, for the per-element membrane energies (`full`, `cubic`):
  // element e's elongation is d.eta + s/2 with s = eta^T Gbar eta (eqs. B4-B6). Kept here so that
  // the beam is discretised once (the engine and the export read it). Empty without geometry.
  struct MembraneElement {
    double EA_over_L = 0.0;
    Eigen::VectorXd d;      // M: axial elongation u1^B - u1^A per unit eta (eq. B6)
    Eigen::MatrixXd Gbar;   // M x M: X_e^T Gbar_e X_e (bending blocks only)
  };
  std::vector<MembraneElement> membrane;

  // Finite-element data kept for evaluation at arbitrary s (nodes x_0 = 0 .. x_E = length).
  std::vector<double> node_x;
  Eigen::MatrixXd X;                    // nodal modal matrix: 6 (E+1) x M, node-major (u1,u2,u3,t1,t2,t3)
  std::vector<double> element_lambda2, element_lambda3;  // shear parameters per element (B7)

  // phi, psi at arc length s (0 <= s <= length; throws std::out_of_range otherwise). Uses the
  // element that contains s; at a node shared by two elements, the element that starts there
  // (the tip uses the last element). Both give the nodal values, so the choice does not matter.
  ShapeAt shape_at(double s) const;
  // Same, into caller-owned 3 x M matrices (no allocation).
  void shape_at(double s, Eigen::Ref<Matrix3X> phi, Eigen::Ref<Matrix3X> psi) const;
};

// Full, unreduced finite-element matrices of one family, for tests and `kanegen modes`.
struct FamilyMatrices {
  Eigen::MatrixXd K, M;   // after the clamped boundary condition at the root
  Eigen::VectorXd omega;  // all natural frequencies, ascending, rad/s
};

// The static attachment shapes of one family: columns K^-1 f for the unit loads at each arc
// length (clamped family DOFs, as family_matrices). For tests and the modal data.
Eigen::MatrixXd attachment_shapes(const Body& beam, ModeFamily family, const std::vector<double>& arc_lengths);

struct BeamModelOptions {
  bool include_geometric = true;  // build G_axial and the membrane elements
  // false: families with more than 64 DOFs use subspace iteration on the banded matrices (fast);
  // true: always the dense generalized eigensolver (the reference the tests compare with).
  bool dense_eigensolver = false;
  // true: the paper's alternative, closed-form clamped-free modes of a uniform beam (Euler-
  // Bernoulli bending, shear ignored; bar axial/torsion), sampled at the nodes and interpolated
  // by the element shape functions. K = diag(omega_analytic^2); M is the mass-point sum, the
  // identity only to discretisation error. Throws ModelError for a non-uniform beam.
  bool analytic_modes = false;
};

// Builds the modal data of a beam body. Throws ModelError (with the body's source location) if
// more modes are requested in a family than its discretisation has. In every family that keeps
// at least one eigenmode, attachment modes are added for each of body.attachment_points (unit
// force along n1 for axial, unit moment about n1 for torsion, unit force and unit moment of the
// plane for each bending family), less any that the basis spans already.
BeamModalData build_modal_data(const Body& beam, const BeamModelOptions& opt = {});

// All finite-element frequencies of one family (clamped-free), no reduction. `axial_force` adds
// the geometric stiffness of a uniform axial force F (N, tension positive) to the bending families
// (K then includes it). A negative eigenvalue lambda (buckled) is reported as omega = -sqrt(-lambda).
// DOF order: node-major over nodes 1..E with axial (u1), torsion (t1), bending12 (u2, t3),
// bending13 (u3, t2).
FamilyMatrices family_matrices(const Body& beam, ModeFamily family, double axial_force = 0.0);

// A beam's natural frequencies in one family, as `kanegen modes` and the Python module report them.
struct FamilyFrequencies {
  ModeFamily family = ModeFamily::Axial;
  // False for torsion when a segment gives no shear modulus G (allowed when the beam keeps neither
  // torsion modes nor shear): the torsion stiffness is then unknown, not zero.
  bool computed = true;
  int kept = 0;                          // eigenmodes kept in the modal model
  Eigen::VectorXd omega;                 // every finite-element frequency, ascending, rad/s
  std::vector<double> attachment_omega;  // Ritz frequencies of the family's attachment modes, rad/s
};
// The four families in the order axial, torsion, bending12, bending13.
std::vector<FamilyFrequencies> beam_frequencies(const Body& beam);

// Analytic Euler-Bernoulli / bar frequencies of a uniform clamped-free beam (shear and rotary
// inertia neglected), the alternative the paper mentions. Empty when the beam is not uniform.
std::vector<double> analytic_frequencies(const Body& beam, ModeFamily family, int count);

// beta_n L of the clamped-free Euler-Bernoulli beam (n >= 1): root of cos(x) cosh(x) = -1 near
// (2n - 1) pi / 2, by Newton's method.
double cantilever_beta_L(int n);

// Clamped-free Euler-Bernoulli eigenfunction n (n >= 1) of a beam of length L:
// W(x) = cosh(bx) - cos(bx) - sigma (sinh(bx) - sin(bx)), sigma = (cosh bL + cos bL)/(sinh bL + sin bL),
// evaluated in a form without cancellation for large b x. Normalised so that integral_0^L W^2 dx = L
// (W(L) = +-2). slope = dW/dx.
struct ModeShapeValue {
  double value = 0.0;
  double slope = 0.0;
};
ModeShapeValue cantilever_mode_shape(int n, double L, double x);

}  // namespace kanegen
