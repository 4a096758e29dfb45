// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: double_pendulum
// Model content hash (SHA-256): 939673d6fce1e2d09117d64f92e59cddd914e2ab4e516b67e42ec8a723055430
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 27 (before CSE 40), dynamics 69
#include "double_pendulum/kinematics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kanegen::generated::double_pendulum {

GeneratedModel::GeneratedModel(const MultibodyModel& mb) : mb_(mb) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("generated code for model 'double_pendulum': ") + what + " differs");
  };
  require(static_cast<int>(mb.bodies.size()) == 2, "number of bodies");
  require(static_cast<int>(mb.loads.size()) == 0, "number of applied loads");
  require(mb.gravity == Vec3(0.0, 0.0, -9.81), "gravity");
  require(mb.nq == 2, "nq");
  require(mb.nu == 2, "nu");
  require(mb.ny == 2, "ny");
  require(mb.np == 0, "np");
  require(mb.bodies[0].invariants && invariant_pattern_within(*mb.bodies[0].invariants,
          "100100000000100010001"),
          "body 1 (link1): inertia invariants non-zero where the generated code leaves them out");
  require(mb.bodies[1].invariants && invariant_pattern_within(*mb.bodies[1].invariants,
          "100100000000100010001"),
          "body 2 (link2): inertia invariants non-zero where the generated code leaves them out");
  require(mb.bodies[0].parent == 0 && mb.bodies[0].n_modes == 0 && mb.bodies[0].flexible == false && mb.bodies[0].quaternion == false, "body 1 (link1): parent, modes, kind, quaternion");
  require(mb.bodies[0].joint_on_beam == false && mb.bodies[0].angles.size() == 1 && mb.bodies[0].translations.size() == 0, "body 1 (link1): joint structure");
  require(mb.bodies[0].angles[0].axis == 1 && mb.bodies[0].angles[0].mode == DofMode::Free && mb.bodies[0].angles[0].coord == 0 && mb.bodies[0].angles[0].speed == 0, "body 1 (link1): shoulder.r2");
  require(mb.bodies[1].parent == 1 && mb.bodies[1].n_modes == 0 && mb.bodies[1].flexible == false && mb.bodies[1].quaternion == false, "body 2 (link2): parent, modes, kind, quaternion");
  require(mb.bodies[1].joint_on_beam == false && mb.bodies[1].angles.size() == 1 && mb.bodies[1].translations.size() == 0, "body 2 (link2): joint structure");
  require(mb.bodies[1].angles[0].axis == 1 && mb.bodies[1].angles[0].mode == DofMode::Free && mb.bodies[1].angles[0].coord == 1 && mb.bodies[1].angles[0].speed == 1, "body 2 (link2): elbow.r2");
  {  // body 1's invariant entries that its steps read
    [[maybe_unused]] const BodyInvariants& inv = *mb.bodies[0].invariants;
    double* pack = inertia_pack_.data() + 0;
    pack[0] = inv.J_slab(1, 1);
    pack[1] = inv.X0(0, 0);
    pack[2] = inv.c0[0];
  }
  {  // body 2's invariant entries that its steps read
    [[maybe_unused]] const BodyInvariants& inv = *mb.bodies[1].invariants;
    double* pack = inertia_pack_.data() + 3;
    pack[0] = inv.J_slab(1, 1);
    pack[1] = inv.X0(0, 0);
    pack[2] = inv.c0[0];
  }
}

// Each body's kinematics is a function of its own, which reads what it needs of its ancestors'
// results where they were stored: GCC's register allocation grows faster than linearly with the
// size of a function, and a long chain as one function took a minute to compile.
namespace kinematics_steps {

// The prescribed DOFs' profiles, sampled once per call.
struct Samples {
};

// Body 1 (link1): 3 operations.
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

// Body 2 (link2): 24 operations.
template <class T>
void body1([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  const T q_1 = q[1];
  const T u_1 = out.u[1];
  const T R0_00 = kin.R_WB[0](0, 0);
  const T R0_02 = kin.R_WB[0](0, 2);
  const T R0_20 = kin.R_WB[0](2, 0);
  const T R0_22 = kin.R_WB[0](2, 2);
  const T w0_1 = kin.w_WB[0][1];
  const T tb1_0 = cos(q_1);
  const T tb1_1 = sin(q_1);
  const T tb1_2 = (w0_1)*(w0_1);
  const T R1_00 = R0_00*tb1_0 - R0_02*tb1_1;
  const T R1_02 = R0_00*tb1_1 + R0_02*tb1_0;
  const T R1_20 = R0_20*tb1_0 - R0_22*tb1_1;
  const T R1_22 = R0_20*tb1_1 + R0_22*tb1_0;
  const T p1_0 = R0_00;
  const T p1_2 = R0_20;
  const T w1_1 = u_1 + w0_1;
  const T v1_0 = R0_20*w0_1;
  const T v1_2 = -R0_00*w0_1;
  const T a1_0 = -R0_00*tb1_2;
  const T a1_2 = -R0_20*tb1_2;
  const T RBP1_0_0 = tb1_0;
  const T RBP1_0_2 = -tb1_1;
  const T RBP1_2_0 = tb1_1;
  const T RBP1_2_2 = tb1_0;
  out.R_WB[1](0, 0) = R1_00;
  out.R_WB[1](0, 1) = 0;
  out.R_WB[1](0, 2) = R1_02;
  out.R_WB[1](1, 0) = 0;
  out.R_WB[1](1, 1) = 1.0;
  out.R_WB[1](1, 2) = 0;
  out.R_WB[1](2, 0) = R1_20;
  out.R_WB[1](2, 1) = 0;
  out.R_WB[1](2, 2) = R1_22;
  out.p_WBo[1][0] = p1_0;
  out.p_WBo[1][1] = 0;
  out.p_WBo[1][2] = p1_2;
  out.w_WB[1][0] = 0;
  out.w_WB[1][1] = w1_1;
  out.w_WB[1][2] = 0;
  out.v_WBo[1][0] = v1_0;
  out.v_WBo[1][1] = 0;
  out.v_WBo[1][2] = v1_2;
  out.a_bias[1][0] = a1_0;
  out.a_bias[1][1] = 0;
  out.a_bias[1][2] = a1_2;
  out.alpha_bias[1][0] = 0;
  out.alpha_bias[1][1] = 0;
  out.alpha_bias[1][2] = 0;
  out.S[1](0, 0) = 0;
  out.S[1](1, 0) = 0;
  out.S[1](2, 0) = 0;
  out.S[1](3, 0) = 0;
  out.S[1](4, 0) = 1.0;
  out.S[1](5, 0) = 0;
  out.R_BP[1](0, 0) = RBP1_0_0;
  out.R_BP[1](0, 1) = 0;
  out.R_BP[1](0, 2) = RBP1_0_2;
  out.R_BP[1](1, 0) = 0;
  out.R_BP[1](1, 1) = 1.0;
  out.R_BP[1](1, 2) = 0;
  out.R_BP[1](2, 0) = RBP1_2_0;
  out.R_BP[1](2, 1) = 0;
  out.R_BP[1](2, 2) = RBP1_2_2;
  out.p_PoBo_P[1][0] = 1.0;
  out.p_PoBo_P[1][1] = 0;
  out.p_PoBo_P[1][2] = 0;
}

}  // namespace kinematics_steps

template <class T>
void GeneratedModel::kinematics(double, const T* q, const T* y, KinematicsT<T>& out) const {
  const kinematics_steps::Samples samples{};
  out.u[0] = y[0];
  out.u[1] = y[1];
  kinematics_steps::body0<T>(mb_, q, samples, out);
  kinematics_steps::body1<T>(mb_, q, samples, out);
}

template void GeneratedModel::kinematics<double>(double, const double*, const double*, KinematicsT<double>&) const;
template void GeneratedModel::kinematics<Dual>(double, const Dual*, const Dual*, KinematicsT<Dual>&) const;

}  // namespace kanegen::generated::double_pendulum
