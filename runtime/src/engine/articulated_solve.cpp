// The articulated-body recursion that solves b y' = f for a tree of rigid bodies
// (articulated_solve.hpp). Spatial vectors are (linear, angular) at the body's origin in its own
// components, as the composite recursion's: a motion maps from parent to body as
//   v_B = R_BP (v_P + omega_P x r_P),  omega_B = R_BP omega_P,
// and a force back as f_P = R_BP^T f_B, m_P = R_BP^T m_B + r_P x f_P.
#include "kanegen/engine/articulated_solve.hpp"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Geometry>

#include "kanegen/engine/body_inertia.hpp"
#include "kanegen/engine/dense_ldlt.hpp"

namespace kanegen::detail {

namespace {

// blockdiag(R, R)^T Ia blockdiag(R, R): the articulated inertia's blocks in parent components.
// Z = Ia blockdiag(R, R) column by column as 6-vectors (what vectorises), then R^T on each half of
// Z's columns. Eigen's products of a transposed map and a block of a 6 x 6 go through its general
// evaluator instead (measured: 830 instructions per body for the three blocks).
Eigen::Matrix<double, 6, 6> rotate(const Eigen::Matrix<double, 6, 6>& Ia, const Eigen::Map<const Mat3>& R) {
  Eigen::Matrix<double, 6, 6> Z, Y;
  for (int h = 0; h < 6; h += 3)
    for (int j = 0; j < 3; ++j) Z.col(h + j) = Ia.col(h) * R(0, j) + Ia.col(h + 1) * R(1, j) + Ia.col(h + 2) * R(2, j);
  for (int c = 0; c < 6; ++c) {
    Y.col(c).head<3>() = R.transpose() * Z.col(c).head<3>();
    Y.col(c).tail<3>() = R.transpose() * Z.col(c).tail<3>();
  }
  return Y;
}

// a [r x] and [r x] a for a 3 x 3 a, without forming [r x].
Mat3 times_skew(const Mat3& a, const Vec3& r) {  // a [r x]: column j is a (r x e_j)
  Mat3 out;
  out.col(0) = a.col(1) * r.z() - a.col(2) * r.y();
  out.col(1) = a.col(2) * r.x() - a.col(0) * r.z();
  out.col(2) = a.col(0) * r.y() - a.col(1) * r.x();
  return out;
}
Mat3 skew_times(const Vec3& r, const Mat3& a) {  // [r x] a: column j is r x a_j
  Mat3 out;
  for (int j = 0; j < 3; ++j) out.col(j) = r.cross(a.col(j));
  return out;
}

// Ia (body components, about the body's origin) carried to the parent: X^T Ia X, added to IA_P
// (first: IA_P = M_P + X^T Ia X, the parent's first child to report). With the blocks rotated to
// parent components (A, B; B^T, C), the shift to the parent's origin (v_B = v_P - [r x] omega_P)
// gives A, B - A [r x]; C + [r x] B' - B^T [r x] with B' that new block.
void add_to_parent(const Eigen::Matrix<double, 6, 6>& Ia, const Eigen::Map<const Mat3>& R_BP, const Vec3& r,
                   bool first, const Eigen::Matrix<double, 6, 6>& M_P, Eigen::Matrix<double, 6, 6>& IA_P) {
  const Eigen::Matrix<double, 6, 6> Y = rotate(Ia, R_BP);
  const Mat3 A = Y.topLeftCorner<3, 3>(), B = Y.topRightCorner<3, 3>(), C = Y.bottomRightCorner<3, 3>();
  const Mat3 B2 = B - times_skew(A, r);
  const Mat3 C2 = C + skew_times(r, B2) - times_skew(B.transpose(), r);
  if (first) {
    IA_P.topLeftCorner<3, 3>() = M_P.topLeftCorner<3, 3>() + A;
    IA_P.topRightCorner<3, 3>() = M_P.topRightCorner<3, 3>() + B2;
    IA_P.bottomLeftCorner<3, 3>() = M_P.bottomLeftCorner<3, 3>() + B2.transpose();
    IA_P.bottomRightCorner<3, 3>() = M_P.bottomRightCorner<3, 3>() + C2;
    return;
  }
  IA_P.topLeftCorner<3, 3>() += A;
  IA_P.topRightCorner<3, 3>() += B2;
  IA_P.bottomLeftCorner<3, 3>() += B2.transpose();
  IA_P.bottomRightCorner<3, 3>() += C2;
}

}  // namespace

bool ArticulatedSolve::applicable(const MultibodyModel& mb) {
  for (size_t i = 0; i < mb.bodies.size(); ++i) {
    const BodyModel& b = mb.bodies[i];
    if (b.flexible || b.n_modes > 0 || b.parent < 0 || b.parent > static_cast<int>(i)) return false;
  }
  return mb.ny > 0;
}

bool ArticulatedSolve::chosen(const MultibodyModel& mb, MassSolve how, long ldlt_operations) {
  switch (how) {
    case MassSolve::Ldlt:
      return false;
    case MassSolve::Articulated:
      if (!applicable(mb))
        throw std::invalid_argument("the articulated-body solve needs a tree of rigid bodies; " + mb.name + " has beams");
      return true;
    case MassSolve::Auto:
      break;
  }
  return applicable(mb) && operations(mb) < ldlt_operations;
}

long ArticulatedSolve::operations(const MultibodyModel& mb) {
  // Per body with n free speeds, counting a multiply and an add as 2: U = IA S 66n, D 11n^2, its
  // LDL^T and D^-1 U^T about n^3 + 12n^2, Ia 72n; carried to the parent 470 (three 3x3 rotations
  // 270, the shift 160, the sum 36); solve() 48n + 2n^2, and 96 to carry a force in and a motion out.
  long ops = 0;
  for (const BodyModel& b : mb.bodies) {
    long n = 0;
    for (const int e : b.joint_speeds) n += mb.speeds[static_cast<size_t>(e)].prescribed ? 0 : 1;
    ops += 66 * n + 25 * n * n + n * n * n + 72 * n + 48 * n;
    if (b.parent > 0) ops += 470 + 96;
  }
  return ops;
}

ArticulatedSolve::ArticulatedSolve(const MultibodyModel& mb, std::vector<TreeMapRefs> maps, JointColumns columns)
    : maps_(std::move(maps)), ny_(mb.ny) {
  if (!applicable(mb))
    throw std::invalid_argument("ArticulatedSolve: " + mb.name + " is not a tree of rigid bodies, parents first");
  if (maps_.size() != mb.bodies.size()) throw std::invalid_argument("ArticulatedSolve: one map per body expected");
  const size_t nb = mb.bodies.size();
  bodies_.resize(nb);
  M_.assign(nb, Mat6::Zero());
  int first_pivot = 0;
  for (size_t i = 0; i < nb; ++i) {
    const BodyModel& bm = mb.bodies[i];
    Body& b = bodies_[i];
    b.parent = bm.parent - 1;
    std::vector<int> cols = bm.joint_speeds;
    if (columns == JointColumns::Ascending) std::sort(cols.begin(), cols.end());
    for (size_t c = 0; c < cols.size(); ++c) {
      const SpeedInfo& s = mb.speeds[static_cast<size_t>(cols[c])];
      if (s.prescribed) continue;  // a known acceleration: its column is in f, not in b
      if (b.n == 6) throw std::invalid_argument("ArticulatedSolve: a joint of " + mb.name + " has more than 6 free speeds");
      b.column[static_cast<size_t>(b.n)] = static_cast<int>(c);
      b.speed[static_cast<size_t>(b.n)] = s.index_in_set;
      ++b.n;
    }
    b.first_pivot = first_pivot;
    first_pivot += b.n;
    BodyInertiaTerms terms(0);
    body_inertia(*bm.invariants, Eigen::VectorXd(), Eigen::VectorXd(), Vec3::Zero(), terms);
    M_[i] = terms.M.topLeftCorner<6, 6>();
  }
  // Children come after their parent, and the inward pass meets the highest-numbered child first.
  for (size_t i = 0; i < nb; ++i) {
    const int p = bodies_[i].parent;
    if (p >= 0) bodies_[static_cast<size_t>(p)].first_child = std::max(bodies_[static_cast<size_t>(p)].first_child, static_cast<int>(i));
  }
  if (first_pivot != ny_) throw std::invalid_argument("ArticulatedSolve: the joints' free speeds are not the model's y");
  IA_.assign(nb, Mat6::Zero());
  S_.assign(nb, Columns{});
  U_.assign(nb, Columns{});
  W_.assign(nb, Columns{});
  LD_.assign(nb, Mat6::Identity());
  u_.assign(nb, std::array<double, 6>{});
  pivots_.assign(static_cast<size_t>(ny_), 1.0);
  p_.assign(nb, Vec6::Zero());
}

bool ArticulatedSolve::compute() {
  const int nb = static_cast<int>(bodies_.size());
  bool positive = true;
  for (int i = nb - 1; i >= 0; --i) {
    const size_t k = static_cast<size_t>(i);
    const Body& b = bodies_[k];
    const int n = b.n;
    Columns& S = S_[k];
    Columns& U = U_[k];
    Columns& W = W_[k];
    Mat6& LD = LD_[k];
    const Mat6& IA = b.first_child < 0 ? M_[k] : IA_[k];  // a leaf's articulated inertia is its own
    for (int j = 0; j < n; ++j) {
      S[j] = Eigen::Map<const Vec6>(maps_[k].S + 6 * b.column[static_cast<size_t>(j)]);
      U[j].noalias() = IA * S[j];
    }
    // D = S^T U and its LDL^T in place (column j's pivot on the diagonal, L below it).
    for (int j = 0; j < n; ++j) {
      double d = S[j].dot(U[j]);
      for (int c = 0; c < j; ++c) d -= LD(j, c) * LD(j, c) * LD(c, c);
      LD(j, j) = d;
      pivots_[static_cast<size_t>(b.first_pivot + j)] = d;
      positive = positive && d > 0.0;
      for (int r = j + 1; r < n; ++r) {
        double e = S[r].dot(U[j]);
        for (int c = 0; c < j; ++c) e -= LD(r, c) * LD(j, c) * LD(c, c);
        LD(r, j) = e / d;
      }
    }
    if (!positive) return false;
    // W = U D^-1: L w = u, w /= d, L^T w = w over the columns, six rows at once.
    for (int j = 0; j < n; ++j) {
      W[j] = U[j];
      for (int c = 0; c < j; ++c) W[j] -= LD(j, c) * W[c];
    }
    for (int j = 0; j < n; ++j) W[j] /= LD(j, j);
    for (int j = n - 1; j >= 0; --j)
      for (int c = j + 1; c < n; ++c) W[j] -= LD(c, j) * W[c];
    if (b.parent < 0) continue;
    Mat6 Ia;
    if (n > 0) Ia.noalias() = IA - W[0] * U[0].transpose();
    else Ia = IA;
    for (int j = 1; j < n; ++j) Ia.noalias() -= W[j] * U[j].transpose();
    add_to_parent(Ia, Eigen::Map<const Mat3>(maps_[k].R_BP), Eigen::Map<const Vec3>(maps_[k].r_P),
                  bodies_[static_cast<size_t>(b.parent)].first_child == i, M_[static_cast<size_t>(b.parent)],
                  IA_[static_cast<size_t>(b.parent)]);
  }
  return positive;
}

bool ArticulatedSolve::solve(const double* f, double* x) const {
  const int nb = static_cast<int>(bodies_.size());
  for (auto& p : p_) p.setZero();
  // Inward: u = f - S^T p, and the articulated bias force p + W u carried to the parent.
  for (int i = nb - 1; i >= 0; --i) {
    const size_t k = static_cast<size_t>(i);
    const Body& b = bodies_[k];
    const int n = b.n;
    auto& u = u_[k];
    const Columns& S = S_[k];
    const Columns& W = W_[k];
    Vec6 pa = p_[k];
    for (int j = 0; j < n; ++j) {
      u[j] = f[b.speed[static_cast<size_t>(j)]] - S[j].dot(p_[k]);
      pa += W[j] * u[j];
    }
    if (b.parent < 0) continue;
    const Eigen::Map<const Mat3> R(maps_[k].R_BP);
    const Eigen::Map<const Vec3> r(maps_[k].r_P);
    const Vec3 fv = R.transpose() * pa.head<3>();
    Vec6& pp = p_[static_cast<size_t>(b.parent)];
    pp.head<3>() += fv;
    pp.tail<3>() += R.transpose() * pa.tail<3>() + r.cross(fv);
  }
  // Outward: a = X a_parent, y' = D^-1 (u - U^T a) = D^-1 u - W^T a, a += S y'. p_ now holds a.
  for (int i = 0; i < nb; ++i) {
    const size_t k = static_cast<size_t>(i);
    const Body& b = bodies_[k];
    Vec6 a = Vec6::Zero();
    if (b.parent >= 0) {
      const Eigen::Map<const Mat3> R(maps_[k].R_BP);
      const Eigen::Map<const Vec3> r(maps_[k].r_P);
      const Vec6& ap = p_[static_cast<size_t>(b.parent)];
      a.head<3>() = R * (ap.head<3>() + ap.tail<3>().cross(r));
      a.tail<3>() = R * ap.tail<3>();
    }
    auto& u = u_[k];
    const Mat6& LD = LD_[k];
    const Columns& S = S_[k];
    const Columns& W = W_[k];
    const int n = b.n;
    for (int j = 0; j < n; ++j)
      for (int c = 0; c < j; ++c) u[j] -= LD(j, c) * u[c];
    for (int j = 0; j < n; ++j) u[j] /= LD(j, j);
    for (int j = n - 1; j >= 0; --j)
      for (int c = j + 1; c < n; ++c) u[j] -= LD(c, j) * u[c];
    Vec6 acc = a;
    for (int j = 0; j < n; ++j) {
      u[j] -= W[j].dot(a);
      acc += S[j] * u[j];
      x[b.speed[static_cast<size_t>(j)]] = u[j];
    }
    p_[k] = acc;
  }
  return all_finite(x, ny_);
}

std::vector<TreeMapRefs> tree_maps(const MultibodyData& d) {
  std::vector<TreeMapRefs> maps;
  for (size_t k = 0; k < d.joint_S.size(); ++k)
    maps.push_back({d.joint_S[k].data(), d.parent_map[k].Q.data(), d.parent_map[k].r_P.data()});
  return maps;
}

std::optional<ArticulatedSolve> generic_articulated_solve(const MultibodyModel& mb, const MultibodyData& d,
                                                          MassSolve how) {
  if (!ArticulatedSolve::chosen(mb, how, DenseLdlt::operations(mb.ny))) return std::nullopt;
  return std::optional<ArticulatedSolve>(std::in_place, mb, tree_maps(d), JointColumns::ModelOrder);
}

}  // namespace kanegen::detail
