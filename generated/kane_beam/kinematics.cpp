// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: kane_beam
// Model content hash (SHA-256): ca83ad7f541b13a7e43b2843afda21dcdf9ce3f6f08f50e2d122fbb507168c7b
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 3 (before CSE 5), dynamics 347
#include "kane_beam/kinematics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "kanegen/engine/zero_pattern.hpp"

namespace kanegen::generated::kane_beam {

GeneratedModel::GeneratedModel(const MultibodyModel& mb) : mb_(mb) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("generated code for model 'kane_beam': ") + what + " differs");
  };
  require(static_cast<int>(mb.bodies.size()) == 2, "number of bodies");
  require(static_cast<int>(mb.loads.size()) == 0, "number of applied loads");
  require(mb.gravity == Vec3(0.0, 0.0, 0.0), "gravity");
  require(mb.nq == 8, "nq");
  require(mb.nu == 9, "nu");
  require(mb.ny == 8, "ny");
  require(mb.np == 1, "np");
  require(mb.bodies[0].invariants && invariant_pattern_within(*mb.bodies[0].invariants,
          "000000000000100010001"),
          "body 1 (hub): inertia invariants non-zero where the generated code leaves them out");
  require(mb.bodies[1].invariants && invariant_pattern_within(*mb.bodies[1].invariants,
          "100100100010010010001001001100000000100000000100000000000100000000100000000100000000000100000000"
          "100000000100100000000000000000000100000000100000000100000000000100000000100000000100000000000100"
          "000000000100000000100000000100000000000100000000100000000100010000000010000000000010000000010000"
          "000010000000000010000000010000000010010000000010000000000010000000010000000010000000000010000000"
          "010000000010010000000010000000000010000000010000000010000000000010000000010000000010001000000001"
          "000000000001000000001000000001000000000001000000001000000001001000000001000000000001000000001000"
          "000001000000000001000000001000000001001000000001000000000001000000001000000001000000000001000000"
          "001000000001100010001000000001001001010010010000000001001001010010010000000001001001010010010000"
          "000001001001010010010001001000000000100100100001001000000000100100100001001000000000100100100010"
          "010100100100000000000010010100100100000000000010010100100100000000000100000000100000000100000000"
          "100000000100000000100000000100000000100000000100100101001001000000000100100101001001000100100000"
          "000010010010000100100000000010010010000100100000000010010010001001010010010000000000001001010010"
          "010000000000001001010010010000000000000000000000000000001010000001010000001010000000100010000100"
          "010000100010000000000000000000000000000000000000000000000000000000000000000010010010000000000000"
          "000010010010000000000000000010010010000000010010010000000000000000010010010000000000000000010010"
          "0100000000000"),
          "body 2 (beam): inertia invariants non-zero where the generated code leaves them out");
  require(second_moments_symmetric(*mb.bodies[1].invariants),
          "body 2 (beam): inertia invariants X2_sr not exactly X2_rs^T, which the generated code assumes");
  require(mb.bodies[1].modal && pattern_within(zero_pattern(mb.bodies[1].modal->K),
          "1000000001000000001000000001000000001000000001000000001000000001"),
          "body 2 (beam): modal stiffness non-zero where the generated code leaves it out");
  require(mb.bodies[1].modal->G_axial.size() == 2, "body 2 (beam): number of axial G matrices");
  require(pattern_within(zero_pattern(mb.bodies[1].modal->G_axial[0]),
          "0000000000000000001110000011100000111000000001110000011100000111"),
          "body 2 (beam): axial G matrix 0 non-zero where the generated code leaves it out");
  require(pattern_within(zero_pattern(mb.bodies[1].modal->G_axial[1]),
          "0000000000000000001110000011100000111000000001110000011100000111"),
          "body 2 (beam): axial G matrix 1 non-zero where the generated code leaves it out");
  require(mb.bodies[0].parent == 0 && mb.bodies[0].n_modes == 0 && mb.bodies[0].flexible == false && mb.bodies[0].quaternion == false, "body 1 (hub): parent, modes, kind, quaternion");
  require(mb.bodies[0].joint_on_beam == false && mb.bodies[0].angles.size() == 1 && mb.bodies[0].translations.size() == 0, "body 1 (hub): joint structure");
  require(mb.bodies[0].angles[0].axis == 2 && mb.bodies[0].angles[0].mode == DofMode::Prescribed && mb.bodies[0].angles[0].coord == -1 && mb.bodies[0].angles[0].speed == 0, "body 1 (hub): hub_joint.r3");
  require(mb.bodies[1].parent == 1 && mb.bodies[1].n_modes == 8 && mb.bodies[1].flexible == true && mb.bodies[1].quaternion == false, "body 2 (beam): parent, modes, kind, quaternion");
  require(mb.bodies[1].joint_on_beam == false && mb.bodies[1].angles.size() == 0 && mb.bodies[1].translations.size() == 0, "body 2 (beam): joint structure");
  require(mb.bodies[1].modal_coord == 0 && mb.bodies[1].modal_speed == 1, "body 2 (beam): modal coordinates");
  require(mb.bodies[1].modal->membrane.size() == 10 && mb.bodies[1].modal->damping.size() == 8 && (mb.bodies[1].modal->damping.cwiseAbs().maxCoeff() > 0.0) == false, "body 2 (beam): membrane elements, damping");
  {  // body 1's invariant entries that its steps read
    [[maybe_unused]] const BodyInvariants& inv = *mb.bodies[0].invariants;
    double* pack = inertia_pack_.data() + 0;
    pack[0] = inv.J_slab(2, 2);
  }
  {  // body 2's invariant entries that its steps read
    [[maybe_unused]] const BodyInvariants& inv = *mb.bodies[1].invariants;
    double* pack = inertia_pack_.data() + 1;
    pack[0] = inv.Gamma0(2, 2);
    pack[1] = inv.Gamma0(2, 3);
    pack[2] = inv.Gamma0(2, 4);
    pack[3] = inv.Gamma1[0](2, 2);
    pack[4] = inv.Gamma1[0](2, 3);
    pack[5] = inv.Gamma1[0](2, 4);
    pack[6] = inv.Gamma1[1](2, 2);
    pack[7] = inv.Gamma1[1](2, 3);
    pack[8] = inv.Gamma1[1](2, 4);
    pack[9] = inv.Gamma1[2](2, 0);
    pack[10] = inv.Gamma1[2](2, 1);
    pack[11] = inv.Gamma1[3](2, 0);
    pack[12] = inv.Gamma1[3](2, 1);
    pack[13] = inv.Gamma1[4](2, 0);
    pack[14] = inv.Gamma1[4](2, 1);
    pack[15] = inv.Jpsi(2, 2);
    pack[16] = inv.Jpsi(2, 3);
    pack[17] = inv.Jpsi(2, 4);
    pack[18] = inv.J_slab(2, 2);
    pack[19] = inv.X0(0, 0);
    pack[20] = inv.X1[0](0, 0);
    pack[21] = inv.X1[1](0, 0);
    pack[22] = inv.X2[0](0, 0);
    pack[23] = inv.X2[18](1, 1);
    pack[24] = inv.X2[19](1, 1);
    pack[25] = inv.X2[20](1, 1);
    pack[26] = inv.X2[26](1, 1);
    pack[27] = inv.X2[27](1, 1);
    pack[28] = inv.X2[28](1, 1);
    pack[29] = inv.X2[34](1, 1);
    pack[30] = inv.X2[35](1, 1);
    pack[31] = inv.X2[36](1, 1);
    pack[32] = inv.X2[45](2, 2);
    pack[33] = inv.X2[46](2, 2);
    pack[34] = inv.X2[47](2, 2);
    pack[35] = inv.X2[53](2, 2);
    pack[36] = inv.X2[54](2, 2);
    pack[37] = inv.X2[55](2, 2);
    pack[38] = inv.X2[61](2, 2);
    pack[39] = inv.X2[62](2, 2);
    pack[40] = inv.X2[63](2, 2);
    pack[41] = inv.X2[9](0, 0);
    pack[42] = inv.w[10][2];
    pack[43] = inv.w[11][2];
    pack[44] = inv.w[12][2];
    pack[45] = inv.w[16][2];
    pack[46] = inv.w[17][2];
    pack[47] = inv.w[24][2];
    pack[48] = inv.w[25][2];
    pack[49] = inv.w[2][2];
    pack[50] = inv.w[32][2];
    pack[51] = inv.w[33][2];
    pack[52] = inv.w[3][2];
    pack[53] = inv.w[4][2];
  }
  {  // body 2's G_j for membrane_products(), [row][column][mode]
    const BeamModalData& md = *mb.bodies[1].modal;
    double* pack = membrane_pack_.data() + 0;
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](2, 2);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](2, 3);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](2, 4);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](3, 2);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](3, 3);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](3, 4);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 2);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 3);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 4);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 5);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 6);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 7);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 5);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 6);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 7);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 5);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 6);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 7);
  }
}

// Each body's kinematics is a function of its own, which reads what it needs of its ancestors'
// results where they were stored: GCC's register allocation grows faster than linearly with the
// size of a function, and a long chain as one function took a minute to compile.
namespace kinematics_steps {

// The prescribed DOFs' profiles, sampled once per call.
struct Samples {
  ProfileSample ps_ang1_0;
};

// Body 1 (hub): 3 operations.
template <class T>
void body0([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  [[maybe_unused]] const ProfileSample& ps_ang1_0 = samples.ps_ang1_0;
  const T pq_ang1_0 = ps_ang1_0.q;
  const T u_0 = out.u[0];
  const T tb0_0 = cos(pq_ang1_0);
  const T tb0_1 = sin(pq_ang1_0);
  const T R0_00 = tb0_0;
  const T R0_01 = -tb0_1;
  const T R0_10 = tb0_1;
  const T R0_11 = tb0_0;
  const T w0_2 = u_0;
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
  out.p_WBo[0][1] = 0;
  out.p_WBo[0][2] = 0;
  out.w_WB[0][0] = 0;
  out.w_WB[0][1] = 0;
  out.w_WB[0][2] = w0_2;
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
  out.S[0](4, 0) = 0;
  out.S[0](5, 0) = 1.0;
}

// Body 2 (beam): 0 operations.
template <class T>
void body1([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
  [[maybe_unused]] const ProfileSample& ps_ang1_0 = samples.ps_ang1_0;
  const T R0_00 = kin.R_WB[0](0, 0);
  const T R0_01 = kin.R_WB[0](0, 1);
  const T R0_10 = kin.R_WB[0](1, 0);
  const T R0_11 = kin.R_WB[0](1, 1);
  const T w0_2 = kin.w_WB[0][2];
  const T R1_00 = R0_00;
  const T R1_01 = R0_01;
  const T R1_10 = R0_10;
  const T R1_11 = R0_11;
  const T w1_2 = w0_2;
  out.R_WB[1](0, 0) = R1_00;
  out.R_WB[1](0, 1) = R1_01;
  out.R_WB[1](0, 2) = 0;
  out.R_WB[1](1, 0) = R1_10;
  out.R_WB[1](1, 1) = R1_11;
  out.R_WB[1](1, 2) = 0;
  out.R_WB[1](2, 0) = 0;
  out.R_WB[1](2, 1) = 0;
  out.R_WB[1](2, 2) = 1.0;
  out.p_WBo[1][0] = 0;
  out.p_WBo[1][1] = 0;
  out.p_WBo[1][2] = 0;
  out.w_WB[1][0] = 0;
  out.w_WB[1][1] = 0;
  out.w_WB[1][2] = w1_2;
  out.v_WBo[1][0] = 0;
  out.v_WBo[1][1] = 0;
  out.v_WBo[1][2] = 0;
  out.a_bias[1][0] = 0;
  out.a_bias[1][1] = 0;
  out.a_bias[1][2] = 0;
  out.alpha_bias[1][0] = 0;
  out.alpha_bias[1][1] = 0;
  out.alpha_bias[1][2] = 0;
  out.R_BP[1](0, 0) = 1.0;
  out.R_BP[1](0, 1) = 0;
  out.R_BP[1](0, 2) = 0;
  out.R_BP[1](1, 0) = 0;
  out.R_BP[1](1, 1) = 1.0;
  out.R_BP[1](1, 2) = 0;
  out.R_BP[1](2, 0) = 0;
  out.R_BP[1](2, 1) = 0;
  out.R_BP[1](2, 2) = 1.0;
  out.p_PoBo_P[1][0] = 0;
  out.p_PoBo_P[1][1] = 0;
  out.p_PoBo_P[1][2] = 0;
}

}  // namespace kinematics_steps

template <class T>
void GeneratedModel::kinematics(double t, const T*, const T* y, KinematicsT<T>& out) const {
  const kinematics_steps::Samples samples{kanegen::evaluate(*mb_.bodies[0].angles[0].profile, t)};
  const ProfileSample& ps_ang1_0 = samples.ps_ang1_0;
  out.ud_p[0] = ps_ang1_0.qdd;
  out.u[0] = ps_ang1_0.qd;
  out.u[1] = y[0];
  out.u[2] = y[1];
  out.u[3] = y[2];
  out.u[4] = y[3];
  out.u[5] = y[4];
  out.u[6] = y[5];
  out.u[7] = y[6];
  out.u[8] = y[7];
  kinematics_steps::body0<T>(mb_, nullptr, samples, out);
  kinematics_steps::body1<T>(mb_, nullptr, samples, out);
}

template void GeneratedModel::kinematics<double>(double, const double*, const double*, KinematicsT<double>&) const;
template void GeneratedModel::kinematics<Dual>(double, const Dual*, const Dual*, KinematicsT<Dual>&) const;

}  // namespace kanegen::generated::kane_beam
