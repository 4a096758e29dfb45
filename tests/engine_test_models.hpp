#pragma once
// Small models built in code for the engine tests (independent of the YAML loader).
#include <random>
#include <Eigen/Geometry>
#include <vector>

#include "kanegen/engine/multibody.hpp"
#include "kanegen/model/model.hpp"

namespace kanegen::test {

struct LinkSpec {
  double mass, com_x, Iyy, joint_x;  // joint_x: position of the joint on the parent's n1 axis
};

inline Body rigid_body(const std::string& name, double mass, const Vec3& com, const Vec3& inertia_diag) {
  Body b;
  b.name = name;
  b.kind = BodyKind::Rigid;
  b.mass = mass;
  b.com = com;
  b.inertia = inertia_diag.asDiagonal();
  return b;
}

inline Joint joint(const std::string& name, const std::string& parent, const std::string& child, const Vec3& at) {
  Joint j;
  j.name = name;
  j.parent = parent;
  j.child = child;
  j.position = at;
  return j;
}

inline DofSpec free_dof(double initial = 0.0, double rate = 0.0) {
  DofSpec d;
  d.mode = DofMode::Free;
  d.initial = initial;
  d.initial_rate = rate;
  return d;
}

inline DofSpec prescribed_dof(const std::string& profile) {
  DofSpec d;
  d.mode = DofMode::Prescribed;
  d.profile = profile;
  return d;
}

inline Profile sine_profile(const std::string& name, double amplitude, double omega) {
  Profile p;
  p.name = name;
  p.type = ProfileType::Sine;
  p.amplitude = amplitude;
  p.omega = omega;
  return p;
}

inline void finish(Model& m) {
  std::vector<int> parent(m.bodies.size() + 1, 0);
  for (size_t k = 1; k <= m.bodies.size(); ++k) parent[k] = m.body_number(m.joints[k - 1].parent);
  m.tree = make_tree_array(parent);
}

// A planar chain of rigid links turning about n2, gravity along -z.
inline Model pendulum_chain(const std::vector<LinkSpec>& links, double g) {
  Model m;
  m.name = "pendulum_chain";
  m.gravity = Vec3(0, 0, -g);
  for (size_t i = 0; i < links.size(); ++i) {
    const std::string name = "link" + std::to_string(i + 1);
    const LinkSpec& L = links[i];
    m.bodies.push_back(rigid_body(name, L.mass, Vec3(L.com_x, 0, 0), Vec3(0.5 * L.Iyy, L.Iyy, L.Iyy)));
    Joint j = joint("j" + std::to_string(i + 1), i == 0 ? "ground" : "link" + std::to_string(i), name, Vec3(L.joint_x, 0, 0));
    j.rotation[1] = free_dof();
    m.joints.push_back(j);
  }
  finish(m);
  return m;
}

inline BeamSegment segment(double length, int elements, double A = 1e-3, double I2 = 1e-7, double I3 = 2e-7) {
  BeamSegment s;
  s.length = length;
  s.E = 7e10;
  s.G = 2.7e10;
  s.rho = 2700;
  s.A = A;
  s.I2 = I2;
  s.I3 = I3;
  s.J = I2 + I3;
  s.k2 = 2.0;
  s.k3 = 2.0;
  s.elements = elements;
  return s;
}

inline Body beam_body(const std::string& name, std::vector<BeamSegment> segs, ModeCounts modes, BeamMassModel mm) {
  Body b;
  b.name = name;
  b.kind = BodyKind::Beam;
  b.segments = std::move(segs);
  b.modes = modes;
  b.mass_model = mm;
  return b;
}

// A free-floating rigid tree: a base with 6 free DOFs (Euler parameters) and three children with one,
// two and one rotations. No gravity: momentum and energy are conserved.
inline Model free_floating_tree() {
  Model m;
  m.name = "free_floating_tree";
  m.bodies.push_back(rigid_body("base", 5.0, Vec3(0.1, -0.05, 0.02), Vec3(0.4, 0.5, 0.6)));
  m.bodies.push_back(rigid_body("arm1", 1.0, Vec3(0.4, 0, 0), Vec3(0.01, 0.05, 0.05)));
  m.bodies.push_back(rigid_body("arm2", 0.7, Vec3(0.3, 0.02, 0), Vec3(0.02, 0.03, 0.04)));
  m.bodies.push_back(rigid_body("arm3", 0.5, Vec3(0.2, 0, 0.01), Vec3(0.005, 0.01, 0.012)));
  Joint j0 = joint("float", "ground", "base", Vec3(0, 0, 0));
  for (int a = 0; a < 3; ++a) {
    j0.rotation[a] = free_dof(0.1 * (a + 1), 0.3 - 0.2 * a);
    j0.translation[a] = free_dof(0.0, 0.1 * a);
  }
  Joint j1 = joint("shoulder", "base", "arm1", Vec3(0.5, 0, 0));
  j1.rotation[2] = free_dof(0.3, 0.5);
  Joint j2 = joint("wrist", "arm1", "arm2", Vec3(0.8, 0, 0));
  j2.rotation[0] = free_dof(0.2, -0.4);
  j2.rotation[1] = free_dof(-0.1, 0.7);
  Joint j3 = joint("side", "base", "arm3", Vec3(0, 0.4, 0));
  j3.R_PJ = Eigen::AngleAxisd(0.6, Vec3(1, 1, 0).normalized()).toRotationMatrix();
  j3.rotation[1] = free_dof(0.0, 1.0);
  m.joints = {j0, j1, j2, j3};
  finish(m);
  return m;
}

// Rigid hub (one free rotation, one prescribed translation) carrying a clamped beam, a second beam
// on a revolute joint at an interior point of the first, and a rigid tip mass on the second beam.
inline Model flexible_tree(BeamMassModel mm) {
  Model m;
  m.name = "flexible_tree";
  m.gravity = Vec3(0, 0, -9.81);
  m.bodies.push_back(rigid_body("hub", 20.0, Vec3(0, 0, 0.05), Vec3(1.0, 1.0, 1.5)));
  m.bodies.push_back(beam_body("beam1", {segment(1.2, 3), segment(0.8, 2, 6e-4, 0.8e-7, 1.5e-7)}, {1, 1, 2, 2}, mm));
  m.bodies.push_back(beam_body("beam2", {segment(1.5, 4)}, {1, 1, 2, 2}, mm));
  m.bodies.push_back(rigid_body("tip", 0.5, Vec3(0.05, 0, 0), Vec3(1e-3, 2e-3, 2e-3)));
  m.profiles["shake"] = sine_profile("shake", 0.05, 3.0);
  Joint j0 = joint("hub_joint", "ground", "hub", Vec3(0, 0, 0));
  j0.rotation[2] = free_dof(0.2, 0.5);
  j0.translation[1] = prescribed_dof("shake");
  Joint j1 = joint("clamp", "hub", "beam1", Vec3(0.3, 0, 0));
  j1.R_PJ = Eigen::AngleAxisd(0.3, Vec3::UnitY()).toRotationMatrix();
  Joint j2 = joint("elbow", "beam1", "beam2", Vec3(0, 0, 0));
  j2.on_beam = true;
  j2.arc_length = 1.4;
  j2.rotation[1] = free_dof(0.4, -0.3);
  Joint j3 = joint("tip_joint", "beam2", "tip", Vec3(0, 0, 0));
  j3.on_beam = true;
  j3.arc_length = 1.5;
  m.joints = {j0, j1, j2, j3};
  finish(m);
  return m;
}

// Random coordinates: angles in (-pi, pi), unit quaternions, translations and modal coordinates of a
// size typical of small deformations.
template <class Rng>
Eigen::VectorXd random_coordinates(const MultibodyModel& mb, Rng& rng) {
  std::uniform_real_distribution<double> U(-1, 1);
  Eigen::VectorXd q(mb.nq);
  for (int i = 0; i < mb.nq; ++i) q[i] = 3.0 * U(rng);
  for (const BodyModel& bm : mb.bodies) {
    if (bm.quaternion) q.segment<4>(bm.quat_coord).normalize();
    for (const JointTranslation& t : bm.translations)
      if (t.coord >= 0) q[t.coord] = 0.2 * U(rng);
    for (int r = 0; r < bm.n_modes; ++r) q[bm.modal_coord + r] = 1e-3 * U(rng);
  }
  return q;
}

}  // namespace kanegen::test
