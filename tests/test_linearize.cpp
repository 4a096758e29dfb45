// `kanegen linearize` / `campbell` (analysis/linearize.hpp, analysis/campbell.hpp) against what is
// known of the Kane beam: the frequencies at rest are those of `kanegen modes`; spinning, the first
// out-of-plane frequency follows Southwell's omega^2 = omega_0^2 + K Omega^2 with K = 1.193 and the
// in-plane one omega_0^2 + (K - 1) Omega^2; without geometric stiffening the in-plane frequency
// reaches zero at Omega = omega_0 = 3.80 rad/s and the steady state beyond is unstable (the
// paper's finding); a symmetric section's torsion does not feel the spin.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "cli_run.hpp"
#include "engine_test_models.hpp"
#include "kanegen/analysis/campbell.hpp"
#include "kanegen/analysis/linearize.hpp"
#include "kanegen/beam/modal_data.hpp"
#include "kanegen/engine/evaluator.hpp"
#include "kanegen/engine/simulation.hpp"
#include "kanegen/model/loader.hpp"

using namespace kanegen;

namespace {

const std::string kModels = std::string(KANEGEN_SOURCE_DIR) + "/models/";
const std::string kOut = std::string(KANEGEN_TEST_OUTPUT) + "/";

Model kane_beam() { return load_model(kModels + "kane_beam.yaml"); }

// The beam refined for the Southwell comparison: 20 consistent-mass elements (formulation note 5:
// the frequencies' discretisation error well below the 0.5% asked of K), 8 axial modes (the axial
// force resolved, as in test_southwell.cpp), 6 + 6 bending modes.
Model refined_kane_beam(int torsion = 0) {
  Model m = kane_beam();
  Body& b = m.bodies[1];
  b.segments[0].elements = 20;
  b.mass_model = BeamMassModel::Consistent;
  b.modes = {8, torsion, 6, 6};
  return m;
}

struct SpinResult {
  SteadyState steady;
  Linearization lin;
};

// Steady state of the hub spun at Omega, and its linearisation (generic engine).
SpinResult spin(const Model& m, double Omega, bool stiffening = true) {
  Model spun = spin_joint(m, find_joint_dof(m, "hub_joint.r3"), Omega, 0.0);
  spun.options.geometric_stiffening = stiffening;
  const MultibodyModel mb = build_multibody(spun);
  GenericEvaluator ev(mb);
  EvalOptions eo;
  eo.geometric_stiffening = stiffening;
  MultibodySystem sys(ev, eo);
  SpinResult r;
  r.steady = steady_state(sys, 0.0, sys.initial_state());
  REQUIRE(r.steady.converged);
  r.lin = linearize(sys, 0.0, r.steady.x);
  return r;
}

// The mode whose largest energy share is in the coordinate labelled `label` (e.g. "beam bending13 #1").
const Mode& mode_labelled(const Linearization& lin, const std::string& label) {
  const Mode* best = nullptr;
  for (const Mode& md : lin.modes)
    if (md.label.rfind(label, 0) == 0 && (!best || md.dominant_share[0] > best->dominant_share[0])) best = &md;
  INFO("no mode dominated by " << label);
  REQUIRE(best != nullptr);
  return *best;
}

}  // namespace

// A compound pendulum (mass 1 kg, centre of mass 1 m from the pivot, Iyy 0.1 kg m^2 about it, g =
// 9.81): hanging, omega^2 = m g l / (Iyy + m l^2); inverted, the same with the sign reversed: a real
// pair +-sqrt(9.81 / 1.1), unstable. With a torque above m g l there is no equilibrium at all.
TEST_CASE("linearize: a pendulum's hanging and inverted equilibria, and none under a large torque", "[linearize]") {
  Model m = kanegen::test::pendulum_chain({{1.0, 1.0, 0.1, 0.0}}, 9.81);
  const double w2 = 9.81 / 1.1;
  for (double start : {1.2, -1.2}) {  // Ry(theta) turns n1 towards -z: theta = pi/2 hangs
    m.joints[0].rotation[1].initial = start;
    const MultibodyModel mb = build_multibody(m);
    GenericEvaluator ev(mb);
    MultibodySystem sys(ev, {});
    const SteadyState ss = steady_state(sys, 0.0, sys.initial_state());
    REQUIRE(ss.converged);
    const double theta = ss.x[0];
    const Linearization lin = linearize(sys, 0.0, ss.x);
    REQUIRE(lin.modes.size() == 1);
    const Mode& md = lin.modes[0];
    std::printf("pendulum from %+.1f rad: theta %.12f rad after %d iterations, omega^2 %.12f (expected %+.12f)%s\n", start,
                theta, ss.iterations, md.omega_squared, theta > 0 ? w2 : -w2, md.unstable ? ", unstable" : "");
    CHECK(std::abs(std::abs(theta) - M_PI / 2) < 1e-12);
    // Central differences: O(h^2) of the pendulum's cos = ~1e-11 relative.
    CHECK(md.omega_squared == Approx(theta > 0 ? w2 : -w2).epsilon(1e-9));
    CHECK(md.unstable == (theta < 0));
    CHECK(md.real == (theta < 0));
    CHECK(md.label == "j1.r2");
  }
  Load torque;
  torque.name = "push";
  torque.kind = LoadKind::Torque;
  torque.body = "link1";
  torque.value = Vec3(0, 20.0, 0);  // N m, above m g l = 9.81 N m
  m.loads.push_back(torque);
  const MultibodyModel mb = build_multibody(m);
  GenericEvaluator ev(mb);
  MultibodySystem sys(ev, {});
  const SteadyState ss = steady_state(sys, 0.0, sys.initial_state());
  std::printf("pendulum under 20 N m: %s\n", ss.failure.c_str());
  CHECK_FALSE(ss.converged);
  CHECK_FALSE(ss.failure.empty());
}

namespace {

// The largest relative difference between the linearisation's beam frequencies and the finite-element
// frequencies of `kanegen modes` (family_matrices), over every kept mode of the Kane beam.
double worst_rest_difference(const Model& m, const Linearization& lin) {
  std::printf("Kane beam at rest: Jacobian %s, %zu modes\n", to_string(lin.method), lin.modes.size());
  const Body& beam = m.bodies[1];
  double worst = 0;
  for (ModeFamily f : {ModeFamily::Axial, ModeFamily::Bending12, ModeFamily::Bending13}) {
    const FamilyMatrices fm = family_matrices(beam, f);
    for (int i = 0; i < mode_count(beam.modes, f); ++i) {
      const std::string label = std::string("beam ") + to_string(f) + " #" + std::to_string(i + 1);
      const Mode& md = mode_labelled(lin, label);
      const double rel = md.natural_frequency / fm.omega[i] - 1.0;
      std::printf("  %-22s linearize %.12g rad/s, modes %.12g rad/s, relative %+.2e, share %.12f\n", label.c_str(),
                  md.natural_frequency, fm.omega[i], rel, md.dominant_share[0]);
      worst = std::max(worst, std::abs(rel));
      CHECK_FALSE(md.unstable);
      // At rest the modes are the beam's own. The families bending12 and bending13 have equal
      // frequencies (I2 = I3), so the eigensolver may mix a degenerate pair slightly (measured: 1.5e-4
      // of the energy in the other family for mode #2).
      CHECK(md.dominant_share[0] > 0.99);
    }
  }
  std::printf("  largest relative difference %.2e\n", worst);
  CHECK_FALSE(lin.unstable());
  return worst;
}

}  // namespace

TEST_CASE("linearize: the Kane beam at rest has the frequencies of kanegen modes", "[linearize]") {
  const Model m = kane_beam();
  const SpinResult r = spin(m, 0.0);
  CHECK(r.steady.iterations <= 1);
  // Central differences take h = eps^(1/3) ~ 6e-6, and the condensed membrane energy is quartic in the
  // bending coordinates with a large coefficient: the O(h^2) truncation error of the bending stiffness
  // is ~8e-8 of omega^2 = 14.4 (measured: -df/dq at h = 1e-3, 1e-4, 1e-5 is 14.43508, 14.43281,
  // 14.4327855), ~3e-9 relative in omega. The axial frequencies (no quartic term) agree to 1e-15.
  REQUIRE(r.lin.method == JacobianMethod::CentralDifference);
  CHECK(worst_rest_difference(m, r.lin) < 1e-8);
}

TEST_CASE("linearize: with the exact Jacobian of the generated engine, the Kane beam at rest has the frequencies of "
          "kanegen modes to 1e-9", "[linearize][jacobian]") {
  // The model file as it is (its generated code is found by the file's hash), at t = 0: at rest.
  const Model m = kane_beam();
  const MultibodyModel mb = build_multibody(m);
  const std::unique_ptr<Evaluator> ev = make_evaluator(mb, Engine::Generated);
  MultibodySystem sys(*ev, scenario_options(m).eval);
  const Linearization lin = linearize(sys, 0.0, sys.initial_state());
  REQUIRE(lin.method == JacobianMethod::Exact);  // no truncation error: the issue's 1e-9
  CHECK(worst_rest_difference(m, lin) < 1e-9);
}

TEST_CASE("linearize: Southwell's coefficient of the spinning Kane beam, in and out of the plane", "[linearize]") {
  const Model m = refined_kane_beam();
  const SpinResult r0 = spin(m, 0.0);
  const double w0_out = mode_labelled(r0.lin, "beam bending13 #1").natural_frequency;
  const double w0_in = mode_labelled(r0.lin, "beam bending12 #1").natural_frequency;
  std::printf("refined Kane beam at rest: omega_0 %.6f rad/s out of the plane, %.6f in it\n", w0_out, w0_in);
  for (double Omega : {0.5, 1.0}) {
    const SpinResult r = spin(m, Omega);
    const Mode& out = mode_labelled(r.lin, "beam bending13 #1");
    const Mode& in = mode_labelled(r.lin, "beam bending12 #1");
    const double K = (out.omega_squared - w0_out * w0_out) / (Omega * Omega);
    const double K_in = (in.omega_squared - w0_in * w0_in) / (Omega * Omega);
    std::printf("  Omega %.1f: Newton %d iterations; out of plane omega %.6f, K = %.5f (%+.3f%% from 1.193); in plane "
                "omega %.6f, (omega^2 - omega_0^2)/Omega^2 = %.5f (K - 1 = %.5f: %+.2f%%)\n",
                Omega, r.steady.iterations, out.natural_frequency, K, 100 * (K / 1.193 - 1), in.natural_frequency, K_in,
                K - 1, 100 * (K_in / (K - 1) - 1));
    CHECK(std::abs(K / 1.193 - 1.0) < 0.005);
    // In the plane the rotating frame's -Omega^2 softening acts on the translational part of the
    // modal mass only, and the Coriolis coupling with the axial modes shifts it: the relation is
    // approximate (measured: -0.04% at Omega = 0.5 and 1).
    CHECK(std::abs(K_in / (K - 1) - 1.0) < 0.005);
    CHECK_FALSE(r.lin.unstable());
  }
}

TEST_CASE("linearize: without stiffening the in-plane mode loses its stiffness at Omega = omega_0", "[linearize]") {
  const Model m = kane_beam();
  const double omega0 = family_matrices(m.bodies[1], ModeFamily::Bending12).omega[0];
  // omega^2 of the in-plane mode is linear in Omega^2 without stiffening (omega_0^2 - c Omega^2):
  // its zero from two rates either side of omega_0.
  const double Oa = 3.0, Ob = 4.5;
  const double wa = mode_labelled(spin(m, Oa, false).lin, "beam bending12 #1").omega_squared;
  const SpinResult rb = spin(m, Ob, false);
  const Mode& mb = mode_labelled(rb.lin, "beam bending12 #1");
  const double c = (wa - mb.omega_squared) / (Ob * Ob - Oa * Oa);
  const double Omega_c = std::sqrt((wa + c * Oa * Oa) / c);
  std::printf("no stiffening: in-plane omega^2 %.6f at Omega %.1f, %.6f at %.1f (growth rate %.6f 1/s): zero at Omega = "
              "%.6f rad/s; omega_0 = %.6f rad/s (%+.3e)\n",
              wa, Oa, mb.omega_squared, Ob, mb.growth_rate, Omega_c, omega0, Omega_c / omega0 - 1);
  // The softening -c Omega^2 acts on the translational part of the modal mass (u2) only, not on the
  // sections' rotary inertia: c = 0.996 (measured), and the zero lies 0.2% above omega_0.
  std::printf("  omega^2 = omega_0^2 - c Omega^2 with c = %.6f\n", c);
  CHECK(c > 0.99);
  CHECK(c <= 1.0);
  CHECK(std::abs(Omega_c / omega0 - 1.0) < 5e-3);
  CHECK(mb.real);
  CHECK(mb.unstable);
  CHECK(rb.lin.unstable());
  // Below omega_0 and with stiffening at the same rate: stable.
  CHECK_FALSE(spin(m, 3.5, false).lin.unstable());
  CHECK_FALSE(spin(m, Ob, true).lin.unstable());
}

TEST_CASE("linearize: the torsion of a symmetric section does not feel a spin normal to the beam", "[linearize]") {
  const Model m = refined_kane_beam(2);
  const double w0 = mode_labelled(spin(m, 0.0).lin, "beam torsion #1").natural_frequency;
  for (double Omega : {4.0, 10.0}) {
    const double w = mode_labelled(spin(m, Omega).lin, "beam torsion #1").natural_frequency;
    std::printf("torsion: omega %.9f rad/s at Omega %.0f (rest %.9f): %+.2e\n", w, Omega, w0, w / w0 - 1);
    CHECK(std::abs(w / w0 - 1.0) < 1e-6);
  }
}

TEST_CASE("campbell: modes followed by MAC across the in-plane zero without stiffening", "[linearize]") {
  Model m = kane_beam();
  CampbellOptions opt;
  for (double r = 0; r <= 6.0 + 1e-9; r += 0.5) opt.rates.push_back(r);
  opt.modes = 4;
  opt.eval.geometric_stiffening = false;
  m.options.geometric_stiffening = false;
  const CampbellDiagram cd = campbell(m, find_joint_dof(m, "hub_joint.r3"), opt);
  REQUIRE(cd.points.size() == opt.rates.size());
  REQUIRE(cd.labels.size() == 4);
  int in_plane = -1;
  for (size_t k = 0; k < cd.labels.size(); ++k)
    if (cd.labels[k].rfind("beam bending12 #1", 0) == 0) in_plane = static_cast<int>(k);
  REQUIRE(in_plane >= 0);
  for (const CampbellPoint& p : cd.points) {
    REQUIRE(p.steady);
    const Mode& md = p.modes[in_plane];
    CHECK(md.label.rfind("beam bending12 #1", 0) == 0);  // the same mode all along
    CHECK(md.unstable == (p.rate > 3.8));
  }
}

TEST_CASE("kanegen linearize and campbell on the command line", "[linearize][cli]") {
  using kanegen::test::run_cli;
  const std::string kb = kModels + "kane_beam.yaml";
  const auto rest = run_cli("linearize " + kb + " --at 0");
  CHECK(rest.status == 0);
  CHECK(rest.out.find("3.79905") != std::string::npos);
  CHECK(rest.out.find("central-difference") != std::string::npos);
  const auto steady = run_cli("linearize " + kb + " --scenario spin_up_6_no_stiffening --steady --json");
  CHECK(steady.status == 0);
  CHECK(steady.out.find("\"unstable\": true") != std::string::npos);
  const auto none = run_cli("linearize " + kb);
  CHECK(none.status == 2);
  CHECK(none.out.find("--at T") != std::string::npos);
  const std::string dir = kOut + "campbell_cli";
  std::filesystem::remove_all(dir);
  const auto bad_joint = run_cli("campbell " + kb + " --joint hub.r3 --rates 0:6:1 -o " + dir);
  CHECK(bad_joint.status == 2);
  CHECK(bad_joint.out.find("no joint named 'hub'") != std::string::npos);
  const auto bad_dof = run_cli("campbell " + kb + " --joint hub_joint.r4 --rates 0:6:1 -o " + dir);
  CHECK(bad_dof.status == 2);
  CHECK(bad_dof.out.find("unknown DOF") != std::string::npos);
  for (const char* rates : {"6:0:1", "0:6", "0:6:0", "a:6:1"}) {
    const auto bad = run_cli("campbell " + kb + " --joint hub_joint.r3 --rates " + rates + " -o " + dir);
    INFO(bad.out);
    CHECK(bad.status == 2);
    CHECK(bad.out.find("--rates") != std::string::npos);
  }
  CHECK_FALSE(std::filesystem::exists(dir));  // bad input writes nothing
  const auto ok = run_cli("campbell " + kb + " --joint hub_joint.r3 --rates 0:6:2 --modes 3 --no-plot -o " + dir);
  CHECK(ok.status == 0);
  std::ifstream csv(dir + "/campbell.csv");
  REQUIRE(csv.good());
  std::string line;
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  CHECK(rows == 2 + 4 * 3);  // comment, header, 4 rates x 3 modes
}
