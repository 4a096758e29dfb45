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
  for (int k = 1; k <= N; ++k) {
    const Body& body = m.bodies[k - 1];
    const Joint& joint = m.joints[k - 1];
    BodyModel& bm = mb.bodies[k - 1];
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
    for (const MassPoint& p : bm.points)
      bm.point_Q.push_back(0.5 * p.inertia.trace() * Mat3::Identity() - p.inertia);
    bm.invariants = std::make_shared<BodyInvariants>(compute_invariants(bm.points, bm.point_Q));
  }
  for (int k = 1; k <= N; ++k) {
    BodyModel& bm = mb.bodies[k - 1];
    if (bm.joint_on_beam) bm.joint_shape = mb.bodies[bm.parent - 1].modal->shape_at(bm.joint_arc_length);
  }

  // Extended speeds and coordinates, grouped as in the paper (eq. 11): rotations, translations, modes.
  std::vector<double> q0, u0;
  auto add_speed = [&](const std::string& name, SpeedKind kind, int body, bool prescribed, double rate) {
    SpeedInfo s;
    s.name = name;
    s.kind = kind;
    s.body = body;
    s.prescribed = prescribed;
    mb.speeds.push_back(s);
    u0.push_back(rate);
    return static_cast<int>(mb.speeds.size()) - 1;
  };
  auto add_coord = [&](const std::string& name, double value) {
    mb.coord_names.push_back(name);
    q0.push_back(value);
    return static_cast<int>(q0.size()) - 1;
  };

  for (int k = 1; k <= N; ++k) {
    const Joint& joint = m.joints[k - 1];
    BodyModel& bm = mb.bodies[k - 1];
    int n_free = 0;
    for (const DofSpec& d : joint.rotation) n_free += d.mode == DofMode::Free;
    if (n_free == 3) {
      bm.quaternion = true;
      // Initial orientation from the initial angles in the joint's rotation order.
      Mat3 R = Mat3::Identity();
      for (int a : joint.rotation_order) R = R * detail::axis_rotation(a, joint.rotation[a].initial);
      Eigen::Quaterniond qi(R);
      qi.normalize();
      bm.quat_coord = add_coord(joint.name + ".qw", qi.w());
      add_coord(joint.name + ".qx", qi.x());
      add_coord(joint.name + ".qy", qi.y());
      add_coord(joint.name + ".qz", qi.z());
      // Initial omega-hat: the initial rates read as components in n^{k*}.
      bm.quat_speed = add_speed(joint.name + ".w1", SpeedKind::Rotation, k, false, joint.rotation[0].initial_rate);
      add_speed(joint.name + ".w2", SpeedKind::Rotation, k, false, joint.rotation[1].initial_rate);
      add_speed(joint.name + ".w3", SpeedKind::Rotation, k, false, joint.rotation[2].initial_rate);
    } else {
      for (int a : joint.rotation_order) {
        const DofSpec& d = joint.rotation[a];
        JointAngle ang;
        ang.axis = a;
        ang.mode = d.mode;
        ang.name = joint.name + ".r" + kAxisNames[a];
        if (d.mode == DofMode::Locked) {
          ang.locked_value = d.initial;
          if (ang.locked_value == 0.0) continue;  // a zero locked angle is the identity
        } else if (d.mode == DofMode::Free) {
          ang.coord = add_coord(ang.name, d.initial);
          ang.speed = add_speed(ang.name, SpeedKind::Rotation, k, false, d.initial_rate);
        } else {
          ang.profile = find_profile(m, d);
          ang.speed = add_speed(ang.name, SpeedKind::Rotation, k, true, 0.0);
        }
        bm.angles.push_back(ang);
      }
    }
  }
  for (int k = 1; k <= N; ++k) {
    const Joint& joint = m.joints[k - 1];
    BodyModel& bm = mb.bodies[k - 1];
    for (int a = 0; a < 3; ++a) {
      const DofSpec& d = joint.translation[a];
      JointTranslation tr;
      tr.axis = a;
      tr.mode = d.mode;
      tr.name = joint.name + ".t" + kAxisNames[a];
      if (d.mode == DofMode::Locked) {
        tr.locked_value = d.initial;
        if (tr.locked_value == 0.0) continue;
      } else if (d.mode == DofMode::Free) {
        tr.coord = add_coord(tr.name, d.initial);
        tr.speed = add_speed(tr.name, SpeedKind::Translation, k, false, d.initial_rate);
      } else {
        tr.profile = find_profile(m, d);
        tr.speed = add_speed(tr.name, SpeedKind::Translation, k, true, 0.0);
      }
      bm.translations.push_back(tr);
    }
  }
  for (int k = 1; k <= N; ++k) {
    BodyModel& bm = mb.bodies[k - 1];
    if (bm.n_modes == 0) continue;
    for (int r = 0; r < bm.n_modes; ++r) {
      const ModeInfo& mi = bm.modal->modes[r];
      const std::string name = bm.name + "." + to_string(mi.family) + "_" + std::to_string(mi.index_in_family + 1);
      const int c = add_coord(name, 0.0);
      const int s = add_speed(name, SpeedKind::Modal, k, false, 0.0);
      if (r == 0) {
        bm.modal_coord = c;
        bm.modal_speed = s;
      }
    }
  }

  mb.nq = static_cast<int>(q0.size());
  mb.nu = static_cast<int>(mb.speeds.size());
  for (int j = 0; j < mb.nu; ++j) {
    SpeedInfo& s = mb.speeds[j];
    if (s.prescribed) {
      s.index_in_set = static_cast<int>(mb.prescribed_speeds.size());
      mb.prescribed_speeds.push_back(j);
    } else {
      s.index_in_set = static_cast<int>(mb.free_speeds.size());
      mb.free_speeds.push_back(j);
    }
  }
  mb.ny = static_cast<int>(mb.free_speeds.size());
  mb.np = static_cast<int>(mb.prescribed_speeds.size());
  mb.q0 = Eigen::Map<Eigen::VectorXd>(q0.data(), mb.nq);
  mb.y0.resize(mb.ny);
  for (int i = 0; i < mb.ny; ++i) mb.y0[i] = u0[mb.free_speeds[i]];

  for (const Load& l : m.loads) {
    MultibodyModel::ResolvedLoad rl;
    rl.body = m.body_number(l.body);
    rl.kind = l.kind;
    rl.frame = l.frame;
    rl.point = l.point;
    rl.value = l.value;
    const BodyModel& bm = mb.bodies[rl.body - 1];
    if (bm.flexible) {
      rl.shape = bm.modal->shape_at(l.point.x());
    } else {
      rl.shape.phi.resize(3, 0);
      rl.shape.psi.resize(3, 0);
    }
    if (!l.profile.empty()) {
      auto it = m.profiles.find(l.profile);
      if (it == m.profiles.end())
        throw ModelError(l.where, "unknown profile '" + l.profile + "'", "a name listed under 'profiles'");
      rl.profile = &it->second;
    }
    mb.loads.push_back(rl);
  }
  for (const Sensor& sn : m.sensors) {
    MultibodyModel::ResolvedSensor rs;
    rs.name = sn.name;
    rs.kind = sn.kind;
    rs.body = m.body_number(sn.body);
    const BodyModel& bm = mb.bodies[rs.body - 1];
    rs.point = sn.kind == SensorKind::Deflection ? Vec3(sn.arc_length, 0, 0) : sn.point;
    if (bm.flexible) {
      rs.shape = bm.modal->shape_at(rs.point.x());
    } else {
      rs.shape.phi.resize(3, 0);
      rs.shape.psi.resize(3, 0);
    }
    mb.sensors.push_back(rs);
  }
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
  lambda.setZero(model.np);
  Vp.setZero(3, nu);
  Wp.setZero(3, nu);
  JWp.setZero(3, nu);
  int max_modes = 0;
  for (const BodyModel& bm : model.bodies) {
    max_modes = std::max(max_modes, bm.n_modes);
    const int nb = 6 + bm.n_modes;
    body_terms.emplace_back(bm.n_modes);
    body_P.push_back(Eigen::MatrixXd::Zero(nb, nu));
    body_PtM.push_back(Eigen::MatrixXd::Zero(nu, nb));
    body_acc.push_back(Eigen::VectorXd::Zero(nb));
    body_force.push_back(Eigen::VectorXd::Zero(nb));
    body_nu.push_back(Eigen::VectorXd::Zero(nb));
  }
  eta_scratch.setZero(max_modes);
  gbar_eta.setZero(max_modes);
}

}  // namespace kanegen
