// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: space_manipulator
// Model content hash (SHA-256): 2b1b0102d19b054fe57209066b386e14f2c62da25f58afd9661d88124fd39995
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 100 (before CSE 169), dynamics 1532
#include "space_manipulator/kinematics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "kanegen/engine/zero_pattern.hpp"

namespace kanegen::generated::space_manipulator {

GeneratedModel::GeneratedModel(const MultibodyModel& mb) : mb_(mb) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("generated code for model 'space_manipulator': ") + what + " differs");
  };
  require(static_cast<int>(mb.bodies.size()) == 3, "number of bodies");
  require(static_cast<int>(mb.loads.size()) == 0, "number of applied loads");
  require(mb.gravity == Vec3(0.0, 0.0, 0.0), "gravity");
  require(mb.nq == 9, "nq");
  require(mb.nu == 12, "nu");
  require(mb.ny == 9, "ny");
  require(mb.np == 3, "np");
  require(mb.bodies[0].invariants && invariant_pattern_within(*mb.bodies[0].invariants,
          "100100000000100010001"),
          "body 1 (link1): inertia invariants non-zero where the generated code leaves them out");
  require(mb.bodies[1].invariants && invariant_pattern_within(*mb.bodies[1].invariants,
          "100100000000100010001"),
          "body 2 (link2): inertia invariants non-zero where the generated code leaves them out");
  require(mb.bodies[2].invariants && invariant_pattern_within(*mb.bodies[2].invariants,
          "100100100000010010010001001001100000000100000000100000000000000000000100000000100000000100000000"
          "000100000000100000000100100000000000000000000000000000100000000100000000100000000000100000000100"
          "000000100000000000100000000000000000000100000000100000000100000000000100000000100000000100000000"
          "000000000000000000000000000000000000000000000000000000000000000000000000000010000000010000000000"
          "000000000010000000010000000010000000000010000000010000000010010000000010000000000000000000010000"
          "000010000000010000000000010000000010000000010010000000010000000000000000000010000000010000000010"
          "000000000010000000010000000010001000000001000000000000000000001000000001000000001000000000001000"
          "000001000000001001000000001000000000000000000001000000001000000001000000000001000000001000000001"
          "001000000001000000000000000000001000000001000000001000000000001000000001000000001100010001000000"
          "100001001001010010010000000000001001001010010010000000000001001001010010010000000000001001001010"
          "010010000000000000000000000000000001001000000000000100100100001001000000000000100100100001001000"
          "000000000100100100010010000100100100000000000010010000100100100000000000010010000100100100000000"
          "000100000000010000000001000000000100000000010000000001000000000100000000010000000001000000000001"
          "001001010010010000000000001001001010010010000000000000000000000000000001001000000000000100100100"
          "001001000000000000100100100001001000000000000100100100010010000100100100000000000010010000100100"
          "100000000000010010000100100100000000000000000000000000000000001010010100000010100000010100000001"
          "000100001000100001000100000000000000000000000000000000000000000000000000000000000000000010010010"
          "001001001000000010000000000100100100000000010000000000100100100000000010000000000100100100000000"
          "001100100100000000000000000001100100100000000000000000001100100100000000000"),
          "body 3 (flex): inertia invariants non-zero where the generated code leaves them out");
  require(second_moments_symmetric(*mb.bodies[2].invariants),
          "body 3 (flex): inertia invariants X2_sr not exactly X2_rs^T, which the generated code assumes");
  require(mb.bodies[2].modal && pattern_within(zero_pattern(mb.bodies[2].modal->K),
          "100000000010000000001000000000100000000010000000001000000000100000000010000000001"),
          "body 3 (flex): modal stiffness non-zero where the generated code leaves it out");
  require(mb.bodies[2].modal->G_axial.size() == 2, "body 3 (flex): number of axial G matrices");
  require(pattern_within(zero_pattern(mb.bodies[2].modal->G_axial[0]),
          "000000000000000000000000000000111000000111000000111000000000111000000111000000111"),
          "body 3 (flex): axial G matrix 0 non-zero where the generated code leaves it out");
  require(pattern_within(zero_pattern(mb.bodies[2].modal->G_axial[1]),
          "000000000000000000000000000000111000000111000000111000000000111000000111000000111"),
          "body 3 (flex): axial G matrix 1 non-zero where the generated code leaves it out");
  require(mb.bodies[0].parent == 0 && mb.bodies[0].n_modes == 0 && mb.bodies[0].flexible == false && mb.bodies[0].quaternion == false, "body 1 (link1): parent, modes, kind, quaternion");
  require(mb.bodies[0].joint_on_beam == false && mb.bodies[0].angles.size() == 1 && mb.bodies[0].translations.size() == 0, "body 1 (link1): joint structure");
  require(mb.bodies[0].angles[0].axis == 1 && mb.bodies[0].angles[0].mode == DofMode::Prescribed && mb.bodies[0].angles[0].coord == -1 && mb.bodies[0].angles[0].speed == 0, "body 1 (link1): joint1.r2");
  require(mb.bodies[1].parent == 1 && mb.bodies[1].n_modes == 0 && mb.bodies[1].flexible == false && mb.bodies[1].quaternion == false, "body 2 (link2): parent, modes, kind, quaternion");
  require(mb.bodies[1].joint_on_beam == false && mb.bodies[1].angles.size() == 1 && mb.bodies[1].translations.size() == 0, "body 2 (link2): joint structure");
  require(mb.bodies[1].angles[0].axis == 2 && mb.bodies[1].angles[0].mode == DofMode::Prescribed && mb.bodies[1].angles[0].coord == -1 && mb.bodies[1].angles[0].speed == 1, "body 2 (link2): joint2.r3");
  require(mb.bodies[2].parent == 2 && mb.bodies[2].n_modes == 9 && mb.bodies[2].flexible == true && mb.bodies[2].quaternion == false, "body 3 (flex): parent, modes, kind, quaternion");
  require(mb.bodies[2].joint_on_beam == false && mb.bodies[2].angles.size() == 1 && mb.bodies[2].translations.size() == 0, "body 3 (flex): joint structure");
  require(mb.bodies[2].modal_coord == 0 && mb.bodies[2].modal_speed == 3, "body 3 (flex): modal coordinates");
  require(mb.bodies[2].modal->membrane.size() == 12 && mb.bodies[2].modal->damping.size() == 9 && (mb.bodies[2].modal->damping.cwiseAbs().maxCoeff() > 0.0) == false, "body 3 (flex): membrane elements, damping");
  require(mb.bodies[2].angles[0].axis == 2 && mb.bodies[2].angles[0].mode == DofMode::Prescribed && mb.bodies[2].angles[0].coord == -1 && mb.bodies[2].angles[0].speed == 2, "body 3 (flex): joint3.r3");
  {  // body 3's G_j for membrane_products(), [row][column][mode]
    const BeamModalData& md = *mb.bodies[2].modal;
    double* pack = membrane_pack_.data() + 0;
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](3, 3);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](3, 4);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](3, 5);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 3);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 4);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 5);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 3);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 4);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 5);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 6);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 7);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 8);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 6);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 7);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 8);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](8, 6);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](8, 7);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](8, 8);
  }
}

// Each body's kinematics is a function of its own, which reads what it needs of its ancestors'
// results where they were stored: GCC's register allocation grows faster than linearly with the
// size of a function, and a long chain as one function took a minute to compile.
namespace kinematics_steps {

// The prescribed DOFs' profiles, sampled once per call.
struct Samples {
  ProfileSample ps_ang1_0;
  ProfileSample ps_ang2_0;
  ProfileSample ps_ang3_0;
};

// Body 1 (link1): 3 operations.
template <class T>
void body0([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  [[maybe_unused]] const ProfileSample& ps_ang1_0 = samples.ps_ang1_0;
  [[maybe_unused]] const ProfileSample& ps_ang2_0 = samples.ps_ang2_0;
  [[maybe_unused]] const ProfileSample& ps_ang3_0 = samples.ps_ang3_0;
  const T pq_ang1_0 = ps_ang1_0.q;
  const T u_0 = out.u[0];
  const T tb0_0 = cos(pq_ang1_0);
  const T tb0_1 = sin(pq_ang1_0);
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

// Body 2 (link2): 24 operations.
template <class T>
void body1([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  [[maybe_unused]] const ProfileSample& ps_ang1_0 = samples.ps_ang1_0;
  [[maybe_unused]] const ProfileSample& ps_ang2_0 = samples.ps_ang2_0;
  [[maybe_unused]] const ProfileSample& ps_ang3_0 = samples.ps_ang3_0;
  const T pq_ang2_0 = ps_ang2_0.q;
  const T u_1 = out.u[1];
  const T R0_00 = kin.R_WB[0](0, 0);
  const T R0_02 = kin.R_WB[0](0, 2);
  const T R0_20 = kin.R_WB[0](2, 0);
  const T R0_22 = kin.R_WB[0](2, 2);
  const T w0_1 = kin.w_WB[0][1];
  const T tb1_0 = cos(pq_ang2_0);
  const T tb1_1 = sin(pq_ang2_0);
  const T tb1_2 = 8.0*R0_00;
  const T tb1_3 = 8.0*R0_20;
  const T tb1_4 = R0_02*u_1;
  const T tb1_5 = R0_22*u_1;
  const T tb1_6 = (w0_1)*(w0_1);
  const T R1_00 = R0_00*tb1_0;
  const T R1_01 = -R0_00*tb1_1;
  const T R1_02 = R0_02;
  const T R1_10 = tb1_1;
  const T R1_11 = tb1_0;
  const T R1_20 = R0_20*tb1_0;
  const T R1_21 = -R0_20*tb1_1;
  const T R1_22 = R0_22;
  const T p1_0 = tb1_2;
  const T p1_2 = tb1_3;
  const T w1_0 = tb1_4;
  const T w1_1 = w0_1;
  const T w1_2 = tb1_5;
  const T v1_0 = tb1_3*w0_1;
  const T v1_2 = -tb1_2*w0_1;
  const T al1_0 = tb1_5*w0_1;
  const T al1_2 = -tb1_4*w0_1;
  const T a1_0 = -tb1_2*tb1_6;
  const T a1_2 = -tb1_3*tb1_6;
  const T RBP1_0_0 = tb1_0;
  const T RBP1_0_1 = tb1_1;
  const T RBP1_1_0 = -tb1_1;
  const T RBP1_1_1 = tb1_0;
  out.R_WB[1](0, 0) = R1_00;
  out.R_WB[1](0, 1) = R1_01;
  out.R_WB[1](0, 2) = R1_02;
  out.R_WB[1](1, 0) = R1_10;
  out.R_WB[1](1, 1) = R1_11;
  out.R_WB[1](1, 2) = 0;
  out.R_WB[1](2, 0) = R1_20;
  out.R_WB[1](2, 1) = R1_21;
  out.R_WB[1](2, 2) = R1_22;
  out.p_WBo[1][0] = p1_0;
  out.p_WBo[1][1] = 0;
  out.p_WBo[1][2] = p1_2;
  out.w_WB[1][0] = w1_0;
  out.w_WB[1][1] = w1_1;
  out.w_WB[1][2] = w1_2;
  out.v_WBo[1][0] = v1_0;
  out.v_WBo[1][1] = 0;
  out.v_WBo[1][2] = v1_2;
  out.a_bias[1][0] = a1_0;
  out.a_bias[1][1] = 0;
  out.a_bias[1][2] = a1_2;
  out.alpha_bias[1][0] = al1_0;
  out.alpha_bias[1][1] = 0;
  out.alpha_bias[1][2] = al1_2;
  out.S[1](0, 0) = 0;
  out.S[1](1, 0) = 0;
  out.S[1](2, 0) = 0;
  out.S[1](3, 0) = 0;
  out.S[1](4, 0) = 0;
  out.S[1](5, 0) = 1.0;
  out.R_BP[1](0, 0) = RBP1_0_0;
  out.R_BP[1](0, 1) = RBP1_0_1;
  out.R_BP[1](0, 2) = 0;
  out.R_BP[1](1, 0) = RBP1_1_0;
  out.R_BP[1](1, 1) = RBP1_1_1;
  out.R_BP[1](1, 2) = 0;
  out.R_BP[1](2, 0) = 0;
  out.R_BP[1](2, 1) = 0;
  out.R_BP[1](2, 2) = 1.0;
  out.p_PoBo_P[1][0] = 8.0;
  out.p_PoBo_P[1][1] = 0;
  out.p_PoBo_P[1][2] = 0;
}

// Body 3 (flex): 73 operations.
template <class T>
void body2([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  [[maybe_unused]] const ProfileSample& ps_ang1_0 = samples.ps_ang1_0;
  [[maybe_unused]] const ProfileSample& ps_ang2_0 = samples.ps_ang2_0;
  [[maybe_unused]] const ProfileSample& ps_ang3_0 = samples.ps_ang3_0;
  const T pq_ang3_0 = ps_ang3_0.q;
  const T u_2 = out.u[2];
  const T R1_00 = kin.R_WB[1](0, 0);
  const T R1_01 = kin.R_WB[1](0, 1);
  const T R1_02 = kin.R_WB[1](0, 2);
  const T R1_10 = kin.R_WB[1](1, 0);
  const T R1_11 = kin.R_WB[1](1, 1);
  const T R1_20 = kin.R_WB[1](2, 0);
  const T R1_21 = kin.R_WB[1](2, 1);
  const T R1_22 = kin.R_WB[1](2, 2);
  const T a1_0 = kin.a_bias[1][0];
  const T a1_2 = kin.a_bias[1][2];
  const T al1_0 = kin.alpha_bias[1][0];
  const T al1_2 = kin.alpha_bias[1][2];
  const T p1_0 = kin.p_WBo[1][0];
  const T p1_2 = kin.p_WBo[1][2];
  const T v1_0 = kin.v_WBo[1][0];
  const T v1_2 = kin.v_WBo[1][2];
  const T w1_0 = kin.w_WB[1][0];
  const T w1_1 = kin.w_WB[1][1];
  const T w1_2 = kin.w_WB[1][2];
  const T tb2_0 = cos(pq_ang3_0);
  const T tb2_1 = sin(pq_ang3_0);
  const T tb2_2 = 8.0*R1_00;
  const T tb2_3 = 8.0*R1_10;
  const T tb2_4 = 8.0*R1_20;
  const T tb2_5 = R1_02*u_2;
  const T tb2_6 = R1_22*u_2;
  const T tb2_7 = tb2_3*w1_2;
  const T tb2_8 = tb2_2*w1_2 - tb2_4*w1_0;
  const T tb2_9 = tb2_2*w1_1;
  const T tb2_10 = 8.0*R1_10*w1_0 - tb2_9;
  const T tb2_11 = 8.0*R1_20*w1_1 - tb2_7;
  const T R2_00 = R1_00*tb2_0 + R1_01*tb2_1;
  const T R2_01 = -R1_00*tb2_1 + R1_01*tb2_0;
  const T R2_02 = R1_02;
  const T R2_10 = R1_10*tb2_0 + R1_11*tb2_1;
  const T R2_11 = -R1_10*tb2_1 + R1_11*tb2_0;
  const T R2_20 = R1_20*tb2_0 + R1_21*tb2_1;
  const T R2_21 = -R1_20*tb2_1 + R1_21*tb2_0;
  const T R2_22 = R1_22;
  const T p2_0 = p1_0 + tb2_2;
  const T p2_1 = tb2_3;
  const T p2_2 = p1_2 + tb2_4;
  const T w2_0 = tb2_5 + w1_0;
  const T w2_1 = w1_1;
  const T w2_2 = tb2_6 + w1_2;
  const T v2_0 = tb2_4*w1_1 - tb2_7 + v1_0;
  const T v2_1 = tb2_8;
  const T v2_2 = tb2_3*w1_0 - tb2_9 + v1_2;
  const T al2_0 = al1_0 + tb2_6*w1_1;
  const T al2_1 = tb2_5*w1_2 - tb2_6*w1_0;
  const T al2_2 = al1_2 - tb2_5*w1_1;
  const T a2_0 = a1_0 - al1_2*tb2_3 + tb2_10*w1_1 - tb2_8*w1_2;
  const T a2_1 = -al1_0*tb2_4 + al1_2*tb2_2 - tb2_10*w1_0 + tb2_11*w1_2;
  const T a2_2 = a1_2 + al1_0*tb2_3 - tb2_11*w1_1 + tb2_8*w1_0;
  const T RBP2_0_0 = tb2_0;
  const T RBP2_0_1 = tb2_1;
  const T RBP2_1_0 = -tb2_1;
  const T RBP2_1_1 = tb2_0;
  out.R_WB[2](0, 0) = R2_00;
  out.R_WB[2](0, 1) = R2_01;
  out.R_WB[2](0, 2) = R2_02;
  out.R_WB[2](1, 0) = R2_10;
  out.R_WB[2](1, 1) = R2_11;
  out.R_WB[2](1, 2) = 0;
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
  out.S[2](4, 0) = 0;
  out.S[2](5, 0) = 1.0;
  out.R_BP[2](0, 0) = RBP2_0_0;
  out.R_BP[2](0, 1) = RBP2_0_1;
  out.R_BP[2](0, 2) = 0;
  out.R_BP[2](1, 0) = RBP2_1_0;
  out.R_BP[2](1, 1) = RBP2_1_1;
  out.R_BP[2](1, 2) = 0;
  out.R_BP[2](2, 0) = 0;
  out.R_BP[2](2, 1) = 0;
  out.R_BP[2](2, 2) = 1.0;
  out.p_PoBo_P[2][0] = 8.0;
  out.p_PoBo_P[2][1] = 0;
  out.p_PoBo_P[2][2] = 0;
}

}  // namespace kinematics_steps

template <class T>
void GeneratedModel::kinematics(double t, const T*, const T* y, KinematicsT<T>& out) const {
  const kinematics_steps::Samples samples{kanegen::evaluate(*mb_.bodies[0].angles[0].profile, t), kanegen::evaluate(*mb_.bodies[1].angles[0].profile, t), kanegen::evaluate(*mb_.bodies[2].angles[0].profile, t)};
  const ProfileSample& ps_ang1_0 = samples.ps_ang1_0;
  const ProfileSample& ps_ang2_0 = samples.ps_ang2_0;
  const ProfileSample& ps_ang3_0 = samples.ps_ang3_0;
  out.ud_p[0] = ps_ang1_0.qdd;
  out.ud_p[1] = ps_ang2_0.qdd;
  out.ud_p[2] = ps_ang3_0.qdd;
  out.u[0] = ps_ang1_0.qd;
  out.u[1] = ps_ang2_0.qd;
  out.u[2] = ps_ang3_0.qd;
  out.u[3] = y[0];
  out.u[4] = y[1];
  out.u[5] = y[2];
  out.u[6] = y[3];
  out.u[7] = y[4];
  out.u[8] = y[5];
  out.u[9] = y[6];
  out.u[10] = y[7];
  out.u[11] = y[8];
  kinematics_steps::body0<T>(mb_, nullptr, samples, out);
  kinematics_steps::body1<T>(mb_, nullptr, samples, out);
  kinematics_steps::body2<T>(mb_, nullptr, samples, out);
}

template void GeneratedModel::kinematics<double>(double, const double*, const double*, KinematicsT<double>&) const;
template void GeneratedModel::kinematics<Dual>(double, const Dual*, const Dual*, KinematicsT<Dual>&) const;

}  // namespace kanegen::generated::space_manipulator
