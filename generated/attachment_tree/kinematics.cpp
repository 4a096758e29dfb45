// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: attachment_tree
// Model content hash (SHA-256): 644b2975a5079c3c1051fbeaef022244a3d130468c5f60706bc905c6dd5abaa9
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 1059 (before CSE 20741), dynamics 12451
#include "attachment_tree/kinematics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "kanegen/engine/zero_pattern.hpp"

namespace kanegen::generated::attachment_tree {

GeneratedModel::GeneratedModel(const MultibodyModel& mb) : mb_(mb) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("generated code for model 'attachment_tree': ") + what + " differs");
  };
  require(static_cast<int>(mb.bodies.size()) == 4, "number of bodies");
  require(static_cast<int>(mb.loads.size()) == 2, "number of applied loads");
  require(mb.gravity == Vec3(0.0, 0.0, -9.81), "gravity");
  require(mb.nq == 31, "nq");
  require(mb.nu == 32, "nu");
  require(mb.ny == 31, "ny");
  require(mb.np == 1, "np");
  require(mb.bodies[0].invariants && invariant_pattern_within(*mb.bodies[0].invariants,
          "001000000001100010001"),
          "body 1 (hub): inertia invariants non-zero where the generated code leaves them out");
  require(mb.bodies[1].invariants && invariant_pattern_within(*mb.bodies[1].invariants,
          "100100100100000000000010010010010010010001001001001001001100000000100000000100000000100000000000"
          "000000000000000000000000000100000000100000000100000000100000000100000000100000000000100000000100"
          "000000100000000100000000100000000100100000000000000000000000000000000000000000000000000000000100"
          "000000100000000100000000100000000100000000100000000000100000000100000000100000000100000000100000"
          "000100000000000100000000000000000000000000000000000000000000000100000000100000000100000000100000"
          "000100000000100000000000100000000100000000100000000100000000100000000100000000000000000000100000"
          "000000000000000000000000000000000100000000100000000100000000100000000100000000100000000000100000"
          "000100000000100000000100000000100000000100000000000000000000000000000000000000000000000000000000"
          "000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
          "000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
          "000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
          "000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
          "000000000000000000000000000000000000000000000000010000000010000000010000000000000000000000000000"
          "000000000010000000010000000010000000010000000010000000010000000000010000000010000000010000000010"
          "000000010000000010010000000010000000010000000000000000000000000000000000000010000000010000000010"
          "000000010000000010000000010000000000010000000010000000010000000010000000010000000010010000000010"
          "000000010000000000000000000000000000000000000010000000010000000010000000010000000010000000010000"
          "000000010000000010000000010000000010000000010000000010010000000010000000010000000000000000000000"
          "000000000000000010000000010000000010000000010000000010000000010000000000010000000010000000010000"
          "000010000000010000000010010000000010000000010000000000000000000000000000000000000010000000010000"
          "000010000000010000000010000000010000000000010000000010000000010000000010000000010000000010010000"
          "000010000000010000000000000000000000000000000000000010000000010000000010000000010000000010000000"
          "010000000000010000000010000000010000000010000000010000000010001000000001000000001000000000000000"
          "000000000000000000000001000000001000000001000000001000000001000000001000000000001000000001000000"
          "001000000001000000001000000001001000000001000000001000000000000000000000000000000000000001000000"
          "001000000001000000001000000001000000001000000000001000000001000000001000000001000000001000000001"
          "001000000001000000001000000000000000000000000000000000000001000000001000000001000000001000000001"
          "000000001000000000001000000001000000001000000001000000001000000001001000000001000000001000000000"
          "000000000000000000000000000001000000001000000001000000001000000001000000001000000000001000000001"
          "000000001000000001000000001000000001001000000001000000001000000000000000000000000000000000000001"
          "000000001000000001000000001000000001000000001000000000001000000001000000001000000001000000001000"
          "000001001000000001000000001000000000000000000000000000000000000001000000001000000001000000001000"
          "000001000000001000000000001000000001000000001000000001000000001000000001100010001000000000100100"
          "100001001001001001001010010010010010010000000000000000000001001001001001001010010010010010010000"
          "000000000000000001001001001001001010010010010010010000000000000000000001001001001001001010010010"
          "010010010000000000000000000001001001001001001010010010010010010000000000000000000000000000000000"
          "000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
          "000000000000000000000000000000000001001001000000000000000000000000000100100100100100100001001001"
          "000000000000000000000000000100100100100100100001001001000000000000000000000000000100100100100100"
          "100001001001000000000000000000000000000100100100100100100001001001000000000000000000000000000100"
          "100100100100100001001001000000000000000000000000000100100100100100100010010010000000000100100100"
          "100100100000000000000000000010010010000000000100100100100100100000000000000000000010010010000000"
          "000100100100100100100000000000000000000010010010000000000100100100100100100000000000000000000010"
          "010010000000000100100100100100100000000000000000000010010010000000000100100100100100100000000000"
          "000000000100000000000000000010000000000000000001000000000000000000100000000000000000010000000000"
          "000000001000000000000000000100000000000000000010000000000000000001000000000000000000100000000000"
          "000000010000000000000000001000000000000000000100000000000000000010000000000000000001000000000000"
          "000000100000000000000000010000000000000000001000000000000000000001001001001001001010010010010010"
          "010000000000000000000001001001001001001010010010010010010000000000000000000001001001001001001010"
          "010010010010010000000000000000000000000000000000000000000000000000000000000000000000000000000000"
          "000000000000000000000000000000000000000000000000000000000000000000000000000000000001001001000000"
          "000000000000000000000100100100100100100001001001000000000000000000000000000100100100100100100001"
          "001001000000000000000000000000000100100100100100100001001001000000000000000000000000000100100100"
          "100100100001001001000000000000000000000000000100100100100100100001001001000000000000000000000000"
          "000100100100100100100010010010000000000100100100100100100000000000000000000010010010000000000100"
          "100100100100100000000000000000000010010010000000000100100100100100100000000000000000000010010010"
          "000000000100100100100100100000000000000000000010010010000000000100100100100100100000000000000000"
          "000010010010000000000100100100100100100000000000000000000000000000000000000000000000000001010000"
          "001010000001010010100000010100000010100000010100000010100000010100000001000100001000100001000100"
          "001000100001000100001000100000000000000000000000000000000000000000000000000000000000000000000000"
          "000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
          "000000000000000010010010010010010001001001001001001000000000000000000010010010010010010001001001"
          "001001001000000000000000000010010010010010010001001001001001001000000000010010010000000000000000"
          "000100100100100100100000000000010010010000000000000000000100100100100100100000000000010010010000"
          "000000000000000100100100100100100000000000010010010000000000000000000100100100100100100000000000"
          "010010010000000000000000000100100100100100100000000000010010010000000000000000000100100100100100"
          "100000000000001001001100100100100100100000000000000000000000000000001001001100100100100100100000"
          "000000000000000000000000001001001100100100100100100000000000000000000000000000001001001100100100"
          "100100100000000000000000000000000000001001001100100100100100100000000000000000000000000000001001"
          "001100100100100100100000000000000000000"),
          "body 2 (beam1): inertia invariants non-zero where the generated code leaves them out");
  require(mb.bodies[2].invariants && invariant_pattern_within(*mb.bodies[2].invariants,
          "100100100000000010010010001001001001100000000100000000100000000000000000000000000000100000000100"
          "000000100000000000100000000100000000100000000100100000000000000000000000000000000000000100000000"
          "100000000100000000000100000000100000000100000000100000000000100000000000000000000000000000100000"
          "000100000000100000000000100000000100000000100000000100000000000000000000000000000000000000000000"
          "000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
          "000000000000000000000000000000000000000000000000000000000000010000000010000000000000000000000000"
          "000010000000010000000010000000000010000000010000000010000000010010000000010000000000000000000000"
          "000000010000000010000000010000000000010000000010000000010000000010010000000010000000000000000000"
          "000000000010000000010000000010000000000010000000010000000010000000010001000000001000000000000000"
          "000000000000001000000001000000001000000000001000000001000000001000000001001000000001000000000000"
          "000000000000000001000000001000000001000000000001000000001000000001000000001001000000001000000000"
          "000000000000000000001000000001000000001000000000001000000001000000001000000001001000000001000000"
          "000000000000000000000001000000001000000001000000000001000000001000000001000000001100010001000000"
          "100100001001001010010010010000000000000001001001010010010010000000000000001001001010010010010000"
          "000000000001001001010010010010000000000000000000000000000000000000000000000000000000000000000000"
          "001001000000000000000100100100100001001000000000000000100100100100001001000000000000000100100100"
          "100010010000000100100100000000000000010010000000100100100000000000000010010000000100100100000000"
          "000000010010000000100100100000000000000100000000000100000000000100000000000100000000000100000000"
          "000100000000000100000000000100000000000100000000000100000000000100000000000000100100101001001001"
          "000000000000000100100101001001001000000000000000000000000000000000000000000000000000000000000000"
          "000000100100000000000000010010010010000100100000000000000010010010010000100100000000000000010010"
          "010010001001000000010010010000000000000001001000000010010010000000000000001001000000010010010000"
          "000000000001001000000010010010000000000000000000000000000000000000101000000101001010000001010000"
          "001010000000100010000100010000100010000100010000000000000000000000000000000000000000000000000000"
          "000000000000000000000000000001001001000100100100100000000000001001001000100100100100000001001000"
          "000000010010010010000000001001000000000010010010010000000001001000000000010010010010000000000100"
          "110010010000000000000000000000100110010010000000000000000000000100110010010000000000000000000000"
          "1001100100100000000000000"),
          "body 3 (beam2): inertia invariants non-zero where the generated code leaves them out");
  require(mb.bodies[3].invariants && invariant_pattern_within(*mb.bodies[3].invariants,
          "100100000000100010001"),
          "body 4 (tip): inertia invariants non-zero where the generated code leaves them out");
  require(second_moments_symmetric(*mb.bodies[1].invariants),
          "body 2 (beam1): inertia invariants X2_sr not exactly X2_rs^T, which the generated code assumes");
  require(mb.bodies[1].modal && pattern_within(zero_pattern(mb.bodies[1].modal->K),
          "100000000000000000010000000000000000001000000000000000000100000000000000000010000000000000000001"
          "000000000000000000100000000000000000010000000000000000001000000000000000000100000000000000000010"
          "000000000000000001000000000000000000100000000000000000010000000000000000001000000000000000000100"
          "000000000000000010000000000000000001"),
          "body 2 (beam1): modal stiffness non-zero where the generated code leaves it out");
  require(mb.bodies[1].modal->G_axial.size() == 3, "body 2 (beam1): number of axial G matrices");
  require(pattern_within(zero_pattern(mb.bodies[1].modal->G_axial[0]),
          "000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
          "000000000000000000111111000000000000111111000000000000111111000000000000111111000000000000111111"
          "000000000000111111000000000000000000111111000000000000111111000000000000111111000000000000111111"
          "000000000000111111000000000000111111"),
          "body 2 (beam1): axial G matrix 0 non-zero where the generated code leaves it out");
  require(pattern_within(zero_pattern(mb.bodies[1].modal->G_axial[1]),
          "000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
          "000000000000000000111111000000000000111111000000000000111111000000000000111111000000000000111111"
          "000000000000111111000000000000000000111111000000000000111111000000000000111111000000000000111111"
          "000000000000111111000000000000111111"),
          "body 2 (beam1): axial G matrix 1 non-zero where the generated code leaves it out");
  require(pattern_within(zero_pattern(mb.bodies[1].modal->G_axial[2]),
          "000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
          "000000000000000000111111000000000000111111000000000000111111000000000000111111000000000000111111"
          "000000000000111111000000000000000000111111000000000000111111000000000000111111000000000000111111"
          "000000000000111111000000000000111111"),
          "body 2 (beam1): axial G matrix 2 non-zero where the generated code leaves it out");
  require(second_moments_symmetric(*mb.bodies[2].invariants),
          "body 3 (beam2): inertia invariants X2_sr not exactly X2_rs^T, which the generated code assumes");
  require(mb.bodies[2].modal && pattern_within(zero_pattern(mb.bodies[2].modal->K),
          "100000000000100000000000100000000000100000000000100000000000100000000000100000000000100000000000"
          "1000000000001000000000001"),
          "body 3 (beam2): modal stiffness non-zero where the generated code leaves it out");
  require(mb.bodies[2].modal->G_axial.size() == 2, "body 3 (beam2): number of axial G matrices");
  require(pattern_within(zero_pattern(mb.bodies[2].modal->G_axial[0]),
          "000000000000000000000000000000000000000000000000111000000001110000000011100000000000111100000001"
          "1110000000111100000001111"),
          "body 3 (beam2): axial G matrix 0 non-zero where the generated code leaves it out");
  require(pattern_within(zero_pattern(mb.bodies[2].modal->G_axial[1]),
          "000000000000000000000000000000000000000000000000111000000001110000000011100000000000111100000001"
          "1110000000111100000001111"),
          "body 3 (beam2): axial G matrix 1 non-zero where the generated code leaves it out");
  require(mb.loads[0].body == 2 && mb.loads[0].kind == LoadKind::Force && mb.loads[0].frame == LoadFrame::Body && (mb.loads[0].profile != nullptr) == true, "applied load 1 (body, force or torque, frame, profile)");
  require(mb.loads[1].body == 3 && mb.loads[1].kind == LoadKind::Torque && mb.loads[1].frame == LoadFrame::World && (mb.loads[1].profile != nullptr) == false, "applied load 2 (body, force or torque, frame, profile)");
  require(mb.bodies[0].parent == 0 && mb.bodies[0].n_modes == 0 && mb.bodies[0].flexible == false && mb.bodies[0].quaternion == false, "body 1 (hub): parent, modes, kind, quaternion");
  require(mb.bodies[0].joint_on_beam == false && mb.bodies[0].angles.size() == 1 && mb.bodies[0].translations.size() == 1, "body 1 (hub): joint structure");
  require(mb.bodies[0].angles[0].axis == 2 && mb.bodies[0].angles[0].mode == DofMode::Free && mb.bodies[0].angles[0].coord == 0 && mb.bodies[0].angles[0].speed == 0, "body 1 (hub): hub_joint.r3");
  require(mb.bodies[0].translations[0].axis == 1 && mb.bodies[0].translations[0].mode == DofMode::Prescribed && mb.bodies[0].translations[0].coord == -1 && mb.bodies[0].translations[0].speed == 2, "body 1 (hub): hub_joint.t2");
  require(mb.bodies[1].parent == 1 && mb.bodies[1].n_modes == 18 && mb.bodies[1].flexible == true && mb.bodies[1].quaternion == false, "body 2 (beam1): parent, modes, kind, quaternion");
  require(mb.bodies[1].joint_on_beam == false && mb.bodies[1].angles.size() == 0 && mb.bodies[1].translations.size() == 0, "body 2 (beam1): joint structure");
  require(mb.bodies[1].modal_coord == 2 && mb.bodies[1].modal_speed == 3, "body 2 (beam1): modal coordinates");
  require(mb.bodies[1].modal->membrane.size() == 5 && mb.bodies[1].modal->damping.size() == 18 && (mb.bodies[1].modal->damping.cwiseAbs().maxCoeff() > 0.0) == true, "body 2 (beam1): membrane elements, damping");
  require(mb.bodies[2].parent == 2 && mb.bodies[2].n_modes == 11 && mb.bodies[2].flexible == true && mb.bodies[2].quaternion == false, "body 3 (beam2): parent, modes, kind, quaternion");
  require(mb.bodies[2].joint_on_beam == true && mb.bodies[2].angles.size() == 1 && mb.bodies[2].translations.size() == 0, "body 3 (beam2): joint structure");
  require(mb.bodies[2].modal_coord == 20 && mb.bodies[2].modal_speed == 21, "body 3 (beam2): modal coordinates");
  require(mb.bodies[2].modal->membrane.size() == 4 && mb.bodies[2].modal->damping.size() == 11 && (mb.bodies[2].modal->damping.cwiseAbs().maxCoeff() > 0.0) == false, "body 3 (beam2): membrane elements, damping");
  require(mb.bodies[2].angles[0].axis == 1 && mb.bodies[2].angles[0].mode == DofMode::Free && mb.bodies[2].angles[0].coord == 1 && mb.bodies[2].angles[0].speed == 1, "body 3 (beam2): elbow.r2");
  require(mb.bodies[2].joint_shape.phi(0, 3) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 4) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 5) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 6) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 7) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 8) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 9) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 10) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 11) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 12) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 13) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 14) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 15) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 16) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 17) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 0) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 1) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 2) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 3) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 4) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 5) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 12) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 13) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 14) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 15) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 16) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 17) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 0) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 1) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 2) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 3) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 4) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 5) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 6) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 7) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 8) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 9) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 10) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 11) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 0) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 1) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 2) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 6) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 7) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 8) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 9) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 10) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 11) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 12) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 13) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 14) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 15) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 16) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 17) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 0) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 1) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 2) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 3) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 4) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 5) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 6) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 7) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 8) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 9) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 10) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 11) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 0) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 1) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 2) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 3) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 4) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 5) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 12) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 13) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 14) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 15) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 16) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 17) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[3].parent == 3 && mb.bodies[3].n_modes == 0 && mb.bodies[3].flexible == false && mb.bodies[3].quaternion == false, "body 4 (tip): parent, modes, kind, quaternion");
  require(mb.bodies[3].joint_on_beam == true && mb.bodies[3].angles.size() == 0 && mb.bodies[3].translations.size() == 0, "body 4 (tip): joint structure");
  require(mb.bodies[3].joint_shape.phi(0, 2) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(0, 3) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(0, 4) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(0, 5) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(0, 6) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(0, 7) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(0, 8) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(0, 9) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(0, 10) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(1, 0) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(1, 1) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(1, 2) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(1, 3) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(1, 7) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(1, 8) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(1, 9) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(1, 10) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(2, 0) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(2, 1) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(2, 2) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(2, 3) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(2, 4) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(2, 5) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(2, 6) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 0) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 1) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 4) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 5) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 6) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 7) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 8) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 9) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 10) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(1, 0) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(1, 1) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(1, 2) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(1, 3) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(1, 4) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(1, 5) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(1, 6) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(2, 0) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(2, 1) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(2, 2) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(2, 3) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(2, 7) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(2, 8) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(2, 9) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(2, 10) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  {  // body 2's G_j for membrane_products(), [row][column][mode]
    const BeamModalData& md = *mb.bodies[1].modal;
    double* pack = membrane_pack_.data() + 0;
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 6);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 7);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 8);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 9);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 10);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 11);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 6);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 7);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 8);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 9);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 10);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 11);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](8, 6);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](8, 7);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](8, 8);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](8, 9);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](8, 10);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](8, 11);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](9, 6);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](9, 7);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](9, 8);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](9, 9);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](9, 10);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](9, 11);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](10, 6);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](10, 7);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](10, 8);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](10, 9);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](10, 10);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](10, 11);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](11, 6);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](11, 7);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](11, 8);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](11, 9);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](11, 10);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](11, 11);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](12, 12);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](12, 13);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](12, 14);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](12, 15);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](12, 16);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](12, 17);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](13, 12);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](13, 13);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](13, 14);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](13, 15);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](13, 16);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](13, 17);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](14, 12);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](14, 13);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](14, 14);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](14, 15);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](14, 16);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](14, 17);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](15, 12);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](15, 13);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](15, 14);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](15, 15);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](15, 16);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](15, 17);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](16, 12);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](16, 13);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](16, 14);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](16, 15);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](16, 16);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](16, 17);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](17, 12);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](17, 13);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](17, 14);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](17, 15);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](17, 16);
    for (int j = 0; j < 3; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](17, 17);
  }
  {  // body 3's G_j for membrane_products(), [row][column][mode]
    const BeamModalData& md = *mb.bodies[2].modal;
    double* pack = membrane_pack_.data() + 216;
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 4);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 5);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 6);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 4);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 5);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 6);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 4);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 5);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 6);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 7);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 8);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 9);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 10);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](8, 7);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](8, 8);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](8, 9);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](8, 10);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](9, 7);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](9, 8);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](9, 9);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](9, 10);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](10, 7);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](10, 8);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](10, 9);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](10, 10);
  }
}

// Each body's kinematics is a function of its own, which reads what it needs of its ancestors'
// results where they were stored: GCC's register allocation grows faster than linearly with the
// size of a function, and a long chain as one function took a minute to compile.
namespace kinematics_steps {

// The prescribed DOFs' profiles, sampled once per call.
struct Samples {
  ProfileSample ps_tr1_0;
};

// Body 1 (hub): 3 operations.
template <class T>
void body0([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  [[maybe_unused]] const ProfileSample& ps_tr1_0 = samples.ps_tr1_0;
  const T pq_tr1_0 = ps_tr1_0.q;
  const T q_0 = q[0];
  const T u_0 = out.u[0];
  const T u_2 = out.u[2];
  const T tb0_0 = cos(q_0);
  const T tb0_1 = sin(q_0);
  const T R0_00 = tb0_0;
  const T R0_01 = -tb0_1;
  const T R0_10 = tb0_1;
  const T R0_11 = tb0_0;
  const T p0_1 = pq_tr1_0;
  const T w0_2 = u_0;
  const T v0_1 = u_2;
  const T S0_0_1 = tb0_1;
  const T S0_1_1 = tb0_0;
  out.R_WB[0](0, 0) = R0_00;
  out.R_WB[0](0, 1) = R0_01;
  out.R_WB[0](0, 2) = 0;
  out.R_WB[0](1, 0) = R0_10;
  out.R_WB[0](1, 1) = R0_11;
  out.R_WB[0](1, 2) = 0;
  out.R_WB[0](2, 0) = 0;
  out.R_WB[0](2, 1) = 0;
  out.R_WB[0](2, 2) = 1.0;
  out.p_WBo[0][0] = 0;
  out.p_WBo[0][1] = p0_1;
  out.p_WBo[0][2] = 0;
  out.w_WB[0][0] = 0;
  out.w_WB[0][1] = 0;
  out.w_WB[0][2] = w0_2;
  out.v_WBo[0][0] = 0;
  out.v_WBo[0][1] = v0_1;
  out.v_WBo[0][2] = 0;
  out.a_bias[0][0] = 0;
  out.a_bias[0][1] = 0;
  out.a_bias[0][2] = 0;
  out.alpha_bias[0][0] = 0;
  out.alpha_bias[0][1] = 0;
  out.alpha_bias[0][2] = 0;
  out.S[0](0, 0) = 0;
  out.S[0](1, 0) = 0;
  out.S[0](2, 0) = 0;
  out.S[0](3, 0) = 0;
  out.S[0](4, 0) = 0;
  out.S[0](5, 0) = 1.0;
  out.S[0](0, 1) = S0_0_1;
  out.S[0](1, 1) = S0_1_1;
  out.S[0](2, 1) = 0;
  out.S[0](3, 1) = 0;
  out.S[0](4, 1) = 0;
  out.S[0](5, 1) = 0;
}

// Body 2 (beam1): 16 operations.
template <class T>
void body1([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  [[maybe_unused]] const ProfileSample& ps_tr1_0 = samples.ps_tr1_0;
  const T R0_00 = kin.R_WB[0](0, 0);
  const T R0_01 = kin.R_WB[0](0, 1);
  const T R0_10 = kin.R_WB[0](1, 0);
  const T R0_11 = kin.R_WB[0](1, 1);
  const T p0_1 = kin.p_WBo[0][1];
  const T v0_1 = kin.v_WBo[0][1];
  const T w0_2 = kin.w_WB[0][2];
  const T tb1_0 = 0.3*R0_00;
  const T tb1_1 = 0.3*R0_10;
  const T tb1_2 = (w0_2)*(w0_2);
  const T R1_00 = 0.955336489125606*R0_00;
  const T R1_01 = R0_01;
  const T R1_02 = 0.29552020666133955*R0_00;
  const T R1_10 = 0.955336489125606*R0_10;
  const T R1_11 = R0_11;
  const T R1_12 = 0.29552020666133955*R0_10;
  const T p1_0 = tb1_0;
  const T p1_1 = p0_1 + tb1_1;
  const T w1_2 = w0_2;
  const T v1_0 = -tb1_1*w0_2;
  const T v1_1 = tb1_0*w0_2 + v0_1;
  const T a1_0 = -tb1_0*tb1_2;
  const T a1_1 = -tb1_1*tb1_2;
  out.R_WB[1](0, 0) = R1_00;
  out.R_WB[1](0, 1) = R1_01;
  out.R_WB[1](0, 2) = R1_02;
  out.R_WB[1](1, 0) = R1_10;
  out.R_WB[1](1, 1) = R1_11;
  out.R_WB[1](1, 2) = R1_12;
  out.R_WB[1](2, 0) = -0.29552020666133955;
  out.R_WB[1](2, 1) = 0;
  out.R_WB[1](2, 2) = 0.955336489125606;
  out.p_WBo[1][0] = p1_0;
  out.p_WBo[1][1] = p1_1;
  out.p_WBo[1][2] = 0;
  out.w_WB[1][0] = 0;
  out.w_WB[1][1] = 0;
  out.w_WB[1][2] = w1_2;
  out.v_WBo[1][0] = v1_0;
  out.v_WBo[1][1] = v1_1;
  out.v_WBo[1][2] = 0;
  out.a_bias[1][0] = a1_0;
  out.a_bias[1][1] = a1_1;
  out.a_bias[1][2] = 0;
  out.alpha_bias[1][0] = 0;
  out.alpha_bias[1][1] = 0;
  out.alpha_bias[1][2] = 0;
  out.R_BP[1](0, 0) = 0.955336489125606;
  out.R_BP[1](0, 1) = 0;
  out.R_BP[1](0, 2) = -0.29552020666133955;
  out.R_BP[1](1, 0) = 0;
  out.R_BP[1](1, 1) = 1.0;
  out.R_BP[1](1, 2) = 0;
  out.R_BP[1](2, 0) = 0.29552020666133955;
  out.R_BP[1](2, 1) = 0;
  out.R_BP[1](2, 2) = 0.955336489125606;
  out.p_PoBo_P[1][0] = 0.3;
  out.p_PoBo_P[1][1] = 0;
  out.p_PoBo_P[1][2] = 0;
}

// Body 3 (beam2): 613 operations.
template <class T>
void body2([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  [[maybe_unused]] const ProfileSample& ps_tr1_0 = samples.ps_tr1_0;
  const T jphi3_0_0 = mb_.bodies[2].joint_shape.phi(0, 0);
  const T jphi3_0_1 = mb_.bodies[2].joint_shape.phi(0, 1);
  const T jphi3_0_2 = mb_.bodies[2].joint_shape.phi(0, 2);
  const T jphi3_1_6 = mb_.bodies[2].joint_shape.phi(1, 6);
  const T jphi3_1_7 = mb_.bodies[2].joint_shape.phi(1, 7);
  const T jphi3_1_8 = mb_.bodies[2].joint_shape.phi(1, 8);
  const T jphi3_1_9 = mb_.bodies[2].joint_shape.phi(1, 9);
  const T jphi3_1_10 = mb_.bodies[2].joint_shape.phi(1, 10);
  const T jphi3_1_11 = mb_.bodies[2].joint_shape.phi(1, 11);
  const T jphi3_2_12 = mb_.bodies[2].joint_shape.phi(2, 12);
  const T jphi3_2_13 = mb_.bodies[2].joint_shape.phi(2, 13);
  const T jphi3_2_14 = mb_.bodies[2].joint_shape.phi(2, 14);
  const T jphi3_2_15 = mb_.bodies[2].joint_shape.phi(2, 15);
  const T jphi3_2_16 = mb_.bodies[2].joint_shape.phi(2, 16);
  const T jphi3_2_17 = mb_.bodies[2].joint_shape.phi(2, 17);
  const T jpsi3_0_3 = mb_.bodies[2].joint_shape.psi(0, 3);
  const T jpsi3_0_4 = mb_.bodies[2].joint_shape.psi(0, 4);
  const T jpsi3_0_5 = mb_.bodies[2].joint_shape.psi(0, 5);
  const T jpsi3_1_12 = mb_.bodies[2].joint_shape.psi(1, 12);
  const T jpsi3_1_13 = mb_.bodies[2].joint_shape.psi(1, 13);
  const T jpsi3_1_14 = mb_.bodies[2].joint_shape.psi(1, 14);
  const T jpsi3_1_15 = mb_.bodies[2].joint_shape.psi(1, 15);
  const T jpsi3_1_16 = mb_.bodies[2].joint_shape.psi(1, 16);
  const T jpsi3_1_17 = mb_.bodies[2].joint_shape.psi(1, 17);
  const T jpsi3_2_6 = mb_.bodies[2].joint_shape.psi(2, 6);
  const T jpsi3_2_7 = mb_.bodies[2].joint_shape.psi(2, 7);
  const T jpsi3_2_8 = mb_.bodies[2].joint_shape.psi(2, 8);
  const T jpsi3_2_9 = mb_.bodies[2].joint_shape.psi(2, 9);
  const T jpsi3_2_10 = mb_.bodies[2].joint_shape.psi(2, 10);
  const T jpsi3_2_11 = mb_.bodies[2].joint_shape.psi(2, 11);
  const T q_1 = q[1];
  const T q_2 = q[2];
  const T q_3 = q[3];
  const T q_4 = q[4];
  const T q_5 = q[5];
  const T q_6 = q[6];
  const T q_7 = q[7];
  const T q_8 = q[8];
  const T q_9 = q[9];
  const T q_10 = q[10];
  const T q_11 = q[11];
  const T q_12 = q[12];
  const T q_13 = q[13];
  const T q_14 = q[14];
  const T q_15 = q[15];
  const T q_16 = q[16];
  const T q_17 = q[17];
  const T q_18 = q[18];
  const T q_19 = q[19];
  const T u_1 = out.u[1];
  const T u_3 = out.u[3];
  const T u_4 = out.u[4];
  const T u_5 = out.u[5];
  const T u_6 = out.u[6];
  const T u_7 = out.u[7];
  const T u_8 = out.u[8];
  const T u_9 = out.u[9];
  const T u_10 = out.u[10];
  const T u_11 = out.u[11];
  const T u_12 = out.u[12];
  const T u_13 = out.u[13];
  const T u_14 = out.u[14];
  const T u_15 = out.u[15];
  const T u_16 = out.u[16];
  const T u_17 = out.u[17];
  const T u_18 = out.u[18];
  const T u_19 = out.u[19];
  const T u_20 = out.u[20];
  const T R1_00 = kin.R_WB[1](0, 0);
  const T R1_01 = kin.R_WB[1](0, 1);
  const T R1_02 = kin.R_WB[1](0, 2);
  const T R1_10 = kin.R_WB[1](1, 0);
  const T R1_11 = kin.R_WB[1](1, 1);
  const T R1_12 = kin.R_WB[1](1, 2);
  const T a1_0 = kin.a_bias[1][0];
  const T a1_1 = kin.a_bias[1][1];
  const T p1_0 = kin.p_WBo[1][0];
  const T p1_1 = kin.p_WBo[1][1];
  const T v1_0 = kin.v_WBo[1][0];
  const T v1_1 = kin.v_WBo[1][1];
  const T w1_2 = kin.w_WB[1][2];
  const T tb2_0 = sin(q_1);
  const T tb2_1 = jpsi3_1_12*q_14 + jpsi3_1_13*q_15 + jpsi3_1_14*q_16 + jpsi3_1_15*q_17 + jpsi3_1_16*q_18 + jpsi3_1_17*q_19;
  const T tb2_2 = sin(tb2_1);
  const T tb2_3 = jpsi3_0_3*q_5 + jpsi3_0_4*q_6 + jpsi3_0_5*q_7;
  const T tb2_4 = cos(tb2_3);
  const T tb2_5 = cos(tb2_1);
  const T tb2_6 = tb2_4*tb2_5;
  const T tb2_7 = sin(tb2_3);
  const T tb2_8 = tb2_5*tb2_7;
  const T tb2_9 = R1_00*tb2_2 - R1_01*tb2_8 + R1_02*tb2_6;
  const T tb2_10 = cos(q_1);
  const T tb2_11 = jpsi3_2_10*q_12 + jpsi3_2_11*q_13 + jpsi3_2_6*q_8 + jpsi3_2_7*q_9 + jpsi3_2_8*q_10 + jpsi3_2_9*q_11;
  const T tb2_12 = cos(tb2_11);
  const T tb2_13 = tb2_12*tb2_5;
  const T tb2_14 = sin(tb2_11);
  const T tb2_15 = tb2_14*tb2_4;
  const T tb2_16 = tb2_12*tb2_7;
  const T tb2_17 = tb2_15 + tb2_16*tb2_2;
  const T tb2_18 = tb2_14*tb2_7;
  const T tb2_19 = tb2_12*tb2_2*tb2_4;
  const T tb2_20 = tb2_18 - tb2_19;
  const T tb2_21 = R1_00*tb2_13 + R1_01*tb2_17 + R1_02*tb2_20;
  const T tb2_22 = tb2_14*tb2_5;
  const T tb2_23 = tb2_15*tb2_2;
  const T tb2_24 = tb2_16 + tb2_23;
  const T tb2_25 = tb2_12*tb2_4 - tb2_18*tb2_2;
  const T tb2_26 = -R1_00*tb2_22 + R1_01*tb2_25 + R1_02*tb2_24;
  const T tb2_27 = R1_10*tb2_2 - R1_11*tb2_8 + R1_12*tb2_6;
  const T tb2_28 = R1_10*tb2_13 + R1_11*tb2_17 + R1_12*tb2_20;
  const T tb2_29 = -R1_10*tb2_22 + R1_11*tb2_25 + R1_12*tb2_24;
  const T tb2_30 = 0.29552020666133955*tb2_2;
  const T tb2_31 = -tb2_30 + 0.955336489125606*tb2_4*tb2_5;
  const T tb2_32 = -0.29552020666133955*tb2_13 + 0.955336489125606*tb2_14*tb2_7 - 0.955336489125606*tb2_19;
  const T tb2_33 = 0.955336489125606*tb2_16 + 0.29552020666133955*tb2_22 + 0.955336489125606*tb2_23;
  const T tb2_34 = jphi3_0_0*q_2;
  const T tb2_35 = jphi3_0_1*q_3;
  const T tb2_36 = jphi3_0_2*q_4;
  const T tb2_37 = tb2_34 + tb2_35 + tb2_36 + 1.4;
  const T tb2_38 = jphi3_1_10*q_12 + jphi3_1_11*q_13 + jphi3_1_6*q_8 + jphi3_1_7*q_9 + jphi3_1_8*q_10 + jphi3_1_9*q_11;
  const T tb2_39 = jphi3_2_12*q_14;
  const T tb2_40 = jphi3_2_13*q_15;
  const T tb2_41 = jphi3_2_14*q_16;
  const T tb2_42 = jphi3_2_15*q_17;
  const T tb2_43 = jphi3_2_16*q_18;
  const T tb2_44 = jphi3_2_17*q_19;
  const T tb2_45 = tb2_39 + tb2_40 + tb2_41 + tb2_42 + tb2_43 + tb2_44;
  const T tb2_46 = R1_00*tb2_37 + R1_01*tb2_38 + R1_02*tb2_45;
  const T tb2_47 = R1_10*tb2_37 + R1_11*tb2_38 + R1_12*tb2_45;
  const T tb2_48 = tb2_26*u_1;
  const T tb2_49 = jpsi3_2_10*u_13 + jpsi3_2_11*u_14 + jpsi3_2_6*u_9 + jpsi3_2_7*u_10 + jpsi3_2_8*u_11 + jpsi3_2_9*u_12;
  const T tb2_50 = jpsi3_0_3*u_6;
  const T tb2_51 = jpsi3_0_4*u_7;
  const T tb2_52 = jpsi3_0_5*u_8;
  const T tb2_53 = tb2_50 + tb2_51 + tb2_52;
  const T tb2_54 = tb2_2*tb2_49 + tb2_53;
  const T tb2_55 = jpsi3_1_12*u_15 + jpsi3_1_13*u_16 + jpsi3_1_14*u_17 + jpsi3_1_15*u_18 + jpsi3_1_16*u_19 + jpsi3_1_17*u_20;
  const T tb2_56 = tb2_55*tb2_7;
  const T tb2_57 = tb2_49*tb2_6 + tb2_56;
  const T tb2_58 = tb2_4*tb2_55;
  const T tb2_59 = -tb2_49*tb2_8 + tb2_58;
  const T tb2_60 = R1_00*tb2_54 + R1_01*tb2_59 + R1_02*tb2_57;
  const T tb2_61 = tb2_29*u_1;
  const T tb2_62 = R1_10*tb2_54 + R1_11*tb2_59 + R1_12*tb2_57;
  const T tb2_63 = tb2_30*tb2_49 - 0.955336489125606*tb2_4*tb2_49*tb2_5 + 0.29552020666133955*tb2_50 + 0.29552020666133955*tb2_51 + 0.29552020666133955*tb2_52 - 0.955336489125606*tb2_55*tb2_7 - w1_2;
  const T tb2_64 = jphi3_0_0*u_3;
  const T tb2_65 = jphi3_0_1*u_4;
  const T tb2_66 = jphi3_0_2*u_5;
  const T tb2_67 = tb2_64 + tb2_65 + tb2_66;
  const T tb2_68 = jphi3_1_10*u_13 + jphi3_1_11*u_14 + jphi3_1_6*u_9 + jphi3_1_7*u_10 + jphi3_1_8*u_11 + jphi3_1_9*u_12;
  const T tb2_69 = jphi3_2_12*u_15;
  const T tb2_70 = jphi3_2_13*u_16;
  const T tb2_71 = jphi3_2_14*u_17;
  const T tb2_72 = jphi3_2_15*u_18;
  const T tb2_73 = jphi3_2_16*u_19;
  const T tb2_74 = jphi3_2_17*u_20;
  const T tb2_75 = tb2_69 + tb2_70 + tb2_71 + tb2_72 + tb2_73 + tb2_74;
  const T tb2_76 = R1_00*tb2_67 + R1_01*tb2_68 + R1_02*tb2_75;
  const T tb2_77 = R1_10*tb2_67 + R1_11*tb2_68 + R1_12*tb2_75;
  const T tb2_78 = tb2_5*tb2_55;
  const T tb2_79 = tb2_49*((tb2_4)*(tb2_4)*tb2_78 + (tb2_7)*(tb2_7)*tb2_78);
  const T tb2_80 = tb2_49*(tb2_2*tb2_55*tb2_7 - tb2_53*tb2_6) - tb2_53*tb2_56;
  const T tb2_81 = tb2_53*tb2_58;
  const T tb2_82 = tb2_49*(-tb2_2*tb2_58 - tb2_53*tb2_8);
  const T tb2_83 = tb2_81 + tb2_82;
  const T tb2_84 = tb2_33*u_1;
  const T tb2_85 = -tb2_63;
  const T tb2_86 = 2.0*w1_2;
  const T tb2_87 = (w1_2)*(w1_2);
  const T tb2_88 = -tb2_0*tb2_2 + tb2_10*tb2_12*tb2_5;
  const T tb2_89 = tb2_0*tb2_8 + tb2_10*tb2_17;
  const T tb2_90 = -tb2_0*tb2_6 + tb2_10*tb2_20;
  const T tb2_91 = tb2_0*tb2_13 + tb2_10*tb2_2;
  const T tb2_92 = tb2_0*tb2_17 - tb2_10*tb2_8;
  const T tb2_93 = tb2_0*tb2_20 + tb2_10*tb2_6;
  const T tb2_94 = tb2_2*tb2_88;
  const T tb2_95 = tb2_8*tb2_89;
  const T tb2_96 = tb2_6*tb2_90;
  const T tb2_97 = tb2_4*tb2_89;
  const T tb2_98 = tb2_7*tb2_90;
  const T tb2_99 = tb2_2*tb2_22;
  const T tb2_100 = tb2_25*tb2_8;
  const T tb2_101 = tb2_24*tb2_7;
  const T tb2_102 = tb2_25*tb2_4;
  const T tb2_103 = tb2_2*tb2_91;
  const T tb2_104 = tb2_6*tb2_93;
  const T tb2_105 = tb2_8*tb2_92;
  const T tb2_106 = tb2_7*tb2_93;
  const T tb2_107 = tb2_4*tb2_92;
  const T R2_00 = -tb2_0*tb2_9 + tb2_10*tb2_21;
  const T R2_01 = tb2_26;
  const T R2_02 = tb2_0*tb2_21 + tb2_10*tb2_9;
  const T R2_10 = -tb2_0*tb2_27 + tb2_10*tb2_28;
  const T R2_11 = tb2_29;
  const T R2_12 = tb2_0*tb2_28 + tb2_10*tb2_27;
  const T R2_20 = -tb2_0*tb2_31 + tb2_10*tb2_32;
  const T R2_21 = tb2_33;
  const T R2_22 = tb2_0*tb2_32 + tb2_10*tb2_31;
  const T p2_0 = p1_0 + tb2_46;
  const T p2_1 = p1_1 + tb2_47;
  const T p2_2 = -0.29552020666133955*tb2_34 - 0.29552020666133955*tb2_35 - 0.29552020666133955*tb2_36 + 0.955336489125606*tb2_39 + 0.955336489125606*tb2_40 + 0.955336489125606*tb2_41 + 0.955336489125606*tb2_42 + 0.955336489125606*tb2_43 + 0.955336489125606*tb2_44 - 0.41372828932587535;
  const T w2_0 = tb2_48 + tb2_60;
  const T w2_1 = tb2_61 + tb2_62;
  const T w2_2 = tb2_33*u_1 - tb2_63;
  const T v2_0 = -tb2_47*w1_2 + tb2_76 + v1_0;
  const T v2_1 = tb2_46*w1_2 + tb2_77 + v1_1;
  const T v2_2 = -0.29552020666133955*tb2_64 - 0.29552020666133955*tb2_65 - 0.29552020666133955*tb2_66 + 0.955336489125606*tb2_69 + 0.955336489125606*tb2_70 + 0.955336489125606*tb2_71 + 0.955336489125606*tb2_72 + 0.955336489125606*tb2_73 + 0.955336489125606*tb2_74;
  const T al2_0 = R1_00*tb2_79 + R1_01*tb2_80 + R1_02*tb2_83 - tb2_61*tb2_85 + tb2_62*tb2_84 - tb2_62*w1_2;
  const T al2_1 = R1_10*tb2_79 + R1_11*tb2_80 + R1_12*tb2_83 + tb2_48*tb2_85 - tb2_60*tb2_84 + tb2_60*w1_2;
  const T al2_2 = -tb2_48*tb2_62 + tb2_60*tb2_61 - 0.29552020666133955*tb2_79 + 0.955336489125606*tb2_81 + 0.955336489125606*tb2_82;
  const T a2_0 = a1_0 - tb2_46*tb2_87 - tb2_77*tb2_86;
  const T a2_1 = a1_1 - tb2_47*tb2_87 + tb2_76*tb2_86;
  const T RBP2_0_0 = tb2_88;
  const T RBP2_0_1 = tb2_89;
  const T RBP2_0_2 = tb2_90;
  const T RBP2_1_0 = -tb2_22;
  const T RBP2_1_1 = tb2_25;
  const T RBP2_1_2 = tb2_24;
  const T RBP2_2_0 = tb2_91;
  const T RBP2_2_1 = tb2_92;
  const T RBP2_2_2 = tb2_93;
  const T rP2_0_0 = tb2_37;
  const T rP2_1_0 = tb2_38;
  const T rP2_2_0 = tb2_45;
  const T Tm2_0_0 = jphi3_0_0*tb2_88;
  const T Tm2_0_1 = jphi3_0_1*tb2_88;
  const T Tm2_0_2 = jphi3_0_2*tb2_88;
  const T Tm2_0_6 = jphi3_1_6*tb2_89;
  const T Tm2_0_7 = jphi3_1_7*tb2_89;
  const T Tm2_0_8 = jphi3_1_8*tb2_89;
  const T Tm2_0_9 = jphi3_1_9*tb2_89;
  const T Tm2_0_10 = jphi3_1_10*tb2_89;
  const T Tm2_0_11 = jphi3_1_11*tb2_89;
  const T Tm2_0_12 = jphi3_2_12*tb2_90;
  const T Tm2_0_13 = jphi3_2_13*tb2_90;
  const T Tm2_0_14 = jphi3_2_14*tb2_90;
  const T Tm2_0_15 = jphi3_2_15*tb2_90;
  const T Tm2_0_16 = jphi3_2_16*tb2_90;
  const T Tm2_0_17 = jphi3_2_17*tb2_90;
  const T Tm2_1_0 = -jphi3_0_0*tb2_22;
  const T Tm2_1_1 = -jphi3_0_1*tb2_22;
  const T Tm2_1_2 = -jphi3_0_2*tb2_22;
  const T Tm2_1_6 = jphi3_1_6*tb2_25;
  const T Tm2_1_7 = jphi3_1_7*tb2_25;
  const T Tm2_1_8 = jphi3_1_8*tb2_25;
  const T Tm2_1_9 = jphi3_1_9*tb2_25;
  const T Tm2_1_10 = jphi3_1_10*tb2_25;
  const T Tm2_1_11 = jphi3_1_11*tb2_25;
  const T Tm2_1_12 = jphi3_2_12*tb2_24;
  const T Tm2_1_13 = jphi3_2_13*tb2_24;
  const T Tm2_1_14 = jphi3_2_14*tb2_24;
  const T Tm2_1_15 = jphi3_2_15*tb2_24;
  const T Tm2_1_16 = jphi3_2_16*tb2_24;
  const T Tm2_1_17 = jphi3_2_17*tb2_24;
  const T Tm2_2_0 = jphi3_0_0*tb2_91;
  const T Tm2_2_1 = jphi3_0_1*tb2_91;
  const T Tm2_2_2 = jphi3_0_2*tb2_91;
  const T Tm2_2_6 = jphi3_1_6*tb2_92;
  const T Tm2_2_7 = jphi3_1_7*tb2_92;
  const T Tm2_2_8 = jphi3_1_8*tb2_92;
  const T Tm2_2_9 = jphi3_1_9*tb2_92;
  const T Tm2_2_10 = jphi3_1_10*tb2_92;
  const T Tm2_2_11 = jphi3_1_11*tb2_92;
  const T Tm2_2_12 = jphi3_2_12*tb2_93;
  const T Tm2_2_13 = jphi3_2_13*tb2_93;
  const T Tm2_2_14 = jphi3_2_14*tb2_93;
  const T Tm2_2_15 = jphi3_2_15*tb2_93;
  const T Tm2_2_16 = jphi3_2_16*tb2_93;
  const T Tm2_2_17 = jphi3_2_17*tb2_93;
  const T Tm2_3_3 = jpsi3_0_3*tb2_88;
  const T Tm2_3_4 = jpsi3_0_4*tb2_88;
  const T Tm2_3_5 = jpsi3_0_5*tb2_88;
  const T Tm2_3_6 = jpsi3_2_6*tb2_94 - jpsi3_2_6*tb2_95 + jpsi3_2_6*tb2_96;
  const T Tm2_3_7 = jpsi3_2_7*tb2_94 - jpsi3_2_7*tb2_95 + jpsi3_2_7*tb2_96;
  const T Tm2_3_8 = jpsi3_2_8*tb2_94 - jpsi3_2_8*tb2_95 + jpsi3_2_8*tb2_96;
  const T Tm2_3_9 = jpsi3_2_9*tb2_94 - jpsi3_2_9*tb2_95 + jpsi3_2_9*tb2_96;
  const T Tm2_3_10 = jpsi3_2_10*tb2_94 - jpsi3_2_10*tb2_95 + jpsi3_2_10*tb2_96;
  const T Tm2_3_11 = jpsi3_2_11*tb2_94 - jpsi3_2_11*tb2_95 + jpsi3_2_11*tb2_96;
  const T Tm2_3_12 = jpsi3_1_12*tb2_97 + jpsi3_1_12*tb2_98;
  const T Tm2_3_13 = jpsi3_1_13*tb2_97 + jpsi3_1_13*tb2_98;
  const T Tm2_3_14 = jpsi3_1_14*tb2_97 + jpsi3_1_14*tb2_98;
  const T Tm2_3_15 = jpsi3_1_15*tb2_97 + jpsi3_1_15*tb2_98;
  const T Tm2_3_16 = jpsi3_1_16*tb2_97 + jpsi3_1_16*tb2_98;
  const T Tm2_3_17 = jpsi3_1_17*tb2_97 + jpsi3_1_17*tb2_98;
  const T Tm2_4_3 = -jpsi3_0_3*tb2_22;
  const T Tm2_4_4 = -jpsi3_0_4*tb2_22;
  const T Tm2_4_5 = -jpsi3_0_5*tb2_22;
  const T Tm2_4_6 = -jpsi3_2_6*tb2_100 + jpsi3_2_6*tb2_24*tb2_4*tb2_5 - jpsi3_2_6*tb2_99;
  const T Tm2_4_7 = -jpsi3_2_7*tb2_100 + jpsi3_2_7*tb2_24*tb2_4*tb2_5 - jpsi3_2_7*tb2_99;
  const T Tm2_4_8 = -jpsi3_2_8*tb2_100 + jpsi3_2_8*tb2_24*tb2_4*tb2_5 - jpsi3_2_8*tb2_99;
  const T Tm2_4_9 = -jpsi3_2_9*tb2_100 + jpsi3_2_9*tb2_24*tb2_4*tb2_5 - jpsi3_2_9*tb2_99;
  const T Tm2_4_10 = -jpsi3_2_10*tb2_100 + jpsi3_2_10*tb2_24*tb2_4*tb2_5 - jpsi3_2_10*tb2_99;
  const T Tm2_4_11 = -jpsi3_2_11*tb2_100 + jpsi3_2_11*tb2_24*tb2_4*tb2_5 - jpsi3_2_11*tb2_99;
  const T Tm2_4_12 = jpsi3_1_12*tb2_101 + jpsi3_1_12*tb2_102;
  const T Tm2_4_13 = jpsi3_1_13*tb2_101 + jpsi3_1_13*tb2_102;
  const T Tm2_4_14 = jpsi3_1_14*tb2_101 + jpsi3_1_14*tb2_102;
  const T Tm2_4_15 = jpsi3_1_15*tb2_101 + jpsi3_1_15*tb2_102;
  const T Tm2_4_16 = jpsi3_1_16*tb2_101 + jpsi3_1_16*tb2_102;
  const T Tm2_4_17 = jpsi3_1_17*tb2_101 + jpsi3_1_17*tb2_102;
  const T Tm2_5_3 = jpsi3_0_3*tb2_91;
  const T Tm2_5_4 = jpsi3_0_4*tb2_91;
  const T Tm2_5_5 = jpsi3_0_5*tb2_91;
  const T Tm2_5_6 = jpsi3_2_6*tb2_103 + jpsi3_2_6*tb2_104 - jpsi3_2_6*tb2_105;
  const T Tm2_5_7 = jpsi3_2_7*tb2_103 + jpsi3_2_7*tb2_104 - jpsi3_2_7*tb2_105;
  const T Tm2_5_8 = jpsi3_2_8*tb2_103 + jpsi3_2_8*tb2_104 - jpsi3_2_8*tb2_105;
  const T Tm2_5_9 = jpsi3_2_9*tb2_103 + jpsi3_2_9*tb2_104 - jpsi3_2_9*tb2_105;
  const T Tm2_5_10 = jpsi3_2_10*tb2_103 + jpsi3_2_10*tb2_104 - jpsi3_2_10*tb2_105;
  const T Tm2_5_11 = jpsi3_2_11*tb2_103 + jpsi3_2_11*tb2_104 - jpsi3_2_11*tb2_105;
  const T Tm2_5_12 = jpsi3_1_12*tb2_106 + jpsi3_1_12*tb2_107;
  const T Tm2_5_13 = jpsi3_1_13*tb2_106 + jpsi3_1_13*tb2_107;
  const T Tm2_5_14 = jpsi3_1_14*tb2_106 + jpsi3_1_14*tb2_107;
  const T Tm2_5_15 = jpsi3_1_15*tb2_106 + jpsi3_1_15*tb2_107;
  const T Tm2_5_16 = jpsi3_1_16*tb2_106 + jpsi3_1_16*tb2_107;
  const T Tm2_5_17 = jpsi3_1_17*tb2_106 + jpsi3_1_17*tb2_107;
  out.R_WB[2](0, 0) = R2_00;
  out.R_WB[2](0, 1) = R2_01;
  out.R_WB[2](0, 2) = R2_02;
  out.R_WB[2](1, 0) = R2_10;
  out.R_WB[2](1, 1) = R2_11;
  out.R_WB[2](1, 2) = R2_12;
  out.R_WB[2](2, 0) = R2_20;
  out.R_WB[2](2, 1) = R2_21;
  out.R_WB[2](2, 2) = R2_22;
  out.p_WBo[2][0] = p2_0;
  out.p_WBo[2][1] = p2_1;
  out.p_WBo[2][2] = p2_2;
  out.w_WB[2][0] = w2_0;
  out.w_WB[2][1] = w2_1;
  out.w_WB[2][2] = w2_2;
  out.v_WBo[2][0] = v2_0;
  out.v_WBo[2][1] = v2_1;
  out.v_WBo[2][2] = v2_2;
  out.a_bias[2][0] = a2_0;
  out.a_bias[2][1] = a2_1;
  out.a_bias[2][2] = 0;
  out.alpha_bias[2][0] = al2_0;
  out.alpha_bias[2][1] = al2_1;
  out.alpha_bias[2][2] = al2_2;
  out.S[2](0, 0) = 0;
  out.S[2](1, 0) = 0;
  out.S[2](2, 0) = 0;
  out.S[2](3, 0) = 0;
  out.S[2](4, 0) = 1.0;
  out.S[2](5, 0) = 0;
  out.R_BP[2](0, 0) = RBP2_0_0;
  out.R_BP[2](0, 1) = RBP2_0_1;
  out.R_BP[2](0, 2) = RBP2_0_2;
  out.R_BP[2](1, 0) = RBP2_1_0;
  out.R_BP[2](1, 1) = RBP2_1_1;
  out.R_BP[2](1, 2) = RBP2_1_2;
  out.R_BP[2](2, 0) = RBP2_2_0;
  out.R_BP[2](2, 1) = RBP2_2_1;
  out.R_BP[2](2, 2) = RBP2_2_2;
  out.p_PoBo_P[2][0] = rP2_0_0;
  out.p_PoBo_P[2][1] = rP2_1_0;
  out.p_PoBo_P[2][2] = rP2_2_0;
  out.Tm[2](0, 0) = Tm2_0_0;
  out.Tm[2](1, 0) = Tm2_1_0;
  out.Tm[2](2, 0) = Tm2_2_0;
  out.Tm[2](3, 0) = 0;
  out.Tm[2](4, 0) = 0;
  out.Tm[2](5, 0) = 0;
  out.Tm[2](0, 1) = Tm2_0_1;
  out.Tm[2](1, 1) = Tm2_1_1;
  out.Tm[2](2, 1) = Tm2_2_1;
  out.Tm[2](3, 1) = 0;
  out.Tm[2](4, 1) = 0;
  out.Tm[2](5, 1) = 0;
  out.Tm[2](0, 2) = Tm2_0_2;
  out.Tm[2](1, 2) = Tm2_1_2;
  out.Tm[2](2, 2) = Tm2_2_2;
  out.Tm[2](3, 2) = 0;
  out.Tm[2](4, 2) = 0;
  out.Tm[2](5, 2) = 0;
  out.Tm[2](0, 3) = 0;
  out.Tm[2](1, 3) = 0;
  out.Tm[2](2, 3) = 0;
  out.Tm[2](3, 3) = Tm2_3_3;
  out.Tm[2](4, 3) = Tm2_4_3;
  out.Tm[2](5, 3) = Tm2_5_3;
  out.Tm[2](0, 4) = 0;
  out.Tm[2](1, 4) = 0;
  out.Tm[2](2, 4) = 0;
  out.Tm[2](3, 4) = Tm2_3_4;
  out.Tm[2](4, 4) = Tm2_4_4;
  out.Tm[2](5, 4) = Tm2_5_4;
  out.Tm[2](0, 5) = 0;
  out.Tm[2](1, 5) = 0;
  out.Tm[2](2, 5) = 0;
  out.Tm[2](3, 5) = Tm2_3_5;
  out.Tm[2](4, 5) = Tm2_4_5;
  out.Tm[2](5, 5) = Tm2_5_5;
  out.Tm[2](0, 6) = Tm2_0_6;
  out.Tm[2](1, 6) = Tm2_1_6;
  out.Tm[2](2, 6) = Tm2_2_6;
  out.Tm[2](3, 6) = Tm2_3_6;
  out.Tm[2](4, 6) = Tm2_4_6;
  out.Tm[2](5, 6) = Tm2_5_6;
  out.Tm[2](0, 7) = Tm2_0_7;
  out.Tm[2](1, 7) = Tm2_1_7;
  out.Tm[2](2, 7) = Tm2_2_7;
  out.Tm[2](3, 7) = Tm2_3_7;
  out.Tm[2](4, 7) = Tm2_4_7;
  out.Tm[2](5, 7) = Tm2_5_7;
  out.Tm[2](0, 8) = Tm2_0_8;
  out.Tm[2](1, 8) = Tm2_1_8;
  out.Tm[2](2, 8) = Tm2_2_8;
  out.Tm[2](3, 8) = Tm2_3_8;
  out.Tm[2](4, 8) = Tm2_4_8;
  out.Tm[2](5, 8) = Tm2_5_8;
  out.Tm[2](0, 9) = Tm2_0_9;
  out.Tm[2](1, 9) = Tm2_1_9;
  out.Tm[2](2, 9) = Tm2_2_9;
  out.Tm[2](3, 9) = Tm2_3_9;
  out.Tm[2](4, 9) = Tm2_4_9;
  out.Tm[2](5, 9) = Tm2_5_9;
  out.Tm[2](0, 10) = Tm2_0_10;
  out.Tm[2](1, 10) = Tm2_1_10;
  out.Tm[2](2, 10) = Tm2_2_10;
  out.Tm[2](3, 10) = Tm2_3_10;
  out.Tm[2](4, 10) = Tm2_4_10;
  out.Tm[2](5, 10) = Tm2_5_10;
  out.Tm[2](0, 11) = Tm2_0_11;
  out.Tm[2](1, 11) = Tm2_1_11;
  out.Tm[2](2, 11) = Tm2_2_11;
  out.Tm[2](3, 11) = Tm2_3_11;
  out.Tm[2](4, 11) = Tm2_4_11;
  out.Tm[2](5, 11) = Tm2_5_11;
  out.Tm[2](0, 12) = Tm2_0_12;
  out.Tm[2](1, 12) = Tm2_1_12;
  out.Tm[2](2, 12) = Tm2_2_12;
  out.Tm[2](3, 12) = Tm2_3_12;
  out.Tm[2](4, 12) = Tm2_4_12;
  out.Tm[2](5, 12) = Tm2_5_12;
  out.Tm[2](0, 13) = Tm2_0_13;
  out.Tm[2](1, 13) = Tm2_1_13;
  out.Tm[2](2, 13) = Tm2_2_13;
  out.Tm[2](3, 13) = Tm2_3_13;
  out.Tm[2](4, 13) = Tm2_4_13;
  out.Tm[2](5, 13) = Tm2_5_13;
  out.Tm[2](0, 14) = Tm2_0_14;
  out.Tm[2](1, 14) = Tm2_1_14;
  out.Tm[2](2, 14) = Tm2_2_14;
  out.Tm[2](3, 14) = Tm2_3_14;
  out.Tm[2](4, 14) = Tm2_4_14;
  out.Tm[2](5, 14) = Tm2_5_14;
  out.Tm[2](0, 15) = Tm2_0_15;
  out.Tm[2](1, 15) = Tm2_1_15;
  out.Tm[2](2, 15) = Tm2_2_15;
  out.Tm[2](3, 15) = Tm2_3_15;
  out.Tm[2](4, 15) = Tm2_4_15;
  out.Tm[2](5, 15) = Tm2_5_15;
  out.Tm[2](0, 16) = Tm2_0_16;
  out.Tm[2](1, 16) = Tm2_1_16;
  out.Tm[2](2, 16) = Tm2_2_16;
  out.Tm[2](3, 16) = Tm2_3_16;
  out.Tm[2](4, 16) = Tm2_4_16;
  out.Tm[2](5, 16) = Tm2_5_16;
  out.Tm[2](0, 17) = Tm2_0_17;
  out.Tm[2](1, 17) = Tm2_1_17;
  out.Tm[2](2, 17) = Tm2_2_17;
  out.Tm[2](3, 17) = Tm2_3_17;
  out.Tm[2](4, 17) = Tm2_4_17;
  out.Tm[2](5, 17) = Tm2_5_17;
}

// Body 4 (tip): 427 operations.
template <class T>
void body3([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  [[maybe_unused]] const ProfileSample& ps_tr1_0 = samples.ps_tr1_0;
  const T jphi4_0_0 = mb_.bodies[3].joint_shape.phi(0, 0);
  const T jphi4_0_1 = mb_.bodies[3].joint_shape.phi(0, 1);
  const T jphi4_1_4 = mb_.bodies[3].joint_shape.phi(1, 4);
  const T jphi4_1_5 = mb_.bodies[3].joint_shape.phi(1, 5);
  const T jphi4_1_6 = mb_.bodies[3].joint_shape.phi(1, 6);
  const T jphi4_2_7 = mb_.bodies[3].joint_shape.phi(2, 7);
  const T jphi4_2_8 = mb_.bodies[3].joint_shape.phi(2, 8);
  const T jphi4_2_9 = mb_.bodies[3].joint_shape.phi(2, 9);
  const T jphi4_2_10 = mb_.bodies[3].joint_shape.phi(2, 10);
  const T jpsi4_0_2 = mb_.bodies[3].joint_shape.psi(0, 2);
  const T jpsi4_0_3 = mb_.bodies[3].joint_shape.psi(0, 3);
  const T jpsi4_1_7 = mb_.bodies[3].joint_shape.psi(1, 7);
  const T jpsi4_1_8 = mb_.bodies[3].joint_shape.psi(1, 8);
  const T jpsi4_1_9 = mb_.bodies[3].joint_shape.psi(1, 9);
  const T jpsi4_1_10 = mb_.bodies[3].joint_shape.psi(1, 10);
  const T jpsi4_2_4 = mb_.bodies[3].joint_shape.psi(2, 4);
  const T jpsi4_2_5 = mb_.bodies[3].joint_shape.psi(2, 5);
  const T jpsi4_2_6 = mb_.bodies[3].joint_shape.psi(2, 6);
  const T q_20 = q[20];
  const T q_21 = q[21];
  const T q_22 = q[22];
  const T q_23 = q[23];
  const T q_24 = q[24];
  const T q_25 = q[25];
  const T q_26 = q[26];
  const T q_27 = q[27];
  const T q_28 = q[28];
  const T q_29 = q[29];
  const T q_30 = q[30];
  const T u_21 = out.u[21];
  const T u_22 = out.u[22];
  const T u_23 = out.u[23];
  const T u_24 = out.u[24];
  const T u_25 = out.u[25];
  const T u_26 = out.u[26];
  const T u_27 = out.u[27];
  const T u_28 = out.u[28];
  const T u_29 = out.u[29];
  const T u_30 = out.u[30];
  const T u_31 = out.u[31];
  const T R2_00 = kin.R_WB[2](0, 0);
  const T R2_01 = kin.R_WB[2](0, 1);
  const T R2_02 = kin.R_WB[2](0, 2);
  const T R2_10 = kin.R_WB[2](1, 0);
  const T R2_11 = kin.R_WB[2](1, 1);
  const T R2_12 = kin.R_WB[2](1, 2);
  const T R2_20 = kin.R_WB[2](2, 0);
  const T R2_21 = kin.R_WB[2](2, 1);
  const T R2_22 = kin.R_WB[2](2, 2);
  const T a2_0 = kin.a_bias[2][0];
  const T a2_1 = kin.a_bias[2][1];
  const T al2_0 = kin.alpha_bias[2][0];
  const T al2_1 = kin.alpha_bias[2][1];
  const T al2_2 = kin.alpha_bias[2][2];
  const T p2_0 = kin.p_WBo[2][0];
  const T p2_1 = kin.p_WBo[2][1];
  const T p2_2 = kin.p_WBo[2][2];
  const T v2_0 = kin.v_WBo[2][0];
  const T v2_1 = kin.v_WBo[2][1];
  const T v2_2 = kin.v_WBo[2][2];
  const T w2_0 = kin.w_WB[2][0];
  const T w2_1 = kin.w_WB[2][1];
  const T w2_2 = kin.w_WB[2][2];
  const T tb3_0 = jpsi4_2_4*q_24 + jpsi4_2_5*q_25 + jpsi4_2_6*q_26;
  const T tb3_1 = cos(tb3_0);
  const T tb3_2 = jpsi4_1_10*q_30 + jpsi4_1_7*q_27 + jpsi4_1_8*q_28 + jpsi4_1_9*q_29;
  const T tb3_3 = cos(tb3_2);
  const T tb3_4 = tb3_1*tb3_3;
  const T tb3_5 = jpsi4_0_2*q_22 + jpsi4_0_3*q_23;
  const T tb3_6 = cos(tb3_5);
  const T tb3_7 = sin(tb3_0);
  const T tb3_8 = tb3_6*tb3_7;
  const T tb3_9 = sin(tb3_2);
  const T tb3_10 = sin(tb3_5);
  const T tb3_11 = tb3_1*tb3_10;
  const T tb3_12 = tb3_11*tb3_9 + tb3_8;
  const T tb3_13 = tb3_10*tb3_7;
  const T tb3_14 = -tb3_1*tb3_6*tb3_9 + tb3_13;
  const T tb3_15 = tb3_3*tb3_7;
  const T tb3_16 = tb3_11 + tb3_8*tb3_9;
  const T tb3_17 = tb3_1*tb3_6 - tb3_13*tb3_9;
  const T tb3_18 = tb3_3*tb3_6;
  const T tb3_19 = tb3_10*tb3_3;
  const T tb3_20 = jphi4_0_0*q_20 + jphi4_0_1*q_21 + 1.5;
  const T tb3_21 = jphi4_1_4*q_24 + jphi4_1_5*q_25 + jphi4_1_6*q_26;
  const T tb3_22 = jphi4_2_10*q_30 + jphi4_2_7*q_27 + jphi4_2_8*q_28 + jphi4_2_9*q_29;
  const T tb3_23 = R2_00*tb3_20 + R2_01*tb3_21 + R2_02*tb3_22;
  const T tb3_24 = R2_10*tb3_20 + R2_11*tb3_21 + R2_12*tb3_22;
  const T tb3_25 = R2_20*tb3_20 + R2_21*tb3_21 + R2_22*tb3_22;
  const T tb3_26 = jpsi4_2_4*u_25 + jpsi4_2_5*u_26 + jpsi4_2_6*u_27;
  const T tb3_27 = jpsi4_0_2*u_23 + jpsi4_0_3*u_24;
  const T tb3_28 = tb3_26*tb3_9 + tb3_27;
  const T tb3_29 = jpsi4_1_10*u_31 + jpsi4_1_7*u_28 + jpsi4_1_8*u_29 + jpsi4_1_9*u_30;
  const T tb3_30 = tb3_10*tb3_29;
  const T tb3_31 = tb3_18*tb3_26 + tb3_30;
  const T tb3_32 = -tb3_19*tb3_26 + tb3_29*tb3_6;
  const T tb3_33 = R2_00*tb3_28 + R2_01*tb3_32 + R2_02*tb3_31;
  const T tb3_34 = R2_10*tb3_28 + R2_11*tb3_32 + R2_12*tb3_31;
  const T tb3_35 = R2_20*tb3_28 + R2_21*tb3_32 + R2_22*tb3_31;
  const T tb3_36 = -tb3_24*w2_2 + tb3_25*w2_1;
  const T tb3_37 = jphi4_0_0*u_21 + jphi4_0_1*u_22;
  const T tb3_38 = jphi4_1_4*u_25 + jphi4_1_5*u_26 + jphi4_1_6*u_27;
  const T tb3_39 = jphi4_2_10*u_31 + jphi4_2_7*u_28 + jphi4_2_8*u_29 + jphi4_2_9*u_30;
  const T tb3_40 = R2_00*tb3_37 + R2_01*tb3_38 + R2_02*tb3_39;
  const T tb3_41 = tb3_25*w2_0;
  const T tb3_42 = R2_10*tb3_37 + R2_11*tb3_38 + R2_12*tb3_39;
  const T tb3_43 = -tb3_23*w2_1 + tb3_24*w2_0;
  const T tb3_44 = R2_20*tb3_37 + R2_21*tb3_38 + R2_22*tb3_39;
  const T tb3_45 = (tb3_10)*(tb3_10);
  const T tb3_46 = tb3_29*tb3_3;
  const T tb3_47 = (tb3_6)*(tb3_6);
  const T tb3_48 = tb3_26*(tb3_45*tb3_46 + tb3_46*tb3_47);
  const T tb3_49 = tb3_26*(tb3_10*tb3_29*tb3_9 - tb3_18*tb3_27) - tb3_27*tb3_30;
  const T tb3_50 = tb3_29*tb3_6;
  const T tb3_51 = tb3_26*(-tb3_19*tb3_27 - tb3_50*tb3_9) + tb3_27*tb3_50;
  const T tb3_52 = 2.0*tb3_44;
  const T tb3_53 = 2.0*w2_2;
  const T tb3_54 = tb3_23*w2_2 - tb3_41;
  const T tb3_55 = tb3_4*tb3_9;
  const T tb3_56 = tb3_14*tb3_18;
  const T tb3_57 = tb3_12*tb3_19;
  const T tb3_58 = tb3_12*tb3_6;
  const T tb3_59 = tb3_10*tb3_14;
  const T tb3_60 = tb3_15*tb3_9;
  const T tb3_61 = tb3_17*tb3_19;
  const T tb3_62 = tb3_10*tb3_16;
  const T tb3_63 = tb3_17*tb3_6;
  const T tb3_64 = (tb3_9)*(tb3_9);
  const T tb3_65 = (tb3_3)*(tb3_3);
  const T tb3_66 = jpsi4_2_4*tb3_65;
  const T tb3_67 = jpsi4_2_5*tb3_65;
  const T tb3_68 = jpsi4_2_6*tb3_65;
  const T R3_00 = R2_00*tb3_4 + R2_01*tb3_12 + R2_02*tb3_14;
  const T R3_01 = -R2_00*tb3_15 + R2_01*tb3_17 + R2_02*tb3_16;
  const T R3_02 = R2_00*tb3_9 - R2_01*tb3_19 + R2_02*tb3_18;
  const T R3_10 = R2_10*tb3_4 + R2_11*tb3_12 + R2_12*tb3_14;
  const T R3_11 = -R2_10*tb3_15 + R2_11*tb3_17 + R2_12*tb3_16;
  const T R3_12 = R2_10*tb3_9 - R2_11*tb3_19 + R2_12*tb3_18;
  const T R3_20 = R2_20*tb3_4 + R2_21*tb3_12 + R2_22*tb3_14;
  const T R3_21 = -R2_20*tb3_15 + R2_21*tb3_17 + R2_22*tb3_16;
  const T R3_22 = R2_20*tb3_9 - R2_21*tb3_19 + R2_22*tb3_18;
  const T p3_0 = p2_0 + tb3_23;
  const T p3_1 = p2_1 + tb3_24;
  const T p3_2 = p2_2 + tb3_25;
  const T w3_0 = tb3_33 + w2_0;
  const T w3_1 = tb3_34 + w2_1;
  const T w3_2 = tb3_35 + w2_2;
  const T v3_0 = tb3_36 + tb3_40 + v2_0;
  const T v3_1 = tb3_23*w2_2 - tb3_41 + tb3_42 + v2_1;
  const T v3_2 = tb3_43 + tb3_44 + v2_2;
  const T al3_0 = R2_00*tb3_48 + R2_01*tb3_49 + R2_02*tb3_51 + al2_0 - tb3_34*w2_2 + tb3_35*w2_1;
  const T al3_1 = R2_10*tb3_48 + R2_11*tb3_49 + R2_12*tb3_51 + al2_1 + tb3_33*w2_2 - tb3_35*w2_0;
  const T al3_2 = R2_20*tb3_48 + R2_21*tb3_49 + R2_22*tb3_51 + al2_2 - tb3_33*w2_1 + tb3_34*w2_0;
  const T a3_0 = a2_0 + al2_1*tb3_25 - al2_2*tb3_24 - tb3_42*tb3_53 + tb3_43*w2_1 + tb3_52*w2_1 - tb3_54*w2_2;
  const T a3_1 = a2_1 - al2_0*tb3_25 + al2_2*tb3_23 + tb3_36*w2_2 + tb3_40*tb3_53 - tb3_43*w2_0 - tb3_52*w2_0;
  const T a3_2 = al2_0*tb3_24 - al2_1*tb3_23 - tb3_36*w2_1 - 2.0*tb3_40*w2_1 + 2.0*tb3_42*w2_0 + tb3_54*w2_0;
  const T RBP3_0_0 = tb3_4;
  const T RBP3_0_1 = tb3_12;
  const T RBP3_0_2 = tb3_14;
  const T RBP3_1_0 = -tb3_15;
  const T RBP3_1_1 = tb3_17;
  const T RBP3_1_2 = tb3_16;
  const T RBP3_2_0 = tb3_9;
  const T RBP3_2_1 = -tb3_19;
  const T RBP3_2_2 = tb3_18;
  const T rP3_0_0 = tb3_20;
  const T rP3_1_0 = tb3_21;
  const T rP3_2_0 = tb3_22;
  const T Tm3_0_0 = jphi4_0_0*tb3_4;
  const T Tm3_0_1 = jphi4_0_1*tb3_4;
  const T Tm3_0_4 = jphi4_1_4*tb3_12;
  const T Tm3_0_5 = jphi4_1_5*tb3_12;
  const T Tm3_0_6 = jphi4_1_6*tb3_12;
  const T Tm3_0_7 = jphi4_2_7*tb3_14;
  const T Tm3_0_8 = jphi4_2_8*tb3_14;
  const T Tm3_0_9 = jphi4_2_9*tb3_14;
  const T Tm3_0_10 = jphi4_2_10*tb3_14;
  const T Tm3_1_0 = -jphi4_0_0*tb3_15;
  const T Tm3_1_1 = -jphi4_0_1*tb3_15;
  const T Tm3_1_4 = jphi4_1_4*tb3_17;
  const T Tm3_1_5 = jphi4_1_5*tb3_17;
  const T Tm3_1_6 = jphi4_1_6*tb3_17;
  const T Tm3_1_7 = jphi4_2_7*tb3_16;
  const T Tm3_1_8 = jphi4_2_8*tb3_16;
  const T Tm3_1_9 = jphi4_2_9*tb3_16;
  const T Tm3_1_10 = jphi4_2_10*tb3_16;
  const T Tm3_2_0 = jphi4_0_0*tb3_9;
  const T Tm3_2_1 = jphi4_0_1*tb3_9;
  const T Tm3_2_4 = -jphi4_1_4*tb3_19;
  const T Tm3_2_5 = -jphi4_1_5*tb3_19;
  const T Tm3_2_6 = -jphi4_1_6*tb3_19;
  const T Tm3_2_7 = jphi4_2_7*tb3_18;
  const T Tm3_2_8 = jphi4_2_8*tb3_18;
  const T Tm3_2_9 = jphi4_2_9*tb3_18;
  const T Tm3_2_10 = jphi4_2_10*tb3_18;
  const T Tm3_3_2 = jpsi4_0_2*tb3_4;
  const T Tm3_3_3 = jpsi4_0_3*tb3_4;
  const T Tm3_3_4 = jpsi4_2_4*tb3_55 + jpsi4_2_4*tb3_56 - jpsi4_2_4*tb3_57;
  const T Tm3_3_5 = jpsi4_2_5*tb3_55 + jpsi4_2_5*tb3_56 - jpsi4_2_5*tb3_57;
  const T Tm3_3_6 = jpsi4_2_6*tb3_55 + jpsi4_2_6*tb3_56 - jpsi4_2_6*tb3_57;
  const T Tm3_3_7 = jpsi4_1_7*tb3_58 + jpsi4_1_7*tb3_59;
  const T Tm3_3_8 = jpsi4_1_8*tb3_58 + jpsi4_1_8*tb3_59;
  const T Tm3_3_9 = jpsi4_1_9*tb3_58 + jpsi4_1_9*tb3_59;
  const T Tm3_3_10 = jpsi4_1_10*tb3_58 + jpsi4_1_10*tb3_59;
  const T Tm3_4_2 = -jpsi4_0_2*tb3_15;
  const T Tm3_4_3 = -jpsi4_0_3*tb3_15;
  const T Tm3_4_4 = jpsi4_2_4*tb3_16*tb3_3*tb3_6 - jpsi4_2_4*tb3_60 - jpsi4_2_4*tb3_61;
  const T Tm3_4_5 = jpsi4_2_5*tb3_16*tb3_3*tb3_6 - jpsi4_2_5*tb3_60 - jpsi4_2_5*tb3_61;
  const T Tm3_4_6 = jpsi4_2_6*tb3_16*tb3_3*tb3_6 - jpsi4_2_6*tb3_60 - jpsi4_2_6*tb3_61;
  const T Tm3_4_7 = jpsi4_1_7*tb3_62 + jpsi4_1_7*tb3_63;
  const T Tm3_4_8 = jpsi4_1_8*tb3_62 + jpsi4_1_8*tb3_63;
  const T Tm3_4_9 = jpsi4_1_9*tb3_62 + jpsi4_1_9*tb3_63;
  const T Tm3_4_10 = jpsi4_1_10*tb3_62 + jpsi4_1_10*tb3_63;
  const T Tm3_5_2 = jpsi4_0_2*tb3_9;
  const T Tm3_5_3 = jpsi4_0_3*tb3_9;
  const T Tm3_5_4 = jpsi4_2_4*tb3_64 + tb3_45*tb3_66 + tb3_47*tb3_66;
  const T Tm3_5_5 = jpsi4_2_5*tb3_64 + tb3_45*tb3_67 + tb3_47*tb3_67;
  const T Tm3_5_6 = jpsi4_2_6*tb3_64 + tb3_45*tb3_68 + tb3_47*tb3_68;
  out.R_WB[3](0, 0) = R3_00;
  out.R_WB[3](0, 1) = R3_01;
  out.R_WB[3](0, 2) = R3_02;
  out.R_WB[3](1, 0) = R3_10;
  out.R_WB[3](1, 1) = R3_11;
  out.R_WB[3](1, 2) = R3_12;
  out.R_WB[3](2, 0) = R3_20;
  out.R_WB[3](2, 1) = R3_21;
  out.R_WB[3](2, 2) = R3_22;
  out.p_WBo[3][0] = p3_0;
  out.p_WBo[3][1] = p3_1;
  out.p_WBo[3][2] = p3_2;
  out.w_WB[3][0] = w3_0;
  out.w_WB[3][1] = w3_1;
  out.w_WB[3][2] = w3_2;
  out.v_WBo[3][0] = v3_0;
  out.v_WBo[3][1] = v3_1;
  out.v_WBo[3][2] = v3_2;
  out.a_bias[3][0] = a3_0;
  out.a_bias[3][1] = a3_1;
  out.a_bias[3][2] = a3_2;
  out.alpha_bias[3][0] = al3_0;
  out.alpha_bias[3][1] = al3_1;
  out.alpha_bias[3][2] = al3_2;
  out.R_BP[3](0, 0) = RBP3_0_0;
  out.R_BP[3](0, 1) = RBP3_0_1;
  out.R_BP[3](0, 2) = RBP3_0_2;
  out.R_BP[3](1, 0) = RBP3_1_0;
  out.R_BP[3](1, 1) = RBP3_1_1;
  out.R_BP[3](1, 2) = RBP3_1_2;
  out.R_BP[3](2, 0) = RBP3_2_0;
  out.R_BP[3](2, 1) = RBP3_2_1;
  out.R_BP[3](2, 2) = RBP3_2_2;
  out.p_PoBo_P[3][0] = rP3_0_0;
  out.p_PoBo_P[3][1] = rP3_1_0;
  out.p_PoBo_P[3][2] = rP3_2_0;
  out.Tm[3](0, 0) = Tm3_0_0;
  out.Tm[3](1, 0) = Tm3_1_0;
  out.Tm[3](2, 0) = Tm3_2_0;
  out.Tm[3](3, 0) = 0;
  out.Tm[3](4, 0) = 0;
  out.Tm[3](5, 0) = 0;
  out.Tm[3](0, 1) = Tm3_0_1;
  out.Tm[3](1, 1) = Tm3_1_1;
  out.Tm[3](2, 1) = Tm3_2_1;
  out.Tm[3](3, 1) = 0;
  out.Tm[3](4, 1) = 0;
  out.Tm[3](5, 1) = 0;
  out.Tm[3](0, 2) = 0;
  out.Tm[3](1, 2) = 0;
  out.Tm[3](2, 2) = 0;
  out.Tm[3](3, 2) = Tm3_3_2;
  out.Tm[3](4, 2) = Tm3_4_2;
  out.Tm[3](5, 2) = Tm3_5_2;
  out.Tm[3](0, 3) = 0;
  out.Tm[3](1, 3) = 0;
  out.Tm[3](2, 3) = 0;
  out.Tm[3](3, 3) = Tm3_3_3;
  out.Tm[3](4, 3) = Tm3_4_3;
  out.Tm[3](5, 3) = Tm3_5_3;
  out.Tm[3](0, 4) = Tm3_0_4;
  out.Tm[3](1, 4) = Tm3_1_4;
  out.Tm[3](2, 4) = Tm3_2_4;
  out.Tm[3](3, 4) = Tm3_3_4;
  out.Tm[3](4, 4) = Tm3_4_4;
  out.Tm[3](5, 4) = Tm3_5_4;
  out.Tm[3](0, 5) = Tm3_0_5;
  out.Tm[3](1, 5) = Tm3_1_5;
  out.Tm[3](2, 5) = Tm3_2_5;
  out.Tm[3](3, 5) = Tm3_3_5;
  out.Tm[3](4, 5) = Tm3_4_5;
  out.Tm[3](5, 5) = Tm3_5_5;
  out.Tm[3](0, 6) = Tm3_0_6;
  out.Tm[3](1, 6) = Tm3_1_6;
  out.Tm[3](2, 6) = Tm3_2_6;
  out.Tm[3](3, 6) = Tm3_3_6;
  out.Tm[3](4, 6) = Tm3_4_6;
  out.Tm[3](5, 6) = Tm3_5_6;
  out.Tm[3](0, 7) = Tm3_0_7;
  out.Tm[3](1, 7) = Tm3_1_7;
  out.Tm[3](2, 7) = Tm3_2_7;
  out.Tm[3](3, 7) = Tm3_3_7;
  out.Tm[3](4, 7) = Tm3_4_7;
  out.Tm[3](5, 7) = 0;
  out.Tm[3](0, 8) = Tm3_0_8;
  out.Tm[3](1, 8) = Tm3_1_8;
  out.Tm[3](2, 8) = Tm3_2_8;
  out.Tm[3](3, 8) = Tm3_3_8;
  out.Tm[3](4, 8) = Tm3_4_8;
  out.Tm[3](5, 8) = 0;
  out.Tm[3](0, 9) = Tm3_0_9;
  out.Tm[3](1, 9) = Tm3_1_9;
  out.Tm[3](2, 9) = Tm3_2_9;
  out.Tm[3](3, 9) = Tm3_3_9;
  out.Tm[3](4, 9) = Tm3_4_9;
  out.Tm[3](5, 9) = 0;
  out.Tm[3](0, 10) = Tm3_0_10;
  out.Tm[3](1, 10) = Tm3_1_10;
  out.Tm[3](2, 10) = Tm3_2_10;
  out.Tm[3](3, 10) = Tm3_3_10;
  out.Tm[3](4, 10) = Tm3_4_10;
  out.Tm[3](5, 10) = 0;
}

}  // namespace kinematics_steps

template <class T>
void GeneratedModel::kinematics(double t, const T* q, const T* y, KinematicsT<T>& out) const {
  const kinematics_steps::Samples samples{kanegen::evaluate(*mb_.bodies[0].translations[0].profile, t)};
  const ProfileSample& ps_tr1_0 = samples.ps_tr1_0;
  out.ud_p[0] = ps_tr1_0.qdd;
  out.u[0] = y[0];
  out.u[1] = y[1];
  out.u[2] = ps_tr1_0.qd;
  out.u[3] = y[2];
  out.u[4] = y[3];
  out.u[5] = y[4];
  out.u[6] = y[5];
  out.u[7] = y[6];
  out.u[8] = y[7];
  out.u[9] = y[8];
  out.u[10] = y[9];
  out.u[11] = y[10];
  out.u[12] = y[11];
  out.u[13] = y[12];
  out.u[14] = y[13];
  out.u[15] = y[14];
  out.u[16] = y[15];
  out.u[17] = y[16];
  out.u[18] = y[17];
  out.u[19] = y[18];
  out.u[20] = y[19];
  out.u[21] = y[20];
  out.u[22] = y[21];
  out.u[23] = y[22];
  out.u[24] = y[23];
  out.u[25] = y[24];
  out.u[26] = y[25];
  out.u[27] = y[26];
  out.u[28] = y[27];
  out.u[29] = y[28];
  out.u[30] = y[29];
  out.u[31] = y[30];
  kinematics_steps::body0<T>(mb_, q, samples, out);
  kinematics_steps::body1<T>(mb_, q, samples, out);
  kinematics_steps::body2<T>(mb_, q, samples, out);
  kinematics_steps::body3<T>(mb_, q, samples, out);
}

template void GeneratedModel::kinematics<double>(double, const double*, const double*, KinematicsT<double>&) const;
template void GeneratedModel::kinematics<Dual>(double, const Dual*, const Dual*, KinematicsT<Dual>&) const;

}  // namespace kanegen::generated::attachment_tree
