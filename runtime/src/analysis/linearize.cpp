// Linearisation about an operating point, steady states and the modes of A (analysis/linearize.hpp).
#include "kanegen/analysis/linearize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include "kanegen/beam/modal_data.hpp"

namespace kanegen {

namespace {

constexpr const char* kDofNames[6] = {"r1", "r2", "r3", "t1", "t2", "t3"};

DofSpec& dof_spec(Joint& j, bool rotation, int axis) { return rotation ? j.rotation[axis] : j.translation[axis]; }
const DofSpec& dof_spec(const Joint& j, bool rotation, int axis) {
  return rotation ? j.rotation[axis] : j.translation[axis];
}

// The value of a DOF at time T: its profile's when prescribed, its initial (free) or locked value otherwise.
double dof_value_at(const Model& m, const DofSpec& s, double T) {
  if (s.mode != DofMode::Prescribed) return s.initial;
  const auto it = m.profiles.find(s.profile);
  if (it == m.profiles.end()) throw std::invalid_argument("profile '" + s.profile + "' is not defined");
  return evaluate(it->second, T).q;
}

Profile linear_profile(const std::string& name, double q, double rate, double T) {
  Profile p;
  p.name = name;
  p.type = ProfileType::Polynomial;
  p.coefficients = {q, rate};
  p.t0 = T;
  return p;
}

// For each free speed: the coordinate that moves with it and the factor from that coordinate to
// a small displacement along the speed (1; 2 for the vector part of Euler parameters, whose
// small-rotation value is half the angle).
struct SpeedCoordinate {
  int coord = -1;
  double factor = 1.0;
};

std::vector<SpeedCoordinate> speed_coordinates(const MultibodyModel& model) {
  std::vector<SpeedCoordinate> out(model.ny);
  auto put = [&](int speed, int coord, double factor) {
    if (speed < 0 || coord < 0) return;
    const SpeedInfo& s = model.speeds[speed];
    if (s.prescribed) return;
    out[s.index_in_set] = {coord, factor};
  };
  for (const BodyModel& b : model.bodies) {
    if (b.quaternion)
      for (int k = 0; k < 3; ++k) put(b.quat_speed + k, b.quat_coord + 1 + k, 2.0);
    for (const JointAngle& a : b.angles)
      if (a.mode == DofMode::Free) put(a.speed, a.coord, 1.0);
    for (const JointTranslation& tr : b.translations)
      if (tr.mode == DofMode::Free) put(tr.speed, tr.coord, 1.0);
    for (int k = 0; k < b.n_modes; ++k) put(b.modal_speed + k, b.modal_coord + k, 1.0);
  }
  return out;
}

void normalise_quaternions(const MultibodyModel& model, Eigen::Ref<Eigen::VectorXd> q) {
  for (const BodyModel& b : model.bodies)
    if (b.quaternion) {
      const double n = q.segment(b.quat_coord, 4).norm();
      if (n > 0) q.segment(b.quat_coord, 4) /= n;
    }
}

JacobianMethod preferred_method(const StateJacobian& jac) {
  return jac.exact_available() ? JacobianMethod::Exact : JacobianMethod::CentralDifference;
}

// J at (t, x) by the preferred method; falls back to central differences if Exact fails.
bool jacobian(StateJacobian& jac, double t, const Eigen::VectorXd& x, Eigen::MatrixXd& J, JacobianMethod& used,
              std::string& note) {
  used = preferred_method(jac);
  if (jac.compute(t, x, J, used)) return true;
  if (used == JacobianMethod::Exact) {
    note = "exact Jacobian failed (" + jac.failure() + "), central differences used";
    used = JacobianMethod::CentralDifference;
    return jac.compute(t, x, J, used);
  }
  return false;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

Model hold_prescribed_rates(const Model& m, double T) {
  Model out = m;
  std::map<std::string, Profile> held;
  for (const Joint& j : m.joints)
    for (const auto* set : {&j.rotation, &j.translation})
      for (const DofSpec& s : *set) {
        if (s.mode != DofMode::Prescribed || held.count(s.profile)) continue;
        const auto it = m.profiles.find(s.profile);
        if (it == m.profiles.end()) throw std::invalid_argument("profile '" + s.profile + "' is not defined");
        const ProfileSample p = evaluate(it->second, T);
        held[s.profile] = linear_profile(s.profile, p.q, p.qd, T);
      }
  for (auto& kv : held) out.profiles[kv.first] = kv.second;
  return out;
}

JointDof find_joint_dof(const Model& m, const std::string& name) {
  std::string names;
  for (const Joint& j : m.joints) names += (names.empty() ? "" : ", ") + j.name;
  const auto dot = name.rfind('.');
  if (dot == std::string::npos)
    throw std::invalid_argument("--joint '" + name + "': expected JOINT.DOF (DOF one of r1 r2 r3 t1 t2 t3), joints: " +
                                names);
  const std::string jn = name.substr(0, dot), dn = name.substr(dot + 1);
  JointDof out;
  for (size_t k = 0; k < m.joints.size(); ++k)
    if (m.joints[k].name == jn) out.joint = static_cast<int>(k);
  if (out.joint < 0) throw std::invalid_argument("--joint '" + name + "': no joint named '" + jn + "' (joints: " + names + ")");
  for (int d = 0; d < 6; ++d)
    if (dn == kDofNames[d]) {
      out.rotation = d < 3;
      out.axis = d % 3;
      return out;
    }
  throw std::invalid_argument("--joint '" + name + "': unknown DOF '" + dn + "' (one of r1 r2 r3 t1 t2 t3)");
}

Model spin_joint(const Model& m, const JointDof& dof, double rate, double T) {
  Model out = m;
  // Every prescribed DOF still at its value at T (the other joints hold the configuration).
  std::map<std::string, Profile> held;
  for (const Joint& j : m.joints)
    for (const auto* set : {&j.rotation, &j.translation})
      for (const DofSpec& s : *set)
        if (s.mode == DofMode::Prescribed && !held.count(s.profile))
          held[s.profile] = linear_profile(s.profile, dof_value_at(m, s, T), 0.0, T);
  for (auto& kv : held) out.profiles[kv.first] = kv.second;
  // The spun DOF gets a profile of its own (its old one may drive other DOFs too).
  DofSpec& s = dof_spec(out.joints[dof.joint], dof.rotation, dof.axis);
  const double q0 = dof_value_at(m, dof_spec(m.joints[dof.joint], dof.rotation, dof.axis), T);
  std::string name = "campbell_spin";
  while (out.profiles.count(name)) name += "_";
  out.profiles[name] = linear_profile(name, q0, rate, T);
  s.mode = DofMode::Prescribed;
  s.profile = name;
  return out;
}

// ---------------------------------------------------------------------------------------------

SteadyState steady_state(MultibodySystem& sys, double t, const Eigen::VectorXd& x_guess, const SteadyStateOptions& opt) {
  const MultibodyModel& model = sys.model();
  const int nq = model.nq, ny = model.ny, n = sys.state_size();
  SteadyState out;
  out.x = x_guess;
  out.x.segment(nq, ny).setZero();
  normalise_quaternions(model, out.x.head(nq));
  Eigen::VectorXd xdot(n);
  Eigen::MatrixXd J(n, n);
  StateJacobian jac(sys);
  if (ny == 0) {
    out.converged = true;
    return out;
  }
  auto residual = [&](double& r) {
    if (!sys.rhs(t, out.x, xdot)) return false;
    r = xdot.segment(nq, ny).lpNorm<Eigen::Infinity>();
    return std::isfinite(r);
  };
  double r = 0;
  if (!residual(r)) {
    out.failure = "the equations cannot be evaluated at the initial guess: " + sys.failure();
    return out;
  }
  out.residual_scale = r > 0 ? r : 1.0;
  for (int it = 0; it < opt.max_iterations; ++it) {
    out.residual = r;
    std::string note;
    if (!jacobian(jac, t, out.x, J, out.method, note)) {
      out.failure = "the Jacobian cannot be evaluated: " + jac.failure();
      return out;
    }
    // dy'/dq at y = 0; the minimum-norm least-squares step leaves neutral directions alone.
    const Eigen::MatrixXd Jyq = J.block(nq, 0, ny, nq);
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(Jyq);
    // Rank threshold: the Jacobian's own error (~1e-10 relative) is far below 1e-9 of its largest pivot.
    cod.setThreshold(1e-9);
    const Eigen::VectorXd step = -cod.solve(Eigen::VectorXd(xdot.segment(nq, ny)));
    if (!step.allFinite()) {
      out.failure = "Newton step not finite";
      return out;
    }
    out.x.head(nq) += step;
    normalise_quaternions(model, out.x.head(nq));
    out.iterations = it + 1;
    if (!residual(r)) {
      out.failure = "the equations cannot be evaluated at Newton iterate " + std::to_string(it + 1) + ": " + sys.failure();
      return out;
    }
    out.residual = r;
    const double q_scale = 1.0 + out.x.head(nq).lpNorm<Eigen::Infinity>();
    const bool small_step = step.lpNorm<Eigen::Infinity>() <= opt.step_tolerance * q_scale;
    const bool small_residual = r <= opt.residual_tolerance * out.residual_scale;
    if (small_step && small_residual) {
      out.converged = true;
      return out;
    }
    if (small_step) {
      // The step vanished but y' did not: a least-squares minimum that is no equilibrium.
      out.failure = "no equilibrium: Newton stalled with |y'| = " + std::to_string(r) + " (least-squares minimum)";
      return out;
    }
    if (!(out.x.head(nq).lpNorm<Eigen::Infinity>() < 1e6)) {
      out.failure = "Newton diverged (coordinates beyond 1e6)";
      return out;
    }
  }
  out.failure = "Newton did not converge in " + std::to_string(opt.max_iterations) + " iterations (|y'| = " +
                std::to_string(r) + ", from " + std::to_string(out.residual_scale) + ")";
  return out;
}

// ---------------------------------------------------------------------------------------------

bool Linearization::unstable() const {
  return std::any_of(modes.begin(), modes.end(), [](const Mode& m) { return m.unstable; });
}

std::string free_speed_label(const MultibodyModel& model, int i) {
  const SpeedInfo& s = model.speeds[model.free_speeds[i]];
  if (s.kind != SpeedKind::Modal) return s.name;
  const BodyModel& b = model.bodies[s.body - 1];
  const int k = model.free_speeds[i] - b.modal_speed;
  const ModeInfo& mi = b.modal->modes[k];
  const int fi = static_cast<int>(mi.family);
  // Attachment modes follow the family's eigenmodes; number them among themselves.
  const int eigen = b.modal->family_count[fi] - b.modal->family_attachment[fi];
  const int number = mi.attachment ? k - b.modal->family_offset[fi] - eigen + 1 : k - b.modal->family_offset[fi] + 1;
  return b.name + " " + to_string(mi.family) + (mi.attachment ? " attachment #" : " #") + std::to_string(number);
}

double mac(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  const double na = a.squaredNorm(), nb = b.squaredNorm();
  if (!(na > 0) || !(nb > 0)) return 0.0;
  return std::norm(a.dot(b)) / (na * nb);
}

std::vector<Mode> modes_of(const MultibodyModel& model, const Eigen::MatrixXd& A, const Eigen::MatrixXd& b,
                           double tolerance) {
  const int ny = model.ny;
  std::vector<Mode> modes;
  if (A.rows() == 0) return modes;
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, true);
  if (es.info() != Eigen::Success) throw std::runtime_error("the eigenvalues of A did not converge");
  const Eigen::VectorXcd lam = es.eigenvalues();
  const Eigen::MatrixXcd V = es.eigenvectors();
  const std::vector<SpeedCoordinate> sc = speed_coordinates(model);
  auto shape_of = [&](int j) {
    Eigen::VectorXcd d(ny);
    for (int i = 0; i < ny; ++i) {
      const double w = std::sqrt(std::max(0.0, b(i, i)));
      d[i] = sc[i].coord >= 0 ? sc[i].factor * w * V(sc[i].coord, j) : std::complex<double>(0.0);
    }
    const double n = d.norm();
    if (n > 0) d /= n;
    return d;
  };
  auto finish = [&](Mode& m) {
    m.natural_frequency = std::sqrt(std::max(0.0, m.omega_squared));
    m.unstable = m.growth_rate > tolerance;
    std::vector<int> order(ny);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int c) { return std::norm(m.shape[a]) > std::norm(m.shape[c]); });
    for (int i : order) {
      const double share = std::norm(m.shape[i]);
      if (!m.dominant.empty() && (share < 0.1 || m.dominant.size() >= 3)) break;
      m.dominant.push_back(i);
      m.dominant_share.push_back(share);
    }
    for (size_t k = 0; k < m.dominant.size(); ++k)
      m.label += (k ? " + " : "") + free_speed_label(model, m.dominant[k]);
    modes.push_back(std::move(m));
  };
  std::vector<int> reals;
  for (int j = 0; j < lam.size(); ++j) {
    if (lam[j].imag() < 0) continue;  // the conjugate of a kept eigenvalue
    if (lam[j].imag() == 0) {
      reals.push_back(j);
      continue;
    }
    Mode m;
    m.lambda = lam[j];
    m.omega_squared = std::norm(lam[j]);
    m.damped_frequency = lam[j].imag();
    m.damping_ratio = -lam[j].real() / std::abs(lam[j]);
    m.growth_rate = lam[j].real();
    m.shape = shape_of(j);
    finish(m);
  }
  // Real eigenvalues: the two of one second-order mode share its shape (an eigenvector [phi; lambda phi]),
  // so they are paired by the correlation of their shapes, best pair first.
  std::vector<Eigen::VectorXcd> shapes;
  for (int j : reals) shapes.push_back(shape_of(j));
  std::vector<bool> used(reals.size(), false);
  for (;;) {
    int ba = -1, bb = -1;
    double best = -1;
    for (size_t a = 0; a < reals.size(); ++a)
      for (size_t c = a + 1; c < reals.size(); ++c)
        if (!used[a] && !used[c]) {
          const double v = mac(shapes[a], shapes[c]);
          if (v > best) best = v, ba = static_cast<int>(a), bb = static_cast<int>(c);
        }
    if (ba < 0) break;
    used[ba] = used[bb] = true;
    double l1 = lam[reals[ba]].real(), l2 = lam[reals[bb]].real();
    if (l1 < l2) std::swap(l1, l2), std::swap(ba, bb);
    Mode m;
    m.real = true;
    m.lambda = l1;
    m.lambda_other = l2;
    m.omega_squared = l1 * l2;
    const double w = std::sqrt(std::abs(m.omega_squared));
    m.damping_ratio = w > 0 ? -(l1 + l2) / (2 * w) : std::numeric_limits<double>::quiet_NaN();
    m.growth_rate = l1;
    m.shape = shapes[ba];
    finish(m);
  }
  for (size_t a = 0; a < reals.size(); ++a)
    if (!used[a]) {
      Mode m;
      m.real = m.single = true;
      m.lambda = lam[reals[a]].real();
      m.growth_rate = m.lambda.real();
      m.damping_ratio = std::numeric_limits<double>::quiet_NaN();
      m.shape = shapes[a];
      finish(m);
    }
  std::stable_sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& c) { return a.omega_squared < c.omega_squared; });
  return modes;
}

Linearization linearize(MultibodySystem& sys, double t, const Eigen::VectorXd& x) {
  const MultibodyModel& model = sys.model();
  const int nq = model.nq, ny = model.ny, n = sys.state_size();
  Linearization out;
  out.t = t;
  out.x = x;
  StateJacobian jac(sys);
  Eigen::MatrixXd J(n, n);
  if (!jacobian(jac, t, x, J, out.method, out.method_note))
    throw std::runtime_error("cannot linearise at t = " + std::to_string(t) + ": " + jac.failure());
  if (out.method == JacobianMethod::CentralDifference && out.method_note.empty())
    out.method_note = "no exact Jacobian for this evaluator";
  out.A = J.topLeftCorner(nq + ny, nq + ny);
  for (int i = 0; i < nq; ++i) out.state_names.push_back(model.coord_names[i]);
  for (int i = 0; i < ny; ++i) out.state_names.push_back("d/dt " + model.speeds[model.free_speeds[i]].name);
  if (nq + ny > 0) {
    const Eigen::VectorXcd lam = Eigen::EigenSolver<Eigen::MatrixXd>(out.A, false).eigenvalues();
    out.scale = lam.cwiseAbs().maxCoeff();
  }
  out.tolerance = 1e-6 * out.scale;
  // compute() leaves the evaluator at x: its b is the operating point's.
  out.modes = modes_of(model, out.A, Eigen::MatrixXd(sys.view().b), out.tolerance);
  return out;
}

}  // namespace kanegen
