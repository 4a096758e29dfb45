// Generated code (generator/, issue 4) against the generic engine: the generated functions must
// reproduce runtime/src/engine/multibody_eval.cpp to rounding at random states. Checked in stages
// as Drake does: positions and rotations, then velocities and partial velocities, then the bias
// accelerations, so a failure says which level of the recursion is wrong.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "attachment_tree/kinematics.hpp"
#include "double_pendulum/kinematics.hpp"
#include "engine_test_models.hpp"
#include "same_order_sums.hpp"
#include "flexible_chain/kinematics.hpp"
#include "flexible_tree/kinematics.hpp"
#include "flexible_tree_walk_loop/kinematics.hpp"
#include "free_floating_tree_walk_loop/kinematics.hpp"
#include "free_floating_tree/kinematics.hpp"
#include "kane_beam/kinematics.hpp"
#include "kanegen/engine/body_inertia.hpp"
#include "kanegen/engine/generated_evaluator.hpp"
#include "kanegen/engine/generated_registry.hpp"
#include "kanegen/engine/multibody.hpp"
#include "kanegen/engine/simulation.hpp"
#include "kanegen/model/loader.hpp"
#include "run_helpers.hpp"
#include "space_manipulator/kinematics.hpp"
#include "two_segment_beam/kinematics.hpp"

namespace {

using namespace kanegen;

// Both sides do the same arithmetic in a different order (CSE, unrolling): with a few hundred
// operations per entry and unit roundoff 1.1e-16 the difference is bounded by ~1e-14 of the
// magnitudes involved. The magnitudes are those of the reference, floored at 1 (the states are
// O(1): m, rad, m/s, rad/s), so exact zeros of the engine do not demand exact zeros here.
constexpr double kTol = 1e-12;

template <class A, class B>
void check_close(const A& gen, const B& ref, const std::string& what) {
  const double err = (gen - ref).norm();
  const double scale = std::max(1.0, ref.norm());
  INFO(what << ": |generated - engine| = " << err << ", scale " << scale);
  CHECK(err <= kTol * scale);
}

enum class Stage { Static, Velocity, Full };

// Kinematics against kanegen::evaluate in stages. The generated code forms no partial velocities
// (the composite recursion does not need them), so those of the free speeds are checked through
// its dual-number kinematics: along y = e_i with q fixed, the derivative of w_WB, v_WBo is the
// column of W, V of that speed (exactly: both are linear in the speeds).
template <class Generated, template <class> class KinT>
void compare_with_engine(const std::string& path, Stage stage, double t_max) {
  const Model m = load_model(path);
  const MultibodyModel mb = build_multibody(m);
  const Generated gen(mb);
  MultibodyData d(mb);
  KinT<double> k;
  KinT<Dual> kd;
  std::vector<Dual> q_dual(static_cast<size_t>(mb.nq)), y_dual(static_cast<size_t>(mb.ny));
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> U(-1, 1), T(0, t_max);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = test::random_coordinates(mb, rng);
    Eigen::VectorXd y(mb.ny);
    for (int i = 0; i < mb.ny; ++i) y[i] = 2.0 * U(rng);
    const double t = T(rng);
    EvalOptions per_body;  // the method that forms W, V
    per_body.method = KaneMethod::Invariants;
    evaluate(mb, d, t, q, y, per_body);
    gen.kinematics(t, q.data(), y.data(), k);
    INFO("model " << m.name << ", trial " << trial << ", t = " << t);
    for (int b = 0; b < static_cast<int>(mb.bodies.size()); ++b) {
      const std::string body = " of body " + std::to_string(b + 1);
      check_close(k.R_WB[b], d.R_WB[b], "R_WB" + body);
      check_close(k.p_WBo[b], d.p_WBo[b], "p_WBo" + body);
      if (stage == Stage::Static) continue;
      check_close(k.u, d.u, "u");
      check_close(k.w_WB[b], d.w_WB[b], "w_WB" + body);
      check_close(k.v_WBo[b], d.v_WBo[b], "v_WBo" + body);
      if (stage == Stage::Velocity) continue;
      check_close(k.alpha_bias[b], d.alpha_bias[b], "alpha_bias" + body);
      check_close(k.a_bias[b], d.a_bias[b], "a_bias" + body);
    }
    if (stage == Stage::Static) continue;
    for (int i = 0; i < mb.nq; ++i) q_dual[static_cast<size_t>(i)] = Dual(q[i]);
    for (int j = 0; j < mb.nu; ++j) {
      const SpeedInfo& s = mb.speeds[static_cast<size_t>(j)];
      if (s.prescribed) continue;
      for (int i = 0; i < mb.ny; ++i) y_dual[static_cast<size_t>(i)] = Dual(y[i], i == s.index_in_set ? 1.0 : 0.0);
      gen.kinematics(t, q_dual.data(), y_dual.data(), kd);
      for (int b = 0; b < static_cast<int>(mb.bodies.size()); ++b) {
        const std::string what = " of body " + std::to_string(b + 1) + ", speed " + s.name;
        const Eigen::Vector3d W_col(kd.w_WB[b][0].d, kd.w_WB[b][1].d, kd.w_WB[b][2].d);
        const Eigen::Vector3d V_col(kd.v_WBo[b][0].d, kd.v_WBo[b][1].d, kd.v_WBo[b][2].d);
        check_close(W_col, d.W[b].col(j), "W" + what);
        check_close(V_col, d.V[b].col(j), "V" + what);
      }
    }
  }
}

// Kane's equations: B, F, b, f and the energies against kanegen::evaluate with the same options.
// B, F are sums over bodies of products of the partials and the body's terms; the error is relative
// to the largest entry of the result (norm), so a small entry next to a large one is not asked for
// more digits than the sum carries. F and f collect inertia terms of size |B| |u|^2 (bias
// accelerations are quadratic in the speeds) that may cancel, so their scale includes that size.
template <class Generated, class Dyn>
void compare_dynamics(const std::string& path, const EvalOptions& opt, double t_max) {
  const Model m = load_model(path);
  const MultibodyModel mb = build_multibody(m);
  const Generated gen(mb);
  MultibodyData d(mb);
  Dyn out(gen);
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> U(-1, 1), T(0, t_max);
  Eigen::MatrixXd b_first;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = test::random_coordinates(mb, rng);
    Eigen::VectorXd y(mb.ny);
    for (int i = 0; i < mb.ny; ++i) y[i] = 2.0 * U(rng);
    const double t = T(rng);
    // The workspace last held another state under other options: evaluate() must leave nothing of it in B,
    // whose unwritten entries are cleared only once, by DynamicsT's constructor.
    EvalOptions before = opt;
    before.geometric_stiffening = trial % 2 == 0 ? !opt.geometric_stiffening : opt.geometric_stiffening;
    before.membrane = trial % 3 == 0 ? MembraneEnergy::Cubic : MembraneEnergy::Condensed;
    before.kinetic_energy = trial % 5 != 0;
    const Eigen::VectorXd q_before = test::random_coordinates(mb, rng);
    const Eigen::VectorXd y_before = Eigen::VectorXd::NullaryExpr(mb.ny, [&] { return 2.0 * U(rng); });
    gen.evaluate(T(rng), q_before.data(), y_before.data(), before, out);
    evaluate(mb, d, t, q, y, opt);
    gen.evaluate(t, q.data(), y.data(), opt, out);
    {
      Dyn fresh(gen);
      gen.evaluate(t, q.data(), y.data(), opt, fresh);
      CHECK(fresh.B == out.B);  // the same bits
    }
    INFO("model " << m.name << ", trial " << trial << ", t = " << t << ", stiffening " << opt.geometric_stiffening);
    // The generator's claim that b is the same everywhere (the evaluator then factorises it once): the same
    // bits at every state, time and option, here and in the workspace used under other options before.
    if constexpr (Generated::kConstantMass) {
      if (trial == 0) b_first = out.b;
      CHECK(Eigen::MatrixXd(out.b) == b_first);
    }
    check_close(out.kin.ud_p, d.ud_p, "ud_p");
    const double sB = d.B.norm(), sF = d.F.norm();
    INFO("|B| = " << sB << ", |F| = " << sF);
    CHECK((out.B - d.B).norm() <= kTol * sB);
    const double force_scale = sF + sB * (1.0 + d.u.squaredNorm() + d.ud_p.norm());
    CHECK((out.F - d.F).norm() <= kTol * force_scale);
    CHECK((out.b - d.b).norm() <= kTol * sB);
    CHECK((out.f - d.f).norm() <= kTol * force_scale);
    const Energies& e = d.energies;
    const double e_scale = std::abs(e.kinetic) + std::abs(e.strain) + std::abs(e.potential);
    CHECK(std::abs(out.kinetic - e.kinetic) <= kTol * e_scale);
    CHECK(std::abs(out.strain - e.strain) <= kTol * e_scale);
    CHECK(std::abs(out.potential - e.potential) <= kTol * e_scale);
    CHECK(std::abs(out.power_damping - e.power_damping) <= kTol * std::max(1.0, e_scale));
    // The loads' power is |value| |velocity of the point|: the same arithmetic in another order.
    CHECK(std::abs(out.power_loads - e.power_loads) <= kTol * std::max(1.0, std::abs(e.power_loads) + force_scale));

    // The prescribed speeds' forces: the generated sums over B's written entries against the runtime's over
    // whole rows, on the same evaluation: the same bits (the zeros left out add nothing; same_order_sums.hpp).
    if (mb.np > 0) {
      Energies energies;
      const EvaluationView v(mb, out.kin.u.data(), out.kin.ud_p.data(), out.B.data(), out.F.data(), out.b.data(),
                             out.f.data(), out.kin.R_WB.data(), out.kin.p_WBo.data(), &energies);
      Eigen::VectorXd ydot(mb.ny), lambda(mb.np), lambda_generated(mb.np);
      for (int i = 0; i < mb.ny; ++i) ydot[i] = 3.0 * std::sin(1.0 + i + 0.37 * trial);
      const double power = prescribed_forces(mb, v, ydot, lambda);
      CHECK(test::same_order_sums(Generated::prescribed_forces(out, ydot.data(), lambda_generated.data()), power));
      CHECK(test::same_order_sums(lambda_generated, lambda));
      CHECK(lambda.norm() > 0);
    }

    // Without the kinetic energy (what the integrators' evaluations ask for), each engine gives the
    // same bits as with it for everything else, and T = 0.
    EvalOptions no_kinetic = opt;
    no_kinetic.kinetic_energy = false;
    const Dyn with_kinetic = out;
    const Eigen::MatrixXd B_with = d.B, b_with = d.b;
    const Eigen::VectorXd F_with = d.F, f_with = d.f;
    const Energies e_with = d.energies;
    evaluate(mb, d, t, q, y, no_kinetic);
    gen.evaluate(t, q.data(), y.data(), no_kinetic, out);
    CHECK(d.energies.kinetic == 0.0);
    CHECK(out.kinetic == 0.0);
    CHECK((d.B == B_with && d.F == F_with && d.b == b_with && d.f == f_with));
    CHECK((d.energies.strain == e_with.strain && d.energies.potential == e_with.potential &&
           d.energies.power_loads == e_with.power_loads && d.energies.power_damping == e_with.power_damping));
    CHECK((out.B == with_kinetic.B && out.F == with_kinetic.F && out.b == with_kinetic.b && out.f == with_kinetic.f));
    CHECK((out.strain == with_kinetic.strain && out.potential == with_kinetic.potential &&
           out.power_loads == with_kinetic.power_loads && out.power_damping == with_kinetic.power_damping));
  }
}

const std::string kPendulum = std::string(KANEGEN_SOURCE_DIR) + "/models/double_pendulum.yaml";
const std::string kKaneBeam = std::string(KANEGEN_SOURCE_DIR) + "/models/kane_beam.yaml";
const std::string kFlexibleTree = std::string(KANEGEN_TEST_DATA) + "/models/generated/flexible_tree.yaml";
const std::string kFloating = std::string(KANEGEN_TEST_DATA) + "/models/generated/free_floating_tree.yaml";
const std::string kManipulator = std::string(KANEGEN_SOURCE_DIR) + "/models/space_manipulator.yaml";
const std::string kTwoSegment = std::string(KANEGEN_SOURCE_DIR) + "/models/two_segment_beam.yaml";
const std::string kAttachmentTree = std::string(KANEGEN_TEST_DATA) + "/models/generated/attachment_tree.yaml";
// Five equal flexible links: their generated steps are shared (generator/kanegen_gen/share.py).
const std::string kFlexibleChain = std::string(KANEGEN_TEST_DATA) + "/models/generated/flexible_chain.yaml";
// Two trees above generated with the column walk as the runtime's loop (generator/generated.cmake).
const std::string kFlexibleTreeLoop = std::string(KANEGEN_WALK_LOOP_DIR) + "/flexible_tree_walk_loop.yaml";
const std::string kFloatingLoop = std::string(KANEGEN_WALK_LOOP_DIR) + "/free_floating_tree_walk_loop.yaml";

}  // namespace

TEST_CASE("generated kinematics: double pendulum", "[generated]") {
  namespace g = kanegen::generated::double_pendulum;
  SECTION("static") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kPendulum, Stage::Static, 10.0); }
  SECTION("velocity") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kPendulum, Stage::Velocity, 10.0); }
  SECTION("full") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kPendulum, Stage::Full, 10.0); }
}

TEST_CASE("generated kinematics: Kane's spinning beam (prescribed hub angle)", "[generated]") {
  namespace g = kanegen::generated::kane_beam;
  // t over the spin-up (15 s) and after it, where the profile is a different formula.
  SECTION("static") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kKaneBeam, Stage::Static, 30.0); }
  SECTION("velocity") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kKaneBeam, Stage::Velocity, 30.0); }
  SECTION("full") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kKaneBeam, Stage::Full, 30.0); }
}

TEST_CASE("generated kinematics: flexible tree (joints on beams, prescribed translation)", "[generated]") {
  namespace g = kanegen::generated::flexible_tree;
  SECTION("static") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kFlexibleTree, Stage::Static, 10.0); }
  SECTION("velocity") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kFlexibleTree, Stage::Velocity, 10.0); }
  SECTION("full") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kFlexibleTree, Stage::Full, 10.0); }
}

TEST_CASE("generated kinematics: chain of equal flexible links", "[generated]") {
  namespace g = kanegen::generated::flexible_chain;
  SECTION("static") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kFlexibleChain, Stage::Static, 10.0); }
  SECTION("velocity") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kFlexibleChain, Stage::Velocity, 10.0); }
  SECTION("full") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kFlexibleChain, Stage::Full, 10.0); }
}

TEST_CASE("generated kinematics: free-floating tree (Euler parameters, locked angle and offset)", "[generated]") {
  namespace g = kanegen::generated::free_floating_tree;
  SECTION("static") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kFloating, Stage::Static, 10.0); }
  SECTION("velocity") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kFloating, Stage::Velocity, 10.0); }
  SECTION("full") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kFloating, Stage::Full, 10.0); }
}

TEST_CASE("generated kinematics: space manipulator (three prescribed joints, two beams)", "[generated]") {
  namespace g = kanegen::generated::space_manipulator;
  SECTION("static") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kManipulator, Stage::Static, 30.0); }
  SECTION("velocity") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kManipulator, Stage::Velocity, 30.0); }
  SECTION("full") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kManipulator, Stage::Full, 30.0); }
}

TEST_CASE("generated kinematics: two-segment beam (clamped, applied tip load)", "[generated]") {
  namespace g = kanegen::generated::two_segment_beam;
  SECTION("static") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kTwoSegment, Stage::Static, 5.0); }
  SECTION("velocity") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kTwoSegment, Stage::Velocity, 5.0); }
  SECTION("full") { compare_with_engine<g::GeneratedModel, g::KinematicsT>(kTwoSegment, Stage::Full, 5.0); }
}

TEST_CASE("generated code refuses a model of another structure", "[generated]") {
  const Model beam = load_model(kKaneBeam);
  const MultibodyModel mb = build_multibody(beam);
  CHECK_THROWS_AS(kanegen::generated::double_pendulum::GeneratedModel(mb), std::invalid_argument);
  CHECK_NOTHROW(kanegen::generated::kane_beam::GeneratedModel(mb));
}

TEST_CASE("generated code refuses second moments that are not exactly symmetric", "[generated]") {
  // The generated h_k forms sum_s eta_s X2_sr as (sum_s eta_s X2_rs)^T, which holds to the bit only where X2_sr is
  // X2_rs^T to the bit (compute_invariants() forms one as the other's transpose).
  MultibodyModel mb = build_multibody(load_model(kKaneBeam));
  const BodyInvariants& inv = *mb.bodies[1].invariants;
  REQUIRE(inv.M == 8);
  CHECK(second_moments_symmetric(inv));
  int off_diagonal = 0;  // the check has entries to compare: X2_rs with r != s that are not zero
  for (int r = 0; r < inv.M; ++r)
    for (int s = 0; s < r; ++s) off_diagonal += (inv.X2[r * inv.M + s].array() != 0.0).count();
  CHECK(off_diagonal > 0);
  BodyInvariants nudged = inv;
  // X2_32 (in-plane bending modes 2 and 1; axial modes' X2_rs(0, 0) is their modal mass, zero): non-zero in the
  // pattern, nudged by one unit in the last place.
  REQUIRE(inv.X2[3 * inv.M + 2](1, 1) != 0.0);
  nudged.X2[3 * inv.M + 2](1, 1) = std::nextafter(inv.X2[3 * inv.M + 2](1, 1), 1e300);
  CHECK_FALSE(second_moments_symmetric(nudged));
  mb.bodies[1].invariants = std::make_shared<BodyInvariants>(nudged);
  CHECK_THROWS_WITH(kanegen::generated::kane_beam::GeneratedModel(mb), Catch::Contains("X2_sr not exactly X2_rs^T"));
}

TEST_CASE("the invariant layout says where each named block's entries are in the pattern", "[generated]") {
  // The generator reads the invariants block by block at the offsets invariant_layout() gives
  // (generator/kanegen_gen/inertia.py checks the names and shapes): an entry set in one block
  // must show in the pattern at that block's offset + i + rows * j.
  const int M = 2;
  const std::vector<InvariantBlock> layout = invariant_layout(M);
  int offset = 0;
  for (const InvariantBlock& b : layout) {
    CHECK(b.offset == offset);
    offset += b.rows * b.cols;
  }
  CHECK(offset == static_cast<int>(invariant_pattern(zero_invariants(M)).size()));
  CHECK(layout.size() == 3u + M + M * M + 3u + M + 1u + M * M + M + M * M);
  struct Entry {
    const char* block;
    int i, j;
    std::function<void(BodyInvariants&)> set;
  };
  const std::vector<Entry> entries = {
      {"c0", 1, 0, [](BodyInvariants& v) { v.c0[1] = 1; }},
      {"C1", 2, 1, [](BodyInvariants& v) { v.C1(2, 1) = 1; }},
      {"X0", 1, 2, [](BodyInvariants& v) { v.X0(1, 2) = 1; }},
      {"X1[1]", 0, 2, [](BodyInvariants& v) { v.X1[1](0, 2) = 1; }},
      {"X2[3]", 2, 1, [](BodyInvariants& v) { v.X2[3](2, 1) = 1; }},
      {"J_slab", 2, 0, [](BodyInvariants& v) { v.J_slab(2, 0) = 1; }},
      {"Jpsi", 1, 1, [](BodyInvariants& v) { v.Jpsi(1, 1) = 1; }},
      {"Gamma0", 0, 1, [](BodyInvariants& v) { v.Gamma0(0, 1) = 1; }},
      {"Gamma1[1]", 2, 0, [](BodyInvariants& v) { v.Gamma1[1](2, 0) = 1; }},
      {"Me", 1, 0, [](BodyInvariants& v) { v.Me(1, 0) = 1; }},
      {"w[2]", 1, 0, [](BodyInvariants& v) { v.w[2][1] = 1; }},
      {"A[0]", 1, 2, [](BodyInvariants& v) { v.A[0](1, 2) = 1; }},
      {"beta[3]", 2, 0, [](BodyInvariants& v) { v.beta[3][2] = 1; }},
  };
  for (const Entry& e : entries) {
    INFO(e.block);
    const auto b = std::find_if(layout.begin(), layout.end(), [&](const InvariantBlock& x) { return x.name == e.block; });
    REQUIRE(b != layout.end());
    BodyInvariants inv = zero_invariants(M);
    e.set(inv);
    const std::string p = invariant_pattern(inv);
    CHECK(std::count(p.begin(), p.end(), '1') == 1);
    CHECK(static_cast<int>(p.find('1')) == b->offset + e.i + b->rows * e.j);
  }
}

TEST_CASE("generated Kane's equations: B, F, b, f, energies", "[generated]") {
  EvalOptions with, without;
  without.geometric_stiffening = false;
  EvalOptions cubic;
  cubic.membrane = MembraneEnergy::Cubic;
  SECTION("double pendulum") {
    namespace g = kanegen::generated::double_pendulum;
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kPendulum, with, 10.0);
  }
  SECTION("Kane's beam") {
    namespace g = kanegen::generated::kane_beam;
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kKaneBeam, with, 30.0);
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kKaneBeam, without, 30.0);
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kKaneBeam, cubic, 30.0);
  }
  SECTION("free-floating tree") {
    namespace g = kanegen::generated::free_floating_tree;
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kFloating, with, 10.0);
  }
  SECTION("space manipulator") {
    namespace g = kanegen::generated::space_manipulator;
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kManipulator, with, 30.0);
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kManipulator, without, 30.0);
  }
  SECTION("two-segment beam (applied load)") {
    namespace g = kanegen::generated::two_segment_beam;
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kTwoSegment, with, 5.0);
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kTwoSegment, without, 5.0);
  }
  SECTION("flexible tree") {
    namespace g = kanegen::generated::flexible_tree;
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kFlexibleTree, with, 10.0);
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kFlexibleTree, without, 10.0);
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kFlexibleTree, cubic, 10.0);
  }
  // The column walk as the runtime's loop, the form the generator takes for trees above its limit
  // (composite.py's WALK_UNROLL_LIMIT).
  SECTION("flexible tree, the column walk as a loop (through beams, a prescribed speed)") {
    namespace g = kanegen::generated::flexible_tree_walk_loop;
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kFlexibleTreeLoop, with, 10.0);
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kFlexibleTreeLoop, without, 10.0);
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kFlexibleTreeLoop, cubic, 10.0);
  }
  // Equal links: links 3 to 5 run one outward step, links 3 and 4 one inward step (the column walk
  // as the runtime's loop, which the generator takes for this chain; generator/kanegen_gen/share.py).
  SECTION("chain of equal flexible links (shared steps)") {
    namespace g = kanegen::generated::flexible_chain;
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kFlexibleChain, with, 10.0);
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kFlexibleChain, without, 10.0);
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kFlexibleChain, cubic, 10.0);
  }
  SECTION("free-floating tree, the column walk as a loop (rigid parents, a branch, 6 root speeds)") {
    namespace g = kanegen::generated::free_floating_tree_walk_loop;
    compare_dynamics<g::GeneratedModel, g::Dynamics>(kFloatingLoop, with, 10.0);
  }
}

TEST_CASE("generated code with attachment modes equals the generic engine", "[generated][attachment]") {
  // The generator prunes by mode family; attachment modes are modes of their family, so the
  // zero patterns it relies on (checked at construction) hold and the results agree to rounding.
  const Model m = load_model(kAttachmentTree);
  const MultibodyModel mb = build_multibody(m);
  int attachment = 0;
  for (const BodyModel& bm : mb.bodies)
    if (bm.modal)
      for (const ModeInfo& mi : bm.modal->modes) attachment += mi.attachment;
  // beam1: 6 at the child and 6 at the load; beam2: 6 at its tip (child and load there: one set).
  REQUIRE(attachment == 18);
  namespace g = kanegen::generated::attachment_tree;
  compare_with_engine<g::GeneratedModel, g::KinematicsT>(kAttachmentTree, Stage::Full, 10.0);
  EvalOptions with, without, full;
  without.geometric_stiffening = false;
  full.membrane = MembraneEnergy::Full;
  compare_dynamics<g::GeneratedModel, g::Dynamics>(kAttachmentTree, with, 10.0);
  compare_dynamics<g::GeneratedModel, g::Dynamics>(kAttachmentTree, without, 10.0);
  compare_dynamics<g::GeneratedModel, g::Dynamics>(kAttachmentTree, full, 10.0);
}

// Where the generator finds b free of the state, the time and the options: beams on prescribed joints (their
// modal mass), not where a free joint's motion reaches a composite.
static_assert(kanegen::generated::kane_beam::GeneratedModel::kConstantMass);
static_assert(kanegen::generated::space_manipulator::GeneratedModel::kConstantMass);
static_assert(kanegen::generated::two_segment_beam::GeneratedModel::kConstantMass);
static_assert(!kanegen::generated::double_pendulum::GeneratedModel::kConstantMass);
static_assert(!kanegen::generated::flexible_tree::GeneratedModel::kConstantMass);
static_assert(!kanegen::generated::free_floating_tree::GeneratedModel::kConstantMass);

// With a constant b the evaluator keeps the factorisation a checked solve made, for the same kind of solve
// (plain, or with the same speeds held). Every solve must give the bits of a fresh evaluator's, which
// factorises, through changes of kind and of the held speeds.
TEST_CASE("a constant b is factorised once: every solve gives a fresh evaluator's bits", "[generated]") {
  for (const std::string& path : {kManipulator, kKaneBeam}) {
    const Model m = load_model(path);
    const MultibodyModel mb = build_multibody(m);
    const GeneratedEntry* entry = GeneratedRegistry::instance().find_by_hash(m.content_hash);
    REQUIRE(entry != nullptr);
    const std::unique_ptr<Evaluator> used = entry->make(mb);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(-1, 1);
    // Plain solves and two sets of held speeds, in a changing order.
    const std::vector<std::vector<int>> held_sets{{}, {0}, {0, 1}, {0}, {}, {0, 1}, {0, 1}, {}};
    for (int trial = 0; trial < 24; ++trial) {
      const Eigen::VectorXd q = test::random_coordinates(mb, rng);
      const Eigen::VectorXd y = Eigen::VectorXd::NullaryExpr(mb.ny, [&] { return 2.0 * U(rng); });
      const double t = 10.0 * (1.0 + U(rng));
      const std::vector<int>& held = held_sets[static_cast<size_t>(trial) % held_sets.size()];
      INFO(m.name << ", trial " << trial << ", " << held.size() << " held");
      const std::unique_ptr<Evaluator> fresh = entry->make(mb);
      Eigen::VectorXd y_used(mb.ny), y_fresh(mb.ny);
      std::string failure;
      for (Evaluator* ev : {used.get(), fresh.get()}) {
        ev->evaluate(t, q, y, EvalOptions{});
        Eigen::VectorXd& out = ev == used.get() ? y_used : y_fresh;
        REQUIRE((held.empty() ? ev->solve(out, failure) : ev->solve_holding(held, out, failure)));
      }
      CHECK(y_used == y_fresh);
      CHECK(used->condition_estimate() == fresh->condition_estimate());
      Eigen::VectorXd again_used(mb.ny), again_fresh(mb.ny);
      used->solve_again(y, again_used);
      fresh->solve_again(y, again_fresh);
      CHECK(again_used == again_fresh);
    }
  }
}

// The claim is a hint: the evaluator compares b with the one it factorised, bit for bit. A model that claims a
// constant b and changes it with time (the Kane beam's code, b(0, 0) and b(2, 2) moved) must still be solved as
// a fresh evaluator solves it.
namespace {
struct KaneBeamClaimingAConstantB : kanegen::generated::kane_beam::GeneratedModel {
  using Base = kanegen::generated::kane_beam::GeneratedModel;
  using Base::Base;
  static_assert(Base::kConstantMass);
  template <class T>
  void evaluate(double t, const T* q, const T* y, const EvalOptions& opt, kanegen::generated::kane_beam::DynamicsT<T>& out) const {
    Base::evaluate(t, q, y, opt, out);
    out.b(0, 0) += 0.1 * t;  // an axial speed's pivot
    out.b(2, 2) += 0.1 * t;  // a bending speed's, which the solve with the axial speeds held reads
  }
};
}  // namespace

TEST_CASE("a b that changes despite the claim is factorised again", "[generated]") {
  namespace g = kanegen::generated::kane_beam;
  const Model m = load_model(kKaneBeam);  // mb points into it (the profiles)
  const MultibodyModel mb = build_multibody(m);
  using Lying = GeneratedEvaluator<KaneBeamClaimingAConstantB, g::Dynamics>;
  Lying used(mb);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(mb.nq), y = Eigen::VectorXd::Constant(mb.ny, 0.1);
  std::string failure;
  // Held: one axial speed (b's own factorisation) and both (the held kernel's, which compares only the entries
  // it reads: b(2, 2) is one).
  const std::vector<int> kernel_held(g::GeneratedModel::kHeldSpeeds.begin(), g::GeneratedModel::kHeldSpeeds.end());
  REQUIRE(kernel_held == std::vector<int>{0, 1});
  for (const std::vector<int>& held : {std::vector<int>{}, std::vector<int>{0}, kernel_held}) {
    for (const double t : {0.0, 1.0, 2.0, 2.0, 3.0}) {
      INFO("t = " << t << ", " << held.size() << " held");
      Lying fresh(mb);
      Eigen::VectorXd y_used(mb.ny), y_fresh(mb.ny);
      used.evaluate(t, q, y, EvalOptions{});
      fresh.evaluate(t, q, y, EvalOptions{});
      REQUIRE((held.empty() ? used.solve(y_used, failure) : used.solve_holding(held, y_used, failure)));
      REQUIRE((held.empty() ? fresh.solve(y_fresh, failure) : fresh.solve_holding(held, y_fresh, failure)));
      CHECK(y_used == y_fresh);
    }
  }
}

TEST_CASE("generated code through the registry: an evaluator whose view is the generated workspace", "[generated]") {
  const Model m = load_model(kFlexibleTree);
  const MultibodyModel mb = build_multibody(m);
  const GeneratedEntry* entry = GeneratedRegistry::instance().find_by_hash(m.content_hash);
  REQUIRE(entry != nullptr);
  CHECK(entry->model_name == "flexible_tree");
  CHECK(GeneratedRegistry::instance().find_by_name("kane_beam") != nullptr);
  CHECK(GeneratedRegistry::instance().find_by_hash("no such hash") == nullptr);
  const std::unique_ptr<Evaluator> eval = entry->make(mb);
  REQUIRE(eval->engine() == Engine::Generated);
  namespace g = kanegen::generated::flexible_tree;
  const auto* typed = dynamic_cast<const GeneratedEvaluator<g::GeneratedModel, g::Dynamics>*>(eval.get());
  REQUIRE(typed != nullptr);
  // The view maps the generated fixed-size results themselves: nothing is copied per call.
  CHECK(eval->view().b.data() == typed->dynamics().b.data());
  CHECK(eval->view().B.data() == typed->dynamics().B.data());
  CHECK(eval->view().f.data() == typed->dynamics().f.data());
  MultibodyData ref(mb);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = test::random_coordinates(mb, rng);
    Eigen::VectorXd y(mb.ny);
    for (int i = 0; i < mb.ny; ++i) y[i] = 2.0 * U(rng);
    const double t = 5.0 * (1.0 + U(rng));
    evaluate(mb, ref, t, q, y, EvalOptions{});
    eval->evaluate(t, q, y, EvalOptions{});
    const EvaluationView& gen = eval->view();
    // Same tolerances and scales as compare_dynamics above.
    CHECK((gen.b - ref.b).norm() <= kTol * ref.B.norm());
    CHECK((gen.f - ref.f).norm() <= kTol * (ref.F.norm() + ref.B.norm() * (1.0 + ref.u.squaredNorm() + ref.ud_p.norm())));
    for (int k = 0; k < static_cast<int>(mb.bodies.size()); ++k) {
      check_close(gen.R_WB[k], ref.R_WB[k], "R_WB");
      check_close(gen.p_WBo[k], ref.p_WBo[k], "p_WBo");
    }
    const Energies& e = ref.energies;
    CHECK(std::abs(gen.energies->kinetic - e.kinetic) <= kTol * (e.kinetic + std::abs(e.strain) + std::abs(e.potential)));
  }
  // A model of another structure is refused at set-up.
  const MultibodyModel other = build_multibody(load_model(kKaneBeam));
  CHECK_THROWS_AS(entry->make(other), std::invalid_argument);
}

// Both engines give the same b and f to rounding (tests above), so an adaptive integrator takes the
// same steps with either and the runs differ by rounding amplified along the run: far below the
// integrator's own error, which is bounded by a small multiple of rtol times the solution's size.
TEST_CASE("simulations with the generic and the generated engine agree to the integrator tolerance", "[generated]") {
  struct Case {
    std::string path, scenario;
    double t_end;
  };
  const std::vector<Case> cases = {{kPendulum, "swing", 2.0},
                                   {kKaneBeam, "spin_up_6", 2.0},
                                   {kTwoSegment, "tip_push", 1.0},
                                   {kManipulator, "deployment", 1.0},
                                   {kManipulator, "deployment_no_stiffening", 1.0}};
  for (const Case& c : cases) {
    const Model m = with_scenario(load_model(c.path), c.scenario);
    const MultibodyModel mb = build_multibody(m);
    SimulationOptions opt = scenario_options(m, c.scenario);
    opt.t_end = c.t_end;
    opt.output_dt = 0.1;
    opt.integrator.method = "dopri5";
    opt.integrator.rtol = 1e-8;
    opt.integrator.atol = 1e-10;
    std::vector<Eigen::VectorXd> runs;
    for (Engine e : {Engine::Generic, Engine::Generated}) {
      Eigen::VectorXd final_state;
      FunctionObserver last([&](const OutputSample& o) {
        final_state = o.x.head(mb.nq + mb.ny);
        return true;
      });
      const SimulationSummary s = kanegen::test::run_simulation(mb, opt, {&last}, e);
      INFO(m.name << " " << c.scenario << " with the " << to_string(e) << " engine: " << s.diagnosis());
      REQUIRE(s.completed());
      runs.push_back(final_state);
    }
    REQUIRE(runs[0].size() == runs[1].size());
    const Eigen::VectorXd &state0 = runs[0], &state1 = runs[1];
    INFO(m.name << " " << c.scenario << ": |x_generated - x_generic| = " << (state1 - state0).norm() << ", |x| = "
                << state0.norm());
    CHECK((state1 - state0).norm() <= 10 * opt.integrator.rtol * std::max(1.0, state0.norm()));
  }
}

TEST_CASE("the generated engine is refused for a model without generated code", "[generated]") {
  const Model m = load_model(std::string(KANEGEN_TEST_DATA) + "/models/good/minimal.yaml");
  const MultibodyModel mb = build_multibody(m);
  try {
    make_evaluator(mb, Engine::Generated);
    FAIL("expected std::invalid_argument");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    CHECK(what.find("no generated code for model") != std::string::npos);
    CHECK(what.find("kane_beam") != std::string::npos);  // the models that have it are named
  }
}
