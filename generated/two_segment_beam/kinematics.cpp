// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: two_segment_beam
// Model content hash (SHA-256): 0e51961569186d3cbc34ce84d67cff7f4865f0d08ed14765f8bc5fd90b126eef
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 0 (before CSE 0), dynamics 0
#include "two_segment_beam/kinematics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kanegen::generated::two_segment_beam {

GeneratedModel::GeneratedModel(const MultibodyModel& mb) : mb_(mb) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("generated code for model 'two_segment_beam': ") + what + " differs");
  };
  require(static_cast<int>(mb.bodies.size()) == 1, "number of bodies");
  require(static_cast<int>(mb.loads.size()) == 1, "number of applied loads");
  require(mb.gravity == Vec3(0.0, 0.0, 0.0), "gravity");
  require(mb.geometric_stiffening == true, "geometric_stiffening option");
  require(mb.nq == 12, "nq");
  require(mb.nu == 12, "nu");
  require(mb.ny == 12, "ny");
  require(mb.np == 0, "np");
  require(mb.loads[0].body == 1 && mb.loads[0].kind == LoadKind::Force && mb.loads[0].frame == LoadFrame::Body && (mb.loads[0].profile != nullptr) == true, "applied load 1 (body, force or torque, frame, profile)");
  require(mb.bodies[0].parent == 0 && mb.bodies[0].n_modes == 12 && mb.bodies[0].flexible == true && mb.bodies[0].quaternion == false, "body 1 (beam): parent, modes, kind, quaternion");
  require(mb.bodies[0].joint_on_beam == false && mb.bodies[0].angles.size() == 0 && mb.bodies[0].translations.size() == 0, "body 1 (beam): joint structure");
  require(mb.bodies[0].modal_coord == 0 && mb.bodies[0].modal_speed == 0, "body 1 (beam): modal coordinates");
  require(mb.bodies[0].membrane.size() == 16 && (mb.bodies[0].modal->damping.size() == 12) == true, "body 1 (beam): membrane elements, damping");
}

void GeneratedModel::kinematics(double t, const double* q, const double* y, Kinematics& out) const {
  (void)t;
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
  (void)q;

  // Body 1 (beam): 0 operations.
  out.R_WB[0](0, 0) = 1.0;
  out.R_WB[0](0, 1) = 0;
  out.R_WB[0](0, 2) = 0;
  out.R_WB[0](1, 0) = 0;
  out.R_WB[0](1, 1) = 1.0;
  out.R_WB[0](1, 2) = 0;
  out.R_WB[0](2, 0) = 0;
  out.R_WB[0](2, 1) = 0;
  out.R_WB[0](2, 2) = 1.0;
  out.p_WBo[0][0] = 0;
  out.p_WBo[0][1] = 0;
  out.p_WBo[0][2] = 0;
  out.w_WB[0][0] = 0;
  out.w_WB[0][1] = 0;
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
  out.W[0].setZero();
  out.V[0].setZero();
}

}  // namespace kanegen::generated::two_segment_beam
