// Modal data of a flexible beam (paper Appendix A, B): per-family clamped finite-element
// eigenproblems, mass-normalised modes, shape data at the mass points, modal stiffness, damping
// and the modal geometric stiffness G_r.
#include "kanegen/beam/modal_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "kanegen/beam/beam_element.hpp"
#include "kanegen/model/errors.hpp"
#include "kanegen/numeric/orthogonality.hpp"

namespace kanegen {

using beam::BeamElement;

const char* to_string(ModeFamily f) { return beam::family_key(f); }

int mode_count(const ModeCounts& c, ModeFamily f) {
  switch (f) {
    case ModeFamily::Axial: return c.axial;
    case ModeFamily::Torsion: return c.torsion;
    case ModeFamily::Bending12: return c.bending12;
    case ModeFamily::Bending13: return c.bending13;
  }
  return 0;
}


namespace {

constexpr ModeFamily kFamilies[4] = {ModeFamily::Axial, ModeFamily::Torsion, ModeFamily::Bending12,
                                     ModeFamily::Bending13};


// Deterministic sign: the component of largest magnitude is made positive. Components within a
// relative 1e-9 of the maximum count as tied (exact ties occur by symmetry, e.g. axial mode 3;
// the two eigensolvers agree to ~1e-10), and the lowest index among them decides.
void fix_sign(Eigen::Ref<Eigen::VectorXd> v) {
  const double vmax = v.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::abs(v(i)) >= vmax * (1.0 - 1e-9)) {
      if (v(i) < 0) v = -v;
      return;
    }
  }
}

double signed_omega(double eigenvalue) {
  return eigenvalue >= 0 ? std::sqrt(eigenvalue) : -std::sqrt(-eigenvalue);
}

// The lowest `count` eigenpairs of K x = lambda M x (K positive definite: the beam is clamped).
// Solved as M x = mu K x, mu = 1/lambda: the Cholesky factor is K's, so the largest mu (the
// lowest frequencies, the ones kept) are as accurate as the rounding of K's entries allows
// (about eps |v|^T |K| |v| / lambda, 1e-9 for mode 1 of 100 elements). The direct form adds an
// error ~eps lambda_max/lambda_1 (1e-6 at a few hundred elements, seen in the tests). It also
// tolerates a singular M (the lumped model of a Timoshenko beam has near-massless zig-zag
// modes): those have mu = 0 and are never among the lowest.
struct FamilyModes {
  Eigen::VectorXd lambda;  // ascending
  Eigen::MatrixXd V;       // columns M-normalised
};

FamilyModes dense_lowest_modes(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M, int count) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(M, K, Eigen::ComputeEigenvectors);
  if (es.info() != Eigen::Success) throw std::runtime_error("beam eigenproblem failed");
  const Eigen::Index n = K.rows();
  FamilyModes out;
  out.lambda.resize(count);
  out.V.resize(n, count);
  for (int j = 0; j < count; ++j) {
    const double mu = es.eigenvalues()(n - 1 - j);
    Eigen::VectorXd v = es.eigenvectors().col(n - 1 - j);
    const double vMv = v.dot(M * v);  // = mu, as v^T K v = 1
    if (!(mu > 0) || !(vMv > 0)) throw std::runtime_error("beam eigenproblem: requested mode has no mass");
    v /= std::sqrt(vMv);
    // 1/mu, not the Rayleigh quotient v^T K v: that sum cancels down from ~lambda_max.
    out.lambda(j) = 1.0 / mu;
    out.V.col(j) = v;
  }
  return out;
}

// Subspace iteration (Bathe) with the banded Cholesky factor of K: X <- K^-1 M X, then
// Rayleigh-Ritz on the p-dimensional subspace. Converges for mode j like (lambda_j/lambda_p+1)^k;
// with p = max(2 count, count + 8) that is <= 0.1 per iteration even for the axial family
// (lambda_n ~ (2n-1)^2). Costs O(n p) per iteration instead of the dense O(n^3). Returns false
// (the caller then uses the dense solver) for small problems or if it does not converge.
bool subspace_lowest_modes(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M, int count, FamilyModes& out) {
  const Eigen::Index n = K.rows();
  const Eigen::Index p = std::min<Eigen::Index>(n, std::max(2 * count, count + 8));
  if (n <= 64 || 2 * p > n) return false;
  const Eigen::SparseMatrix<double> Ks = K.sparseView(), Ms = M.sparseView();
  // The family matrices are banded in node order: no fill-reducing permutation needed.
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> llt(Ks);
  if (llt.info() != Eigen::Success) return false;
  // Deterministic start (xorshift64), so that two builds are bit-identical.
  Eigen::MatrixXd X(n, p);
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  for (Eigen::Index j = 0; j < p; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      state ^= state << 13;
      state ^= state >> 7;
      state ^= state << 17;
      X(i, j) = static_cast<double>(state >> 11) * (2.0 / 9007199254740992.0) - 1.0;
    }
  Eigen::MatrixXd Y, Xb, Kr, Mr, prev;
  for (int it = 0; it < 300; ++it) {
    Y = Ms * X;
    Xb = llt.solve(Y);
    for (Eigen::Index j = 0; j < p; ++j) Xb.col(j).normalize();  // scaling keeps the subspace
    Y = Ms * Xb;
    Mr = Xb.transpose() * Y;
    Kr = Xb.transpose() * (Ks * Xb);
    Mr = 0.5 * (Mr + Mr.transpose()).eval();
    Kr = 0.5 * (Kr + Kr.transpose()).eval();
    // Ritz problem M_r q = mu K_r q, largest mu first (as in the dense solver, K_r's Cholesky).
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Mr, Kr, Eigen::ComputeEigenvectors);
    if (es.info() != Eigen::Success) return false;
    X = Xb * es.eigenvectors().rowwise().reverse();
    out.lambda.resize(count);
    for (int j = 0; j < count; ++j) {
      const double mu = es.eigenvalues()(p - 1 - j);
      if (!(mu > 0)) return false;
      out.lambda(j) = 1.0 / mu;
      X.col(j) /= std::sqrt(X.col(j).dot(Ms * X.col(j)));
    }
    if (it > 0) {
      // Converged when every kept Ritz vector stops moving. The Ritz step's own rounding is
      // ~eps (lambda_p/lambda_1) ~ 1e-11 for bending, so the vectors are good to ~1e-10; they
      // are exactly (to rounding) M-orthonormal and K-orthogonal either way.
      double worst = 0.0;
      for (int j = 0; j < count; ++j) {
        const double s = X.col(j).dot(prev.col(j)) < 0 ? -1.0 : 1.0;
        worst = std::max(worst, (X.col(j) - s * prev.col(j)).norm() / X.col(j).norm());
      }
      if (worst < 1e-10) {
        out.V = X.leftCols(count);
        return true;
      }
    }
    prev = X.leftCols(count);
  }
  return false;
}

FamilyModes lowest_modes(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M, int count, bool dense) {
  FamilyModes out;
  if (!dense && subspace_lowest_modes(K, M, count, out)) return out;
  return dense_lowest_modes(K, M, count);
}

// The paper's alternative to the finite-element modes: closed-form clamped-free modes of a
// uniform beam (Euler-Bernoulli bending, bar axial and torsion), sampled at the nodes and then
// interpolated by the element shape functions like the finite-element modes. Normalised with
// the continuum mass (integral rho A W^2 dx = 1), so the point-sum modal mass is the identity
// only to the discretisation error.
FamilyModes analytic_family_modes(const Body& body, ModeFamily f, int count, const std::vector<double>& node_x) {
  const std::vector<double> omega = analytic_frequencies(body, f, count);
  if (static_cast<int>(omega.size()) != count) {
    SourceLocation w = body.where;
    w.key_path += ".segments";
    throw ModelError(w, "analytic modes need a uniform beam, but the segments of '" + body.name + "' differ",
                     "segments with equal section properties, or finite-element modes");
  }
  const BeamSegment& s = body.segments.front();
  const double L = body.beam_length();
  const int E = static_cast<int>(node_x.size()) - 1;
  const int nd = beam::family_dofs_per_node(f);
  FamilyModes out;
  out.lambda.resize(count);
  out.V = Eigen::MatrixXd::Zero(nd * E, count);
  constexpr double kPi = 3.14159265358979323846;
  for (int j = 0; j < count; ++j) {
    out.lambda(j) = omega[j] * omega[j];
    for (int node = 1; node <= E; ++node) {
      const double x = node_x[node];
      const int row = (node - 1) * nd;
      if (nd == 1) {
        // sin((2n-1) pi x/(2L)), integral of sin^2 = L/2; mass per length rho A or rho Ip.
        const double m = f == ModeFamily::Axial ? s.rho * s.A : s.rho * (s.I2 + s.I3);
        out.V(row, j) = std::sqrt(2.0 / (m * L)) * std::sin((2 * j + 1) * kPi * x / (2 * L));
      } else {
        const ModeShapeValue w = cantilever_mode_shape(j + 1, L, x);
        const double c = 1.0 / std::sqrt(s.rho * s.A * L);  // integral W^2 = L
        out.V(row, j) = c * w.value;
        // bending12: theta3 = +u2'; bending13: theta2 = -u3'.
        out.V(row + 1, j) = (f == ModeFamily::Bending12 ? c : -c) * w.slope;
      }
    }
  }
  return out;
}

}  // namespace

FamilyMatrices family_matrices(const Body& body, ModeFamily family, double axial_force) {
  const std::vector<BeamElement> elements = beam::discretise(body);
  beam::FamilyAssembly a = beam::assemble_family(elements, family, body.mass_model);
  FamilyMatrices out;
  out.K = a.K;
  if (axial_force != 0.0) out.K += axial_force * a.G;
  out.M = a.M;
  Eigen::VectorXd lambda;
  Eigen::LLT<Eigen::MatrixXd> llt(out.K);
  if (llt.info() == Eigen::Success) {
    // K positive definite: solve M x = mu K x (see lowest_modes) for accurate low frequencies.
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(out.M, out.K, Eigen::EigenvaluesOnly);
    if (es.info() != Eigen::Success)
      throw std::runtime_error("family_matrices: eigenproblem failed for body '" + body.name + "'");
    const Eigen::Index n = es.eigenvalues().size();
    lambda.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double mu = es.eigenvalues()(n - 1 - i);
      lambda(i) = mu > 0 ? 1.0 / mu : std::numeric_limits<double>::infinity();
    }
  } else {
    // Buckled (K + F G indefinite): M is positive definite for the consistent model.
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(out.K, out.M, Eigen::EigenvaluesOnly);
    if (es.info() != Eigen::Success)
      throw std::runtime_error("family_matrices: eigenproblem failed for body '" + body.name + "'");
    lambda = es.eigenvalues();
  }
  out.omega = lambda.unaryExpr(&signed_omega);
  return out;
}

namespace {

// --- The stages of build_modal_data(), in order. ---

// Arc lengths of the nodes: the elements' starts and the tip.
std::vector<double> node_positions(const std::vector<BeamElement>& elements, double length) {
  std::vector<double> x;
  for (const BeamElement& e : elements) x.push_back(e.x0);
  x.push_back(length);
  return x;
}

// The element holding arc length s (the last one starting at or before it; the last element at
// the tip), for shape_at() and the attachment loads alike.
int element_holding(const std::vector<double>& node_x, double s) {
  const int E = static_cast<int>(node_x.size()) - 1;
  const int e = static_cast<int>(std::upper_bound(node_x.begin(), node_x.end(), s) - node_x.begin()) - 1;
  return std::min(std::max(e, 0), E - 1);
}

// Nodes and shear parameters, kept for shape_at() at arbitrary arc lengths.
void set_geometry(const Body& body, const std::vector<BeamElement>& elements, BeamModalData& d) {
  d.body = body.name;
  d.length = body.beam_length();
  d.node_x = node_positions(elements, d.length);
  for (const BeamElement& e : elements) {
    d.element_lambda2.push_back(e.lambda2);
    d.element_lambda3.push_back(e.lambda3);
  }
}

// Mode counts per family, checked before any work.
void check_mode_counts(const Body& body, int E) {
  for (ModeFamily f : kFamilies) {
    const int want = mode_count(body.modes, f);
    const int have = beam::family_dofs_per_node(f) * E;
    if (want < 0 || want > have) {
      SourceLocation w = body.where;
      w.key_path += std::string(".modes.") + beam::family_key(f);
      throw ModelError(w,
                       "body '" + body.name + "' asks for " + std::to_string(want) + " " +
                           beam::family_key(f) + " modes but its " + std::to_string(E) +
                           " elements have " + std::to_string(have) + " " + beam::family_key(f) +
                           " degrees of freedom",
                       "0 to " + std::to_string(have) + " (or more elements)");
    }
  }
}

// Unit point loads of family f at arc length s as generalized nodal forces: the virtual work of
// a force e along n_c is (S e_c) . delta e, of a moment R's row (eqs. A1, A2). Axial: force n1;
// torsion: moment n1; bending12: force n2, moment n3; bending13: force n3, moment n2.
void add_unit_loads(const std::vector<BeamElement>& elements, const std::vector<double>& node_x, ModeFamily f, double s,
                    Eigen::MatrixXd& F) {
  struct Row { bool moment; int row; };
  static const Row kRows[4][2] = {{{false, 0}, {false, -1}},
                                  {{true, 0}, {false, -1}},
                                  {{false, 1}, {true, 2}},
                                  {{false, 2}, {true, 1}}};
  const BeamElement& e = elements[element_holding(node_x, s)];
  const double xi = std::min(1.0, std::max(0.0, (s - e.x0) / e.length));
  beam::Matrix3x12 S, R;
  beam::element_shape(e, xi, S, R);
  const int nd = beam::family_dofs_per_node(f);
  const std::array<int, 2> comps = beam::family_components(f);
  for (const Row& r : kRows[static_cast<int>(f)]) {
    if (r.row < 0) continue;
    F.conservativeResize(F.rows(), F.cols() + 1);
    F.col(F.cols() - 1).setZero();
    for (int node = 0; node < 2; ++node) {
      const int global_node = e.index + node;
      if (global_node == 0) continue;  // the clamped root takes the load itself
      for (int c = 0; c < nd; ++c)
        F((global_node - 1) * nd + c, F.cols() - 1) = (r.moment ? R : S)(r.row, 6 * node + comps[c]);
    }
  }
}

Eigen::MatrixXd static_shapes(const std::vector<BeamElement>& elements, const std::vector<double>& node_x, ModeFamily f,
                              const Eigen::MatrixXd& K, const std::vector<double>& arc_lengths) {
  Eigen::MatrixXd F(K.rows(), 0);
  for (double s : arc_lengths) add_unit_loads(elements, node_x, f, s, F);
  if (F.cols() == 0) return F;
  // Banded in node order, as in subspace_lowest_modes: no fill-reducing permutation needed.
  const Eigen::SparseMatrix<double> Ks = K.sparseView();
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> llt(Ks);
  if (llt.info() != Eigen::Success) throw std::runtime_error("attachment modes: family stiffness not positive definite");
  return llt.solve(F);
}

// Appends the attachment modes to a family's modes fm (M-orthonormal): the static shapes are
// M-projected off fm.V (twice: one classical Gram-Schmidt pass loses orthogonality to rounding),
// their independent part kept, and the reduced eigenproblem of the enlarged basis solved, so that
// the basis is modal again (diagonal modal mass and stiffness, ascending). Its lowest Ritz pairs
// are the eigenmodes (to their own accuracy); the others are above every kept eigenvalue (a
// vector M-orthogonal to the lowest n eigenvectors has a Rayleigh quotient >= lambda_n+1), so
// the attachment modes come last. Returns how many were added.
int append_attachment_modes(const beam::FamilyAssembly& a, const Eigen::MatrixXd& shapes, FamilyModes& fm) {
  Eigen::MatrixXd Rs = shapes;
  for (Eigen::Index j = 0; j < Rs.cols(); ++j) {
    // Unit M-norm first, so that force and moment shapes (different units) compare.
    const double n = std::sqrt(Rs.col(j).dot(a.M * Rs.col(j)));
    if (n > 0 && std::isfinite(n)) Rs.col(j) /= n;
    else Rs.col(j).setZero();  // a load at the clamped root: no deformation
  }
  for (int pass = 0; pass < 2; ++pass) Rs -= fm.V * (fm.V.transpose() * (a.M * Rs));
  Eigen::MatrixXd C = Rs.transpose() * (a.M * Rs);
  C = 0.5 * (C + C.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> gram(C);
  // Kept directions: at least 1e-7 of a unit shape outside the span (eigenvalue 1e-14); the
  // projection's rounding is ~1e-16 of it, and a shape the eigenmodes already span (all DOFs
  // kept, a repeated point, the root) falls below and is dropped.
  std::vector<Eigen::Index> keep;
  for (Eigen::Index j = 0; j < C.rows(); ++j)
    if (gram.eigenvalues()(j) > 1e-14) keep.push_back(j);
  const int n_eigen = static_cast<int>(fm.V.cols());
  const int n_attach = static_cast<int>(keep.size());
  if (n_attach == 0) return 0;
  Eigen::MatrixXd B(fm.V.rows(), n_eigen + n_attach);
  B.leftCols(n_eigen) = fm.V;
  for (int j = 0; j < n_attach; ++j)
    B.col(n_eigen + j) = Rs * gram.eigenvectors().col(keep[j]) / std::sqrt(gram.eigenvalues()(keep[j]));
  Eigen::MatrixXd Kr = B.transpose() * a.K * B, Mr = B.transpose() * a.M * B;
  Kr = 0.5 * (Kr + Kr.transpose()).eval();
  Mr = 0.5 * (Mr + Mr.transpose()).eval();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kr, Mr, Eigen::ComputeEigenvectors);
  if (es.info() != Eigen::Success) throw std::runtime_error("attachment modes: reduced eigenproblem failed");
  fm.V = B * es.eigenvectors();
  fm.lambda = es.eigenvalues();
  return n_attach;
}

// One family's basis and its modal blocks.
struct FamilyBasis {
  Eigen::MatrixXd V;  // family DOFs x count, signs fixed
  Eigen::VectorXd lambda;
  Eigen::MatrixXd K, M;  // modal blocks
  int n_attach = 0;
};

FamilyBasis family_basis(const Body& body, const std::vector<BeamElement>& elements, ModeFamily f,
                         const BeamModelOptions& opt, const std::vector<double>& node_x) {
  FamilyBasis out;
  const int count = mode_count(body.modes, f);
  if (count == 0) return out;
  const beam::FamilyAssembly a = beam::assemble_family(elements, f, body.mass_model);
  FamilyModes fm = opt.analytic_modes ? analytic_family_modes(body, f, count, node_x)
                                      : lowest_modes(a.K, a.M, count, opt.dense_eigensolver);
  if (body.attachment_modes != AttachmentModes::None && !body.attachment_points.empty())
    out.n_attach = append_attachment_modes(a, static_shapes(elements, node_x, f, a.K, body.attachment_points), fm);
  for (Eigen::Index j = 0; j < fm.V.cols(); ++j) fix_sign(fm.V.col(j));
  // The modal mass is always the sum over the mass points (a.M is built from them).
  out.M = fm.V.transpose() * a.M * fm.V;
  if (opt.analytic_modes && out.n_attach == 0)
    out.K = fm.lambda.asDiagonal();
  else
    out.K = fm.V.transpose() * a.K * fm.V;
  // Diagonal in exact arithmetic (orthogonality.hpp); the closed-form modes' mass is so only to
  // discretisation error, entries far above the rounding noise, which stay.
  detail::zero_orthogonal_to_rounding(out.M);
  detail::zero_orthogonal_to_rounding(out.K);
  out.V = std::move(fm.V);
  out.lambda = std::move(fm.lambda);
  return out;
}

// The families' bases into the eta layout: the nodal modal matrix X, the modal mass and
// stiffness blocks, the frequencies and the damping.
void lay_out_families(const Body& body, int E, const FamilyBasis (&bases)[4], BeamModalData& d) {
  int offset = 0;
  for (ModeFamily f : kFamilies) {
    const int fi = static_cast<int>(f);
    d.family_offset[fi] = offset;
    d.family_count[fi] = static_cast<int>(bases[fi].V.cols());
    d.family_attachment[fi] = bases[fi].n_attach;
    offset += d.family_count[fi];
  }
  const int M = offset;
  d.n_modes = M;
  d.X = Eigen::MatrixXd::Zero(6 * (E + 1), M);
  d.K = Eigen::MatrixXd::Zero(M, M);
  d.M = Eigen::MatrixXd::Zero(M, M);
  d.damping = Eigen::VectorXd::Zero(M);
  d.modes.resize(M);
  for (ModeFamily f : kFamilies) {
    const int fi = static_cast<int>(f);
    const FamilyBasis& b = bases[fi];
    const int count = d.family_count[fi], off = d.family_offset[fi];
    if (count == 0) continue;
    const int nd = beam::family_dofs_per_node(f);
    const std::array<int, 2> comps = beam::family_components(f);
    for (int j = 0; j < count; ++j) {
      d.modes[off + j] = {f, j, std::sqrt(std::max(0.0, b.lambda(j))), j >= count - b.n_attach};
      for (int node = 1; node <= E; ++node)
        for (int c = 0; c < nd; ++c) d.X(6 * node + comps[c], off + j) = b.V((node - 1) * nd + c, j);
    }
    d.M.block(off, off, count, count) = b.M;
    d.K.block(off, off, count, count) = b.K;
  }
  for (int r = 0; r < M; ++r) d.damping(r) = 2.0 * body.modal_damping * d.modes[r].omega;
}

// Mass points and their shape data (eqs. A6, A7): phi = S X_e, psi = R X_e with X_e the 12
// rows of the element's two nodes (consecutive in the node-major X).
void build_mass_points(const std::vector<BeamElement>& elements, BeamMassModel mass_model, BeamModalData& d) {
  beam::Matrix3x12 S, R;
  for (const BeamElement& e : elements) {
    const auto Xe = d.X.middleRows(6 * e.index, 12);
    for (const beam::ElementMassPoint& p : beam::element_mass_points(e, mass_model)) {
      beam::element_shape(e, p.xi, S, R);
      MassPoint mp;
      mp.mass = p.mass;
      mp.r = Vec3(e.x0 + p.xi * e.length, 0.0, 0.0);
      mp.inertia = p.inertia_diag.asDiagonal();
      mp.phi = S * Xe;
      mp.psi = R * Xe;
      mp.element = e.index;
      d.points.push_back(std::move(mp));
    }
  }
}

// Geometric stiffness (eq. B6 and formulation note 3.2): the axial force of element e in
// axial mode r (unit eta_r) is F_e = (EA/L)(X(u1 at B, r) - X(u1 at A, r)); then
// G_r = sum_e F_e X_e^T Gbar_e X_e, which only has bending rows and columns. The per-element
// terms are the membrane elements, projected once here for both uses.
void build_geometric_stiffness(const std::vector<BeamElement>& elements, BeamModalData& d) {
  const int M = d.n_modes;
  const int na = d.family_count[static_cast<int>(ModeFamily::Axial)];
  const int a0 = d.family_offset[static_cast<int>(ModeFamily::Axial)];
  d.G_axial.assign(na, Eigen::MatrixXd::Zero(M, M));
  d.axial_compliance.resize(na);
  for (int j = 0; j < na; ++j) d.axial_compliance[j] = 1.0 / d.K(a0 + j, a0 + j);
  Eigen::MatrixXd XtG(M, 12);
  for (const BeamElement& e : elements) {
    const auto Xe = d.X.middleRows(6 * e.index, 12);
    BeamModalData::MembraneElement me;
    me.EA_over_L = e.EA / e.length;
    me.d = Xe.row(6) - Xe.row(0);
    XtG.noalias() = Xe.transpose() * beam::element_geometric(e);
    me.Gbar.resize(M, M);
    me.Gbar.noalias() = XtG * Xe;
    for (int j = 0; j < na; ++j) d.G_axial[j] += (me.EA_over_L * me.d(a0 + j)) * me.Gbar;
    d.membrane.push_back(std::move(me));
  }
  for (auto& G : d.G_axial) G = 0.5 * (G + G.transpose()).eval();  // exact symmetry
}

}  // namespace

Eigen::MatrixXd attachment_shapes(const Body& body, ModeFamily family, const std::vector<double>& arc_lengths) {
  const std::vector<BeamElement> elements = beam::discretise(body);
  const beam::FamilyAssembly a = beam::assemble_family(elements, family, body.mass_model);
  return static_shapes(elements, node_positions(elements, body.beam_length()), family, a.K, arc_lengths);
}

BeamModalData build_modal_data(const Body& body, const BeamModelOptions& opt) {
  const std::vector<BeamElement> elements = beam::discretise(body);
  BeamModalData d;
  set_geometry(body, elements, d);
  const int E = static_cast<int>(elements.size());
  check_mode_counts(body, E);
  FamilyBasis bases[4];
  for (ModeFamily f : kFamilies) bases[static_cast<int>(f)] = family_basis(body, elements, f, opt, d.node_x);
  lay_out_families(body, E, bases, d);
  build_mass_points(elements, body.mass_model, d);
  // Without axial modes G_axial stays empty, as before; the membrane elements serve the
  // per-element energies, which need no kept axial mode.
  if (opt.include_geometric) build_geometric_stiffness(elements, d);
  return d;
}

void BeamModalData::shape_at(double s, Eigen::Ref<Matrix3X> phi, Eigen::Ref<Matrix3X> psi) const {
  const int E = static_cast<int>(node_x.size()) - 1;
  // Allow rounding of a sum of segment lengths at the tip.
  const double tol = 1e-12 * std::max(1.0, length);
  if (E < 1 || !(s >= -tol && s <= length + tol))
    throw std::out_of_range("shape_at: arc length " + std::to_string(s) + " outside [0, " +
                            std::to_string(length) + "] of body '" + body + "'");
  s = std::min(std::max(s, 0.0), length);
  const int e = element_holding(node_x, s);
  beam::BeamElement el;
  el.index = e;
  el.x0 = node_x[e];
  el.length = node_x[e + 1] - node_x[e];
  el.lambda2 = element_lambda2[e];
  el.lambda3 = element_lambda3[e];
  const double xi = std::min(1.0, std::max(0.0, (s - el.x0) / el.length));
  beam::Matrix3x12 S, R;
  beam::element_shape(el, xi, S, R);
  phi.noalias() = S * X.middleRows(6 * e, 12);
  psi.noalias() = R * X.middleRows(6 * e, 12);
}

ShapeAt BeamModalData::shape_at(double s) const {
  ShapeAt out;
  out.phi.resize(3, n_modes);
  out.psi.resize(3, n_modes);
  shape_at(s, out.phi, out.psi);
  return out;
}

}  // namespace kanegen
