#include "kanegen/beam/beam_element.hpp"

#include <cmath>
#include <string>

#include "kanegen/model/errors.hpp"

namespace kanegen {
namespace beam {

namespace {

void require_positive(const BeamSegment& seg, const char* key, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    SourceLocation w = seg.where;
    w.key_path += std::string(".") + key;
    throw ModelError(w, "must be positive and finite, got " + std::to_string(value), "a value > 0");
  }
}

void require_non_negative(const BeamSegment& seg, const char* key, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    SourceLocation w = seg.where;
    w.key_path += std::string(".") + key;
    throw ModelError(w, "must be non-negative and finite, got " + std::to_string(value),
                     "a value >= 0 (0 = no shear deformation)");
  }
}

// Scatters a 4x4 plane matrix on (u, t, u, t) into the 12x12 element matrix at the plane's
// components; sign = -1 flips the rotation DOFs (the n1-n3 plane, theta2 = -u3').
void scatter_plane(Matrix12& out, const Eigen::Matrix4d& plane, int u_comp, int t_comp, double sign) {
  const int idx[4] = {u_comp, t_comp, 6 + u_comp, 6 + t_comp};
  const double s[4] = {1.0, sign, 1.0, sign};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out(idx[i], idx[j]) += s[i] * s[j] * plane(i, j);
}

}  // namespace

double shear_parameter(double E, double I, double G, double A, double k, double L) {
  if (k == 0.0) return 0.0;
  return 12.0 * E * I / (G * (A / k) * L * L);
}

std::vector<BeamElement> discretise(const Body& beam) {
  std::vector<BeamElement> out;
  if (!beam.is_beam() || beam.segments.empty()) {
    SourceLocation w = beam.where;
    w.key_path += ".segments";
    throw ModelError(w, "beam body '" + beam.name + "' has no segments", "at least one segment");
  }
  double x = 0.0;
  for (std::size_t si = 0; si < beam.segments.size(); ++si) {
    const BeamSegment& seg = beam.segments[si];
    require_positive(seg, "length", seg.length);
    require_positive(seg, "E", seg.E);
    require_positive(seg, "rho", seg.rho);
    require_positive(seg, "A", seg.A);
    require_positive(seg, "I2", seg.I2);
    require_positive(seg, "I3", seg.I3);
    require_positive(seg, "J", seg.J);
    require_non_negative(seg, "k2", seg.k2);
    require_non_negative(seg, "k3", seg.k3);
    // G enters only the torsion stiffness and the shear parameters (k > 0); a beam without
    // either may omit it (models/README.md; the loader reports it missing where it is needed).
    if (beam.modes.torsion > 0 || seg.k2 > 0.0 || seg.k3 > 0.0) require_positive(seg, "G", seg.G);
    if (seg.elements < 1) {
      SourceLocation w = seg.where;
      w.key_path += ".elements";
      throw ModelError(w, "must be at least 1, got " + std::to_string(seg.elements), "an integer >= 1");
    }
    const double L = seg.length / seg.elements;
    for (int i = 0; i < seg.elements; ++i) {
      BeamElement e;
      e.index = static_cast<int>(out.size());
      e.segment = static_cast<int>(si);
      e.x0 = x + i * L;
      e.length = L;
      e.EA = seg.E * seg.A;
      e.GJ = seg.G * seg.J;
      e.EI2 = seg.E * seg.I2;
      e.EI3 = seg.E * seg.I3;
      e.rhoA = seg.rho * seg.A;
      e.rhoI2 = seg.rho * seg.I2;
      e.rhoI3 = seg.rho * seg.I3;
      e.lambda2 = shear_parameter(seg.E, seg.I3, seg.G, seg.A, seg.k2, L);
      e.lambda3 = shear_parameter(seg.E, seg.I2, seg.G, seg.A, seg.k3, L);
      out.push_back(e);
    }
    x += seg.length;
  }
  return out;
}

PlaneShape plane_shape(double xi, double L, double lam) {
  // IIE shape functions (Luo 2008, eqs. for N_v, N_theta), with d = 1 + lambda.
  const double d = 1.0 + lam;
  const double x2 = xi * xi, x3 = x2 * xi;
  PlaneShape p;
  p.u << (2 * x3 - 3 * x2 - lam * xi + 1 + lam) / d,
      L * (x3 - (2 + lam / 2) * x2 + (1 + lam / 2) * xi) / d,
      (-2 * x3 + 3 * x2 + lam * xi) / d,
      L * (x3 - (1 - lam / 2) * x2 - (lam / 2) * xi) / d;
  p.theta << 6 * (x2 - xi) / (d * L),
      (3 * x2 - (4 + lam) * xi + 1 + lam) / d,
      -6 * (x2 - xi) / (d * L),
      (3 * x2 - (2 - lam) * xi) / d;
  p.du << (6 * x2 - 6 * xi - lam) / (d * L),
      (3 * x2 - (4 + lam) * xi + 1 + lam / 2) / d,
      (-6 * x2 + 6 * xi + lam) / (d * L),
      (3 * x2 - (2 - lam) * xi - lam / 2) / d;
  return p;
}

Eigen::Matrix4d plane_stiffness(double EI, double L, double lam) {
  const double L2 = L * L;
  Eigen::Matrix4d k;
  k << 12, 6 * L, -12, 6 * L,
      6 * L, (4 + lam) * L2, -6 * L, (2 - lam) * L2,
      -12, -6 * L, 12, -6 * L,
      6 * L, (2 - lam) * L2, -6 * L, (4 + lam) * L2;
  return k * (EI / (L * L2 * (1 + lam)));
}

Eigen::Matrix4d plane_geometric(double L, double lam) {
  const double d2 = (1 + lam) * (1 + lam);
  const double g1 = (6.0 / 5.0 + 2 * lam + lam * lam) / d2;
  const double g2 = L / (10 * d2);
  const double g5 = L * L * (2.0 / 15.0 + lam / 6 + lam * lam / 12) / d2;
  const double g6 = -L * L * (1.0 / 30.0 + lam / 6 + lam * lam / 12) / d2;
  Eigen::Matrix4d g;
  g << g1, g2, -g1, g2,
      g2, g5, -g2, g6,
      -g1, -g2, g1, -g2,
      g2, g6, -g2, g5;
  return g / L;
}

void element_shape(const BeamElement& e, double xi, Matrix3x12& S, Matrix3x12& R) {
  S.setZero();
  R.setZero();
  // Axial and torsion: linear.
  S(0, 0) = 1 - xi;
  S(0, 6) = xi;
  R(0, 3) = 1 - xi;
  R(0, 9) = xi;
  // n1-n2 plane: (u2, t3) with t3 = u2' when lambda2 = 0.
  const PlaneShape p2 = plane_shape(xi, e.length, e.lambda2);
  const int b12[4] = {1, 5, 7, 11};
  for (int j = 0; j < 4; ++j) {
    S(1, b12[j]) = p2.u(j);
    R(2, b12[j]) = p2.theta(j);
  }
  // n1-n3 plane: the plane rotation is -t2, so the rotation DOFs and the rotation row flip sign.
  const PlaneShape p3 = plane_shape(xi, e.length, e.lambda3);
  const int b13[4] = {2, 4, 8, 10};
  const double flip[4] = {1.0, -1.0, 1.0, -1.0};
  for (int j = 0; j < 4; ++j) {
    S(2, b13[j]) = flip[j] * p3.u(j);
    R(1, b13[j]) = -flip[j] * p3.theta(j);
  }
}

Matrix12 element_stiffness(const BeamElement& e) {
  Matrix12 k = Matrix12::Zero();
  const double ka = e.EA / e.length, kt = e.GJ / e.length;
  k(0, 0) = k(6, 6) = ka;
  k(0, 6) = k(6, 0) = -ka;
  k(3, 3) = k(9, 9) = kt;
  k(3, 9) = k(9, 3) = -kt;
  scatter_plane(k, plane_stiffness(e.EI3, e.length, e.lambda2), 1, 5, 1.0);
  scatter_plane(k, plane_stiffness(e.EI2, e.length, e.lambda3), 2, 4, -1.0);
  return k;
}

Matrix12 element_geometric(const BeamElement& e) {
  Matrix12 g = Matrix12::Zero();
  scatter_plane(g, plane_geometric(e.length, e.lambda2), 1, 5, 1.0);
  scatter_plane(g, plane_geometric(e.length, e.lambda3), 2, 4, -1.0);
  return g;
}

std::vector<ElementMassPoint> element_mass_points(const BeamElement& e, BeamMassModel model) {
  std::vector<ElementMassPoint> pts;
  const double L = e.length;
  if (model == BeamMassModel::Lumped) {
    // The paper's grid point at the element's mass centre. The m L^2/12 terms are the rotary
    // inertia of the element's distributed mass about its centre, so a rigid bar is exact.
    ElementMassPoint p;
    p.xi = 0.5;
    p.mass = e.rhoA * L;
    p.inertia_diag << (e.rhoI2 + e.rhoI3) * L, e.rhoI2 * L + p.mass * L * L / 12.0,
        e.rhoI3 * L + p.mass * L * L / 12.0;
    pts.push_back(p);
  } else {
    // 4-point Gauss-Legendre is exact to degree 7; the mass integrands (cubic x cubic) are degree 6.
    static const double t[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                0.8611363115940526};
    static const double w[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                0.3478548451374538};
    for (int g = 0; g < 4; ++g) {
      ElementMassPoint p;
      p.xi = 0.5 * (1.0 + t[g]);
      const double h = 0.5 * w[g] * L;
      p.mass = e.rhoA * h;
      p.inertia_diag << (e.rhoI2 + e.rhoI3) * h, e.rhoI2 * h, e.rhoI3 * h;
      pts.push_back(p);
    }
  }
  return pts;
}

Matrix12 element_mass(const BeamElement& e, BeamMassModel model) {
  Matrix12 m = Matrix12::Zero();
  Matrix3x12 S, R;
  for (const ElementMassPoint& p : element_mass_points(e, model)) {
    element_shape(e, p.xi, S, R);
    m.noalias() += p.mass * S.transpose() * S;
    m.noalias() += R.transpose() * p.inertia_diag.asDiagonal() * R;
  }
  return m;
}

int family_dofs_per_node(ModeFamily f) {
  return (f == ModeFamily::Axial || f == ModeFamily::Torsion) ? 1 : 2;
}

std::array<int, 2> family_components(ModeFamily f) {
  switch (f) {
    case ModeFamily::Axial: return {0, -1};
    case ModeFamily::Torsion: return {3, -1};
    case ModeFamily::Bending12: return {1, 5};
    case ModeFamily::Bending13: return {2, 4};
  }
  return {0, -1};
}

const char* family_key(ModeFamily f) {
  switch (f) {
    case ModeFamily::Axial: return "axial";
    case ModeFamily::Torsion: return "torsion";
    case ModeFamily::Bending12: return "bending12";
    case ModeFamily::Bending13: return "bending13";
  }
  return "?";
}

FamilyAssembly assemble_family(const std::vector<BeamElement>& elements, ModeFamily f,
                               BeamMassModel mass_model) {
  const int nd = family_dofs_per_node(f);
  const std::array<int, 2> comps = family_components(f);
  const int n = nd * static_cast<int>(elements.size());
  FamilyAssembly a;
  a.K = Eigen::MatrixXd::Zero(n, n);
  a.M = Eigen::MatrixXd::Zero(n, n);
  a.G = Eigen::MatrixXd::Zero(n, n);
  const bool bending = nd == 2;
  // Local 12-DOF index and family index of each of the element's 2 nd family DOFs.
  for (const BeamElement& e : elements) {
    int local[4], global[4];
    int m = 0;
    for (int node = 0; node < 2; ++node)
      for (int c = 0; c < nd; ++c, ++m) {
        local[m] = 6 * node + comps[c];
        const int global_node = e.index + node;  // node 0 is the clamped root
        global[m] = global_node == 0 ? -1 : (global_node - 1) * nd + c;
      }
    const Matrix12 ke = element_stiffness(e);
    const Matrix12 me = element_mass(e, mass_model);
    Matrix12 ge;
    if (bending) ge = element_geometric(e);
    for (int i = 0; i < 2 * nd; ++i) {
      if (global[i] < 0) continue;
      for (int j = 0; j < 2 * nd; ++j) {
        if (global[j] < 0) continue;
        a.K(global[i], global[j]) += ke(local[i], local[j]);
        a.M(global[i], global[j]) += me(local[i], local[j]);
        if (bending) a.G(global[i], global[j]) += ge(local[i], local[j]);
      }
    }
  }
  return a;
}

}  // namespace beam
}  // namespace kanegen
