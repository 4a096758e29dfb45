// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: flexible_tree_walk_loop
// Model content hash (SHA-256): cd9fe336818937b7a41ef5e3508b7beafcffffc9d3e2d9a4a551f1f705feb64a
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 724 (before CSE 6286), dynamics 5585
#include "flexible_tree_walk_loop/kinematics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "kanegen/engine/zero_pattern.hpp"

namespace kanegen::generated::flexible_tree_walk_loop {

GeneratedModel::GeneratedModel(const MultibodyModel& mb) : mb_(mb) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("generated code for model 'flexible_tree_walk_loop': ") + what + " differs");
  };
  require(static_cast<int>(mb.bodies.size()) == 4, "number of bodies");
  require(static_cast<int>(mb.loads.size()) == 0, "number of applied loads");
  require(mb.gravity == Vec3(0.0, 0.0, -9.81), "gravity");
  require(mb.nq == 14, "nq");
  require(mb.nu == 15, "nu");
  require(mb.ny == 14, "ny");
  require(mb.np == 1, "np");
  require(mb.bodies[0].invariants && invariant_pattern_within(*mb.bodies[0].invariants,
          "001000000001100010001"),
          "body 1 (hub): inertia invariants non-zero where the generated code leaves them out");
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
          "body 2 (beam1): inertia invariants non-zero where the generated code leaves them out");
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
          "body 3 (beam2): inertia invariants non-zero where the generated code leaves them out");
  require(mb.bodies[3].invariants && invariant_pattern_within(*mb.bodies[3].invariants,
          "100100000000100010001"),
          "body 4 (tip): inertia invariants non-zero where the generated code leaves them out");
  require(second_moments_symmetric(*mb.bodies[1].invariants),
          "body 2 (beam1): inertia invariants X2_sr not exactly X2_rs^T, which the generated code assumes");
  require(mb.bodies[1].modal && pattern_within(zero_pattern(mb.bodies[1].modal->K),
          "100000010000001000000100000010000001"),
          "body 2 (beam1): modal stiffness non-zero where the generated code leaves it out");
  require(mb.bodies[1].modal->G_axial.size() == 1, "body 2 (beam1): number of axial G matrices");
  require(pattern_within(zero_pattern(mb.bodies[1].modal->G_axial[0]),
          "000000000000001100001100000011000011"),
          "body 2 (beam1): axial G matrix 0 non-zero where the generated code leaves it out");
  require(second_moments_symmetric(*mb.bodies[2].invariants),
          "body 3 (beam2): inertia invariants X2_sr not exactly X2_rs^T, which the generated code assumes");
  require(mb.bodies[2].modal && pattern_within(zero_pattern(mb.bodies[2].modal->K),
          "100000010000001000000100000010000001"),
          "body 3 (beam2): modal stiffness non-zero where the generated code leaves it out");
  require(mb.bodies[2].modal->G_axial.size() == 1, "body 3 (beam2): number of axial G matrices");
  require(pattern_within(zero_pattern(mb.bodies[2].modal->G_axial[0]),
          "000000000000001100001100000011000011"),
          "body 3 (beam2): axial G matrix 0 non-zero where the generated code leaves it out");
  require(mb.bodies[0].parent == 0 && mb.bodies[0].n_modes == 0 && mb.bodies[0].flexible == false && mb.bodies[0].quaternion == false, "body 1 (hub): parent, modes, kind, quaternion");
  require(mb.bodies[0].joint_on_beam == false && mb.bodies[0].angles.size() == 1 && mb.bodies[0].translations.size() == 1, "body 1 (hub): joint structure");
  require(mb.bodies[0].angles[0].axis == 2 && mb.bodies[0].angles[0].mode == DofMode::Free && mb.bodies[0].angles[0].coord == 0 && mb.bodies[0].angles[0].speed == 0, "body 1 (hub): hub_joint.r3");
  require(mb.bodies[0].translations[0].axis == 1 && mb.bodies[0].translations[0].mode == DofMode::Prescribed && mb.bodies[0].translations[0].coord == -1 && mb.bodies[0].translations[0].speed == 2, "body 1 (hub): hub_joint.t2");
  require(mb.bodies[1].parent == 1 && mb.bodies[1].n_modes == 6 && mb.bodies[1].flexible == true && mb.bodies[1].quaternion == false, "body 2 (beam1): parent, modes, kind, quaternion");
  require(mb.bodies[1].joint_on_beam == false && mb.bodies[1].angles.size() == 0 && mb.bodies[1].translations.size() == 0, "body 2 (beam1): joint structure");
  require(mb.bodies[1].modal_coord == 2 && mb.bodies[1].modal_speed == 3, "body 2 (beam1): modal coordinates");
  require(mb.bodies[1].modal->membrane.size() == 5 && mb.bodies[1].modal->damping.size() == 6 && (mb.bodies[1].modal->damping.cwiseAbs().maxCoeff() > 0.0) == false, "body 2 (beam1): membrane elements, damping");
  require(mb.bodies[2].parent == 2 && mb.bodies[2].n_modes == 6 && mb.bodies[2].flexible == true && mb.bodies[2].quaternion == false, "body 3 (beam2): parent, modes, kind, quaternion");
  require(mb.bodies[2].joint_on_beam == true && mb.bodies[2].angles.size() == 1 && mb.bodies[2].translations.size() == 0, "body 3 (beam2): joint structure");
  require(mb.bodies[2].modal_coord == 8 && mb.bodies[2].modal_speed == 9, "body 3 (beam2): modal coordinates");
  require(mb.bodies[2].modal->membrane.size() == 4 && mb.bodies[2].modal->damping.size() == 6 && (mb.bodies[2].modal->damping.cwiseAbs().maxCoeff() > 0.0) == false, "body 3 (beam2): membrane elements, damping");
  require(mb.bodies[2].angles[0].axis == 1 && mb.bodies[2].angles[0].mode == DofMode::Free && mb.bodies[2].angles[0].coord == 1 && mb.bodies[2].angles[0].speed == 1, "body 3 (beam2): elbow.r2");
  require(mb.bodies[2].joint_shape.phi(0, 1) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 2) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 3) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 4) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(0, 5) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 0) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 1) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 4) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(1, 5) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 0) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 1) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 2) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.phi(2, 3) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 0) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 2) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 3) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 4) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(0, 5) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 0) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 1) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 2) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(1, 3) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 0) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 1) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 4) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[2].joint_shape.psi(2, 5) == 0.0, "body 3 (beam2): zero pattern of the connection-point shape");
  require(mb.bodies[3].parent == 3 && mb.bodies[3].n_modes == 0 && mb.bodies[3].flexible == false && mb.bodies[3].quaternion == false, "body 4 (tip): parent, modes, kind, quaternion");
  require(mb.bodies[3].joint_on_beam == true && mb.bodies[3].angles.size() == 0 && mb.bodies[3].translations.size() == 0, "body 4 (tip): joint structure");
  require(mb.bodies[3].joint_shape.phi(0, 1) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(0, 2) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(0, 3) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(0, 4) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(0, 5) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(1, 0) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(1, 1) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(1, 4) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(1, 5) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(2, 0) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(2, 1) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(2, 2) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.phi(2, 3) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 0) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 2) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 3) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 4) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(0, 5) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(1, 0) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(1, 1) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(1, 2) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(1, 3) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(2, 0) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(2, 1) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(2, 4) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  require(mb.bodies[3].joint_shape.psi(2, 5) == 0.0, "body 4 (tip): zero pattern of the connection-point shape");
  {  // body 2's G_j for membrane_products(), [row][column][mode]
    const BeamModalData& md = *mb.bodies[1].modal;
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
  {  // body 3's G_j for membrane_products(), [row][column][mode]
    const BeamModalData& md = *mb.bodies[2].modal;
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

// Body 3 (beam2): 359 operations.
template <class T>
void body2([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  [[maybe_unused]] const ProfileSample& ps_tr1_0 = samples.ps_tr1_0;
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
  const T q_1 = q[1];
  const T q_2 = q[2];
  const T q_3 = q[3];
  const T q_4 = q[4];
  const T q_5 = q[5];
  const T q_6 = q[6];
  const T q_7 = q[7];
  const T u_1 = out.u[1];
  const T u_3 = out.u[3];
  const T u_4 = out.u[4];
  const T u_5 = out.u[5];
  const T u_6 = out.u[6];
  const T u_7 = out.u[7];
  const T u_8 = out.u[8];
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
  const T tb2_1 = jpsi3_1_4*q_6 + jpsi3_1_5*q_7;
  const T tb2_2 = sin(tb2_1);
  const T tb2_3 = jpsi3_0_1*q_3;
  const T tb2_4 = cos(tb2_3);
  const T tb2_5 = cos(tb2_1);
  const T tb2_6 = tb2_4*tb2_5;
  const T tb2_7 = sin(tb2_3);
  const T tb2_8 = tb2_5*tb2_7;
  const T tb2_9 = R1_00*tb2_2 - R1_01*tb2_8 + R1_02*tb2_6;
  const T tb2_10 = cos(q_1);
  const T tb2_11 = jpsi3_2_2*q_4 + jpsi3_2_3*q_5;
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
  const T tb2_35 = tb2_34 + 1.4;
  const T tb2_36 = jphi3_1_2*q_4 + jphi3_1_3*q_5;
  const T tb2_37 = jphi3_2_4*q_6 + jphi3_2_5*q_7;
  const T tb2_38 = R1_00*tb2_35 + R1_01*tb2_36 + R1_02*tb2_37;
  const T tb2_39 = R1_10*tb2_35 + R1_11*tb2_36 + R1_12*tb2_37;
  const T tb2_40 = tb2_26*u_1;
  const T tb2_41 = jpsi3_0_1*u_4;
  const T tb2_42 = jpsi3_2_2*u_5 + jpsi3_2_3*u_6;
  const T tb2_43 = tb2_2*tb2_42 + tb2_41;
  const T tb2_44 = jpsi3_1_4*u_7 + jpsi3_1_5*u_8;
  const T tb2_45 = tb2_44*tb2_7;
  const T tb2_46 = tb2_42*tb2_6 + tb2_45;
  const T tb2_47 = tb2_4*tb2_44;
  const T tb2_48 = -tb2_42*tb2_8 + tb2_47;
  const T tb2_49 = R1_00*tb2_43 + R1_01*tb2_48 + R1_02*tb2_46;
  const T tb2_50 = tb2_29*u_1;
  const T tb2_51 = R1_10*tb2_43 + R1_11*tb2_48 + R1_12*tb2_46;
  const T tb2_52 = tb2_33*u_1;
  const T tb2_53 = -tb2_30*tb2_42 - 0.29552020666133955*tb2_41 + 0.955336489125606*tb2_42*tb2_6 + 0.955336489125606*tb2_45 + w1_2;
  const T tb2_54 = jphi3_0_0*u_3;
  const T tb2_55 = jphi3_1_2*u_5 + jphi3_1_3*u_6;
  const T tb2_56 = jphi3_2_4*u_7;
  const T tb2_57 = jphi3_2_5*u_8;
  const T tb2_58 = tb2_56 + tb2_57;
  const T tb2_59 = R1_00*tb2_54 + R1_01*tb2_55 + R1_02*tb2_58;
  const T tb2_60 = R1_10*tb2_54 + R1_11*tb2_55 + R1_12*tb2_58;
  const T tb2_61 = tb2_44*tb2_5;
  const T tb2_62 = tb2_42*((tb2_4)*(tb2_4)*tb2_61 + tb2_61*(tb2_7)*(tb2_7));
  const T tb2_63 = -tb2_41*tb2_45 + tb2_42*(tb2_2*tb2_44*tb2_7 - tb2_41*tb2_6);
  const T tb2_64 = tb2_41*tb2_47;
  const T tb2_65 = tb2_42*(-tb2_2*tb2_47 - tb2_41*tb2_8);
  const T tb2_66 = tb2_64 + tb2_65;
  const T tb2_67 = 2.0*w1_2;
  const T tb2_68 = (w1_2)*(w1_2);
  const T tb2_69 = -tb2_0*tb2_2 + tb2_10*tb2_12*tb2_5;
  const T tb2_70 = tb2_0*tb2_8 + tb2_10*tb2_17;
  const T tb2_71 = -tb2_0*tb2_6 + tb2_10*tb2_20;
  const T tb2_72 = tb2_0*tb2_13 + tb2_10*tb2_2;
  const T tb2_73 = tb2_0*tb2_17 - tb2_10*tb2_8;
  const T tb2_74 = tb2_0*tb2_20 + tb2_10*tb2_6;
  const T tb2_75 = tb2_2*tb2_69;
  const T tb2_76 = tb2_70*tb2_8;
  const T tb2_77 = tb2_6*tb2_71;
  const T tb2_78 = tb2_4*tb2_70;
  const T tb2_79 = tb2_7*tb2_71;
  const T tb2_80 = tb2_2*tb2_22;
  const T tb2_81 = tb2_25*tb2_8;
  const T tb2_82 = tb2_24*tb2_7;
  const T tb2_83 = tb2_25*tb2_4;
  const T tb2_84 = tb2_2*tb2_72;
  const T tb2_85 = tb2_6*tb2_74;
  const T tb2_86 = tb2_73*tb2_8;
  const T tb2_87 = tb2_7*tb2_74;
  const T tb2_88 = tb2_4*tb2_73;
  const T R2_00 = -tb2_0*tb2_9 + tb2_10*tb2_21;
  const T R2_01 = tb2_26;
  const T R2_02 = tb2_0*tb2_21 + tb2_10*tb2_9;
  const T R2_10 = -tb2_0*tb2_27 + tb2_10*tb2_28;
  const T R2_11 = tb2_29;
  const T R2_12 = tb2_0*tb2_28 + tb2_10*tb2_27;
  const T R2_20 = -tb2_0*tb2_31 + tb2_10*tb2_32;
  const T R2_21 = tb2_33;
  const T R2_22 = tb2_0*tb2_32 + tb2_10*tb2_31;
  const T p2_0 = p1_0 + tb2_38;
  const T p2_1 = p1_1 + tb2_39;
  const T p2_2 = 0.955336489125606*jphi3_2_4*q_6 + 0.955336489125606*jphi3_2_5*q_7 - 0.29552020666133955*tb2_34 - 0.41372828932587535;
  const T w2_0 = tb2_40 + tb2_49;
  const T w2_1 = tb2_50 + tb2_51;
  const T w2_2 = tb2_52 + tb2_53;
  const T v2_0 = -tb2_39*w1_2 + tb2_59 + v1_0;
  const T v2_1 = tb2_38*w1_2 + tb2_60 + v1_1;
  const T v2_2 = -0.29552020666133955*tb2_54 + 0.955336489125606*tb2_56 + 0.955336489125606*tb2_57;
  const T al2_0 = R1_00*tb2_62 + R1_01*tb2_63 + R1_02*tb2_66 - tb2_50*tb2_53 + tb2_51*tb2_52 - tb2_51*w1_2;
  const T al2_1 = R1_10*tb2_62 + R1_11*tb2_63 + R1_12*tb2_66 + tb2_40*tb2_53 - tb2_49*tb2_52 + tb2_49*w1_2;
  const T al2_2 = -tb2_40*tb2_51 + tb2_49*tb2_50 - 0.29552020666133955*tb2_62 + 0.955336489125606*tb2_64 + 0.955336489125606*tb2_65;
  const T a2_0 = a1_0 - tb2_38*tb2_68 - tb2_60*tb2_67;
  const T a2_1 = a1_1 - tb2_39*tb2_68 + tb2_59*tb2_67;
  const T RBP2_0_0 = tb2_69;
  const T RBP2_0_1 = tb2_70;
  const T RBP2_0_2 = tb2_71;
  const T RBP2_1_0 = -tb2_22;
  const T RBP2_1_1 = tb2_25;
  const T RBP2_1_2 = tb2_24;
  const T RBP2_2_0 = tb2_72;
  const T RBP2_2_1 = tb2_73;
  const T RBP2_2_2 = tb2_74;
  const T rP2_0_0 = tb2_35;
  const T rP2_1_0 = tb2_36;
  const T rP2_2_0 = tb2_37;
  const T Tm2_0_0 = jphi3_0_0*tb2_69;
  const T Tm2_0_2 = jphi3_1_2*tb2_70;
  const T Tm2_0_3 = jphi3_1_3*tb2_70;
  const T Tm2_0_4 = jphi3_2_4*tb2_71;
  const T Tm2_0_5 = jphi3_2_5*tb2_71;
  const T Tm2_1_0 = -jphi3_0_0*tb2_22;
  const T Tm2_1_2 = jphi3_1_2*tb2_25;
  const T Tm2_1_3 = jphi3_1_3*tb2_25;
  const T Tm2_1_4 = jphi3_2_4*tb2_24;
  const T Tm2_1_5 = jphi3_2_5*tb2_24;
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
  const T Tm2_4_1 = -jpsi3_0_1*tb2_22;
  const T Tm2_4_2 = jpsi3_2_2*tb2_24*tb2_4*tb2_5 - jpsi3_2_2*tb2_80 - jpsi3_2_2*tb2_81;
  const T Tm2_4_3 = jpsi3_2_3*tb2_24*tb2_4*tb2_5 - jpsi3_2_3*tb2_80 - jpsi3_2_3*tb2_81;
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

// Body 4 (tip): 346 operations.
template <class T>
void body3([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  [[maybe_unused]] const ProfileSample& ps_tr1_0 = samples.ps_tr1_0;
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
  const T q_8 = q[8];
  const T q_9 = q[9];
  const T q_10 = q[10];
  const T q_11 = q[11];
  const T q_12 = q[12];
  const T q_13 = q[13];
  const T u_9 = out.u[9];
  const T u_10 = out.u[10];
  const T u_11 = out.u[11];
  const T u_12 = out.u[12];
  const T u_13 = out.u[13];
  const T u_14 = out.u[14];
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
  const T tb3_0 = jpsi4_1_4*q_12 + jpsi4_1_5*q_13;
  const T tb3_1 = cos(tb3_0);
  const T tb3_2 = jpsi4_2_2*q_10 + jpsi4_2_3*q_11;
  const T tb3_3 = cos(tb3_2);
  const T tb3_4 = tb3_1*tb3_3;
  const T tb3_5 = jpsi4_0_1*q_9;
  const T tb3_6 = cos(tb3_5);
  const T tb3_7 = sin(tb3_2);
  const T tb3_8 = tb3_6*tb3_7;
  const T tb3_9 = sin(tb3_0);
  const T tb3_10 = sin(tb3_5);
  const T tb3_11 = tb3_10*tb3_3;
  const T tb3_12 = tb3_11*tb3_9 + tb3_8;
  const T tb3_13 = tb3_10*tb3_7;
  const T tb3_14 = tb3_13 - tb3_3*tb3_6*tb3_9;
  const T tb3_15 = tb3_1*tb3_7;
  const T tb3_16 = tb3_11 + tb3_8*tb3_9;
  const T tb3_17 = -tb3_13*tb3_9 + tb3_3*tb3_6;
  const T tb3_18 = tb3_1*tb3_6;
  const T tb3_19 = tb3_1*tb3_10;
  const T tb3_20 = jphi4_0_0*q_8 + 1.5;
  const T tb3_21 = jphi4_1_2*q_10 + jphi4_1_3*q_11;
  const T tb3_22 = jphi4_2_4*q_12 + jphi4_2_5*q_13;
  const T tb3_23 = R2_00*tb3_20 + R2_01*tb3_21 + R2_02*tb3_22;
  const T tb3_24 = R2_10*tb3_20 + R2_11*tb3_21 + R2_12*tb3_22;
  const T tb3_25 = R2_20*tb3_20 + R2_21*tb3_21 + R2_22*tb3_22;
  const T tb3_26 = jpsi4_0_1*u_10;
  const T tb3_27 = jpsi4_2_2*u_11 + jpsi4_2_3*u_12;
  const T tb3_28 = tb3_26 + tb3_27*tb3_9;
  const T tb3_29 = jpsi4_1_4*u_13 + jpsi4_1_5*u_14;
  const T tb3_30 = tb3_10*tb3_29;
  const T tb3_31 = tb3_18*tb3_27 + tb3_30;
  const T tb3_32 = tb3_29*tb3_6;
  const T tb3_33 = -tb3_19*tb3_27 + tb3_32;
  const T tb3_34 = R2_00*tb3_28 + R2_01*tb3_33 + R2_02*tb3_31;
  const T tb3_35 = R2_10*tb3_28 + R2_11*tb3_33 + R2_12*tb3_31;
  const T tb3_36 = R2_20*tb3_28 + R2_21*tb3_33 + R2_22*tb3_31;
  const T tb3_37 = -tb3_24*w2_2 + tb3_25*w2_1;
  const T tb3_38 = jphi4_0_0*u_9;
  const T tb3_39 = jphi4_1_2*u_11 + jphi4_1_3*u_12;
  const T tb3_40 = jphi4_2_4*u_13 + jphi4_2_5*u_14;
  const T tb3_41 = R2_00*tb3_38 + R2_01*tb3_39 + R2_02*tb3_40;
  const T tb3_42 = tb3_25*w2_0;
  const T tb3_43 = R2_10*tb3_38 + R2_11*tb3_39 + R2_12*tb3_40;
  const T tb3_44 = -tb3_23*w2_1 + tb3_24*w2_0;
  const T tb3_45 = R2_20*tb3_38 + R2_21*tb3_39 + R2_22*tb3_40;
  const T tb3_46 = (tb3_10)*(tb3_10);
  const T tb3_47 = tb3_1*tb3_29;
  const T tb3_48 = (tb3_6)*(tb3_6);
  const T tb3_49 = tb3_27*(tb3_46*tb3_47 + tb3_47*tb3_48);
  const T tb3_50 = -tb3_26*tb3_30 + tb3_27*(tb3_10*tb3_29*tb3_9 - tb3_18*tb3_26);
  const T tb3_51 = tb3_26*tb3_32 + tb3_27*(-tb3_19*tb3_26 - tb3_32*tb3_9);
  const T tb3_52 = 2.0*tb3_45;
  const T tb3_53 = 2.0*w2_2;
  const T tb3_54 = tb3_23*w2_2 - tb3_42;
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
  const T tb3_65 = (tb3_1)*(tb3_1);
  const T tb3_66 = jpsi4_2_2*tb3_65;
  const T tb3_67 = jpsi4_2_3*tb3_65;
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
  const T w3_0 = tb3_34 + w2_0;
  const T w3_1 = tb3_35 + w2_1;
  const T w3_2 = tb3_36 + w2_2;
  const T v3_0 = tb3_37 + tb3_41 + v2_0;
  const T v3_1 = tb3_23*w2_2 - tb3_42 + tb3_43 + v2_1;
  const T v3_2 = tb3_44 + tb3_45 + v2_2;
  const T al3_0 = R2_00*tb3_49 + R2_01*tb3_50 + R2_02*tb3_51 + al2_0 - tb3_35*w2_2 + tb3_36*w2_1;
  const T al3_1 = R2_10*tb3_49 + R2_11*tb3_50 + R2_12*tb3_51 + al2_1 + tb3_34*w2_2 - tb3_36*w2_0;
  const T al3_2 = R2_20*tb3_49 + R2_21*tb3_50 + R2_22*tb3_51 + al2_2 - tb3_34*w2_1 + tb3_35*w2_0;
  const T a3_0 = a2_0 + al2_1*tb3_25 - al2_2*tb3_24 - tb3_43*tb3_53 + tb3_44*w2_1 + tb3_52*w2_1 - tb3_54*w2_2;
  const T a3_1 = a2_1 - al2_0*tb3_25 + al2_2*tb3_23 + tb3_37*w2_2 + tb3_41*tb3_53 - tb3_44*w2_0 - tb3_52*w2_0;
  const T a3_2 = al2_0*tb3_24 - al2_1*tb3_23 - tb3_37*w2_1 - 2.0*tb3_41*w2_1 + 2.0*tb3_43*w2_0 + tb3_54*w2_0;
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
  const T Tm3_0_2 = jphi4_1_2*tb3_12;
  const T Tm3_0_3 = jphi4_1_3*tb3_12;
  const T Tm3_0_4 = jphi4_2_4*tb3_14;
  const T Tm3_0_5 = jphi4_2_5*tb3_14;
  const T Tm3_1_0 = -jphi4_0_0*tb3_15;
  const T Tm3_1_2 = jphi4_1_2*tb3_17;
  const T Tm3_1_3 = jphi4_1_3*tb3_17;
  const T Tm3_1_4 = jphi4_2_4*tb3_16;
  const T Tm3_1_5 = jphi4_2_5*tb3_16;
  const T Tm3_2_0 = jphi4_0_0*tb3_9;
  const T Tm3_2_2 = -jphi4_1_2*tb3_19;
  const T Tm3_2_3 = -jphi4_1_3*tb3_19;
  const T Tm3_2_4 = jphi4_2_4*tb3_18;
  const T Tm3_2_5 = jphi4_2_5*tb3_18;
  const T Tm3_3_1 = jpsi4_0_1*tb3_4;
  const T Tm3_3_2 = jpsi4_2_2*tb3_55 + jpsi4_2_2*tb3_56 - jpsi4_2_2*tb3_57;
  const T Tm3_3_3 = jpsi4_2_3*tb3_55 + jpsi4_2_3*tb3_56 - jpsi4_2_3*tb3_57;
  const T Tm3_3_4 = jpsi4_1_4*tb3_58 + jpsi4_1_4*tb3_59;
  const T Tm3_3_5 = jpsi4_1_5*tb3_58 + jpsi4_1_5*tb3_59;
  const T Tm3_4_1 = -jpsi4_0_1*tb3_15;
  const T Tm3_4_2 = jpsi4_2_2*tb3_1*tb3_16*tb3_6 - jpsi4_2_2*tb3_60 - jpsi4_2_2*tb3_61;
  const T Tm3_4_3 = jpsi4_2_3*tb3_1*tb3_16*tb3_6 - jpsi4_2_3*tb3_60 - jpsi4_2_3*tb3_61;
  const T Tm3_4_4 = jpsi4_1_4*tb3_62 + jpsi4_1_4*tb3_63;
  const T Tm3_4_5 = jpsi4_1_5*tb3_62 + jpsi4_1_5*tb3_63;
  const T Tm3_5_1 = jpsi4_0_1*tb3_9;
  const T Tm3_5_2 = jpsi4_2_2*tb3_64 + tb3_46*tb3_66 + tb3_48*tb3_66;
  const T Tm3_5_3 = jpsi4_2_3*tb3_64 + tb3_46*tb3_67 + tb3_48*tb3_67;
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
  out.Tm[3](5, 4) = 0;
  out.Tm[3](0, 5) = Tm3_0_5;
  out.Tm[3](1, 5) = Tm3_1_5;
  out.Tm[3](2, 5) = Tm3_2_5;
  out.Tm[3](3, 5) = Tm3_3_5;
  out.Tm[3](4, 5) = Tm3_4_5;
  out.Tm[3](5, 5) = 0;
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
  kinematics_steps::body0<T>(mb_, q, samples, out);
  kinematics_steps::body1<T>(mb_, q, samples, out);
  kinematics_steps::body2<T>(mb_, q, samples, out);
  kinematics_steps::body3<T>(mb_, q, samples, out);
}

template void GeneratedModel::kinematics<double>(double, const double*, const double*, KinematicsT<double>&) const;
template void GeneratedModel::kinematics<Dual>(double, const Dual*, const Dual*, KinematicsT<Dual>&) const;

}  // namespace kanegen::generated::flexible_tree_walk_loop
