// Builds the engine's constant model: DOF maps, modal data, resolved loads, initial state.
#include <Eigen/Geometry>

#include "kanegen/engine/multibody.hpp"
#include "kanegen/model/errors.hpp"
#include "rotations.hpp"

namespace kanegen {

namespace {

const char* kAxisNames[3] = {"1", "2", "3"};

const Profile* find_profile(const Model& m, const DofSpec& d) {
  auto it = m.profiles.find(d.profile);
  if (it == m.profiles.end())
    throw ModelError(d.where, "unknown profile '" + d.profile + "'", "a name listed under 'profiles'");
  return &it->second;
}

// The body's mass points and, for a beam, its modal data (the beam layer discretises it once and
// owns the membrane data).
void build_body(const Body& body, const Joint& joint, const Model& m, BodyModel& bm) {
  bm.name = body.name;
  bm.parent = m.body_number(joint.parent);
  bm.flexible = body.is_beam();
  bm.R_PJ = joint.R_PJ;
  bm.joint_position = joint.position;
  bm.joint_on_beam = joint.on_beam;
  bm.joint_arc_length = joint.arc_length;
  if (bm.flexible) {
    bm.modal = std::make_shared<BeamModalData>(build_modal_data(body));
    bm.points = bm.modal->points;
    bm.n_modes = bm.modal->n_modes;
  } else {
    MassPoint p;
    p.mass = body.mass;
    p.r = body.com;
    p.inertia = body.inertia;
    p.phi.resize(3, 0);
    p.psi.resize(3, 0);
    bm.points.push_back(p);
  }
  for (const MassPoint& p : bm.points) bm.point_Q.push_back(0.5 * p.inertia.trace() * Mat3::Identity() - p.inertia);
  bm.invariants = std::make_shared<BodyInvariants>(compute_invariants(bm.points, bm.point_Q));
}

// Extended speeds and coordinates as they are numbered, with their initial values.
struct DofTable {
  MultibodyModel& mb;
  std::vector<double> q0, u0;
  int speed(const std::string& name, SpeedKind kind, int body, bool prescribed, double rate) {
    SpeedInfo s;
    s.name = name;
    s.kind = kind;
    s.body = body;
    s.prescribed = prescribed;
    mb.speeds.push_back(s);
    u0.push_back(rate);
    return static_cast<int>(mb.speeds.size()) - 1;
  }
  int coord(const std::string& name, double value) {
    mb.coord_names.push_back(name);
    q0.push_back(value);
    return static_cast<int>(q0.size()) - 1;
  }
};

// A joint DOF's mode and, as it is free or prescribed, its coordinate and speed or its profile.
// False for a DOF locked at zero: the identity, left out of the joint.
template <class Dof>
bool resolve_dof(const Model& m, const DofSpec& d, SpeedKind kind, int k, Dof& dof, DofTable& t) {
  dof.mode = d.mode;
  if (d.mode == DofMode::Locked) {
    dof.locked_value = d.initial;
    return dof.locked_value != 0.0;
  }
  if (d.mode == DofMode::Free) {
    dof.coord = t.coord(dof.name, d.initial);
    dof.speed = t.speed(dof.name, kind, k, false, d.initial_rate);
  } else {
    dof.profile = find_profile(m, d);
    dof.speed = t.speed(dof.name, kind, k, true, 0.0);
  }
  return true;
}

// Three free rotations: Euler parameters, the initial orientation from the initial angles in the
// joint's rotation order, the initial rates read as omega-hat components in n^{k*}.
void add_euler_parameters(const Joint& joint, int k, BodyModel& bm, DofTable& t) {
  bm.quaternion = true;
  Mat3 R = Mat3::Identity();
  for (int a : joint.rotation_order) R = R * detail::axis_rotation(a, joint.rotation[a].initial);
  Eigen::Quaterniond qi(R);
  qi.normalize();
  bm.quat_coord = t.coord(joint.name + ".qw", qi.w());
  t.coord(joint.name + ".qx", qi.x());
  t.coord(joint.name + ".qy", qi.y());
  t.coord(joint.name + ".qz", qi.z());
  bm.quat_speed = t.speed(joint.name + ".w1", SpeedKind::Rotation, k, false, joint.rotation[0].initial_rate);
  t.speed(joint.name + ".w2", SpeedKind::Rotation, k, false, joint.rotation[1].initial_rate);
  t.speed(joint.name + ".w3", SpeedKind::Rotation, k, false, joint.rotation[2].initial_rate);
}

void add_rotations(const Model& m, const Joint& joint, int k, BodyModel& bm, DofTable& t) {
  int n_free = 0;
  for (const DofSpec& d : joint.rotation) n_free += d.mode == DofMode::Free;
  if (n_free == 3) return add_euler_parameters(joint, k, bm, t);
  for (int a : joint.rotation_order) {
    const DofSpec& d = joint.rotation[a];
    JointAngle ang;
    ang.axis = a;
    ang.name = joint.name + ".r" + kAxisNames[a];
    if (resolve_dof(m, d, SpeedKind::Rotation, k, ang, t)) bm.angles.push_back(ang);
  }
}

void add_translations(const Model& m, const Joint& joint, int k, BodyModel& bm, DofTable& t) {
  for (int a = 0; a < 3; ++a) {
    JointTranslation tr;
    tr.axis = a;
    tr.name = joint.name + ".t" + kAxisNames[a];
    if (resolve_dof(m, joint.translation[a], SpeedKind::Translation, k, tr, t)) bm.translations.push_back(tr);
  }
}

void add_modes(int k, BodyModel& bm, DofTable& t) {
  for (int r = 0; r < bm.n_modes; ++r) {
    const ModeInfo& mi = bm.modal->modes[r];
    const std::string name = bm.name + "." + to_string(mi.family) + "_" + std::to_string(mi.index_in_family + 1);
    const int c = t.coord(name, 0.0);
    const int s = t.speed(name, SpeedKind::Modal, k, false, 0.0);
    if (r == 0) {
      bm.modal_coord = c;
      bm.modal_speed = s;
    }
  }
}

// Splits the extended speeds into free (y) and prescribed, and sets the initial state.
void split_speeds(MultibodyModel& mb, const DofTable& t) {
  mb.nq = static_cast<int>(t.q0.size());
  mb.nu = static_cast<int>(mb.speeds.size());
  for (int j = 0; j < mb.nu; ++j) {
    SpeedInfo& s = mb.speeds[j];
    std::vector<int>& set = s.prescribed ? mb.prescribed_speeds : mb.free_speeds;
    s.index_in_set = static_cast<int>(set.size());
    set.push_back(j);
  }
  mb.ny = static_cast<int>(mb.free_speeds.size());
  mb.np = static_cast<int>(mb.prescribed_speeds.size());
  mb.q0 = Eigen::Map<const Eigen::VectorXd>(t.q0.data(), mb.nq);
  mb.y0.resize(mb.ny);
  for (int i = 0; i < mb.ny; ++i) mb.y0[i] = t.u0[mb.free_speeds[i]];
}

// phi, psi of a body at a point on it: the beam's shapes at the arc length, none on a rigid body.
ShapeAt shape_on(const BodyModel& bm, double arc_length) {
  if (bm.flexible) return bm.modal->shape_at(arc_length);
  ShapeAt none;
  none.phi.resize(3, 0);
  none.psi.resize(3, 0);
  return none;
}

// The order of MultibodyData::joint_S's columns: translations, then rotations (kinematics order).
void collect_joint_speeds(BodyModel& bm) {
  bm.joint_speeds.clear();
  for (const JointTranslation& tr : bm.translations)
    if (tr.speed >= 0) bm.joint_speeds.push_back(tr.speed);
  if (bm.quaternion) {
    for (int a = 0; a < 3; ++a) bm.joint_speeds.push_back(bm.quat_speed + a);
  } else {
    for (const JointAngle& ang : bm.angles)
      if (ang.speed >= 0) bm.joint_speeds.push_back(ang.speed);
  }
}

void resolve_loads(const Model& m, MultibodyModel& mb) {
  for (const Load& l : m.loads) {
    MultibodyModel::ResolvedLoad rl;
    rl.body = m.body_number(l.body);
    rl.kind = l.kind;
    rl.frame = l.frame;
    rl.point = l.point;
    rl.value = l.value;
    rl.shape = shape_on(mb.bodies[rl.body - 1], l.point.x());
    if (!l.profile.empty()) {
      auto it = m.profiles.find(l.profile);
      if (it == m.profiles.end())
        throw ModelError(l.where, "unknown profile '" + l.profile + "'", "a name listed under 'profiles'");
      rl.profile = &it->second;
    }
    mb.loads.push_back(rl);
  }
}

void resolve_sensors(const Model& m, MultibodyModel& mb) {
  for (const Sensor& sn : m.sensors) {
    MultibodyModel::ResolvedSensor rs;
    rs.name = sn.name;
    rs.kind = sn.kind;
    rs.body = m.body_number(sn.body);
    rs.point = sn.kind == SensorKind::Deflection ? Vec3(sn.arc_length, 0, 0) : sn.point;
    rs.shape = shape_on(mb.bodies[rs.body - 1], rs.point.x());
    mb.sensors.push_back(rs);
  }
}

}  // namespace

MultibodyModel build_multibody(const Model& m) {
  MultibodyModel mb;
  mb.name = m.name;
  mb.source = &m;
  mb.gravity = m.gravity;
  mb.geometric_stiffening = m.options.geometric_stiffening;
  const int N = static_cast<int>(m.bodies.size());
  mb.bodies.resize(N);
  // Modal data first: children need their parent's shape at the connection point.
  for (int k = 1; k <= N; ++k) build_body(m.bodies[k - 1], m.joints[k - 1], m, mb.bodies[k - 1]);
  for (BodyModel& bm : mb.bodies)
    if (bm.joint_on_beam) bm.joint_shape = mb.bodies[bm.parent - 1].modal->shape_at(bm.joint_arc_length);
  // Extended speeds and coordinates, grouped as in the paper (eq. 11): rotations, translations, modes.
  DofTable dofs{mb, {}, {}};
  for (int k = 1; k <= N; ++k) add_rotations(m, m.joints[k - 1], k, mb.bodies[k - 1], dofs);
  for (int k = 1; k <= N; ++k) add_translations(m, m.joints[k - 1], k, mb.bodies[k - 1], dofs);
  for (int k = 1; k <= N; ++k) add_modes(k, mb.bodies[k - 1], dofs);
  split_speeds(mb, dofs);
  for (BodyModel& bm : mb.bodies) collect_joint_speeds(bm);
  resolve_loads(m, mb);
  resolve_sensors(m, mb);
  return mb;
}

MultibodyData::MultibodyData(const MultibodyModel& model) {
  const int N = static_cast<int>(model.bodies.size());
  nu = model.nu;
  u.setZero(nu);
  ud_p.setZero(model.np);
  R_WB.assign(N, Mat3::Identity());
  p_WBo.assign(N, Vec3::Zero());
  w_WB.assign(N, Vec3::Zero());
  v_WBo.assign(N, Vec3::Zero());
  a_bias.assign(N, Vec3::Zero());
  alpha_bias.assign(N, Vec3::Zero());
  W.assign(N, Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, nu));
  V.assign(N, Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, nu));
  B.setZero(nu, nu);
  F.setZero(nu);
  b.setZero(model.ny, model.ny);
  f.setZero(model.ny);
  Vp.setZero(3, nu);
  Wp.setZero(3, nu);
  JWp.setZero(3, nu);
  int max_modes = 0;
  for (const BodyModel& bm : model.bodies) {
    max_modes = std::max(max_modes, bm.n_modes);
    const int nb = 6 + bm.n_modes;
    ParentMap pm;
    pm.Tm.setZero(6, bm.parent > 0 ? model.bodies[bm.parent - 1].n_modes : 0);
    parent_map.push_back(pm);
    joint_S.push_back(Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, static_cast<int>(bm.joint_speeds.size())));
    composite_M.push_back(Eigen::MatrixXd::Zero(nb, nb));
    composite_F.push_back(Eigen::VectorXd::Zero(nb));
    body_terms.emplace_back(bm.n_modes);
    body_P.push_back(Eigen::MatrixXd::Zero(nb, nu));
    body_PtM.push_back(Eigen::MatrixXd::Zero(nu, nb));
    body_acc.push_back(Eigen::VectorXd::Zero(nb));
    body_force.push_back(Eigen::VectorXd::Zero(nb));
    body_nu.push_back(Eigen::VectorXd::Zero(nb));
  }
  column.setZero(6 + max_modes);
  coupling.setZero(6, max_modes);
  eta_scratch.setZero(max_modes);
  gbar_eta.setZero(max_modes);
}

}  // namespace kanegen
