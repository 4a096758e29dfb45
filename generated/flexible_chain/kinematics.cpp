// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: flexible_chain
// Model content hash (SHA-256): fad2bca04aef11c59be22fd7071315d541f41033422f32b991825893989ff168
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 1508 (before CSE 16163), dynamics 17106
#include "flexible_chain/kinematics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "kanegen/engine/zero_pattern.hpp"

namespace kanegen::generated::flexible_chain {

GeneratedModel::GeneratedModel(const MultibodyModel& mb) : mb_(mb) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("generated code for model 'flexible_chain': ") + what + " differs");
  };
  require(static_cast<int>(mb.bodies.size()) == 5, "number of bodies");
  require(static_cast<int>(mb.loads.size()) == 0, "number of applied loads");
  require(mb.gravity == Vec3(0.0, 0.0, -9.81), "gravity");
  require(mb.nq == 35, "nq");
  require(mb.nu == 35, "nu");
  require(mb.ny == 35, "ny");
  require(mb.np == 0, "np");
  require(mb.bodies[0].invariants && invariant_pattern_within(*mb.bodies[0].invariants,
          "100100000010010001001100000000100000000000000000000100000000100000000000100000000100100000000000"
          "000000000100000000100000000000100000000100000000000000000000000000000000000000000000000000000000"
          "010000000000000000000010000000010000000000010000000010010000000000000000000010000000010000000000"
          "010000000010001000000000000000000001000000001000000000001000000001001000000000000000000001000000"
          "001000000000001000000001100010001000100001001010010000000001001010010000000001001010010000000000"
          "000000000001000000000100100001000000000100100010000100100000000010000100100000000100000010000001"
          "000000100000010000001000000001001010010000000000000000000001000000000100100001000000000100100010"
          "000100100000000010000100100000000000000000000001010010100000010100000001000100001000100000000000"
          "000000000000000010010001001000010000000100100000010000000100100000001100100000000000001100100000"
          "000"),
          "body 1 (beam1): inertia invariants non-zero where the generated code leaves them out");
  require(mb.bodies[1].invariants && invariant_pattern_within(*mb.bodies[1].invariants,
          "100100000010010001001100000000100000000000000000000100000000100000000000100000000100100000000000"
          "000000000100000000100000000000100000000100000000000000000000000000000000000000000000000000000000"
          "010000000000000000000010000000010000000000010000000010010000000000000000000010000000010000000000"
          "010000000010001000000000000000000001000000001000000000001000000001001000000000000000000001000000"
          "001000000000001000000001100010001000100001001010010000000001001010010000000001001010010000000000"
          "000000000001000000000100100001000000000100100010000100100000000010000100100000000100000010000001"
          "000000100000010000001000000001001010010000000000000000000001000000000100100001000000000100100010"
          "000100100000000010000100100000000000000000000001010010100000010100000001000100001000100000000000"
          "000000000000000010010001001000010000000100100000010000000100100000001100100000000000001100100000"
          "000"),
          "body 2 (beam2): inertia invariants non-zero where the generated code leaves them out");
  require(mb.bodies[2].invariants && invariant_pattern_within(*mb.bodies[2].invariants,
          "100100000010010001001100000000100000000000000000000100000000100000000000100000000100100000000000"
          "000000000100000000100000000000100000000100000000000000000000000000000000000000000000000000000000"
          "010000000000000000000010000000010000000000010000000010010000000000000000000010000000010000000000"
          "010000000010001000000000000000000001000000001000000000001000000001001000000000000000000001000000"
          "001000000000001000000001100010001000100001001010010000000001001010010000000001001010010000000000"
          "000000000001000000000100100001000000000100100010000100100000000010000100100000000100000010000001"
          "000000100000010000001000000001001010010000000000000000000001000000000100100001000000000100100010"
          "000100100000000010000100100000000000000000000001010010100000010100000001000100001000100000000000"
          "000000000000000010010001001000010000000100100000010000000100100000001100100000000000001100100000"
          "000"),
          "body 3 (beam3): inertia invariants non-zero where the generated code leaves them out");
  require(mb.bodies[3].invariants && invariant_pattern_within(*mb.bodies[3].invariants,
          "100100000010010001001100000000100000000000000000000100000000100000000000100000000100100000000000"
          "000000000100000000100000000000100000000100000000000000000000000000000000000000000000000000000000"
          "010000000000000000000010000000010000000000010000000010010000000000000000000010000000010000000000"
          "010000000010001000000000000000000001000000001000000000001000000001001000000000000000000001000000"
          "001000000000001000000001100010001000100001001010010000000001001010010000000001001010010000000000"
          "000000000001000000000100100001000000000100100010000100100000000010000100100000000100000010000001"
          "000000100000010000001000000001001010010000000000000000000001000000000100100001000000000100100010"
          "000100100000000010000100100000000000000000000001010010100000010100000001000100001000100000000000"
          "000000000000000010010001001000010000000100100000010000000100100000001100100000000000001100100000"
          "000"),
          "body 4 (beam4): inertia invariants non-zero where the generated code leaves them out");
  require(mb.bodies[4].invariants && invariant_pattern_within(*mb.bodies[4].invariants,
          "100100000010010001001100000000100000000000000000000100000000100000000000100000000100100000000000"
          "000000000100000000100000000000100000000100000000000000000000000000000000000000000000000000000000"
          "010000000000000000000010000000010000000000010000000010010000000000000000000010000000010000000000"
          "010000000010001000000000000000000001000000001000000000001000000001001000000000000000000001000000"
          "001000000000001000000001100010001000100001001010010000000001001010010000000001001010010000000000"
          "000000000001000000000100100001000000000100100010000100100000000010000100100000000100000010000001"
          "000000100000010000001000000001001010010000000000000000000001000000000100100001000000000100100010"
          "000100100000000010000100100000000000000000000001010010100000010100000001000100001000100000000000"
          "000000000000000010010001001000010000000100100000010000000100100000001100100000000000001100100000"
          "000"),
          "body 5 (beam5): inertia invariants non-zero where the generated code leaves them out");
  require(second_moments_symmetric(*mb.bodies[0].invariants),
          "body 1 (beam1): inertia invariants X2_sr not exactly X2_rs^T, which the generated code assumes");
  require(mb.bodies[0].modal && pattern_within(zero_pattern(mb.bodies[0].modal->K),
          "100000010000001000000100000010000001"),
          "body 1 (beam1): modal stiffness non-zero where the generated code leaves it out");
  require(mb.bodies[0].modal->G_axial.size() == 1, "body 1 (beam1): number of axial G matrices");
  require(pattern_within(zero_pattern(mb.bodies[0].modal->G_axial[0]),
          "000000000000001100001100000011000011"),
          "body 1 (beam1): axial G matrix 0 non-zero where the generated code leaves it out");
  require(second_moments_symmetric(*mb.bodies[1].invariants),
          "body 2 (beam2): inertia invariants X2_sr not exactly X2_rs^T, which the generated code assumes");
  require(mb.bodies[1].modal && pattern_within(zero_pattern(mb.bodies[1].modal->K),
          "100000010000001000000100000010000001"),
          "body 2 (beam2): modal stiffness non-zero where the generated code leaves it out");
  require(mb.bodies[1].modal->G_axial.size() == 1, "body 2 (beam2): number of axial G matrices");
  require(pattern_within(zero_pattern(mb.bodies[1].modal->G_axial[0]),
          "000000000000001100001100000011000011"),
          "body 2 (beam2): axial G matrix 0 non-zero where the generated code leaves it out");
  require(second_moments_symmetric(*mb.bodies[2].invariants),
          "body 3 (beam3): inertia invariants X2_sr not exactly X2_rs^T, which the generated code assumes");
  require(mb.bodies[2].modal && pattern_within(zero_pattern(mb.bodies[2].modal->K),
          "100000010000001000000100000010000001"),
          "body 3 (beam3): modal stiffness non-zero where the generated code leaves it out");
  require(mb.bodies[2].modal->G_axial.size() == 1, "body 3 (beam3): number of axial G matrices");
  require(pattern_within(zero_pattern(mb.bodies[2].modal->G_axial[0]),
          "000000000000001100001100000011000011"),
          "body 3 (beam3): axial G matrix 0 non-zero where the generated code leaves it out");
  require(second_moments_symmetric(*mb.bodies[3].invariants),
          "body 4 (beam4): inertia invariants X2_sr not exactly X2_rs^T, which the generated code assumes");
  require(mb.bodies[3].modal && pattern_within(zero_pattern(mb.bodies[3].modal->K),
          "100000010000001000000100000010000001"),
          "body 4 (beam4): modal stiffness non-zero where the generated code leaves it out");
  require(mb.bodies[3].modal->G_axial.size() == 1, "body 4 (beam4): number of axial G matrices");
  require(pattern_within(zero_pattern(mb.bodies[3].modal->G_axial[0]),
          "000000000000001100001100000011000011"),
          "body 4 (beam4): axial G matrix 0 non-zero where the generated code leaves it out");
  require(second_moments_symmetric(*mb.bodies[4].invariants),
          "body 5 (beam5): inertia invariants X2_sr not exactly X2_rs^T, which the generated code assumes");
  require(mb.bodies[4].modal && pattern_within(zero_pattern(mb.bodies[4].modal->K),
          "100000010000001000000100000010000001"),
          "body 5 (beam5): modal stiffness non-zero where the generated code leaves it out");
  require(mb.bodies[4].modal->G_axial.size() == 1, "body 5 (beam5): number of axial G matrices");
  require(pattern_within(zero_pattern(mb.bodies[4].modal->G_axial[0]),
          "000000000000001100001100000011000011"),
          "body 5 (beam5): axial G matrix 0 non-zero where the generated code leaves it out");
  require(mb.bodies[0].parent == 0 && mb.bodies[0].n_modes == 6 && mb.bodies[0].flexible == true && mb.bodies[0].quaternion == false, "body 1 (beam1): parent, modes, kind, quaternion");
  require(mb.bodies[0].joint_on_beam == false && mb.bodies[0].angles.size() == 1 && mb.bodies[0].translations.size() == 0, "body 1 (beam1): joint structure");
  require(mb.bodies[0].modal_coord == 5 && mb.bodies[0].modal_speed == 5, "body 1 (beam1): modal coordinates");
  require(mb.bodies[0].modal->membrane.size() == 2 && mb.bodies[0].modal->damping.size() == 6 && (mb.bodies[0].modal->damping.cwiseAbs().maxCoeff() > 0.0) == true, "body 1 (beam1): membrane elements, damping");
  require(mb.bodies[0].angles[0].axis == 1 && mb.bodies[0].angles[0].mode == DofMode::Free && mb.bodies[0].angles[0].coord == 0 && mb.bodies[0].angles[0].speed == 0, "body 1 (beam1): joint1.r2");
  require(mb.bodies[1].parent == 1 && mb.bodies[1].n_modes == 6 && mb.bodies[1].flexible == true && mb.bodies[1].quaternion == false, "body 2 (beam2): parent, modes, kind, quaternion");
  require(mb.bodies[1].joint_on_beam == true && mb.bodies[1].angles.size() == 1 && mb.bodies[1].translations.size() == 0, "body 2 (beam2): joint structure");
  require(mb.bodies[1].modal_coord == 11 && mb.bodies[1].modal_speed == 11, "body 2 (beam2): modal coordinates");
  require(mb.bodies[1].modal->membrane.size() == 2 && mb.bodies[1].modal->damping.size() == 6 && (mb.bodies[1].modal->damping.cwiseAbs().maxCoeff() > 0.0) == true, "body 2 (beam2): membrane elements, damping");
  require(mb.bodies[1].angles[0].axis == 1 && mb.bodies[1].angles[0].mode == DofMode::Free && mb.bodies[1].angles[0].coord == 1 && mb.bodies[1].angles[0].speed == 1, "body 2 (beam2): joint2.r2");
  require(mb.bodies[1].joint_shape.phi(0, 1) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.phi(0, 2) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.phi(0, 3) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.phi(0, 4) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.phi(0, 5) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.phi(1, 0) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.phi(1, 1) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.phi(1, 4) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.phi(1, 5) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.phi(2, 0) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.phi(2, 1) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.phi(2, 2) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.phi(2, 3) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.psi(0, 0) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.psi(0, 2) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.psi(0, 3) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.psi(0, 4) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.psi(0, 5) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.psi(1, 0) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.psi(1, 1) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.psi(1, 2) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.psi(1, 3) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.psi(2, 0) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.psi(2, 1) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.psi(2, 4) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[1].joint_shape.psi(2, 5) == 0.0, "body 2 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].parent == 2 && mb.bodies[2].n_modes == 6 && mb.bodies[2].flexible == true && mb.bodies[2].quaternion == false, "body 3 (beam3): parent, modes, kind, quaternion");
  require(mb.bodies[2].joint_on_beam == true && mb.bodies[2].angles.size() == 1 && mb.bodies[2].translations.size() == 0, "body 3 (beam3): joint structure");
  require(mb.bodies[2].modal_coord == 17 && mb.bodies[2].modal_speed == 17, "body 3 (beam3): modal coordinates");
  require(mb.bodies[2].modal->membrane.size() == 2 && mb.bodies[2].modal->damping.size() == 6 && (mb.bodies[2].modal->damping.cwiseAbs().maxCoeff() > 0.0) == true, "body 3 (beam3): membrane elements, damping");
  require(mb.bodies[2].angles[0].axis == 1 && mb.bodies[2].angles[0].mode == DofMode::Free && mb.bodies[2].angles[0].coord == 2 && mb.bodies[2].angles[0].speed == 2, "body 3 (beam3): joint3.r2");
  require(mb.bodies[2].joint_shape.phi(0, 1) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 2) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 3) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 4) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 5) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 0) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 1) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 4) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 5) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 0) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 1) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 2) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 3) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 0) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 2) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 3) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 4) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 5) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 0) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 1) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 2) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 3) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 0) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 1) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 4) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 5) == 0.0, "body 3 (beam3): zero pattern of the connection-point shape");
  require(mb.bodies[3].parent == 3 && mb.bodies[3].n_modes == 6 && mb.bodies[3].flexible == true && mb.bodies[3].quaternion == false, "body 4 (beam4): parent, modes, kind, quaternion");
  require(mb.bodies[3].joint_on_beam == true && mb.bodies[3].angles.size() == 1 && mb.bodies[3].translations.size() == 0, "body 4 (beam4): joint structure");
  require(mb.bodies[3].modal_coord == 23 && mb.bodies[3].modal_speed == 23, "body 4 (beam4): modal coordinates");
  require(mb.bodies[3].modal->membrane.size() == 2 && mb.bodies[3].modal->damping.size() == 6 && (mb.bodies[3].modal->damping.cwiseAbs().maxCoeff() > 0.0) == true, "body 4 (beam4): membrane elements, damping");
  require(mb.bodies[3].angles[0].axis == 1 && mb.bodies[3].angles[0].mode == DofMode::Free && mb.bodies[3].angles[0].coord == 3 && mb.bodies[3].angles[0].speed == 3, "body 4 (beam4): joint4.r2");
  require(mb.bodies[3].joint_shape.phi(0, 1) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(0, 2) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(0, 3) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(0, 4) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(0, 5) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(1, 0) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(1, 1) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(1, 4) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(1, 5) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(2, 0) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(2, 1) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(2, 2) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(2, 3) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 0) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 2) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 3) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 4) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 5) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(1, 0) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(1, 1) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(1, 2) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(1, 3) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(2, 0) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(2, 1) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(2, 4) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(2, 5) == 0.0, "body 4 (beam4): zero pattern of the connection-point shape");
  require(mb.bodies[4].parent == 4 && mb.bodies[4].n_modes == 6 && mb.bodies[4].flexible == true && mb.bodies[4].quaternion == false, "body 5 (beam5): parent, modes, kind, quaternion");
  require(mb.bodies[4].joint_on_beam == true && mb.bodies[4].angles.size() == 1 && mb.bodies[4].translations.size() == 0, "body 5 (beam5): joint structure");
  require(mb.bodies[4].modal_coord == 29 && mb.bodies[4].modal_speed == 29, "body 5 (beam5): modal coordinates");
  require(mb.bodies[4].modal->membrane.size() == 2 && mb.bodies[4].modal->damping.size() == 6 && (mb.bodies[4].modal->damping.cwiseAbs().maxCoeff() > 0.0) == true, "body 5 (beam5): membrane elements, damping");
  require(mb.bodies[4].angles[0].axis == 1 && mb.bodies[4].angles[0].mode == DofMode::Free && mb.bodies[4].angles[0].coord == 4 && mb.bodies[4].angles[0].speed == 4, "body 5 (beam5): joint5.r2");
  require(mb.bodies[4].joint_shape.phi(0, 1) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.phi(0, 2) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.phi(0, 3) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.phi(0, 4) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.phi(0, 5) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.phi(1, 0) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.phi(1, 1) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.phi(1, 4) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.phi(1, 5) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.phi(2, 0) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.phi(2, 1) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.phi(2, 2) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.phi(2, 3) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.psi(0, 0) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.psi(0, 2) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.psi(0, 3) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.psi(0, 4) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.psi(0, 5) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.psi(1, 0) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.psi(1, 1) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.psi(1, 2) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.psi(1, 3) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.psi(2, 0) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.psi(2, 1) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.psi(2, 4) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  require(mb.bodies[4].joint_shape.psi(2, 5) == 0.0, "body 5 (beam5): zero pattern of the connection-point shape");
  {  // body 1's G_j for membrane_products(), [row][column][mode]
    const BeamModalData& md = *mb.bodies[0].modal;
    double* pack = membrane_pack_.data() + 0;
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](2, 2);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](2, 3);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](3, 2);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](3, 3);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 4);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 5);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 4);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 5);
  }
  {  // body 2's G_j for membrane_products(), [row][column][mode]
    const BeamModalData& md = *mb.bodies[1].modal;
    double* pack = membrane_pack_.data() + 8;
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](2, 2);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](2, 3);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](3, 2);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](3, 3);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 4);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 5);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 4);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 5);
  }
  {  // body 3's G_j for membrane_products(), [row][column][mode]
    const BeamModalData& md = *mb.bodies[2].modal;
    double* pack = membrane_pack_.data() + 16;
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](2, 2);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](2, 3);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](3, 2);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](3, 3);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 4);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 5);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 4);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 5);
  }
  {  // body 4's G_j for membrane_products(), [row][column][mode]
    const BeamModalData& md = *mb.bodies[3].modal;
    double* pack = membrane_pack_.data() + 24;
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](2, 2);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](2, 3);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](3, 2);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](3, 3);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 4);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 5);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 4);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 5);
  }
  {  // body 5's G_j for membrane_products(), [row][column][mode]
    const BeamModalData& md = *mb.bodies[4].modal;
    double* pack = membrane_pack_.data() + 32;
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](2, 2);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](2, 3);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](3, 2);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](3, 3);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 4);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 5);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 4);
    for (int j = 0; j < 1; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 5);
  }
}

// Each body's kinematics is a function of its own, which reads what it needs of its ancestors'
// results where they were stored: GCC's register allocation grows faster than linearly with the
// size of a function, and a long chain as one function took a minute to compile.
namespace kinematics_steps {

// The prescribed DOFs' profiles, sampled once per call.
struct Samples {
};

// Body 1 (beam1): 3 operations.
template <class T>
void body0([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  const T q_0 = q[0];
  const T u_0 = out.u[0];
  const T tb0_0 = cos(q_0);
  const T tb0_1 = sin(q_0);
  const T R0_00 = tb0_0;
  const T R0_02 = tb0_1;
  const T R0_20 = -tb0_1;
  const T R0_22 = tb0_0;
  const T w0_1 = u_0;
  out.R_WB[0](0, 0) = R0_00;
  out.R_WB[0](0, 1) = 0;
  out.R_WB[0](0, 2) = R0_02;
  out.R_WB[0](1, 0) = 0;
  out.R_WB[0](1, 1) = 1.0;
  out.R_WB[0](1, 2) = 0;
  out.R_WB[0](2, 0) = R0_20;
  out.R_WB[0](2, 1) = 0;
  out.R_WB[0](2, 2) = R0_22;
  out.p_WBo[0][0] = 0;
  out.p_WBo[0][1] = 0;
  out.p_WBo[0][2] = 0;
  out.w_WB[0][0] = 0;
  out.w_WB[0][1] = w0_1;
  out.w_WB[0][2] = 0;
  out.v_WBo[0][0] = 0;
  out.v_WBo[0][1] = 0;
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
  out.S[0](4, 0) = 1.0;
  out.S[0](5, 0) = 0;
}

// Body 2 (beam2): 281 operations.
template <class T>
void body1([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  const T jphi2_0_0 = mb_.bodies[1].joint_shape.phi(0, 0);
  const T jphi2_1_2 = mb_.bodies[1].joint_shape.phi(1, 2);
  const T jphi2_1_3 = mb_.bodies[1].joint_shape.phi(1, 3);
  const T jphi2_2_4 = mb_.bodies[1].joint_shape.phi(2, 4);
  const T jphi2_2_5 = mb_.bodies[1].joint_shape.phi(2, 5);
  const T jpsi2_0_1 = mb_.bodies[1].joint_shape.psi(0, 1);
  const T jpsi2_1_4 = mb_.bodies[1].joint_shape.psi(1, 4);
  const T jpsi2_1_5 = mb_.bodies[1].joint_shape.psi(1, 5);
  const T jpsi2_2_2 = mb_.bodies[1].joint_shape.psi(2, 2);
  const T jpsi2_2_3 = mb_.bodies[1].joint_shape.psi(2, 3);
  const T q_1 = q[1];
  const T q_5 = q[5];
  const T q_6 = q[6];
  const T q_7 = q[7];
  const T q_8 = q[8];
  const T q_9 = q[9];
  const T q_10 = q[10];
  const T u_1 = out.u[1];
  const T u_5 = out.u[5];
  const T u_6 = out.u[6];
  const T u_7 = out.u[7];
  const T u_8 = out.u[8];
  const T u_9 = out.u[9];
  const T u_10 = out.u[10];
  const T R0_00 = kin.R_WB[0](0, 0);
  const T R0_02 = kin.R_WB[0](0, 2);
  const T R0_20 = kin.R_WB[0](2, 0);
  const T R0_22 = kin.R_WB[0](2, 2);
  const T w0_1 = kin.w_WB[0][1];
  const T tb1_0 = sin(q_1);
  const T tb1_1 = jpsi2_1_4*q_9 + jpsi2_1_5*q_10;
  const T tb1_2 = sin(tb1_1);
  const T tb1_3 = jpsi2_0_1*q_6;
  const T tb1_4 = cos(tb1_3);
  const T tb1_5 = cos(tb1_1);
  const T tb1_6 = tb1_4*tb1_5;
  const T tb1_7 = R0_00*tb1_2 + R0_02*tb1_6;
  const T tb1_8 = cos(q_1);
  const T tb1_9 = jpsi2_2_2*q_7 + jpsi2_2_3*q_8;
  const T tb1_10 = cos(tb1_9);
  const T tb1_11 = tb1_10*tb1_5;
  const T tb1_12 = sin(tb1_3);
  const T tb1_13 = sin(tb1_9);
  const T tb1_14 = tb1_12*tb1_13;
  const T tb1_15 = -tb1_10*tb1_2*tb1_4 + tb1_14;
  const T tb1_16 = R0_00*tb1_11 + R0_02*tb1_15;
  const T tb1_17 = tb1_13*tb1_5;
  const T tb1_18 = tb1_10*tb1_12;
  const T tb1_19 = tb1_13*tb1_4;
  const T tb1_20 = tb1_18 + tb1_19*tb1_2;
  const T tb1_21 = -R0_00*tb1_17 + R0_02*tb1_20;
  const T tb1_22 = tb1_12*tb1_5;
  const T tb1_23 = tb1_18*tb1_2 + tb1_19;
  const T tb1_24 = tb1_0*tb1_22 + tb1_23*tb1_8;
  const T tb1_25 = tb1_10*tb1_4 - tb1_14*tb1_2;
  const T tb1_26 = tb1_0*tb1_23 - tb1_22*tb1_8;
  const T tb1_27 = R0_20*tb1_2 + R0_22*tb1_6;
  const T tb1_28 = R0_20*tb1_11 + R0_22*tb1_15;
  const T tb1_29 = -R0_20*tb1_17 + R0_22*tb1_20;
  const T tb1_30 = jphi2_0_0*q_5 + 1.0;
  const T tb1_31 = jphi2_2_4*q_9 + jphi2_2_5*q_10;
  const T tb1_32 = R0_00*tb1_30 + R0_02*tb1_31;
  const T tb1_33 = jphi2_1_2*q_7 + jphi2_1_3*q_8;
  const T tb1_34 = R0_20*tb1_30 + R0_22*tb1_31;
  const T tb1_35 = tb1_21*u_1;
  const T tb1_36 = jpsi2_0_1*u_6;
  const T tb1_37 = jpsi2_2_2*u_7 + jpsi2_2_3*u_8;
  const T tb1_38 = tb1_2*tb1_37 + tb1_36;
  const T tb1_39 = jpsi2_1_4*u_9 + jpsi2_1_5*u_10;
  const T tb1_40 = tb1_12*tb1_39;
  const T tb1_41 = tb1_37*tb1_6 + tb1_40;
  const T tb1_42 = R0_00*tb1_38 + R0_02*tb1_41;
  const T tb1_43 = tb1_25*u_1;
  const T tb1_44 = tb1_39*tb1_4;
  const T tb1_45 = -tb1_22*tb1_37 + tb1_44 + w0_1;
  const T tb1_46 = tb1_29*u_1;
  const T tb1_47 = R0_20*tb1_38 + R0_22*tb1_41;
  const T tb1_48 = jphi2_0_0*u_5;
  const T tb1_49 = jphi2_2_4*u_9 + jphi2_2_5*u_10;
  const T tb1_50 = R0_00*tb1_48 + R0_02*tb1_49;
  const T tb1_51 = R0_20*tb1_48 + R0_22*tb1_49;
  const T tb1_52 = tb1_39*tb1_5;
  const T tb1_53 = tb1_37*((tb1_12)*(tb1_12)*tb1_52 + (tb1_4)*(tb1_4)*tb1_52);
  const T tb1_54 = tb1_36*tb1_44 + tb1_37*(-tb1_2*tb1_44 - tb1_22*tb1_36);
  const T tb1_55 = (w0_1)*(w0_1);
  const T tb1_56 = -tb1_0*tb1_2 + tb1_10*tb1_5*tb1_8;
  const T tb1_57 = -tb1_0*tb1_6 + tb1_15*tb1_8;
  const T tb1_58 = tb1_0*tb1_11 + tb1_2*tb1_8;
  const T tb1_59 = tb1_0*tb1_15 + tb1_6*tb1_8;
  const T tb1_60 = tb1_2*tb1_56;
  const T tb1_61 = tb1_22*tb1_24;
  const T tb1_62 = tb1_57*tb1_6;
  const T tb1_63 = tb1_24*tb1_4;
  const T tb1_64 = tb1_12*tb1_57;
  const T tb1_65 = tb1_17*tb1_2;
  const T tb1_66 = tb1_22*tb1_25;
  const T tb1_67 = tb1_12*tb1_20;
  const T tb1_68 = tb1_25*tb1_4;
  const T tb1_69 = tb1_2*tb1_58;
  const T tb1_70 = tb1_59*tb1_6;
  const T tb1_71 = tb1_22*tb1_26;
  const T tb1_72 = tb1_12*tb1_59;
  const T tb1_73 = tb1_26*tb1_4;
  const T R1_00 = -tb1_0*tb1_7 + tb1_16*tb1_8;
  const T R1_01 = tb1_21;
  const T R1_02 = tb1_0*tb1_16 + tb1_7*tb1_8;
  const T R1_10 = tb1_24;
  const T R1_11 = tb1_25;
  const T R1_12 = tb1_26;
  const T R1_20 = -tb1_0*tb1_27 + tb1_28*tb1_8;
  const T R1_21 = tb1_29;
  const T R1_22 = tb1_0*tb1_28 + tb1_27*tb1_8;
  const T p1_0 = tb1_32;
  const T p1_1 = tb1_33;
  const T p1_2 = tb1_34;
  const T w1_0 = tb1_35 + tb1_42;
  const T w1_1 = tb1_43 + tb1_45;
  const T w1_2 = tb1_46 + tb1_47;
  const T v1_0 = tb1_34*w0_1 + tb1_50;
  const T v1_1 = jphi2_1_2*u_7 + jphi2_1_3*u_8;
  const T v1_2 = -tb1_32*w0_1 + tb1_51;
  const T al1_0 = R0_00*tb1_53 + R0_02*tb1_54 - tb1_43*tb1_47 + tb1_45*tb1_46 + tb1_47*w0_1;
  const T al1_1 = tb1_21*tb1_47*u_1 - tb1_36*tb1_40 + tb1_37*(tb1_12*tb1_2*tb1_39 - tb1_36*tb1_6) - tb1_42*tb1_46;
  const T al1_2 = R0_20*tb1_53 + R0_22*tb1_54 - tb1_35*tb1_45 + tb1_42*tb1_43 - tb1_42*w0_1;
  const T a1_0 = -tb1_32*tb1_55 + 2.0*tb1_51*w0_1;
  const T a1_2 = -tb1_34*tb1_55 - 2.0*tb1_50*w0_1;
  const T RBP1_0_0 = tb1_56;
  const T RBP1_0_1 = tb1_24;
  const T RBP1_0_2 = tb1_57;
  const T RBP1_1_0 = -tb1_17;
  const T RBP1_1_1 = tb1_25;
  const T RBP1_1_2 = tb1_20;
  const T RBP1_2_0 = tb1_58;
  const T RBP1_2_1 = tb1_26;
  const T RBP1_2_2 = tb1_59;
  const T rP1_0_0 = tb1_30;
  const T rP1_1_0 = tb1_33;
  const T rP1_2_0 = tb1_31;
  const T Tm1_0_0 = jphi2_0_0*tb1_56;
  const T Tm1_0_2 = jphi2_1_2*tb1_24;
  const T Tm1_0_3 = jphi2_1_3*tb1_24;
  const T Tm1_0_4 = jphi2_2_4*tb1_57;
  const T Tm1_0_5 = jphi2_2_5*tb1_57;
  const T Tm1_1_0 = -jphi2_0_0*tb1_17;
  const T Tm1_1_2 = jphi2_1_2*tb1_25;
  const T Tm1_1_3 = jphi2_1_3*tb1_25;
  const T Tm1_1_4 = jphi2_2_4*tb1_20;
  const T Tm1_1_5 = jphi2_2_5*tb1_20;
  const T Tm1_2_0 = jphi2_0_0*tb1_58;
  const T Tm1_2_2 = jphi2_1_2*tb1_26;
  const T Tm1_2_3 = jphi2_1_3*tb1_26;
  const T Tm1_2_4 = jphi2_2_4*tb1_59;
  const T Tm1_2_5 = jphi2_2_5*tb1_59;
  const T Tm1_3_1 = jpsi2_0_1*tb1_56;
  const T Tm1_3_2 = jpsi2_2_2*tb1_60 - jpsi2_2_2*tb1_61 + jpsi2_2_2*tb1_62;
  const T Tm1_3_3 = jpsi2_2_3*tb1_60 - jpsi2_2_3*tb1_61 + jpsi2_2_3*tb1_62;
  const T Tm1_3_4 = jpsi2_1_4*tb1_63 + jpsi2_1_4*tb1_64;
  const T Tm1_3_5 = jpsi2_1_5*tb1_63 + jpsi2_1_5*tb1_64;
  const T Tm1_4_1 = -jpsi2_0_1*tb1_17;
  const T Tm1_4_2 = jpsi2_2_2*tb1_20*tb1_4*tb1_5 - jpsi2_2_2*tb1_65 - jpsi2_2_2*tb1_66;
  const T Tm1_4_3 = jpsi2_2_3*tb1_20*tb1_4*tb1_5 - jpsi2_2_3*tb1_65 - jpsi2_2_3*tb1_66;
  const T Tm1_4_4 = jpsi2_1_4*tb1_67 + jpsi2_1_4*tb1_68;
  const T Tm1_4_5 = jpsi2_1_5*tb1_67 + jpsi2_1_5*tb1_68;
  const T Tm1_5_1 = jpsi2_0_1*tb1_58;
  const T Tm1_5_2 = jpsi2_2_2*tb1_69 + jpsi2_2_2*tb1_70 - jpsi2_2_2*tb1_71;
  const T Tm1_5_3 = jpsi2_2_3*tb1_69 + jpsi2_2_3*tb1_70 - jpsi2_2_3*tb1_71;
  const T Tm1_5_4 = jpsi2_1_4*tb1_72 + jpsi2_1_4*tb1_73;
  const T Tm1_5_5 = jpsi2_1_5*tb1_72 + jpsi2_1_5*tb1_73;
  out.R_WB[1](0, 0) = R1_00;
  out.R_WB[1](0, 1) = R1_01;
  out.R_WB[1](0, 2) = R1_02;
  out.R_WB[1](1, 0) = R1_10;
  out.R_WB[1](1, 1) = R1_11;
  out.R_WB[1](1, 2) = R1_12;
  out.R_WB[1](2, 0) = R1_20;
  out.R_WB[1](2, 1) = R1_21;
  out.R_WB[1](2, 2) = R1_22;
  out.p_WBo[1][0] = p1_0;
  out.p_WBo[1][1] = p1_1;
  out.p_WBo[1][2] = p1_2;
  out.w_WB[1][0] = w1_0;
  out.w_WB[1][1] = w1_1;
  out.w_WB[1][2] = w1_2;
  out.v_WBo[1][0] = v1_0;
  out.v_WBo[1][1] = v1_1;
  out.v_WBo[1][2] = v1_2;
  out.a_bias[1][0] = a1_0;
  out.a_bias[1][1] = 0;
  out.a_bias[1][2] = a1_2;
  out.alpha_bias[1][0] = al1_0;
  out.alpha_bias[1][1] = al1_1;
  out.alpha_bias[1][2] = al1_2;
  out.S[1](0, 0) = 0;
  out.S[1](1, 0) = 0;
  out.S[1](2, 0) = 0;
  out.S[1](3, 0) = 0;
  out.S[1](4, 0) = 1.0;
  out.S[1](5, 0) = 0;
  out.R_BP[1](0, 0) = RBP1_0_0;
  out.R_BP[1](0, 1) = RBP1_0_1;
  out.R_BP[1](0, 2) = RBP1_0_2;
  out.R_BP[1](1, 0) = RBP1_1_0;
  out.R_BP[1](1, 1) = RBP1_1_1;
  out.R_BP[1](1, 2) = RBP1_1_2;
  out.R_BP[1](2, 0) = RBP1_2_0;
  out.R_BP[1](2, 1) = RBP1_2_1;
  out.R_BP[1](2, 2) = RBP1_2_2;
  out.p_PoBo_P[1][0] = rP1_0_0;
  out.p_PoBo_P[1][1] = rP1_1_0;
  out.p_PoBo_P[1][2] = rP1_2_0;
  out.Tm[1](0, 0) = Tm1_0_0;
  out.Tm[1](1, 0) = Tm1_1_0;
  out.Tm[1](2, 0) = Tm1_2_0;
  out.Tm[1](3, 0) = 0;
  out.Tm[1](4, 0) = 0;
  out.Tm[1](5, 0) = 0;
  out.Tm[1](0, 1) = 0;
  out.Tm[1](1, 1) = 0;
  out.Tm[1](2, 1) = 0;
  out.Tm[1](3, 1) = Tm1_3_1;
  out.Tm[1](4, 1) = Tm1_4_1;
  out.Tm[1](5, 1) = Tm1_5_1;
  out.Tm[1](0, 2) = Tm1_0_2;
  out.Tm[1](1, 2) = Tm1_1_2;
  out.Tm[1](2, 2) = Tm1_2_2;
  out.Tm[1](3, 2) = Tm1_3_2;
  out.Tm[1](4, 2) = Tm1_4_2;
  out.Tm[1](5, 2) = Tm1_5_2;
  out.Tm[1](0, 3) = Tm1_0_3;
  out.Tm[1](1, 3) = Tm1_1_3;
  out.Tm[1](2, 3) = Tm1_2_3;
  out.Tm[1](3, 3) = Tm1_3_3;
  out.Tm[1](4, 3) = Tm1_4_3;
  out.Tm[1](5, 3) = Tm1_5_3;
  out.Tm[1](0, 4) = Tm1_0_4;
  out.Tm[1](1, 4) = Tm1_1_4;
  out.Tm[1](2, 4) = Tm1_2_4;
  out.Tm[1](3, 4) = Tm1_3_4;
  out.Tm[1](4, 4) = Tm1_4_4;
  out.Tm[1](5, 4) = Tm1_5_4;
  out.Tm[1](0, 5) = Tm1_0_5;
  out.Tm[1](1, 5) = Tm1_1_5;
  out.Tm[1](2, 5) = Tm1_2_5;
  out.Tm[1](3, 5) = Tm1_3_5;
  out.Tm[1](4, 5) = Tm1_4_5;
  out.Tm[1](5, 5) = Tm1_5_5;
}

// Body 3 (beam3): 408 operations.
template <class T>
void body2([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  const T jphi3_0_0 = mb_.bodies[2].joint_shape.phi(0, 0);
  const T jphi3_1_2 = mb_.bodies[2].joint_shape.phi(1, 2);
  const T jphi3_1_3 = mb_.bodies[2].joint_shape.phi(1, 3);
  const T jphi3_2_4 = mb_.bodies[2].joint_shape.phi(2, 4);
  const T jphi3_2_5 = mb_.bodies[2].joint_shape.phi(2, 5);
  const T jpsi3_0_1 = mb_.bodies[2].joint_shape.psi(0, 1);
  const T jpsi3_1_4 = mb_.bodies[2].joint_shape.psi(1, 4);
  const T jpsi3_1_5 = mb_.bodies[2].joint_shape.psi(1, 5);
  const T jpsi3_2_2 = mb_.bodies[2].joint_shape.psi(2, 2);
  const T jpsi3_2_3 = mb_.bodies[2].joint_shape.psi(2, 3);
  const T q_2 = q[2];
  const T q_11 = q[11];
  const T q_12 = q[12];
  const T q_13 = q[13];
  const T q_14 = q[14];
  const T q_15 = q[15];
  const T q_16 = q[16];
  const T u_2 = out.u[2];
  const T u_11 = out.u[11];
  const T u_12 = out.u[12];
  const T u_13 = out.u[13];
  const T u_14 = out.u[14];
  const T u_15 = out.u[15];
  const T u_16 = out.u[16];
  const T R1_00 = kin.R_WB[1](0, 0);
  const T R1_01 = kin.R_WB[1](0, 1);
  const T R1_02 = kin.R_WB[1](0, 2);
  const T R1_10 = kin.R_WB[1](1, 0);
  const T R1_11 = kin.R_WB[1](1, 1);
  const T R1_12 = kin.R_WB[1](1, 2);
  const T R1_20 = kin.R_WB[1](2, 0);
  const T R1_21 = kin.R_WB[1](2, 1);
  const T R1_22 = kin.R_WB[1](2, 2);
  const T a1_0 = kin.a_bias[1][0];
  const T a1_2 = kin.a_bias[1][2];
  const T al1_0 = kin.alpha_bias[1][0];
  const T al1_1 = kin.alpha_bias[1][1];
  const T al1_2 = kin.alpha_bias[1][2];
  const T p1_0 = kin.p_WBo[1][0];
  const T p1_1 = kin.p_WBo[1][1];
  const T p1_2 = kin.p_WBo[1][2];
  const T v1_0 = kin.v_WBo[1][0];
  const T v1_1 = kin.v_WBo[1][1];
  const T v1_2 = kin.v_WBo[1][2];
  const T w1_0 = kin.w_WB[1][0];
  const T w1_1 = kin.w_WB[1][1];
  const T w1_2 = kin.w_WB[1][2];
  const T tb2_0 = sin(q_2);
  const T tb2_1 = jpsi3_1_4*q_15 + jpsi3_1_5*q_16;
  const T tb2_2 = sin(tb2_1);
  const T tb2_3 = jpsi3_0_1*q_12;
  const T tb2_4 = cos(tb2_3);
  const T tb2_5 = cos(tb2_1);
  const T tb2_6 = tb2_4*tb2_5;
  const T tb2_7 = sin(tb2_3);
  const T tb2_8 = tb2_5*tb2_7;
  const T tb2_9 = R1_00*tb2_2 - R1_01*tb2_8 + R1_02*tb2_6;
  const T tb2_10 = cos(q_2);
  const T tb2_11 = jpsi3_2_2*q_13 + jpsi3_2_3*q_14;
  const T tb2_12 = cos(tb2_11);
  const T tb2_13 = tb2_12*tb2_5;
  const T tb2_14 = sin(tb2_11);
  const T tb2_15 = tb2_14*tb2_4;
  const T tb2_16 = tb2_12*tb2_7;
  const T tb2_17 = tb2_15 + tb2_16*tb2_2;
  const T tb2_18 = tb2_14*tb2_7;
  const T tb2_19 = -tb2_12*tb2_2*tb2_4 + tb2_18;
  const T tb2_20 = R1_00*tb2_13 + R1_01*tb2_17 + R1_02*tb2_19;
  const T tb2_21 = tb2_14*tb2_5;
  const T tb2_22 = tb2_15*tb2_2 + tb2_16;
  const T tb2_23 = tb2_12*tb2_4 - tb2_18*tb2_2;
  const T tb2_24 = -R1_00*tb2_21 + R1_01*tb2_23 + R1_02*tb2_22;
  const T tb2_25 = R1_10*tb2_2 - R1_11*tb2_8 + R1_12*tb2_6;
  const T tb2_26 = R1_10*tb2_13 + R1_11*tb2_17 + R1_12*tb2_19;
  const T tb2_27 = -R1_10*tb2_21 + R1_11*tb2_23 + R1_12*tb2_22;
  const T tb2_28 = R1_20*tb2_2 - R1_21*tb2_8 + R1_22*tb2_6;
  const T tb2_29 = R1_20*tb2_13 + R1_21*tb2_17 + R1_22*tb2_19;
  const T tb2_30 = -R1_20*tb2_21 + R1_21*tb2_23 + R1_22*tb2_22;
  const T tb2_31 = jphi3_0_0*q_11 + 1.0;
  const T tb2_32 = jphi3_1_2*q_13 + jphi3_1_3*q_14;
  const T tb2_33 = jphi3_2_4*q_15 + jphi3_2_5*q_16;
  const T tb2_34 = R1_00*tb2_31 + R1_01*tb2_32 + R1_02*tb2_33;
  const T tb2_35 = R1_10*tb2_31 + R1_11*tb2_32 + R1_12*tb2_33;
  const T tb2_36 = R1_20*tb2_31 + R1_21*tb2_32 + R1_22*tb2_33;
  const T tb2_37 = tb2_24*u_2;
  const T tb2_38 = jpsi3_0_1*u_12;
  const T tb2_39 = jpsi3_2_2*u_13 + jpsi3_2_3*u_14;
  const T tb2_40 = tb2_2*tb2_39 + tb2_38;
  const T tb2_41 = jpsi3_1_4*u_15 + jpsi3_1_5*u_16;
  const T tb2_42 = tb2_41*tb2_7;
  const T tb2_43 = tb2_39*tb2_6 + tb2_42;
  const T tb2_44 = tb2_4*tb2_41;
  const T tb2_45 = -tb2_39*tb2_8 + tb2_44;
  const T tb2_46 = R1_00*tb2_40 + R1_01*tb2_45 + R1_02*tb2_43;
  const T tb2_47 = tb2_46 + w1_0;
  const T tb2_48 = tb2_27*u_2;
  const T tb2_49 = R1_10*tb2_40 + R1_11*tb2_45 + R1_12*tb2_43;
  const T tb2_50 = tb2_49 + w1_1;
  const T tb2_51 = tb2_30*u_2;
  const T tb2_52 = R1_20*tb2_40 + R1_21*tb2_45 + R1_22*tb2_43;
  const T tb2_53 = tb2_52 + w1_2;
  const T tb2_54 = -tb2_35*w1_2 + tb2_36*w1_1;
  const T tb2_55 = jphi3_0_0*u_11;
  const T tb2_56 = jphi3_1_2*u_13 + jphi3_1_3*u_14;
  const T tb2_57 = jphi3_2_4*u_15 + jphi3_2_5*u_16;
  const T tb2_58 = R1_00*tb2_55 + R1_01*tb2_56 + R1_02*tb2_57;
  const T tb2_59 = tb2_36*w1_0;
  const T tb2_60 = R1_10*tb2_55 + R1_11*tb2_56 + R1_12*tb2_57;
  const T tb2_61 = -tb2_34*w1_1 + tb2_35*w1_0;
  const T tb2_62 = R1_20*tb2_55 + R1_21*tb2_56 + R1_22*tb2_57;
  const T tb2_63 = tb2_41*tb2_5;
  const T tb2_64 = tb2_39*((tb2_4)*(tb2_4)*tb2_63 + tb2_63*(tb2_7)*(tb2_7));
  const T tb2_65 = -tb2_38*tb2_42 + tb2_39*(tb2_2*tb2_41*tb2_7 - tb2_38*tb2_6);
  const T tb2_66 = tb2_38*tb2_44 + tb2_39*(-tb2_2*tb2_44 - tb2_38*tb2_8);
  const T tb2_67 = 2.0*tb2_62;
  const T tb2_68 = tb2_34*w1_2 - tb2_59;
  const T tb2_69 = -tb2_0*tb2_2 + tb2_10*tb2_12*tb2_5;
  const T tb2_70 = tb2_0*tb2_8 + tb2_10*tb2_17;
  const T tb2_71 = -tb2_0*tb2_6 + tb2_10*tb2_19;
  const T tb2_72 = tb2_0*tb2_13 + tb2_10*tb2_2;
  const T tb2_73 = tb2_0*tb2_17 - tb2_10*tb2_8;
  const T tb2_74 = tb2_0*tb2_19 + tb2_10*tb2_6;
  const T tb2_75 = tb2_2*tb2_69;
  const T tb2_76 = tb2_70*tb2_8;
  const T tb2_77 = tb2_6*tb2_71;
  const T tb2_78 = tb2_4*tb2_70;
  const T tb2_79 = tb2_7*tb2_71;
  const T tb2_80 = tb2_2*tb2_21;
  const T tb2_81 = tb2_23*tb2_8;
  const T tb2_82 = tb2_22*tb2_7;
  const T tb2_83 = tb2_23*tb2_4;
  const T tb2_84 = tb2_2*tb2_72;
  const T tb2_85 = tb2_6*tb2_74;
  const T tb2_86 = tb2_73*tb2_8;
  const T tb2_87 = tb2_7*tb2_74;
  const T tb2_88 = tb2_4*tb2_73;
  const T R2_00 = -tb2_0*tb2_9 + tb2_10*tb2_20;
  const T R2_01 = tb2_24;
  const T R2_02 = tb2_0*tb2_20 + tb2_10*tb2_9;
  const T R2_10 = -tb2_0*tb2_25 + tb2_10*tb2_26;
  const T R2_11 = tb2_27;
  const T R2_12 = tb2_0*tb2_26 + tb2_10*tb2_25;
  const T R2_20 = -tb2_0*tb2_28 + tb2_10*tb2_29;
  const T R2_21 = tb2_30;
  const T R2_22 = tb2_0*tb2_29 + tb2_10*tb2_28;
  const T p2_0 = p1_0 + tb2_34;
  const T p2_1 = p1_1 + tb2_35;
  const T p2_2 = p1_2 + tb2_36;
  const T w2_0 = tb2_37 + tb2_47;
  const T w2_1 = tb2_48 + tb2_50;
  const T w2_2 = tb2_51 + tb2_53;
  const T v2_0 = tb2_54 + tb2_58 + v1_0;
  const T v2_1 = tb2_34*w1_2 - tb2_59 + tb2_60 + v1_1;
  const T v2_2 = tb2_61 + tb2_62 + v1_2;
  const T al2_0 = R1_00*tb2_64 + R1_01*tb2_65 + R1_02*tb2_66 + al1_0 - tb2_48*tb2_53 - tb2_49*w1_2 + tb2_50*tb2_51 + tb2_52*w1_1;
  const T al2_1 = R1_10*tb2_64 + R1_11*tb2_65 + R1_12*tb2_66 + al1_1 + tb2_37*tb2_53 + tb2_46*w1_2 - tb2_47*tb2_51 - tb2_52*w1_0;
  const T al2_2 = R1_20*tb2_64 + R1_21*tb2_65 + R1_22*tb2_66 + al1_2 - tb2_37*tb2_50 - tb2_46*w1_1 + tb2_47*tb2_48 + tb2_49*w1_0;
  const T a2_0 = a1_0 + al1_1*tb2_36 - al1_2*tb2_35 - 2.0*tb2_60*w1_2 + tb2_61*w1_1 + tb2_67*w1_1 - tb2_68*w1_2;
  const T a2_1 = -al1_0*tb2_36 + al1_2*tb2_34 + tb2_54*w1_2 + 2.0*tb2_58*w1_2 - tb2_61*w1_0 - tb2_67*w1_0;
  const T a2_2 = a1_2 + al1_0*tb2_35 - al1_1*tb2_34 - tb2_54*w1_1 - 2.0*tb2_58*w1_1 + 2.0*tb2_60*w1_0 + tb2_68*w1_0;
  const T RBP2_0_0 = tb2_69;
  const T RBP2_0_1 = tb2_70;
  const T RBP2_0_2 = tb2_71;
  const T RBP2_1_0 = -tb2_21;
  const T RBP2_1_1 = tb2_23;
  const T RBP2_1_2 = tb2_22;
  const T RBP2_2_0 = tb2_72;
  const T RBP2_2_1 = tb2_73;
  const T RBP2_2_2 = tb2_74;
  const T rP2_0_0 = tb2_31;
  const T rP2_1_0 = tb2_32;
  const T rP2_2_0 = tb2_33;
  const T Tm2_0_0 = jphi3_0_0*tb2_69;
  const T Tm2_0_2 = jphi3_1_2*tb2_70;
  const T Tm2_0_3 = jphi3_1_3*tb2_70;
  const T Tm2_0_4 = jphi3_2_4*tb2_71;
  const T Tm2_0_5 = jphi3_2_5*tb2_71;
  const T Tm2_1_0 = -jphi3_0_0*tb2_21;
  const T Tm2_1_2 = jphi3_1_2*tb2_23;
  const T Tm2_1_3 = jphi3_1_3*tb2_23;
  const T Tm2_1_4 = jphi3_2_4*tb2_22;
  const T Tm2_1_5 = jphi3_2_5*tb2_22;
  const T Tm2_2_0 = jphi3_0_0*tb2_72;
  const T Tm2_2_2 = jphi3_1_2*tb2_73;
  const T Tm2_2_3 = jphi3_1_3*tb2_73;
  const T Tm2_2_4 = jphi3_2_4*tb2_74;
  const T Tm2_2_5 = jphi3_2_5*tb2_74;
  const T Tm2_3_1 = jpsi3_0_1*tb2_69;
  const T Tm2_3_2 = jpsi3_2_2*tb2_75 - jpsi3_2_2*tb2_76 + jpsi3_2_2*tb2_77;
  const T Tm2_3_3 = jpsi3_2_3*tb2_75 - jpsi3_2_3*tb2_76 + jpsi3_2_3*tb2_77;
  const T Tm2_3_4 = jpsi3_1_4*tb2_78 + jpsi3_1_4*tb2_79;
  const T Tm2_3_5 = jpsi3_1_5*tb2_78 + jpsi3_1_5*tb2_79;
  const T Tm2_4_1 = -jpsi3_0_1*tb2_21;
  const T Tm2_4_2 = jpsi3_2_2*tb2_22*tb2_4*tb2_5 - jpsi3_2_2*tb2_80 - jpsi3_2_2*tb2_81;
  const T Tm2_4_3 = jpsi3_2_3*tb2_22*tb2_4*tb2_5 - jpsi3_2_3*tb2_80 - jpsi3_2_3*tb2_81;
  const T Tm2_4_4 = jpsi3_1_4*tb2_82 + jpsi3_1_4*tb2_83;
  const T Tm2_4_5 = jpsi3_1_5*tb2_82 + jpsi3_1_5*tb2_83;
  const T Tm2_5_1 = jpsi3_0_1*tb2_72;
  const T Tm2_5_2 = jpsi3_2_2*tb2_84 + jpsi3_2_2*tb2_85 - jpsi3_2_2*tb2_86;
  const T Tm2_5_3 = jpsi3_2_3*tb2_84 + jpsi3_2_3*tb2_85 - jpsi3_2_3*tb2_86;
  const T Tm2_5_4 = jpsi3_1_4*tb2_87 + jpsi3_1_4*tb2_88;
  const T Tm2_5_5 = jpsi3_1_5*tb2_87 + jpsi3_1_5*tb2_88;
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
  out.a_bias[2][2] = a2_2;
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
  out.Tm[2](0, 1) = 0;
  out.Tm[2](1, 1) = 0;
  out.Tm[2](2, 1) = 0;
  out.Tm[2](3, 1) = Tm2_3_1;
  out.Tm[2](4, 1) = Tm2_4_1;
  out.Tm[2](5, 1) = Tm2_5_1;
  out.Tm[2](0, 2) = Tm2_0_2;
  out.Tm[2](1, 2) = Tm2_1_2;
  out.Tm[2](2, 2) = Tm2_2_2;
  out.Tm[2](3, 2) = Tm2_3_2;
  out.Tm[2](4, 2) = Tm2_4_2;
  out.Tm[2](5, 2) = Tm2_5_2;
  out.Tm[2](0, 3) = Tm2_0_3;
  out.Tm[2](1, 3) = Tm2_1_3;
  out.Tm[2](2, 3) = Tm2_2_3;
  out.Tm[2](3, 3) = Tm2_3_3;
  out.Tm[2](4, 3) = Tm2_4_3;
  out.Tm[2](5, 3) = Tm2_5_3;
  out.Tm[2](0, 4) = Tm2_0_4;
  out.Tm[2](1, 4) = Tm2_1_4;
  out.Tm[2](2, 4) = Tm2_2_4;
  out.Tm[2](3, 4) = Tm2_3_4;
  out.Tm[2](4, 4) = Tm2_4_4;
  out.Tm[2](5, 4) = Tm2_5_4;
  out.Tm[2](0, 5) = Tm2_0_5;
  out.Tm[2](1, 5) = Tm2_1_5;
  out.Tm[2](2, 5) = Tm2_2_5;
  out.Tm[2](3, 5) = Tm2_3_5;
  out.Tm[2](4, 5) = Tm2_4_5;
  out.Tm[2](5, 5) = Tm2_5_5;
}

// Body 4 (beam4): 408 operations.
template <class T>
void body3([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  const T jphi4_0_0 = mb_.bodies[3].joint_shape.phi(0, 0);
  const T jphi4_1_2 = mb_.bodies[3].joint_shape.phi(1, 2);
  const T jphi4_1_3 = mb_.bodies[3].joint_shape.phi(1, 3);
  const T jphi4_2_4 = mb_.bodies[3].joint_shape.phi(2, 4);
  const T jphi4_2_5 = mb_.bodies[3].joint_shape.phi(2, 5);
  const T jpsi4_0_1 = mb_.bodies[3].joint_shape.psi(0, 1);
  const T jpsi4_1_4 = mb_.bodies[3].joint_shape.psi(1, 4);
  const T jpsi4_1_5 = mb_.bodies[3].joint_shape.psi(1, 5);
  const T jpsi4_2_2 = mb_.bodies[3].joint_shape.psi(2, 2);
  const T jpsi4_2_3 = mb_.bodies[3].joint_shape.psi(2, 3);
  const T q_3 = q[3];
  const T q_17 = q[17];
  const T q_18 = q[18];
  const T q_19 = q[19];
  const T q_20 = q[20];
  const T q_21 = q[21];
  const T q_22 = q[22];
  const T u_3 = out.u[3];
  const T u_17 = out.u[17];
  const T u_18 = out.u[18];
  const T u_19 = out.u[19];
  const T u_20 = out.u[20];
  const T u_21 = out.u[21];
  const T u_22 = out.u[22];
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
  const T a2_2 = kin.a_bias[2][2];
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
  const T tb3_0 = sin(q_3);
  const T tb3_1 = jpsi4_1_4*q_21 + jpsi4_1_5*q_22;
  const T tb3_2 = sin(tb3_1);
  const T tb3_3 = jpsi4_0_1*q_18;
  const T tb3_4 = cos(tb3_3);
  const T tb3_5 = cos(tb3_1);
  const T tb3_6 = tb3_4*tb3_5;
  const T tb3_7 = sin(tb3_3);
  const T tb3_8 = tb3_5*tb3_7;
  const T tb3_9 = R2_00*tb3_2 - R2_01*tb3_8 + R2_02*tb3_6;
  const T tb3_10 = cos(q_3);
  const T tb3_11 = jpsi4_2_2*q_19 + jpsi4_2_3*q_20;
  const T tb3_12 = cos(tb3_11);
  const T tb3_13 = tb3_12*tb3_5;
  const T tb3_14 = sin(tb3_11);
  const T tb3_15 = tb3_14*tb3_4;
  const T tb3_16 = tb3_12*tb3_7;
  const T tb3_17 = tb3_15 + tb3_16*tb3_2;
  const T tb3_18 = tb3_14*tb3_7;
  const T tb3_19 = -tb3_12*tb3_2*tb3_4 + tb3_18;
  const T tb3_20 = R2_00*tb3_13 + R2_01*tb3_17 + R2_02*tb3_19;
  const T tb3_21 = tb3_14*tb3_5;
  const T tb3_22 = tb3_15*tb3_2 + tb3_16;
  const T tb3_23 = tb3_12*tb3_4 - tb3_18*tb3_2;
  const T tb3_24 = -R2_00*tb3_21 + R2_01*tb3_23 + R2_02*tb3_22;
  const T tb3_25 = R2_10*tb3_2 - R2_11*tb3_8 + R2_12*tb3_6;
  const T tb3_26 = R2_10*tb3_13 + R2_11*tb3_17 + R2_12*tb3_19;
  const T tb3_27 = -R2_10*tb3_21 + R2_11*tb3_23 + R2_12*tb3_22;
  const T tb3_28 = R2_20*tb3_2 - R2_21*tb3_8 + R2_22*tb3_6;
  const T tb3_29 = R2_20*tb3_13 + R2_21*tb3_17 + R2_22*tb3_19;
  const T tb3_30 = -R2_20*tb3_21 + R2_21*tb3_23 + R2_22*tb3_22;
  const T tb3_31 = jphi4_0_0*q_17 + 1.0;
  const T tb3_32 = jphi4_1_2*q_19 + jphi4_1_3*q_20;
  const T tb3_33 = jphi4_2_4*q_21 + jphi4_2_5*q_22;
  const T tb3_34 = R2_00*tb3_31 + R2_01*tb3_32 + R2_02*tb3_33;
  const T tb3_35 = R2_10*tb3_31 + R2_11*tb3_32 + R2_12*tb3_33;
  const T tb3_36 = R2_20*tb3_31 + R2_21*tb3_32 + R2_22*tb3_33;
  const T tb3_37 = tb3_24*u_3;
  const T tb3_38 = jpsi4_0_1*u_18;
  const T tb3_39 = jpsi4_2_2*u_19 + jpsi4_2_3*u_20;
  const T tb3_40 = tb3_2*tb3_39 + tb3_38;
  const T tb3_41 = jpsi4_1_4*u_21 + jpsi4_1_5*u_22;
  const T tb3_42 = tb3_41*tb3_7;
  const T tb3_43 = tb3_39*tb3_6 + tb3_42;
  const T tb3_44 = tb3_4*tb3_41;
  const T tb3_45 = -tb3_39*tb3_8 + tb3_44;
  const T tb3_46 = R2_00*tb3_40 + R2_01*tb3_45 + R2_02*tb3_43;
  const T tb3_47 = tb3_46 + w2_0;
  const T tb3_48 = tb3_27*u_3;
  const T tb3_49 = R2_10*tb3_40 + R2_11*tb3_45 + R2_12*tb3_43;
  const T tb3_50 = tb3_49 + w2_1;
  const T tb3_51 = tb3_30*u_3;
  const T tb3_52 = R2_20*tb3_40 + R2_21*tb3_45 + R2_22*tb3_43;
  const T tb3_53 = tb3_52 + w2_2;
  const T tb3_54 = -tb3_35*w2_2 + tb3_36*w2_1;
  const T tb3_55 = jphi4_0_0*u_17;
  const T tb3_56 = jphi4_1_2*u_19 + jphi4_1_3*u_20;
  const T tb3_57 = jphi4_2_4*u_21 + jphi4_2_5*u_22;
  const T tb3_58 = R2_00*tb3_55 + R2_01*tb3_56 + R2_02*tb3_57;
  const T tb3_59 = tb3_36*w2_0;
  const T tb3_60 = R2_10*tb3_55 + R2_11*tb3_56 + R2_12*tb3_57;
  const T tb3_61 = -tb3_34*w2_1 + tb3_35*w2_0;
  const T tb3_62 = R2_20*tb3_55 + R2_21*tb3_56 + R2_22*tb3_57;
  const T tb3_63 = tb3_41*tb3_5;
  const T tb3_64 = tb3_39*((tb3_4)*(tb3_4)*tb3_63 + tb3_63*(tb3_7)*(tb3_7));
  const T tb3_65 = -tb3_38*tb3_42 + tb3_39*(tb3_2*tb3_41*tb3_7 - tb3_38*tb3_6);
  const T tb3_66 = tb3_38*tb3_44 + tb3_39*(-tb3_2*tb3_44 - tb3_38*tb3_8);
  const T tb3_67 = 2.0*tb3_62;
  const T tb3_68 = 2.0*w2_2;
  const T tb3_69 = tb3_34*w2_2 - tb3_59;
  const T tb3_70 = -tb3_0*tb3_2 + tb3_10*tb3_12*tb3_5;
  const T tb3_71 = tb3_0*tb3_8 + tb3_10*tb3_17;
  const T tb3_72 = -tb3_0*tb3_6 + tb3_10*tb3_19;
  const T tb3_73 = tb3_0*tb3_13 + tb3_10*tb3_2;
  const T tb3_74 = tb3_0*tb3_17 - tb3_10*tb3_8;
  const T tb3_75 = tb3_0*tb3_19 + tb3_10*tb3_6;
  const T tb3_76 = tb3_2*tb3_70;
  const T tb3_77 = tb3_71*tb3_8;
  const T tb3_78 = tb3_6*tb3_72;
  const T tb3_79 = tb3_4*tb3_71;
  const T tb3_80 = tb3_7*tb3_72;
  const T tb3_81 = tb3_2*tb3_21;
  const T tb3_82 = tb3_23*tb3_8;
  const T tb3_83 = tb3_22*tb3_7;
  const T tb3_84 = tb3_23*tb3_4;
  const T tb3_85 = tb3_2*tb3_73;
  const T tb3_86 = tb3_6*tb3_75;
  const T tb3_87 = tb3_74*tb3_8;
  const T tb3_88 = tb3_7*tb3_75;
  const T tb3_89 = tb3_4*tb3_74;
  const T R3_00 = -tb3_0*tb3_9 + tb3_10*tb3_20;
  const T R3_01 = tb3_24;
  const T R3_02 = tb3_0*tb3_20 + tb3_10*tb3_9;
  const T R3_10 = -tb3_0*tb3_25 + tb3_10*tb3_26;
  const T R3_11 = tb3_27;
  const T R3_12 = tb3_0*tb3_26 + tb3_10*tb3_25;
  const T R3_20 = -tb3_0*tb3_28 + tb3_10*tb3_29;
  const T R3_21 = tb3_30;
  const T R3_22 = tb3_0*tb3_29 + tb3_10*tb3_28;
  const T p3_0 = p2_0 + tb3_34;
  const T p3_1 = p2_1 + tb3_35;
  const T p3_2 = p2_2 + tb3_36;
  const T w3_0 = tb3_37 + tb3_47;
  const T w3_1 = tb3_48 + tb3_50;
  const T w3_2 = tb3_51 + tb3_53;
  const T v3_0 = tb3_54 + tb3_58 + v2_0;
  const T v3_1 = tb3_34*w2_2 - tb3_59 + tb3_60 + v2_1;
  const T v3_2 = tb3_61 + tb3_62 + v2_2;
  const T al3_0 = R2_00*tb3_64 + R2_01*tb3_65 + R2_02*tb3_66 + al2_0 - tb3_48*tb3_53 - tb3_49*w2_2 + tb3_50*tb3_51 + tb3_52*w2_1;
  const T al3_1 = R2_10*tb3_64 + R2_11*tb3_65 + R2_12*tb3_66 + al2_1 + tb3_37*tb3_53 + tb3_46*w2_2 - tb3_47*tb3_51 - tb3_52*w2_0;
  const T al3_2 = R2_20*tb3_64 + R2_21*tb3_65 + R2_22*tb3_66 + al2_2 - tb3_37*tb3_50 - tb3_46*w2_1 + tb3_47*tb3_48 + tb3_49*w2_0;
  const T a3_0 = a2_0 + al2_1*tb3_36 - al2_2*tb3_35 - tb3_60*tb3_68 + tb3_61*w2_1 + tb3_67*w2_1 - tb3_69*w2_2;
  const T a3_1 = a2_1 - al2_0*tb3_36 + al2_2*tb3_34 + tb3_54*w2_2 + tb3_58*tb3_68 - tb3_61*w2_0 - tb3_67*w2_0;
  const T a3_2 = a2_2 + al2_0*tb3_35 - al2_1*tb3_34 - tb3_54*w2_1 - 2.0*tb3_58*w2_1 + 2.0*tb3_60*w2_0 + tb3_69*w2_0;
  const T RBP3_0_0 = tb3_70;
  const T RBP3_0_1 = tb3_71;
  const T RBP3_0_2 = tb3_72;
  const T RBP3_1_0 = -tb3_21;
  const T RBP3_1_1 = tb3_23;
  const T RBP3_1_2 = tb3_22;
  const T RBP3_2_0 = tb3_73;
  const T RBP3_2_1 = tb3_74;
  const T RBP3_2_2 = tb3_75;
  const T rP3_0_0 = tb3_31;
  const T rP3_1_0 = tb3_32;
  const T rP3_2_0 = tb3_33;
  const T Tm3_0_0 = jphi4_0_0*tb3_70;
  const T Tm3_0_2 = jphi4_1_2*tb3_71;
  const T Tm3_0_3 = jphi4_1_3*tb3_71;
  const T Tm3_0_4 = jphi4_2_4*tb3_72;
  const T Tm3_0_5 = jphi4_2_5*tb3_72;
  const T Tm3_1_0 = -jphi4_0_0*tb3_21;
  const T Tm3_1_2 = jphi4_1_2*tb3_23;
  const T Tm3_1_3 = jphi4_1_3*tb3_23;
  const T Tm3_1_4 = jphi4_2_4*tb3_22;
  const T Tm3_1_5 = jphi4_2_5*tb3_22;
  const T Tm3_2_0 = jphi4_0_0*tb3_73;
  const T Tm3_2_2 = jphi4_1_2*tb3_74;
  const T Tm3_2_3 = jphi4_1_3*tb3_74;
  const T Tm3_2_4 = jphi4_2_4*tb3_75;
  const T Tm3_2_5 = jphi4_2_5*tb3_75;
  const T Tm3_3_1 = jpsi4_0_1*tb3_70;
  const T Tm3_3_2 = jpsi4_2_2*tb3_76 - jpsi4_2_2*tb3_77 + jpsi4_2_2*tb3_78;
  const T Tm3_3_3 = jpsi4_2_3*tb3_76 - jpsi4_2_3*tb3_77 + jpsi4_2_3*tb3_78;
  const T Tm3_3_4 = jpsi4_1_4*tb3_79 + jpsi4_1_4*tb3_80;
  const T Tm3_3_5 = jpsi4_1_5*tb3_79 + jpsi4_1_5*tb3_80;
  const T Tm3_4_1 = -jpsi4_0_1*tb3_21;
  const T Tm3_4_2 = jpsi4_2_2*tb3_22*tb3_4*tb3_5 - jpsi4_2_2*tb3_81 - jpsi4_2_2*tb3_82;
  const T Tm3_4_3 = jpsi4_2_3*tb3_22*tb3_4*tb3_5 - jpsi4_2_3*tb3_81 - jpsi4_2_3*tb3_82;
  const T Tm3_4_4 = jpsi4_1_4*tb3_83 + jpsi4_1_4*tb3_84;
  const T Tm3_4_5 = jpsi4_1_5*tb3_83 + jpsi4_1_5*tb3_84;
  const T Tm3_5_1 = jpsi4_0_1*tb3_73;
  const T Tm3_5_2 = jpsi4_2_2*tb3_85 + jpsi4_2_2*tb3_86 - jpsi4_2_2*tb3_87;
  const T Tm3_5_3 = jpsi4_2_3*tb3_85 + jpsi4_2_3*tb3_86 - jpsi4_2_3*tb3_87;
  const T Tm3_5_4 = jpsi4_1_4*tb3_88 + jpsi4_1_4*tb3_89;
  const T Tm3_5_5 = jpsi4_1_5*tb3_88 + jpsi4_1_5*tb3_89;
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
  out.S[3](0, 0) = 0;
  out.S[3](1, 0) = 0;
  out.S[3](2, 0) = 0;
  out.S[3](3, 0) = 0;
  out.S[3](4, 0) = 1.0;
  out.S[3](5, 0) = 0;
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
  out.Tm[3](0, 1) = 0;
  out.Tm[3](1, 1) = 0;
  out.Tm[3](2, 1) = 0;
  out.Tm[3](3, 1) = Tm3_3_1;
  out.Tm[3](4, 1) = Tm3_4_1;
  out.Tm[3](5, 1) = Tm3_5_1;
  out.Tm[3](0, 2) = Tm3_0_2;
  out.Tm[3](1, 2) = Tm3_1_2;
  out.Tm[3](2, 2) = Tm3_2_2;
  out.Tm[3](3, 2) = Tm3_3_2;
  out.Tm[3](4, 2) = Tm3_4_2;
  out.Tm[3](5, 2) = Tm3_5_2;
  out.Tm[3](0, 3) = Tm3_0_3;
  out.Tm[3](1, 3) = Tm3_1_3;
  out.Tm[3](2, 3) = Tm3_2_3;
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
}

// Body 5 (beam5): 408 operations.
template <class T>
void body4([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  const T jphi5_0_0 = mb_.bodies[4].joint_shape.phi(0, 0);
  const T jphi5_1_2 = mb_.bodies[4].joint_shape.phi(1, 2);
  const T jphi5_1_3 = mb_.bodies[4].joint_shape.phi(1, 3);
  const T jphi5_2_4 = mb_.bodies[4].joint_shape.phi(2, 4);
  const T jphi5_2_5 = mb_.bodies[4].joint_shape.phi(2, 5);
  const T jpsi5_0_1 = mb_.bodies[4].joint_shape.psi(0, 1);
  const T jpsi5_1_4 = mb_.bodies[4].joint_shape.psi(1, 4);
  const T jpsi5_1_5 = mb_.bodies[4].joint_shape.psi(1, 5);
  const T jpsi5_2_2 = mb_.bodies[4].joint_shape.psi(2, 2);
  const T jpsi5_2_3 = mb_.bodies[4].joint_shape.psi(2, 3);
  const T q_4 = q[4];
  const T q_23 = q[23];
  const T q_24 = q[24];
  const T q_25 = q[25];
  const T q_26 = q[26];
  const T q_27 = q[27];
  const T q_28 = q[28];
  const T u_4 = out.u[4];
  const T u_23 = out.u[23];
  const T u_24 = out.u[24];
  const T u_25 = out.u[25];
  const T u_26 = out.u[26];
  const T u_27 = out.u[27];
  const T u_28 = out.u[28];
  const T R3_00 = kin.R_WB[3](0, 0);
  const T R3_01 = kin.R_WB[3](0, 1);
  const T R3_02 = kin.R_WB[3](0, 2);
  const T R3_10 = kin.R_WB[3](1, 0);
  const T R3_11 = kin.R_WB[3](1, 1);
  const T R3_12 = kin.R_WB[3](1, 2);
  const T R3_20 = kin.R_WB[3](2, 0);
  const T R3_21 = kin.R_WB[3](2, 1);
  const T R3_22 = kin.R_WB[3](2, 2);
  const T a3_0 = kin.a_bias[3][0];
  const T a3_1 = kin.a_bias[3][1];
  const T a3_2 = kin.a_bias[3][2];
  const T al3_0 = kin.alpha_bias[3][0];
  const T al3_1 = kin.alpha_bias[3][1];
  const T al3_2 = kin.alpha_bias[3][2];
  const T p3_0 = kin.p_WBo[3][0];
  const T p3_1 = kin.p_WBo[3][1];
  const T p3_2 = kin.p_WBo[3][2];
  const T v3_0 = kin.v_WBo[3][0];
  const T v3_1 = kin.v_WBo[3][1];
  const T v3_2 = kin.v_WBo[3][2];
  const T w3_0 = kin.w_WB[3][0];
  const T w3_1 = kin.w_WB[3][1];
  const T w3_2 = kin.w_WB[3][2];
  const T tb4_0 = sin(q_4);
  const T tb4_1 = jpsi5_1_4*q_27 + jpsi5_1_5*q_28;
  const T tb4_2 = sin(tb4_1);
  const T tb4_3 = jpsi5_0_1*q_24;
  const T tb4_4 = cos(tb4_3);
  const T tb4_5 = cos(tb4_1);
  const T tb4_6 = tb4_4*tb4_5;
  const T tb4_7 = sin(tb4_3);
  const T tb4_8 = tb4_5*tb4_7;
  const T tb4_9 = R3_00*tb4_2 - R3_01*tb4_8 + R3_02*tb4_6;
  const T tb4_10 = cos(q_4);
  const T tb4_11 = jpsi5_2_2*q_25 + jpsi5_2_3*q_26;
  const T tb4_12 = cos(tb4_11);
  const T tb4_13 = tb4_12*tb4_5;
  const T tb4_14 = sin(tb4_11);
  const T tb4_15 = tb4_14*tb4_4;
  const T tb4_16 = tb4_12*tb4_7;
  const T tb4_17 = tb4_15 + tb4_16*tb4_2;
  const T tb4_18 = tb4_14*tb4_7;
  const T tb4_19 = -tb4_12*tb4_2*tb4_4 + tb4_18;
  const T tb4_20 = R3_00*tb4_13 + R3_01*tb4_17 + R3_02*tb4_19;
  const T tb4_21 = tb4_14*tb4_5;
  const T tb4_22 = tb4_15*tb4_2 + tb4_16;
  const T tb4_23 = tb4_12*tb4_4 - tb4_18*tb4_2;
  const T tb4_24 = -R3_00*tb4_21 + R3_01*tb4_23 + R3_02*tb4_22;
  const T tb4_25 = R3_10*tb4_2 - R3_11*tb4_8 + R3_12*tb4_6;
  const T tb4_26 = R3_10*tb4_13 + R3_11*tb4_17 + R3_12*tb4_19;
  const T tb4_27 = -R3_10*tb4_21 + R3_11*tb4_23 + R3_12*tb4_22;
  const T tb4_28 = R3_20*tb4_2 - R3_21*tb4_8 + R3_22*tb4_6;
  const T tb4_29 = R3_20*tb4_13 + R3_21*tb4_17 + R3_22*tb4_19;
  const T tb4_30 = -R3_20*tb4_21 + R3_21*tb4_23 + R3_22*tb4_22;
  const T tb4_31 = jphi5_0_0*q_23 + 1.0;
  const T tb4_32 = jphi5_1_2*q_25 + jphi5_1_3*q_26;
  const T tb4_33 = jphi5_2_4*q_27 + jphi5_2_5*q_28;
  const T tb4_34 = R3_00*tb4_31 + R3_01*tb4_32 + R3_02*tb4_33;
  const T tb4_35 = R3_10*tb4_31 + R3_11*tb4_32 + R3_12*tb4_33;
  const T tb4_36 = R3_20*tb4_31 + R3_21*tb4_32 + R3_22*tb4_33;
  const T tb4_37 = tb4_24*u_4;
  const T tb4_38 = jpsi5_0_1*u_24;
  const T tb4_39 = jpsi5_2_2*u_25 + jpsi5_2_3*u_26;
  const T tb4_40 = tb4_2*tb4_39 + tb4_38;
  const T tb4_41 = jpsi5_1_4*u_27 + jpsi5_1_5*u_28;
  const T tb4_42 = tb4_41*tb4_7;
  const T tb4_43 = tb4_39*tb4_6 + tb4_42;
  const T tb4_44 = tb4_4*tb4_41;
  const T tb4_45 = -tb4_39*tb4_8 + tb4_44;
  const T tb4_46 = R3_00*tb4_40 + R3_01*tb4_45 + R3_02*tb4_43;
  const T tb4_47 = tb4_46 + w3_0;
  const T tb4_48 = tb4_27*u_4;
  const T tb4_49 = R3_10*tb4_40 + R3_11*tb4_45 + R3_12*tb4_43;
  const T tb4_50 = tb4_49 + w3_1;
  const T tb4_51 = tb4_30*u_4;
  const T tb4_52 = R3_20*tb4_40 + R3_21*tb4_45 + R3_22*tb4_43;
  const T tb4_53 = tb4_52 + w3_2;
  const T tb4_54 = -tb4_35*w3_2 + tb4_36*w3_1;
  const T tb4_55 = jphi5_0_0*u_23;
  const T tb4_56 = jphi5_1_2*u_25 + jphi5_1_3*u_26;
  const T tb4_57 = jphi5_2_4*u_27 + jphi5_2_5*u_28;
  const T tb4_58 = R3_00*tb4_55 + R3_01*tb4_56 + R3_02*tb4_57;
  const T tb4_59 = tb4_36*w3_0;
  const T tb4_60 = R3_10*tb4_55 + R3_11*tb4_56 + R3_12*tb4_57;
  const T tb4_61 = -tb4_34*w3_1 + tb4_35*w3_0;
  const T tb4_62 = R3_20*tb4_55 + R3_21*tb4_56 + R3_22*tb4_57;
  const T tb4_63 = tb4_41*tb4_5;
  const T tb4_64 = tb4_39*((tb4_4)*(tb4_4)*tb4_63 + tb4_63*(tb4_7)*(tb4_7));
  const T tb4_65 = -tb4_38*tb4_42 + tb4_39*(tb4_2*tb4_41*tb4_7 - tb4_38*tb4_6);
  const T tb4_66 = tb4_38*tb4_44 + tb4_39*(-tb4_2*tb4_44 - tb4_38*tb4_8);
  const T tb4_67 = 2.0*tb4_62;
  const T tb4_68 = 2.0*w3_2;
  const T tb4_69 = tb4_34*w3_2 - tb4_59;
  const T tb4_70 = -tb4_0*tb4_2 + tb4_10*tb4_12*tb4_5;
  const T tb4_71 = tb4_0*tb4_8 + tb4_10*tb4_17;
  const T tb4_72 = -tb4_0*tb4_6 + tb4_10*tb4_19;
  const T tb4_73 = tb4_0*tb4_13 + tb4_10*tb4_2;
  const T tb4_74 = tb4_0*tb4_17 - tb4_10*tb4_8;
  const T tb4_75 = tb4_0*tb4_19 + tb4_10*tb4_6;
  const T tb4_76 = tb4_2*tb4_70;
  const T tb4_77 = tb4_71*tb4_8;
  const T tb4_78 = tb4_6*tb4_72;
  const T tb4_79 = tb4_4*tb4_71;
  const T tb4_80 = tb4_7*tb4_72;
  const T tb4_81 = tb4_2*tb4_21;
  const T tb4_82 = tb4_23*tb4_8;
  const T tb4_83 = tb4_22*tb4_7;
  const T tb4_84 = tb4_23*tb4_4;
  const T tb4_85 = tb4_2*tb4_73;
  const T tb4_86 = tb4_6*tb4_75;
  const T tb4_87 = tb4_74*tb4_8;
  const T tb4_88 = tb4_7*tb4_75;
  const T tb4_89 = tb4_4*tb4_74;
  const T R4_00 = -tb4_0*tb4_9 + tb4_10*tb4_20;
  const T R4_01 = tb4_24;
  const T R4_02 = tb4_0*tb4_20 + tb4_10*tb4_9;
  const T R4_10 = -tb4_0*tb4_25 + tb4_10*tb4_26;
  const T R4_11 = tb4_27;
  const T R4_12 = tb4_0*tb4_26 + tb4_10*tb4_25;
  const T R4_20 = -tb4_0*tb4_28 + tb4_10*tb4_29;
  const T R4_21 = tb4_30;
  const T R4_22 = tb4_0*tb4_29 + tb4_10*tb4_28;
  const T p4_0 = p3_0 + tb4_34;
  const T p4_1 = p3_1 + tb4_35;
  const T p4_2 = p3_2 + tb4_36;
  const T w4_0 = tb4_37 + tb4_47;
  const T w4_1 = tb4_48 + tb4_50;
  const T w4_2 = tb4_51 + tb4_53;
  const T v4_0 = tb4_54 + tb4_58 + v3_0;
  const T v4_1 = tb4_34*w3_2 - tb4_59 + tb4_60 + v3_1;
  const T v4_2 = tb4_61 + tb4_62 + v3_2;
  const T al4_0 = R3_00*tb4_64 + R3_01*tb4_65 + R3_02*tb4_66 + al3_0 - tb4_48*tb4_53 - tb4_49*w3_2 + tb4_50*tb4_51 + tb4_52*w3_1;
  const T al4_1 = R3_10*tb4_64 + R3_11*tb4_65 + R3_12*tb4_66 + al3_1 + tb4_37*tb4_53 + tb4_46*w3_2 - tb4_47*tb4_51 - tb4_52*w3_0;
  const T al4_2 = R3_20*tb4_64 + R3_21*tb4_65 + R3_22*tb4_66 + al3_2 - tb4_37*tb4_50 - tb4_46*w3_1 + tb4_47*tb4_48 + tb4_49*w3_0;
  const T a4_0 = a3_0 + al3_1*tb4_36 - al3_2*tb4_35 - tb4_60*tb4_68 + tb4_61*w3_1 + tb4_67*w3_1 - tb4_69*w3_2;
  const T a4_1 = a3_1 - al3_0*tb4_36 + al3_2*tb4_34 + tb4_54*w3_2 + tb4_58*tb4_68 - tb4_61*w3_0 - tb4_67*w3_0;
  const T a4_2 = a3_2 + al3_0*tb4_35 - al3_1*tb4_34 - tb4_54*w3_1 - 2.0*tb4_58*w3_1 + 2.0*tb4_60*w3_0 + tb4_69*w3_0;
  const T RBP4_0_0 = tb4_70;
  const T RBP4_0_1 = tb4_71;
  const T RBP4_0_2 = tb4_72;
  const T RBP4_1_0 = -tb4_21;
  const T RBP4_1_1 = tb4_23;
  const T RBP4_1_2 = tb4_22;
  const T RBP4_2_0 = tb4_73;
  const T RBP4_2_1 = tb4_74;
  const T RBP4_2_2 = tb4_75;
  const T rP4_0_0 = tb4_31;
  const T rP4_1_0 = tb4_32;
  const T rP4_2_0 = tb4_33;
  const T Tm4_0_0 = jphi5_0_0*tb4_70;
  const T Tm4_0_2 = jphi5_1_2*tb4_71;
  const T Tm4_0_3 = jphi5_1_3*tb4_71;
  const T Tm4_0_4 = jphi5_2_4*tb4_72;
  const T Tm4_0_5 = jphi5_2_5*tb4_72;
  const T Tm4_1_0 = -jphi5_0_0*tb4_21;
  const T Tm4_1_2 = jphi5_1_2*tb4_23;
  const T Tm4_1_3 = jphi5_1_3*tb4_23;
  const T Tm4_1_4 = jphi5_2_4*tb4_22;
  const T Tm4_1_5 = jphi5_2_5*tb4_22;
  const T Tm4_2_0 = jphi5_0_0*tb4_73;
  const T Tm4_2_2 = jphi5_1_2*tb4_74;
  const T Tm4_2_3 = jphi5_1_3*tb4_74;
  const T Tm4_2_4 = jphi5_2_4*tb4_75;
  const T Tm4_2_5 = jphi5_2_5*tb4_75;
  const T Tm4_3_1 = jpsi5_0_1*tb4_70;
  const T Tm4_3_2 = jpsi5_2_2*tb4_76 - jpsi5_2_2*tb4_77 + jpsi5_2_2*tb4_78;
  const T Tm4_3_3 = jpsi5_2_3*tb4_76 - jpsi5_2_3*tb4_77 + jpsi5_2_3*tb4_78;
  const T Tm4_3_4 = jpsi5_1_4*tb4_79 + jpsi5_1_4*tb4_80;
  const T Tm4_3_5 = jpsi5_1_5*tb4_79 + jpsi5_1_5*tb4_80;
  const T Tm4_4_1 = -jpsi5_0_1*tb4_21;
  const T Tm4_4_2 = jpsi5_2_2*tb4_22*tb4_4*tb4_5 - jpsi5_2_2*tb4_81 - jpsi5_2_2*tb4_82;
  const T Tm4_4_3 = jpsi5_2_3*tb4_22*tb4_4*tb4_5 - jpsi5_2_3*tb4_81 - jpsi5_2_3*tb4_82;
  const T Tm4_4_4 = jpsi5_1_4*tb4_83 + jpsi5_1_4*tb4_84;
  const T Tm4_4_5 = jpsi5_1_5*tb4_83 + jpsi5_1_5*tb4_84;
  const T Tm4_5_1 = jpsi5_0_1*tb4_73;
  const T Tm4_5_2 = jpsi5_2_2*tb4_85 + jpsi5_2_2*tb4_86 - jpsi5_2_2*tb4_87;
  const T Tm4_5_3 = jpsi5_2_3*tb4_85 + jpsi5_2_3*tb4_86 - jpsi5_2_3*tb4_87;
  const T Tm4_5_4 = jpsi5_1_4*tb4_88 + jpsi5_1_4*tb4_89;
  const T Tm4_5_5 = jpsi5_1_5*tb4_88 + jpsi5_1_5*tb4_89;
  out.R_WB[4](0, 0) = R4_00;
  out.R_WB[4](0, 1) = R4_01;
  out.R_WB[4](0, 2) = R4_02;
  out.R_WB[4](1, 0) = R4_10;
  out.R_WB[4](1, 1) = R4_11;
  out.R_WB[4](1, 2) = R4_12;
  out.R_WB[4](2, 0) = R4_20;
  out.R_WB[4](2, 1) = R4_21;
  out.R_WB[4](2, 2) = R4_22;
  out.p_WBo[4][0] = p4_0;
  out.p_WBo[4][1] = p4_1;
  out.p_WBo[4][2] = p4_2;
  out.w_WB[4][0] = w4_0;
  out.w_WB[4][1] = w4_1;
  out.w_WB[4][2] = w4_2;
  out.v_WBo[4][0] = v4_0;
  out.v_WBo[4][1] = v4_1;
  out.v_WBo[4][2] = v4_2;
  out.a_bias[4][0] = a4_0;
  out.a_bias[4][1] = a4_1;
  out.a_bias[4][2] = a4_2;
  out.alpha_bias[4][0] = al4_0;
  out.alpha_bias[4][1] = al4_1;
  out.alpha_bias[4][2] = al4_2;
  out.S[4](0, 0) = 0;
  out.S[4](1, 0) = 0;
  out.S[4](2, 0) = 0;
  out.S[4](3, 0) = 0;
  out.S[4](4, 0) = 1.0;
  out.S[4](5, 0) = 0;
  out.R_BP[4](0, 0) = RBP4_0_0;
  out.R_BP[4](0, 1) = RBP4_0_1;
  out.R_BP[4](0, 2) = RBP4_0_2;
  out.R_BP[4](1, 0) = RBP4_1_0;
  out.R_BP[4](1, 1) = RBP4_1_1;
  out.R_BP[4](1, 2) = RBP4_1_2;
  out.R_BP[4](2, 0) = RBP4_2_0;
  out.R_BP[4](2, 1) = RBP4_2_1;
  out.R_BP[4](2, 2) = RBP4_2_2;
  out.p_PoBo_P[4][0] = rP4_0_0;
  out.p_PoBo_P[4][1] = rP4_1_0;
  out.p_PoBo_P[4][2] = rP4_2_0;
  out.Tm[4](0, 0) = Tm4_0_0;
  out.Tm[4](1, 0) = Tm4_1_0;
  out.Tm[4](2, 0) = Tm4_2_0;
  out.Tm[4](3, 0) = 0;
  out.Tm[4](4, 0) = 0;
  out.Tm[4](5, 0) = 0;
  out.Tm[4](0, 1) = 0;
  out.Tm[4](1, 1) = 0;
  out.Tm[4](2, 1) = 0;
  out.Tm[4](3, 1) = Tm4_3_1;
  out.Tm[4](4, 1) = Tm4_4_1;
  out.Tm[4](5, 1) = Tm4_5_1;
  out.Tm[4](0, 2) = Tm4_0_2;
  out.Tm[4](1, 2) = Tm4_1_2;
  out.Tm[4](2, 2) = Tm4_2_2;
  out.Tm[4](3, 2) = Tm4_3_2;
  out.Tm[4](4, 2) = Tm4_4_2;
  out.Tm[4](5, 2) = Tm4_5_2;
  out.Tm[4](0, 3) = Tm4_0_3;
  out.Tm[4](1, 3) = Tm4_1_3;
  out.Tm[4](2, 3) = Tm4_2_3;
  out.Tm[4](3, 3) = Tm4_3_3;
  out.Tm[4](4, 3) = Tm4_4_3;
  out.Tm[4](5, 3) = Tm4_5_3;
  out.Tm[4](0, 4) = Tm4_0_4;
  out.Tm[4](1, 4) = Tm4_1_4;
  out.Tm[4](2, 4) = Tm4_2_4;
  out.Tm[4](3, 4) = Tm4_3_4;
  out.Tm[4](4, 4) = Tm4_4_4;
  out.Tm[4](5, 4) = Tm4_5_4;
  out.Tm[4](0, 5) = Tm4_0_5;
  out.Tm[4](1, 5) = Tm4_1_5;
  out.Tm[4](2, 5) = Tm4_2_5;
  out.Tm[4](3, 5) = Tm4_3_5;
  out.Tm[4](4, 5) = Tm4_4_5;
  out.Tm[4](5, 5) = Tm4_5_5;
}

}  // namespace kinematics_steps

template <class T>
void GeneratedModel::kinematics(double, const T* q, const T* y, KinematicsT<T>& out) const {
  const kinematics_steps::Samples samples{};
  out.u[0] = y[0];
  out.u[1] = y[1];
  out.u[2] = y[2];
  out.u[3] = y[3];
  out.u[4] = y[4];
  out.u[5] = y[5];
  out.u[6] = y[6];
  out.u[7] = y[7];
  out.u[8] = y[8];
  out.u[9] = y[9];
  out.u[10] = y[10];
  out.u[11] = y[11];
  out.u[12] = y[12];
  out.u[13] = y[13];
  out.u[14] = y[14];
  out.u[15] = y[15];
  out.u[16] = y[16];
  out.u[17] = y[17];
  out.u[18] = y[18];
  out.u[19] = y[19];
  out.u[20] = y[20];
  out.u[21] = y[21];
  out.u[22] = y[22];
  out.u[23] = y[23];
  out.u[24] = y[24];
  out.u[25] = y[25];
  out.u[26] = y[26];
  out.u[27] = y[27];
  out.u[28] = y[28];
  out.u[29] = y[29];
  out.u[30] = y[30];
  out.u[31] = y[31];
  out.u[32] = y[32];
  out.u[33] = y[33];
  out.u[34] = y[34];
  kinematics_steps::body0<T>(mb_, q, samples, out);
  kinematics_steps::body1<T>(mb_, q, samples, out);
  kinematics_steps::body2<T>(mb_, q, samples, out);
  kinematics_steps::body3<T>(mb_, q, samples, out);
  kinematics_steps::body4<T>(mb_, q, samples, out);
}

template void GeneratedModel::kinematics<double>(double, const double*, const double*, KinematicsT<double>&) const;
template void GeneratedModel::kinematics<Dual>(double, const Dual*, const Dual*, KinematicsT<Dual>&) const;

}  // namespace kanegen::generated::flexible_chain
