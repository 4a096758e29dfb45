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
  {  // body 1's invariant entries that its steps read
    [[maybe_unused]] const BodyInvariants& inv = *mb.bodies[0].invariants;
    double* pack = inertia_pack_.data() + 0;
    pack[0] = inv.J_slab(1, 1);
    pack[1] = inv.X0(0, 0);
  }
  {  // body 2's invariant entries that its steps read
    [[maybe_unused]] const BodyInvariants& inv = *mb.bodies[1].invariants;
    double* pack = inertia_pack_.data() + 2;
    pack[0] = inv.J_slab(0, 0);
    pack[1] = inv.J_slab(1, 1);
    pack[2] = inv.J_slab(2, 2);
    pack[3] = inv.X0(0, 0);
    pack[4] = inv.c0[0];
  }
  {  // body 3's invariant entries that its steps read
    [[maybe_unused]] const BodyInvariants& inv = *mb.bodies[2].invariants;
    double* pack = inertia_pack_.data() + 7;
    pack[0] = inv.A[2](1, 2);
    pack[1] = inv.A[2](2, 1);
    pack[2] = inv.A[3](0, 1);
    pack[3] = inv.A[3](1, 0);
    pack[4] = inv.A[4](0, 1);
    pack[5] = inv.A[4](1, 0);
    pack[6] = inv.A[5](0, 1);
    pack[7] = inv.A[5](1, 0);
    pack[8] = inv.A[6](0, 2);
    pack[9] = inv.A[6](2, 0);
    pack[10] = inv.A[7](0, 2);
    pack[11] = inv.A[7](2, 0);
    pack[12] = inv.A[8](0, 2);
    pack[13] = inv.A[8](2, 0);
    pack[14] = inv.C1(0, 0);
    pack[15] = inv.C1(0, 1);
    pack[16] = inv.C1(1, 3);
    pack[17] = inv.C1(1, 4);
    pack[18] = inv.C1(1, 5);
    pack[19] = inv.C1(2, 6);
    pack[20] = inv.C1(2, 7);
    pack[21] = inv.C1(2, 8);
    pack[22] = inv.Gamma0(1, 6);
    pack[23] = inv.Gamma0(1, 7);
    pack[24] = inv.Gamma0(1, 8);
    pack[25] = inv.Gamma0(2, 3);
    pack[26] = inv.Gamma0(2, 4);
    pack[27] = inv.Gamma0(2, 5);
    pack[28] = inv.Gamma1[0](1, 6);
    pack[29] = inv.Gamma1[0](1, 7);
    pack[30] = inv.Gamma1[0](1, 8);
    pack[31] = inv.Gamma1[0](2, 3);
    pack[32] = inv.Gamma1[0](2, 4);
    pack[33] = inv.Gamma1[0](2, 5);
    pack[34] = inv.Gamma1[1](1, 6);
    pack[35] = inv.Gamma1[1](1, 7);
    pack[36] = inv.Gamma1[1](1, 8);
    pack[37] = inv.Gamma1[1](2, 3);
    pack[38] = inv.Gamma1[1](2, 4);
    pack[39] = inv.Gamma1[1](2, 5);
    pack[40] = inv.Gamma1[3](0, 6);
    pack[41] = inv.Gamma1[3](0, 7);
    pack[42] = inv.Gamma1[3](0, 8);
    pack[43] = inv.Gamma1[3](2, 0);
    pack[44] = inv.Gamma1[3](2, 1);
    pack[45] = inv.Gamma1[4](0, 6);
    pack[46] = inv.Gamma1[4](0, 7);
    pack[47] = inv.Gamma1[4](0, 8);
    pack[48] = inv.Gamma1[4](2, 0);
    pack[49] = inv.Gamma1[4](2, 1);
    pack[50] = inv.Gamma1[5](0, 6);
    pack[51] = inv.Gamma1[5](0, 7);
    pack[52] = inv.Gamma1[5](0, 8);
    pack[53] = inv.Gamma1[5](2, 0);
    pack[54] = inv.Gamma1[5](2, 1);
    pack[55] = inv.Gamma1[6](0, 3);
    pack[56] = inv.Gamma1[6](0, 4);
    pack[57] = inv.Gamma1[6](0, 5);
    pack[58] = inv.Gamma1[6](1, 0);
    pack[59] = inv.Gamma1[6](1, 1);
    pack[60] = inv.Gamma1[7](0, 3);
    pack[61] = inv.Gamma1[7](0, 4);
    pack[62] = inv.Gamma1[7](0, 5);
    pack[63] = inv.Gamma1[7](1, 0);
    pack[64] = inv.Gamma1[7](1, 1);
    pack[65] = inv.Gamma1[8](0, 3);
    pack[66] = inv.Gamma1[8](0, 4);
    pack[67] = inv.Gamma1[8](0, 5);
    pack[68] = inv.Gamma1[8](1, 0);
    pack[69] = inv.Gamma1[8](1, 1);
    pack[70] = inv.Jpsi(0, 2);
    pack[71] = inv.Jpsi(1, 6);
    pack[72] = inv.Jpsi(1, 7);
    pack[73] = inv.Jpsi(1, 8);
    pack[74] = inv.Jpsi(2, 3);
    pack[75] = inv.Jpsi(2, 4);
    pack[76] = inv.Jpsi(2, 5);
    pack[77] = inv.J_slab(0, 0);
    pack[78] = inv.J_slab(1, 1);
    pack[79] = inv.J_slab(2, 2);
    pack[80] = inv.X0(0, 0);
    pack[81] = inv.X1[0](0, 0);
    pack[82] = inv.X1[1](0, 0);
    pack[83] = inv.X1[3](0, 1);
    pack[84] = inv.X1[4](0, 1);
    pack[85] = inv.X1[5](0, 1);
    pack[86] = inv.X1[6](0, 2);
    pack[87] = inv.X1[7](0, 2);
    pack[88] = inv.X1[8](0, 2);
    pack[89] = inv.X2[0](0, 0);
    pack[90] = inv.X2[10](0, 0);
    pack[91] = inv.X2[12](0, 1);
    pack[92] = inv.X2[13](0, 1);
    pack[93] = inv.X2[14](0, 1);
    pack[94] = inv.X2[15](0, 2);
    pack[95] = inv.X2[16](0, 2);
    pack[96] = inv.X2[17](0, 2);
    pack[97] = inv.X2[27](1, 0);
    pack[98] = inv.X2[28](1, 0);
    pack[99] = inv.X2[30](1, 1);
    pack[100] = inv.X2[31](1, 1);
    pack[101] = inv.X2[32](1, 1);
    pack[102] = inv.X2[33](1, 2);
    pack[103] = inv.X2[34](1, 2);
    pack[104] = inv.X2[35](1, 2);
    pack[105] = inv.X2[36](1, 0);
    pack[106] = inv.X2[37](1, 0);
    pack[107] = inv.X2[39](1, 1);
    pack[108] = inv.X2[3](0, 1);
    pack[109] = inv.X2[40](1, 1);
    pack[110] = inv.X2[41](1, 1);
    pack[111] = inv.X2[42](1, 2);
    pack[112] = inv.X2[43](1, 2);
    pack[113] = inv.X2[44](1, 2);
    pack[114] = inv.X2[45](1, 0);
    pack[115] = inv.X2[46](1, 0);
    pack[116] = inv.X2[48](1, 1);
    pack[117] = inv.X2[49](1, 1);
    pack[118] = inv.X2[4](0, 1);
    pack[119] = inv.X2[50](1, 1);
    pack[120] = inv.X2[51](1, 2);
    pack[121] = inv.X2[52](1, 2);
    pack[122] = inv.X2[53](1, 2);
    pack[123] = inv.X2[54](2, 0);
    pack[124] = inv.X2[55](2, 0);
    pack[125] = inv.X2[57](2, 1);
    pack[126] = inv.X2[58](2, 1);
    pack[127] = inv.X2[59](2, 1);
    pack[128] = inv.X2[5](0, 1);
    pack[129] = inv.X2[60](2, 2);
    pack[130] = inv.X2[61](2, 2);
    pack[131] = inv.X2[62](2, 2);
    pack[132] = inv.X2[63](2, 0);
    pack[133] = inv.X2[64](2, 0);
    pack[134] = inv.X2[66](2, 1);
    pack[135] = inv.X2[67](2, 1);
    pack[136] = inv.X2[68](2, 1);
    pack[137] = inv.X2[69](2, 2);
    pack[138] = inv.X2[6](0, 2);
    pack[139] = inv.X2[70](2, 2);
    pack[140] = inv.X2[71](2, 2);
    pack[141] = inv.X2[72](2, 0);
    pack[142] = inv.X2[73](2, 0);
    pack[143] = inv.X2[75](2, 1);
    pack[144] = inv.X2[76](2, 1);
    pack[145] = inv.X2[77](2, 1);
    pack[146] = inv.X2[78](2, 2);
    pack[147] = inv.X2[79](2, 2);
    pack[148] = inv.X2[7](0, 2);
    pack[149] = inv.X2[80](2, 2);
    pack[150] = inv.X2[8](0, 2);
    pack[151] = inv.beta[21][1];
    pack[152] = inv.beta[22][1];
    pack[153] = inv.beta[23][1];
    pack[154] = inv.beta[24][2];
    pack[155] = inv.beta[25][2];
    pack[156] = inv.beta[26][2];
    pack[157] = inv.beta[29][1];
    pack[158] = inv.beta[33][0];
    pack[159] = inv.beta[34][0];
    pack[160] = inv.beta[35][0];
    pack[161] = inv.beta[38][1];
    pack[162] = inv.beta[42][0];
    pack[163] = inv.beta[43][0];
    pack[164] = inv.beta[44][0];
    pack[165] = inv.beta[47][1];
    pack[166] = inv.beta[51][0];
    pack[167] = inv.beta[52][0];
    pack[168] = inv.beta[53][0];
    pack[169] = inv.beta[56][2];
    pack[170] = inv.beta[57][0];
    pack[171] = inv.beta[58][0];
    pack[172] = inv.beta[59][0];
    pack[173] = inv.beta[65][2];
    pack[174] = inv.beta[66][0];
    pack[175] = inv.beta[67][0];
    pack[176] = inv.beta[68][0];
    pack[177] = inv.beta[74][2];
    pack[178] = inv.beta[75][0];
    pack[179] = inv.beta[76][0];
    pack[180] = inv.beta[77][0];
    pack[181] = inv.c0[0];
    pack[182] = inv.w[12][2];
    pack[183] = inv.w[13][2];
    pack[184] = inv.w[14][2];
    pack[185] = inv.w[15][1];
    pack[186] = inv.w[16][1];
    pack[187] = inv.w[17][1];
    pack[188] = inv.w[27][2];
    pack[189] = inv.w[28][2];
    pack[190] = inv.w[33][0];
    pack[191] = inv.w[34][0];
    pack[192] = inv.w[35][0];
    pack[193] = inv.w[36][2];
    pack[194] = inv.w[37][2];
    pack[195] = inv.w[3][2];
    pack[196] = inv.w[42][0];
    pack[197] = inv.w[43][0];
    pack[198] = inv.w[44][0];
    pack[199] = inv.w[45][2];
    pack[200] = inv.w[46][2];
    pack[201] = inv.w[4][2];
    pack[202] = inv.w[51][0];
    pack[203] = inv.w[52][0];
    pack[204] = inv.w[53][0];
    pack[205] = inv.w[54][1];
    pack[206] = inv.w[55][1];
    pack[207] = inv.w[57][0];
    pack[208] = inv.w[58][0];
    pack[209] = inv.w[59][0];
    pack[210] = inv.w[5][2];
    pack[211] = inv.w[63][1];
    pack[212] = inv.w[64][1];
    pack[213] = inv.w[66][0];
    pack[214] = inv.w[67][0];
    pack[215] = inv.w[68][0];
    pack[216] = inv.w[6][1];
    pack[217] = inv.w[72][1];
    pack[218] = inv.w[73][1];
    pack[219] = inv.w[75][0];
    pack[220] = inv.w[76][0];
    pack[221] = inv.w[77][0];
    pack[222] = inv.w[7][1];
    pack[223] = inv.w[8][1];
  }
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
