// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: two_segment_beam
// Model content hash (SHA-256): 0e51961569186d3cbc34ce84d67cff7f4865f0d08ed14765f8bc5fd90b126eef
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 0 (before CSE 0), dynamics 261
#include "two_segment_beam/kinematics.hpp"

#include <stdexcept>
#include <string>

#include "kanegen/engine/zero_pattern.hpp"

namespace kanegen::generated::two_segment_beam {

GeneratedModel::GeneratedModel(const MultibodyModel& mb) : mb_(mb) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("generated code for model 'two_segment_beam': ") + what + " differs");
  };
  require(static_cast<int>(mb.bodies.size()) == 1, "number of bodies");
  require(static_cast<int>(mb.loads.size()) == 1, "number of applied loads");
  require(mb.gravity == Vec3(0.0, 0.0, 0.0), "gravity");
  require(mb.nq == 12, "nq");
  require(mb.nu == 12, "nu");
  require(mb.ny == 12, "ny");
  require(mb.np == 0, "np");
  require(mb.bodies[0].invariants && invariant_pattern_within(*mb.bodies[0].invariants,
          "100100100000000010010010010001001001001100000000100000000100000000000000000000000000000100000000"
          "100000000100000000100000000000100000000100000000100000000100100000000000000000000000000000000000"
          "000100000000100000000100000000100000000000100000000100000000100000000100000000000100000000000000"
          "000000000000000100000000100000000100000000100000000000100000000100000000100000000100000000000000"
          "000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
          "000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
          "000000000000010000000010000000000000000000000000000010000000010000000010000000010000000000010000"
          "000010000000010000000010010000000010000000000000000000000000000010000000010000000010000000010000"
          "000000010000000010000000010000000010010000000010000000000000000000000000000010000000010000000010"
          "000000010000000000010000000010000000010000000010010000000010000000000000000000000000000010000000"
          "010000000010000000010000000000010000000010000000010000000010001000000001000000000000000000000000"
          "000001000000001000000001000000001000000000001000000001000000001000000001001000000001000000000000"
          "000000000000000001000000001000000001000000001000000000001000000001000000001000000001001000000001"
          "000000000000000000000000000001000000001000000001000000001000000000001000000001000000001000000001"
          "001000000001000000000000000000000000000001000000001000000001000000001000000000001000000001000000"
          "001000000001100010001000000100100001001001001010010010010000000000000001001001001010010010010000"
          "000000000001001001001010010010010000000000000001001001001010010010010000000000000000000000000000"
          "000000000000000000000000000000000000000000000001001000000000000000000100100100100001001000000000"
          "000000000100100100100001001000000000000000000100100100100001001000000000000000000100100100100010"
          "010000000100100100100000000000000010010000000100100100100000000000000010010000000100100100100000"
          "000000000010010000000100100100100000000000000100000000000010000000000001000000000000100000000000"
          "010000000000001000000000000100000000000010000000000001000000000000100000000000010000000000001000"
          "000000000001001001001010010010010000000000000001001001001010010010010000000000000000000000000000"
          "000000000000000000000000000000000000000000000001001000000000000000000100100100100001001000000000"
          "000000000100100100100001001000000000000000000100100100100001001000000000000000000100100100100010"
          "010000000100100100100000000000000010010000000100100100100000000000000010010000000100100100100000"
          "000000000010010000000100100100100000000000000000000000000000000000001010000001010010100000010100"
          "000010100000010100000001000100001000100001000100001000100000000000000000000000000000000000000000"
          "000000000000000000000000000000000000000000000010010010010001001001001000000000000010010010010001"
          "001001001000000010010000000000000100100100100000000010010000000000000100100100100000000010010000"
          "000000000100100100100000000010010000000000000100100100100000000001001100100100100000000000000000"
          "000001001100100100100000000000000000000001001100100100100000000000000000000001001100100100100000"
          "000000000"),
          "body 1 (beam): inertia invariants non-zero where the generated code leaves them out");
  require(second_moments_symmetric(*mb.bodies[0].invariants),
          "body 1 (beam): inertia invariants X2_sr not exactly X2_rs^T, which the generated code assumes");
  require(mb.bodies[0].modal && pattern_within(zero_pattern(mb.bodies[0].modal->K),
          "100000000000010000000000001000000000000100000000000010000000000001000000000000100000000000010000"
          "000000001000000000000100000000000010000000000001"),
          "body 1 (beam): modal stiffness non-zero where the generated code leaves it out");
  require(mb.bodies[0].modal->G_axial.size() == 2, "body 1 (beam): number of axial G matrices");
  require(pattern_within(zero_pattern(mb.bodies[0].modal->G_axial[0]),
          "000000000000000000000000000000000000000000000000000011110000000011110000000011110000000011110000"
          "000000001111000000001111000000001111000000001111"),
          "body 1 (beam): axial G matrix 0 non-zero where the generated code leaves it out");
  require(pattern_within(zero_pattern(mb.bodies[0].modal->G_axial[1]),
          "000000000000000000000000000000000000000000000000000011110000000011110000000011110000000011110000"
          "000000001111000000001111000000001111000000001111"),
          "body 1 (beam): axial G matrix 1 non-zero where the generated code leaves it out");
  require(mb.loads[0].body == 1 && mb.loads[0].kind == LoadKind::Force && mb.loads[0].frame == LoadFrame::Body && (mb.loads[0].profile != nullptr) == true, "applied load 1 (body, force or torque, frame, profile)");
  require(mb.bodies[0].parent == 0 && mb.bodies[0].n_modes == 12 && mb.bodies[0].flexible == true && mb.bodies[0].quaternion == false, "body 1 (beam): parent, modes, kind, quaternion");
  require(mb.bodies[0].joint_on_beam == false && mb.bodies[0].angles.size() == 0 && mb.bodies[0].translations.size() == 0, "body 1 (beam): joint structure");
  require(mb.bodies[0].modal_coord == 0 && mb.bodies[0].modal_speed == 0, "body 1 (beam): modal coordinates");
  require(mb.bodies[0].modal->membrane.size() == 16 && mb.bodies[0].modal->damping.size() == 12 && (mb.bodies[0].modal->damping.cwiseAbs().maxCoeff() > 0.0) == false, "body 1 (beam): membrane elements, damping");
  {  // body 1's G_j for membrane_products(), [row][column][mode]
    const BeamModalData& md = *mb.bodies[0].modal;
    double* pack = membrane_pack_.data() + 0;
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 4);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 5);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 6);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](4, 7);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 4);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 5);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 6);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](5, 7);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 4);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 5);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 6);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](6, 7);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 4);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 5);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 6);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](7, 7);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](8, 8);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](8, 9);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](8, 10);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](8, 11);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](9, 8);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](9, 9);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](9, 10);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](9, 11);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](10, 8);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](10, 9);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](10, 10);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](10, 11);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](11, 8);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](11, 9);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](11, 10);
    for (int j = 0; j < 2; ++j) *pack++ = md.G_axial[static_cast<size_t>(j)](11, 11);
  }
}

// Each body's kinematics is a function of its own, which reads what it needs of its ancestors'
// results where they were stored: GCC's register allocation grows faster than linearly with the
// size of a function, and a long chain as one function took a minute to compile.
namespace kinematics_steps {

// The prescribed DOFs' profiles, sampled once per call.
struct Samples {
};

// Body 1 (beam): 0 operations.
template <class T>
void body0([[maybe_unused]] const MultibodyModel& mb_, [[maybe_unused]] const T* q,
           [[maybe_unused]] const Samples& samples, KinematicsT<T>& out) {
  using std::sin, std::cos, std::tan, std::sqrt, std::exp, std::log, std::fabs, std::atan2, std::pow;
  [[maybe_unused]] const KinematicsT<T>& kin = out;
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
}

}  // namespace kinematics_steps

template <class T>
void GeneratedModel::kinematics(double, const T*, const T* y, KinematicsT<T>& out) const {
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
  kinematics_steps::body0<T>(mb_, nullptr, samples, out);
}

template void GeneratedModel::kinematics<double>(double, const double*, const double*, KinematicsT<double>&) const;
template void GeneratedModel::kinematics<Dual>(double, const Dual*, const Dual*, KinematicsT<Dual>&) const;

}  // namespace kanegen::generated::two_segment_beam
