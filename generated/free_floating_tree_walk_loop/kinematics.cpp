// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: free_floating_tree_walk_loop
// Model content hash (SHA-256): 11ce701f8a8a0f50eda178ead5f59c4201b6f905a2bff71d8e0506b042a4ef74
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 477 (before CSE 1567), dynamics 2246
#include "free_floating_tree_walk_loop/kinematics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kanegen::generated::free_floating_tree_walk_loop {

GeneratedModel::GeneratedModel(const MultibodyModel& mb) : mb_(mb) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("generated code for model 'free_floating_tree_walk_loop': ") + what + " differs");
  };
  require(static_cast<int>(mb.bodies.size()) == 4, "number of bodies");
  require(static_cast<int>(mb.loads.size()) == 0, "number of applied loads");
  require(mb.gravity == Vec3(0.0, 0.0, 0.0), "gravity");
  require(mb.nq == 11, "nq");
  require(mb.nu == 10, "nu");
  require(mb.ny == 10, "ny");
  require(mb.np == 0, "np");
  require(mb.bodies[0].invariants && invariant_pattern_within(*mb.bodies[0].invariants,
          "111111111111100010001"),
          "body 1 (base): inertia invariants non-zero where the generated code leaves them out");
  require(mb.bodies[1].invariants && invariant_pattern_within(*mb.bodies[1].invariants,
          "100100000000100010001"),
          "body 2 (arm1): inertia invariants non-zero where the generated code leaves them out");
  require(mb.bodies[2].invariants && invariant_pattern_within(*mb.bodies[2].invariants,
          "110110110000100010001"),
          "body 3 (arm2): inertia invariants non-zero where the generated code leaves them out");
  require(mb.bodies[3].invariants && invariant_pattern_within(*mb.bodies[3].invariants,
          "101101000101100010001"),
          "body 4 (arm3): inertia invariants non-zero where the generated code leaves them out");
  require(mb.bodies[0].parent == 0 && mb.bodies[0].n_modes == 0 && mb.bodies[0].flexible == false && mb.bodies[0].quaternion == true, "body 1 (base): parent, modes, kind, quaternion");
  require(mb.bodies[0].joint_on_beam == false && mb.bodies[0].angles.size() == 0 && mb.bodies[0].translations.size() == 3, "body 1 (base): joint structure");
  require(mb.bodies[0].quat_coord == 0 && mb.bodies[0].quat_speed == 0, "body 1 (base): Euler parameters");
  require(mb.bodies[0].translations[0].axis == 0 && mb.bodies[0].translations[0].mode == DofMode::Free && mb.bodies[0].translations[0].coord == 8 && mb.bodies[0].translations[0].speed == 7, "body 1 (base): float.t1");
  require(mb.bodies[0].translations[1].axis == 1 && mb.bodies[0].translations[1].mode == DofMode::Free && mb.bodies[0].translations[1].coord == 9 && mb.bodies[0].translations[1].speed == 8, "body 1 (base): float.t2");
  require(mb.bodies[0].translations[2].axis == 2 && mb.bodies[0].translations[2].mode == DofMode::Free && mb.bodies[0].translations[2].coord == 10 && mb.bodies[0].translations[2].speed == 9, "body 1 (base): float.t3");
  require(mb.bodies[1].parent == 1 && mb.bodies[1].n_modes == 0 && mb.bodies[1].flexible == false && mb.bodies[1].quaternion == false, "body 2 (arm1): parent, modes, kind, quaternion");
  require(mb.bodies[1].joint_on_beam == false && mb.bodies[1].angles.size() == 1 && mb.bodies[1].translations.size() == 0, "body 2 (arm1): joint structure");
  require(mb.bodies[1].angles[0].axis == 2 && mb.bodies[1].angles[0].mode == DofMode::Free && mb.bodies[1].angles[0].coord == 4 && mb.bodies[1].angles[0].speed == 3, "body 2 (arm1): shoulder.r3");
  require(mb.bodies[2].parent == 2 && mb.bodies[2].n_modes == 0 && mb.bodies[2].flexible == false && mb.bodies[2].quaternion == false, "body 3 (arm2): parent, modes, kind, quaternion");
  require(mb.bodies[2].joint_on_beam == false && mb.bodies[2].angles.size() == 2 && mb.bodies[2].translations.size() == 0, "body 3 (arm2): joint structure");
  require(mb.bodies[2].angles[0].axis == 0 && mb.bodies[2].angles[0].mode == DofMode::Free && mb.bodies[2].angles[0].coord == 5 && mb.bodies[2].angles[0].speed == 4, "body 3 (arm2): wrist.r1");
  require(mb.bodies[2].angles[1].axis == 1 && mb.bodies[2].angles[1].mode == DofMode::Free && mb.bodies[2].angles[1].coord == 6 && mb.bodies[2].angles[1].speed == 5, "body 3 (arm2): wrist.r2");
  require(mb.bodies[3].parent == 1 && mb.bodies[3].n_modes == 0 && mb.bodies[3].flexible == false && mb.bodies[3].quaternion == false, "body 4 (arm3): parent, modes, kind, quaternion");
  require(mb.bodies[3].joint_on_beam == false && mb.bodies[3].angles.size() == 2 && mb.bodies[3].translations.size() == 1, "body 4 (arm3): joint structure");
  require(mb.bodies[3].angles[0].axis == 0 && mb.bodies[3].angles[0].mode == DofMode::Locked && mb.bodies[3].angles[0].coord == -1 && mb.bodies[3].angles[0].speed == -1 && mb.bodies[3].angles[0].locked_value == 0.25, "body 4 (arm3): side.r1");
  require(mb.bodies[3].angles[1].axis == 1 && mb.bodies[3].angles[1].mode == DofMode::Free && mb.bodies[3].angles[1].coord == 7 && mb.bodies[3].angles[1].speed == 6, "body 4 (arm3): side.r2");
  require(mb.bodies[3].translations[0].axis == 2 && mb.bodies[3].translations[0].mode == DofMode::Locked && mb.bodies[3].translations[0].coord == -1 && mb.bodies[3].translations[0].speed == -1 && mb.bodies[3].translations[0].locked_value == 0.05, "body 4 (arm3): side.t3");
  {  // body 1's invariant entries that its steps read
    [[maybe_unused]] const BodyInvariants& inv = *mb.bodies[0].invariants;
    double* pack = inertia_pack_.data() + 0;
    pack[0] = inv.J_slab(0, 0);
    pack[1] = inv.J_slab(1, 1);
    pack[2] = inv.J_slab(2, 2);
    pack[3] = inv.X0(0, 0);
    pack[4] = inv.X0(0, 1);
    pack[5] = inv.X0(0, 2);
    pack[6] = inv.X0(1, 0);
    pack[7] = inv.X0(1, 1);
    pack[8] = inv.X0(1, 2);
    pack[9] = inv.X0(2, 0);
    pack[10] = inv.X0(2, 1);
    pack[11] = inv.X0(2, 2);
    pack[12] = inv.c0[0];
    pack[13] = inv.c0[1];
    pack[14] = inv.c0[2];
  }
  {  // body 2's invariant entries that its steps read
    [[maybe_unused]] const BodyInvariants& inv = *mb.bodies[1].invariants;
    double* pack = inertia_pack_.data() + 15;
    pack[0] = inv.J_slab(0, 0);
    pack[1] = inv.J_slab(1, 1);
    pack[2] = inv.J_slab(2, 2);
    pack[3] = inv.X0(0, 0);
    pack[4] = inv.c0[0];
  }
  {  // body 3's invariant entries that its steps read
    [[maybe_unused]] const BodyInvariants& inv = *mb.bodies[2].invariants;
    double* pack = inertia_pack_.data() + 20;
    pack[0] = inv.J_slab(0, 0);
    pack[1] = inv.J_slab(1, 1);
    pack[2] = inv.J_slab(2, 2);
    pack[3] = inv.X0(0, 0);
    pack[4] = inv.X0(0, 1);
    pack[5] = inv.X0(1, 0);
    pack[6] = inv.X0(1, 1);
    pack[7] = inv.c0[0];
    pack[8] = inv.c0[1];
  }
  {  // body 4's invariant entries that its steps read
    [[maybe_unused]] const BodyInvariants& inv = *mb.bodies[3].invariants;
    double* pack = inertia_pack_.data() + 29;
    pack[0] = inv.J_slab(0, 0);
    pack[1] = inv.J_slab(1, 1);
    pack[2] = inv.J_slab(2, 2);
    pack[3] = inv.X0(0, 0);
    pack[4] = inv.X0(0, 2);
    pack[5] = inv.X0(2, 0);
    pack[6] = inv.X0(2, 2);
    pack[7] = inv.c0[0];
    pack[8] = inv.c0[2];
  }
}

// Each body's kinematics is a function of its own, which reads what it needs of its ancestors'
// results where they were stored: GCC's register allocation grows faster than linearly with the
// size of a function, and a long chain as one function took a minute to compile.
namespace kinematics_steps {

// The prescribed DOFs' profiles, sampled once per call.
struct Samples {
};

// Body 1 (base): 43 operations.
template <class T>
void body0([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  const T q_0 = q[0];
  const T q_1 = q[1];
  const T q_2 = q[2];
  const T q_3 = q[3];
  const T q_8 = q[8];
  const T q_9 = q[9];
  const T q_10 = q[10];
  const T u_0 = out.u[0];
  const T u_1 = out.u[1];
  const T u_2 = out.u[2];
  const T u_7 = out.u[7];
  const T u_8 = out.u[8];
  const T u_9 = out.u[9];
  const T tb0_0 = (q_2)*(q_2);
  const T tb0_1 = (q_1)*(q_1);
  const T tb0_2 = (q_3)*(q_3);
  const T tb0_3 = (1.0/((q_0)*(q_0) + tb0_0 + tb0_1 + tb0_2));
  const T tb0_4 = 2.0*tb0_3;
  const T tb0_5 = tb0_0*tb0_4;
  const T tb0_6 = tb0_2*tb0_4 - 1.0;
  const T tb0_7 = -tb0_5 - tb0_6;
  const T tb0_8 = q_0*tb0_4;
  const T tb0_9 = q_3*tb0_8;
  const T tb0_10 = 2.0*q_1*q_2*tb0_3 - tb0_9;
  const T tb0_11 = q_2*tb0_8;
  const T tb0_12 = q_1*tb0_4;
  const T tb0_13 = q_3*tb0_12 + tb0_11;
  const T tb0_14 = q_2*tb0_12 + tb0_9;
  const T tb0_15 = tb0_1*tb0_4;
  const T tb0_16 = -tb0_15 - tb0_6;
  const T tb0_17 = q_1*tb0_8;
  const T tb0_18 = 2.0*q_2*q_3*tb0_3 - tb0_17;
  const T tb0_19 = 2.0*q_1*q_3*tb0_3 - tb0_11;
  const T tb0_20 = q_2*q_3*tb0_4 + tb0_17;
  const T tb0_21 = -tb0_15 - tb0_5 + 1.0;
  const T R0_00 = tb0_7;
  const T R0_01 = tb0_10;
  const T R0_02 = tb0_13;
  const T R0_10 = tb0_14;
  const T R0_11 = tb0_16;
  const T R0_12 = tb0_18;
  const T R0_20 = tb0_19;
  const T R0_21 = tb0_20;
  const T R0_22 = tb0_21;
  const T p0_0 = q_8;
  const T p0_1 = q_9;
  const T p0_2 = q_10;
  const T w0_0 = u_0;
  const T w0_1 = u_1;
  const T w0_2 = u_2;
  const T v0_0 = u_7;
  const T v0_1 = u_8;
  const T v0_2 = u_9;
  const T S0_3_0 = tb0_7;
  const T S0_4_0 = tb0_10;
  const T S0_5_0 = tb0_13;
  const T S0_3_1 = tb0_14;
  const T S0_4_1 = tb0_16;
  const T S0_5_1 = tb0_18;
  const T S0_3_2 = tb0_19;
  const T S0_4_2 = tb0_20;
  const T S0_5_2 = tb0_21;
  const T S0_0_3 = tb0_7;
  const T S0_1_3 = tb0_10;
  const T S0_2_3 = tb0_13;
  const T S0_0_4 = tb0_14;
  const T S0_1_4 = tb0_16;
  const T S0_2_4 = tb0_18;
  const T S0_0_5 = tb0_19;
  const T S0_1_5 = tb0_20;
  const T S0_2_5 = tb0_21;
  out.R_WB[0](0, 0) = R0_00;
  out.R_WB[0](0, 1) = R0_01;
  out.R_WB[0](0, 2) = R0_02;
  out.R_WB[0](1, 0) = R0_10;
  out.R_WB[0](1, 1) = R0_11;
  out.R_WB[0](1, 2) = R0_12;
  out.R_WB[0](2, 0) = R0_20;
  out.R_WB[0](2, 1) = R0_21;
  out.R_WB[0](2, 2) = R0_22;
  out.p_WBo[0][0] = p0_0;
  out.p_WBo[0][1] = p0_1;
  out.p_WBo[0][2] = p0_2;
  out.w_WB[0][0] = w0_0;
  out.w_WB[0][1] = w0_1;
  out.w_WB[0][2] = w0_2;
  out.v_WBo[0][0] = v0_0;
  out.v_WBo[0][1] = v0_1;
  out.v_WBo[0][2] = v0_2;
  out.a_bias[0][0] = 0;
  out.a_bias[0][1] = 0;
  out.a_bias[0][2] = 0;
  out.alpha_bias[0][0] = 0;
  out.alpha_bias[0][1] = 0;
  out.alpha_bias[0][2] = 0;
  out.S[0](0, 0) = 0;
  out.S[0](1, 0) = 0;
  out.S[0](2, 0) = 0;
  out.S[0](3, 0) = S0_3_0;
  out.S[0](4, 0) = S0_4_0;
  out.S[0](5, 0) = S0_5_0;
  out.S[0](0, 1) = 0;
  out.S[0](1, 1) = 0;
  out.S[0](2, 1) = 0;
  out.S[0](3, 1) = S0_3_1;
  out.S[0](4, 1) = S0_4_1;
  out.S[0](5, 1) = S0_5_1;
  out.S[0](0, 2) = 0;
  out.S[0](1, 2) = 0;
  out.S[0](2, 2) = 0;
  out.S[0](3, 2) = S0_3_2;
  out.S[0](4, 2) = S0_4_2;
  out.S[0](5, 2) = S0_5_2;
  out.S[0](0, 3) = S0_0_3;
  out.S[0](1, 3) = S0_1_3;
  out.S[0](2, 3) = S0_2_3;
  out.S[0](3, 3) = 0;
  out.S[0](4, 3) = 0;
  out.S[0](5, 3) = 0;
  out.S[0](0, 4) = S0_0_4;
  out.S[0](1, 4) = S0_1_4;
  out.S[0](2, 4) = S0_2_4;
  out.S[0](3, 4) = 0;
  out.S[0](4, 4) = 0;
  out.S[0](5, 4) = 0;
  out.S[0](0, 5) = S0_0_5;
  out.S[0](1, 5) = S0_1_5;
  out.S[0](2, 5) = S0_2_5;
  out.S[0](3, 5) = 0;
  out.S[0](4, 5) = 0;
  out.S[0](5, 5) = 0;
}

// Body 2 (arm1): 71 operations.
template <class T>
void body1([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  const T q_4 = q[4];
  const T u_3 = out.u[3];
  const T R0_00 = kin.R_WB[0](0, 0);
  const T R0_01 = kin.R_WB[0](0, 1);
  const T R0_02 = kin.R_WB[0](0, 2);
  const T R0_10 = kin.R_WB[0](1, 0);
  const T R0_11 = kin.R_WB[0](1, 1);
  const T R0_12 = kin.R_WB[0](1, 2);
  const T R0_20 = kin.R_WB[0](2, 0);
  const T R0_21 = kin.R_WB[0](2, 1);
  const T R0_22 = kin.R_WB[0](2, 2);
  const T p0_0 = kin.p_WBo[0][0];
  const T p0_1 = kin.p_WBo[0][1];
  const T p0_2 = kin.p_WBo[0][2];
  const T v0_0 = kin.v_WBo[0][0];
  const T v0_1 = kin.v_WBo[0][1];
  const T v0_2 = kin.v_WBo[0][2];
  const T w0_0 = kin.w_WB[0][0];
  const T w0_1 = kin.w_WB[0][1];
  const T w0_2 = kin.w_WB[0][2];
  const T tb1_0 = cos(q_4);
  const T tb1_1 = sin(q_4);
  const T tb1_2 = 0.5*R0_00;
  const T tb1_3 = 0.5*R0_10;
  const T tb1_4 = 0.5*R0_20;
  const T tb1_5 = R0_02*u_3;
  const T tb1_6 = R0_12*u_3;
  const T tb1_7 = R0_22*u_3;
  const T tb1_8 = tb1_3*w0_2;
  const T tb1_9 = tb1_2*w0_2 - tb1_4*w0_0;
  const T tb1_10 = tb1_2*w0_1;
  const T tb1_11 = 0.5*R0_10*w0_0 - tb1_10;
  const T tb1_12 = 0.5*R0_20*w0_1 - tb1_8;
  const T R1_00 = R0_00*tb1_0 + R0_01*tb1_1;
  const T R1_01 = -R0_00*tb1_1 + R0_01*tb1_0;
  const T R1_02 = R0_02;
  const T R1_10 = R0_10*tb1_0 + R0_11*tb1_1;
  const T R1_11 = -R0_10*tb1_1 + R0_11*tb1_0;
  const T R1_12 = R0_12;
  const T R1_20 = R0_20*tb1_0 + R0_21*tb1_1;
  const T R1_21 = -R0_20*tb1_1 + R0_21*tb1_0;
  const T R1_22 = R0_22;
  const T p1_0 = p0_0 + tb1_2;
  const T p1_1 = p0_1 + tb1_3;
  const T p1_2 = p0_2 + tb1_4;
  const T w1_0 = tb1_5 + w0_0;
  const T w1_1 = tb1_6 + w0_1;
  const T w1_2 = tb1_7 + w0_2;
  const T v1_0 = tb1_4*w0_1 - tb1_8 + v0_0;
  const T v1_1 = tb1_9 + v0_1;
  const T v1_2 = -tb1_10 + tb1_3*w0_0 + v0_2;
  const T al1_0 = R0_22*u_3*w0_1 - tb1_6*w0_2;
  const T al1_1 = tb1_5*w0_2 - tb1_7*w0_0;
  const T al1_2 = R0_12*u_3*w0_0 - tb1_5*w0_1;
  const T a1_0 = tb1_11*w0_1 - tb1_9*w0_2;
  const T a1_1 = -tb1_11*w0_0 + tb1_12*w0_2;
  const T a1_2 = -tb1_12*w0_1 + tb1_9*w0_0;
  const T RBP1_0_0 = tb1_0;
  const T RBP1_0_1 = tb1_1;
  const T RBP1_1_0 = -tb1_1;
  const T RBP1_1_1 = tb1_0;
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
  out.a_bias[1][1] = a1_1;
  out.a_bias[1][2] = a1_2;
  out.alpha_bias[1][0] = al1_0;
  out.alpha_bias[1][1] = al1_1;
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
  out.p_PoBo_P[1][0] = 0.5;
  out.p_PoBo_P[1][1] = 0;
  out.p_PoBo_P[1][2] = 0;
}

// Body 3 (arm2): 145 operations.
template <class T>
void body2([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  const T q_5 = q[5];
  const T q_6 = q[6];
  const T u_4 = out.u[4];
  const T u_5 = out.u[5];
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
  const T a1_1 = kin.a_bias[1][1];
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
  const T tb2_0 = cos(q_6);
  const T tb2_1 = sin(q_5);
  const T tb2_2 = sin(q_6);
  const T tb2_3 = tb2_1*tb2_2;
  const T tb2_4 = cos(q_5);
  const T tb2_5 = tb2_2*tb2_4;
  const T tb2_6 = R1_01*tb2_4;
  const T tb2_7 = R1_02*tb2_1;
  const T tb2_8 = tb2_0*tb2_4;
  const T tb2_9 = tb2_0*tb2_1;
  const T tb2_10 = R1_11*tb2_4;
  const T tb2_11 = R1_12*tb2_1;
  const T tb2_12 = R1_21*tb2_4;
  const T tb2_13 = R1_22*tb2_1;
  const T tb2_14 = 0.8*R1_00;
  const T tb2_15 = 0.8*R1_10;
  const T tb2_16 = 0.8*R1_20;
  const T tb2_17 = R1_00*u_4 + tb2_6*u_5 + tb2_7*u_5;
  const T tb2_18 = R1_10*u_4 + tb2_10*u_5 + tb2_11*u_5;
  const T tb2_19 = R1_20*u_4 + tb2_12*u_5 + tb2_13*u_5;
  const T tb2_20 = tb2_15*w1_2;
  const T tb2_21 = tb2_14*w1_2 - tb2_16*w1_0;
  const T tb2_22 = tb2_14*w1_1;
  const T tb2_23 = u_4*u_5;
  const T tb2_24 = tb2_23*tb2_4;
  const T tb2_25 = tb2_1*tb2_23;
  const T tb2_26 = 0.8*R1_10*w1_0 - tb2_22;
  const T tb2_27 = 0.8*R1_20*w1_1 - tb2_20;
  const T R2_00 = R1_00*tb2_0 + R1_01*tb2_3 - R1_02*tb2_5;
  const T R2_01 = tb2_6 + tb2_7;
  const T R2_02 = R1_00*tb2_2 - R1_01*tb2_9 + R1_02*tb2_8;
  const T R2_10 = R1_10*tb2_0 + R1_11*tb2_3 - R1_12*tb2_5;
  const T R2_11 = tb2_10 + tb2_11;
  const T R2_12 = R1_10*tb2_2 - R1_11*tb2_9 + R1_12*tb2_8;
  const T R2_20 = R1_20*tb2_0 + R1_21*tb2_3 - R1_22*tb2_5;
  const T R2_21 = tb2_12 + tb2_13;
  const T R2_22 = R1_20*tb2_2 - R1_21*tb2_9 + R1_22*tb2_8;
  const T p2_0 = p1_0 + tb2_14;
  const T p2_1 = p1_1 + tb2_15;
  const T p2_2 = p1_2 + tb2_16;
  const T w2_0 = tb2_17 + w1_0;
  const T w2_1 = tb2_18 + w1_1;
  const T w2_2 = tb2_19 + w1_2;
  const T v2_0 = tb2_16*w1_1 - tb2_20 + v1_0;
  const T v2_1 = tb2_21 + v1_1;
  const T v2_2 = tb2_15*w1_0 - tb2_22 + v1_2;
  const T al2_0 = -R1_01*tb2_25 + R1_02*tb2_24 + al1_0 - tb2_18*w1_2 + tb2_19*w1_1;
  const T al2_1 = -R1_11*tb2_25 + R1_12*tb2_24 + al1_1 + tb2_17*w1_2 - tb2_19*w1_0;
  const T al2_2 = -R1_21*tb2_25 + R1_22*tb2_24 + al1_2 - tb2_17*w1_1 + tb2_18*w1_0;
  const T a2_0 = a1_0 + al1_1*tb2_16 - al1_2*tb2_15 - tb2_21*w1_2 + tb2_26*w1_1;
  const T a2_1 = a1_1 - al1_0*tb2_16 + al1_2*tb2_14 - tb2_26*w1_0 + tb2_27*w1_2;
  const T a2_2 = a1_2 + al1_0*tb2_15 - al1_1*tb2_14 + tb2_21*w1_0 - tb2_27*w1_1;
  const T S2_3_0 = tb2_0;
  const T S2_5_0 = tb2_2;
  const T S2_4_1 = (tb2_1)*(tb2_1) + (tb2_4)*(tb2_4);
  const T RBP2_0_0 = tb2_0;
  const T RBP2_0_1 = tb2_3;
  const T RBP2_0_2 = -tb2_5;
  const T RBP2_1_1 = tb2_4;
  const T RBP2_1_2 = tb2_1;
  const T RBP2_2_0 = tb2_2;
  const T RBP2_2_1 = -tb2_9;
  const T RBP2_2_2 = tb2_8;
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
  out.S[2](3, 0) = S2_3_0;
  out.S[2](4, 0) = 0;
  out.S[2](5, 0) = S2_5_0;
  out.S[2](0, 1) = 0;
  out.S[2](1, 1) = 0;
  out.S[2](2, 1) = 0;
  out.S[2](3, 1) = 0;
  out.S[2](4, 1) = S2_4_1;
  out.S[2](5, 1) = 0;
  out.R_BP[2](0, 0) = RBP2_0_0;
  out.R_BP[2](0, 1) = RBP2_0_1;
  out.R_BP[2](0, 2) = RBP2_0_2;
  out.R_BP[2](1, 0) = 0;
  out.R_BP[2](1, 1) = RBP2_1_1;
  out.R_BP[2](1, 2) = RBP2_1_2;
  out.R_BP[2](2, 0) = RBP2_2_0;
  out.R_BP[2](2, 1) = RBP2_2_1;
  out.R_BP[2](2, 2) = RBP2_2_2;
  out.p_PoBo_P[2][0] = 0.8;
  out.p_PoBo_P[2][1] = 0;
  out.p_PoBo_P[2][2] = 0;
}

// Body 4 (arm3): 218 operations.
template <class T>
void body3([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  const T q_7 = q[7];
  const T u_6 = out.u[6];
  const T R0_00 = kin.R_WB[0](0, 0);
  const T R0_01 = kin.R_WB[0](0, 1);
  const T R0_02 = kin.R_WB[0](0, 2);
  const T R0_10 = kin.R_WB[0](1, 0);
  const T R0_11 = kin.R_WB[0](1, 1);
  const T R0_12 = kin.R_WB[0](1, 2);
  const T R0_20 = kin.R_WB[0](2, 0);
  const T R0_21 = kin.R_WB[0](2, 1);
  const T R0_22 = kin.R_WB[0](2, 2);
  const T p0_0 = kin.p_WBo[0][0];
  const T p0_1 = kin.p_WBo[0][1];
  const T p0_2 = kin.p_WBo[0][2];
  const T v0_0 = kin.v_WBo[0][0];
  const T v0_1 = kin.v_WBo[0][1];
  const T v0_2 = kin.v_WBo[0][2];
  const T w0_0 = kin.w_WB[0][0];
  const T w0_1 = kin.w_WB[0][1];
  const T w0_2 = kin.w_WB[0][2];
  const T tb3_0 = cos(q_7);
  const T tb3_1 = 0.39926252188357425*R0_02;
  const T tb3_2 = 0.9126678074548391*R0_00 + 0.08733219254516082*R0_01 - tb3_1;
  const T tb3_3 = sin(q_7);
  const T tb3_4 = 0.08733219254516082*R0_00 + 0.9126678074548391*R0_01 + tb3_1;
  const T tb3_5 = 0.24740395925452294*tb3_4;
  const T tb3_6 = 0.39926252188357425*R0_00 - 0.39926252188357425*R0_01 + 0.8253356149096783*R0_02;
  const T tb3_7 = 0.9689124217106447*tb3_6;
  const T tb3_8 = 0.39926252188357425*R0_12;
  const T tb3_9 = 0.9126678074548391*R0_10 + 0.08733219254516082*R0_11 - tb3_8;
  const T tb3_10 = 0.08733219254516082*R0_10 + 0.9126678074548391*R0_11 + tb3_8;
  const T tb3_11 = 0.24740395925452294*tb3_10;
  const T tb3_12 = 0.39926252188357425*R0_10 - 0.39926252188357425*R0_11 + 0.8253356149096783*R0_12;
  const T tb3_13 = 0.9689124217106447*tb3_12;
  const T tb3_14 = 0.39926252188357425*R0_22;
  const T tb3_15 = 0.9126678074548391*R0_20 + 0.08733219254516082*R0_21 - tb3_14;
  const T tb3_16 = 0.08733219254516082*R0_20 + 0.9126678074548391*R0_21 + tb3_14;
  const T tb3_17 = 0.24740395925452294*tb3_16;
  const T tb3_18 = 0.39926252188357425*R0_20 - 0.39926252188357425*R0_21 + 0.8253356149096783*R0_22;
  const T tb3_19 = 0.9689124217106447*tb3_18;
  const T tb3_20 = 0.019963126094178715*R0_00 + 0.04126678074548392*R0_02;
  const T tb3_21 = 0.019963126094178715*R0_10 + 0.04126678074548392*R0_12;
  const T tb3_22 = 0.019963126094178715*R0_20 + 0.04126678074548392*R0_22;
  const T tb3_23 = 0.9689124217106447*u_6;
  const T tb3_24 = 0.24740395925452294*u_6;
  const T tb3_25 = tb3_23*tb3_4 + tb3_24*tb3_6;
  const T tb3_26 = tb3_10*tb3_23 + tb3_12*tb3_24;
  const T tb3_27 = tb3_16*tb3_23 + tb3_18*tb3_24;
  const T tb3_28 = 0.4*R0_21;
  const T tb3_29 = 0.4*w0_2;
  const T tb3_30 = R0_11*tb3_29;
  const T tb3_31 = -0.019963126094178715*R0_21 + tb3_22;
  const T tb3_32 = -0.019963126094178715*R0_11 + tb3_21;
  const T tb3_33 = tb3_31*w0_1 - tb3_32*w0_2;
  const T tb3_34 = -0.019963126094178715*R0_01 + tb3_20;
  const T tb3_35 = tb3_31*w0_0;
  const T tb3_36 = R0_01*tb3_29 - tb3_28*w0_0;
  const T tb3_37 = 0.4*R0_01*w0_1;
  const T tb3_38 = tb3_32*w0_0 - tb3_34*w0_1;
  const T tb3_39 = 0.4*R0_11*w0_0 - tb3_37;
  const T tb3_40 = tb3_34*w0_2 - tb3_35;
  const T tb3_41 = 0.4*R0_21*w0_1 - tb3_30;
  const T R3_00 = tb3_0*tb3_2 + tb3_3*tb3_5 - tb3_3*tb3_7;
  const T R3_01 = 0.18339637486817395*R0_00 + 0.7855160468424707*R0_01 + 0.5910417158189339*R0_02;
  const T R3_02 = -tb3_0*tb3_5 + tb3_0*tb3_7 + tb3_2*tb3_3;
  const T R3_10 = tb3_0*tb3_9 + tb3_11*tb3_3 - tb3_13*tb3_3;
  const T R3_11 = 0.18339637486817395*R0_10 + 0.7855160468424707*R0_11 + 0.5910417158189339*R0_12;
  const T R3_12 = -tb3_0*tb3_11 + tb3_0*tb3_13 + tb3_3*tb3_9;
  const T R3_20 = tb3_0*tb3_15 + tb3_17*tb3_3 - tb3_19*tb3_3;
  const T R3_21 = 0.18339637486817395*R0_20 + 0.7855160468424707*R0_21 + 0.5910417158189339*R0_22;
  const T R3_22 = -tb3_0*tb3_17 + tb3_0*tb3_19 + tb3_15*tb3_3;
  const T p3_0 = 0.3800368739058213*R0_01 + p0_0 + tb3_20;
  const T p3_1 = 0.3800368739058213*R0_11 + p0_1 + tb3_21;
  const T p3_2 = 0.3800368739058213*R0_21 + p0_2 + tb3_22;
  const T w3_0 = tb3_25 + w0_0;
  const T w3_1 = tb3_26 + w0_1;
  const T w3_2 = tb3_27 + w0_2;
  const T v3_0 = tb3_28*w0_1 - tb3_30 + tb3_33 + v0_0;
  const T v3_1 = tb3_34*w0_2 - tb3_35 + tb3_36 + v0_1;
  const T v3_2 = 0.4*R0_11*w0_0 - tb3_37 + tb3_38 + v0_2;
  const T al3_0 = -tb3_26*w0_2 + tb3_27*w0_1;
  const T al3_1 = tb3_25*w0_2 - tb3_27*w0_0;
  const T al3_2 = -tb3_25*w0_1 + tb3_26*w0_0;
  const T a3_0 = -tb3_36*w0_2 + tb3_38*w0_1 + tb3_39*w0_1 - tb3_40*w0_2;
  const T a3_1 = tb3_33*w0_2 - tb3_38*w0_0 - tb3_39*w0_0 + tb3_41*w0_2;
  const T a3_2 = -tb3_33*w0_1 + tb3_36*w0_0 + tb3_40*w0_0 - tb3_41*w0_1;
  const T RBP3_0_0 = 0.9126678074548391*tb3_0 - 0.3652440867704621*tb3_3;
  const T RBP3_0_1 = 0.08733219254516082*tb3_0 + 0.612648046024985*tb3_3;
  const T RBP3_0_2 = -0.39926252188357425*tb3_0 - 0.7008988006702387*tb3_3;
  const T RBP3_2_0 = 0.3652440867704621*tb3_0 + 0.9126678074548391*tb3_3;
  const T RBP3_2_1 = -0.612648046024985*tb3_0 + 0.08733219254516082*tb3_3;
  const T RBP3_2_2 = 0.7008988006702387*tb3_0 - 0.39926252188357425*tb3_3;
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
  out.S[3](4, 0) = 0.9999999999999999;
  out.S[3](5, 0) = 0;
  out.R_BP[3](0, 0) = RBP3_0_0;
  out.R_BP[3](0, 1) = RBP3_0_1;
  out.R_BP[3](0, 2) = RBP3_0_2;
  out.R_BP[3](1, 0) = 0.18339637486817395;
  out.R_BP[3](1, 1) = 0.7855160468424707;
  out.R_BP[3](1, 2) = 0.5910417158189339;
  out.R_BP[3](2, 0) = RBP3_2_0;
  out.R_BP[3](2, 1) = RBP3_2_1;
  out.R_BP[3](2, 2) = RBP3_2_2;
  out.p_PoBo_P[3][0] = 0.019963126094178715;
  out.p_PoBo_P[3][1] = 0.3800368739058213;
  out.p_PoBo_P[3][2] = 0.04126678074548392;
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
  kinematics_steps::body0<T>(mb_, q, samples, out);
  kinematics_steps::body1<T>(mb_, q, samples, out);
  kinematics_steps::body2<T>(mb_, q, samples, out);
  kinematics_steps::body3<T>(mb_, q, samples, out);
}

template void GeneratedModel::kinematics<double>(double, const double*, const double*, KinematicsT<double>&) const;
template void GeneratedModel::kinematics<Dual>(double, const Dual*, const Dual*, KinematicsT<Dual>&) const;

}  // namespace kanegen::generated::free_floating_tree_walk_loop
