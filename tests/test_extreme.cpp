// Extreme cases (models/extreme/): each run in a shortened form either completes with its energy balance
// within a bound derived from the integrator tolerance, or stops with the expected diagnosis and keeps
// what it computed. Never a silent NaN.
//
// Energy bound. An adaptive run keeps each step's local error below rtol relative (atol absolute); the
// energy balance T + U - W - E0 is a smooth function of the state, so its error is of the order of the
// global error, which for these runs (a few hundred to a few thousand error-controlled steps, no
// instability) stays below kGrowth = 1e3 times the tolerance. Relative to the largest energy seen
// (SimulationSummary::energy_scale), the bound is kGrowth * rtol. A real leak (a wrong force, a
// non-conservative term) shows as an error of order 1e-3 or more, far above it.
#include <catch2/catch.hpp>

#include <sys/resource.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "kanegen/beam/modal_data.hpp"
#include "kanegen/engine/simulation.hpp"
#include "kanegen/model/loader.hpp"
#include "kanegen/output/csv_observer.hpp"
#include "run_helpers.hpp"

namespace {

namespace fs = std::filesystem;
using namespace kanegen;
using kanegen::test::run_simulation;

const std::string kExtreme = std::string(KANEGEN_SOURCE_DIR) + "/models/extreme/";
const std::string kOut = std::string(KANEGEN_TEST_OUTPUT) + "/";
constexpr double kGrowth = 1e3;

struct Case {
  Model model;
  MultibodyModel mb;
  SimulationOptions opt;
};

// Loads a case with its scenario's settings; t_end > 0 shortens it.
std::unique_ptr<Case> load_case(const std::string& file, const std::string& scenario, double t_end = 0) {
  auto c = std::make_unique<Case>();
  c->model = with_scenario(load_model(kExtreme + file), scenario);
  c->mb = build_multibody(c->model);
  c->opt = scenario_options(c->model, scenario);
  if (t_end > 0) c->opt.t_end = t_end;
  return c;
}

double relative_energy_error(const SimulationSummary& s) { return s.energy_error / s.energy_scale; }

void check_completed_within_bound(const SimulationSummary& s, double rtol) {
  INFO("diagnosis: " << s.diagnosis() << "; energy error " << s.energy_error << " J of " << s.energy_scale << " J");
  REQUIRE(s.result.status == IntegrationStatus::Completed);
  CHECK(s.energy_scale > 0);
  CHECK(relative_energy_error(s) < kGrowth * rtol);
}

long max_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

}  // namespace

TEST_CASE("extreme: spin at 3 and 10 times the first bending frequency", "[extreme]") {
  for (const char* sc : {"spin_3x", "spin_10x"}) {
    auto c = load_case("overspin.yaml", sc, 2.0);  // 2 s at the full rate
    c->opt.integrator.method = "cvode-bdf";        // the axial modes are stiff at this tension
    const SimulationSummary s = run_simulation(c->mb, c->opt);
    INFO(sc << ": max deflection/length " << s.max_relative_deflection);
    check_completed_within_bound(s, c->opt.integrator.rtol);
    // Stiffening holds the beam: a 38 rad/s spin deflects it far less than the 0.1 L limit.
    CHECK(s.max_relative_deflection < 0.1);
  }
  // Without stiffening the same spin makes the in-plane stiffness negative: the deflection grows
  // until the small-deformation monitor stops the run, with the time.
  // The growth rate sqrt(Omega^2 - omega_0^2) = 37.8 /s takes any disturbance to 1 m within 2 s.
  auto c = load_case("overspin.yaml", "spin_10x_no_stiffening", 2.0);
  c->opt.integrator.method = "cvode-bdf";
  const SimulationSummary s = run_simulation(c->mb, c->opt);
  CHECK(s.result.status == IntegrationStatus::StoppedByObserver);
  CHECK(s.diagnosis().find("small-deformation assumption violated at t = ") != std::string::npos);
}

namespace {

// The flexible pendulum of long_run.yaml over t_end, written to a CSV; checks the energy bound and
// that the run's memory does not grow.
void long_run(double t_end) {
  auto c = load_case("long_run.yaml", "long", t_end);
  // Warm-up: a first short run so that what is allocated once per process is in before measuring.
  SimulationOptions warm = c->opt;
  warm.t_end = 1;
  CsvObserver warm_csv(kOut + "extreme_long_run_warm.csv");
  run_simulation(c->mb, warm, {&warm_csv});
  CsvObserver csv(kOut + "extreme_long_run.csv");
  const long rss0 = max_rss_kb();
  const SimulationSummary s = run_simulation(c->mb, c->opt, {&csv});
  const long rss1 = max_rss_kb();
  WARN("long run of " << t_end << " s: max RSS " << rss0 << " kB before, " << rss1 << " kB after; energy error "
                      << s.energy_error << " J of " << s.energy_scale << " J; steps " << s.result.stats.steps);
  check_completed_within_bound(s, c->opt.integrator.rtol);
  CHECK(csv.rows() == std::lround(t_end / c->opt.output_dt) + 1);
  // Rows go to the file as they are made: the run holds O(1) memory. Keeping the rows in memory
  // would take rows * 9 columns * 8 B (720 kB at 1000 s); allow 256 kB of allocator noise.
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer holds freed blocks in quarantine, so the RSS grows without any leak; there
  // LeakSanitizer checks for leaks instead.
  (void)rss0;
  (void)rss1;
#else
  CHECK(rss1 - rss0 < 256);
#endif
}

}  // namespace

TEST_CASE("extreme: a long run keeps its memory flat and its energy error bounded (100 s)", "[extreme]") {
  long_run(100.0);
}

TEST_CASE("extreme: a long run keeps its memory flat and its energy error bounded (1000 s)", "[extreme][slow]") {
  long_run(1000.0);
}

TEST_CASE("extreme: a very flexible beam stops at the small-deformation limit, rows kept", "[extreme]") {
  auto c = load_case("floppy_beam.yaml", "sag");
  const std::string csv_path = kOut + "extreme_floppy.csv";
  fs::remove(csv_path);
  CsvObserver csv(csv_path);
  const SimulationSummary s = run_simulation(c->mb, c->opt, {&csv});
  INFO(s.diagnosis());
  REQUIRE(s.result.status == IntegrationStatus::StoppedByObserver);
  CHECK(s.diagnosis().find("small-deformation assumption violated at t = ") != std::string::npos);
  // Linear modal model released from rest under a constant load: each mode is an undamped
  // oscillator, eta_i = eta_i''(0) (1 - cos omega_i t) / omega_i^2, so |u_tip''(t)| <= a_max =
  // sum_i |phi_i(L) eta_i''(0)| and the tip cannot pass 0.1 L before sqrt(2 * 0.1 L / a_max).
  // The first mode alone reaches twice the static 0.47 m at half its period (pi / 5.66 rad/s), so
  // the limit is passed before 0.56 s.
  GenericEvaluator ev(c->mb);
  MultibodySystem sys(ev, c->opt.eval);
  Eigen::VectorXd xdot(sys.state_size());
  REQUIRE(sys.rhs(0.0, sys.initial_state(), xdot));
  const auto& phi_tip = c->mb.sensors[0].shape.phi;  // the beam's modal speeds are y: clamped to ground
  double a_max = 0;
  for (int i = 0; i < c->mb.ny; ++i) a_max += (phi_tip.col(i) * sys.ydot()[i]).norm();
  const double L = c->model.bodies[0].beam_length();
  INFO("a_max " << a_max << " m/s^2");
  CHECK(s.result.t_reached > std::sqrt(2 * 0.1 * L / a_max));
  CHECK(s.result.t_reached < 0.56);
  CHECK(csv.written_path() == kOut + "extreme_floppy.partial.csv");
  CHECK(fs::exists(csv.written_path()));
  CHECK_FALSE(fs::exists(csv_path));
  CHECK(csv.rows() > 100);
}

TEST_CASE("extreme: Euler parameters carry a tumbling body through pitch 90 deg", "[extreme]") {
  auto c = load_case("tumbling_body.yaml", "tumble", 20.0);
  double max_sin_pitch = 0;
  const double rtol = c->opt.integrator.rtol;
  FunctionObserver pitch([&](const OutputSample& o) {
    // A 1-2-3 body-fixed sequence has R_WB(0,2) = sin(pitch): 1 at its singularity.
    max_sin_pitch = std::max(max_sin_pitch, std::abs(o.eval.R_WB[0](0, 2)));
    return true;
  });
  const SimulationSummary s = run_simulation(c->mb, c->opt, {&pitch});
  check_completed_within_bound(s, rtol);
  // Spinning about n2 at 1 rad/s, the pitch of the 1-2-3 sequence reaches 90 deg at t = pi/2 with
  // a disturbance of 1e-3 rad/s: within (1e-3 * pi/2)^2 of 1.
  CHECK(max_sin_pitch > 1 - 1e-4);
  // The quaternion is integrated as it is (no renormalisation): its norm drifts with the global error.
  CHECK(s.quaternion_drift < kGrowth * rtol);
}

TEST_CASE("extreme: a 2-angle joint near its gimbal configuration completes, at it stops", "[extreme]") {
  auto near = load_case("gimbal.yaml", "near_gimbal", 2.0);
  const SimulationSummary s = run_simulation(near->mb, near->opt);
  check_completed_within_bound(s, near->opt.integrator.rtol);
  // cond(b) ~ 1 / cos^2(beta) with cos(beta) = sin(1e-3): about 1e6, times the inertia ratios.
  INFO("max cond(b) " << s.max_condition);
  CHECK(s.max_condition > 1e5);
  CHECK(s.max_condition < 1e8);

  auto at = load_case("gimbal.yaml", "at_gimbal", 2.0);
  const SimulationSummary f = run_simulation(at->mb, at->opt);
  INFO(f.diagnosis());
  // The first evaluation (the observer's at t = 0) finds b singular and stops the run.
  CHECK(f.result.status != IntegrationStatus::Completed);
  CHECK(f.diagnosis().find("generalized mass matrix b is") != std::string::npos);
  CHECK(f.diagnosis().find("t = 0") != std::string::npos);
  CHECK(f.result.t_reached == 0.0);
}

TEST_CASE("extreme: a mass ratio of 1e6 between the bodies", "[extreme]") {
  auto c = load_case("mass_ratio.yaml", "swing", 5.0);
  const SimulationSummary s = run_simulation(c->mb, c->opt);
  check_completed_within_bound(s, c->opt.integrator.rtol);
  INFO("max cond(b) " << s.max_condition);
  CHECK(s.max_condition > 1e4);  // the light link's speed is 1e6 lighter than the heavy link's
}

TEST_CASE("extreme: very short elements (1 mm) keep the low modes and the energy balance", "[extreme]") {
  auto c = load_case("short_elements.yaml", "swing", 1.0);
  const SimulationSummary s = run_simulation(c->mb, c->opt);
  check_completed_within_bound(s, c->opt.integrator.rtol);
  // The same strip on 10 elements: the two kept bending frequencies agree (lumped mass converges
  // at order 2: (1/10)^2 = 1e-2 relative at 10 elements for the second mode, less for the first).
  Model coarse = c->model;
  coarse.bodies[0].segments[0].elements = 10;
  const MultibodyModel cm = build_multibody(coarse);
  const auto& fine_modes = c->mb.bodies[0].modal->modes;
  const auto& coarse_modes = cm.bodies[0].modal->modes;
  REQUIRE(fine_modes.size() == 2);
  CHECK(coarse_modes[0].omega == Approx(fine_modes[0].omega).epsilon(1e-2));
  CHECK(coarse_modes[1].omega == Approx(fine_modes[1].omega).epsilon(2e-2));
}

TEST_CASE("extreme: near-zero and no modal damping", "[extreme]") {
  auto light = load_case("light_damping.yaml", "swing", 5.0);
  double worst_work = 0;
  const int nq = light->mb.nq, ny = light->mb.ny;
  FunctionObserver work([&](const OutputSample& o) {
    worst_work = std::max(worst_work, o.x[nq + ny]);  // W: work of damping (no other forces do work)
    return true;
  });
  const SimulationSummary s = run_simulation(light->mb, light->opt, {&work});
  check_completed_within_bound(s, light->opt.integrator.rtol);
  // Damping only removes energy: W <= 0 up to the integration error of W itself (atol).
  CHECK(worst_work <= light->opt.integrator.atol);

  auto none = load_case("long_run.yaml", "long", 5.0);  // zeta = 0
  REQUIRE(none->model.bodies[0].modal_damping == 0.0);
  const SimulationSummary n = run_simulation(none->mb, none->opt);
  check_completed_within_bound(n, none->opt.integrator.rtol);
}

TEST_CASE("extreme: an explicit step past its stability limit stops with a diagnosis, rows finite", "[extreme]") {
  // The Kane beam of a 1000 times stiffer material: highest kept frequency 7.3e4 rad/s, so classical
  // RK4 (stable for |h omega| <= 2.83 on the imaginary axis) is unstable at 1.5 x 2.785 / omega_max.
  const Model m = with_scenario(load_model(std::string(KANEGEN_SOURCE_DIR) + "/models/stiff/kane_beam_stiff1000.yaml"),
                                "spin_up_6");
  const MultibodyModel mb = build_multibody(m);
  double omega_max = 0;
  for (const ModeInfo& mode : mb.bodies[1].modal->modes) omega_max = std::max(omega_max, mode.omega);
  SimulationOptions opt;
  opt.t_end = 0.05;
  opt.output_dt = 0.001;
  opt.integrator.method = "rk4";
  opt.integrator.fixed_step = 1.5 * 2.785 / omega_max;
  fs::remove(kOut + "extreme_unstable_rk4.csv");
  CsvObserver csv(kOut + "extreme_unstable_rk4.csv");
  bool all_finite = true;
  FunctionObserver finite([&](const OutputSample& o) {
    all_finite = all_finite && o.x.allFinite();
    return true;
  });
  const SimulationSummary s = run_simulation(mb, opt, {&csv, &finite});
  INFO(s.diagnosis());
  CHECK(s.result.status != IntegrationStatus::Completed);
  const bool named = s.diagnosis().find("non-finite") != std::string::npos ||
                     s.diagnosis().find("small-deformation assumption violated") != std::string::npos;
  CHECK(named);
  CHECK(s.diagnosis().find("nan") == std::string::npos);  // no NaN quoted as a condition number
  CHECK(all_finite);
  CHECK(fs::exists(kOut + "extreme_unstable_rk4.partial.csv"));
}
