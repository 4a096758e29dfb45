// The Kane et al. (1987) beam spin-up (formulation note, section 4; models/kane_beam.yaml): with
// geometric stiffening the tip deflection stays bounded and returns to small oscillations about
// zero after the spin-up; without it the beam, spun above its first bending frequency, diverges.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include "kanegen/engine/simulation.hpp"
#include "kanegen/model/loader.hpp"
#include "run_helpers.hpp"

using namespace kanegen;

namespace {

struct TipHistory {
  double peak = 0, t_peak = 0, late_max = 0;  // late: after the spin-up (t > 20 s)
};

SimulationSummary run_kane(const std::string& scenario, TipHistory& tip, double t_end) {
  const Model m = with_scenario(load_model(std::string(KANEGEN_SOURCE_DIR) + "/models/kane_beam.yaml"), scenario);
  const MultibodyModel mb = build_multibody(m);
  SimulationOptions opt = scenario_options(m, scenario);
  opt.t_end = t_end;
  opt.output_dt = 0.05;
  opt.integrator.method = "dopri5";
  opt.integrator.rtol = 1e-7;
  opt.integrator.atol = 1e-9;
  RunRecorder rec;
  const SimulationSummary s = kanegen::test::run_simulation(mb, opt, {&rec});
  const std::vector<double> t = rec.column("t"), u2 = rec.column("tip.u2");
  for (size_t i = 0; i < t.size(); ++i) {
    if (std::abs(u2[i]) > tip.peak) {
      tip.peak = std::abs(u2[i]);
      tip.t_peak = t[i];
    }
    if (t[i] > 20.0) tip.late_max = std::max(tip.late_max, std::abs(u2[i]));
  }
  return s;
}

}  // namespace

TEST_CASE("Kane beam spin-up: bounded with geometric stiffening, divergent without", "[slow][kane]") {
  TipHistory with, without;
  const SimulationSummary s1 = run_kane("spin_up_6", with, 30.0);
  std::printf("Kane beam spin-up 6 rad/s with stiffening: peak |u2| %.4f m at t = %.2f s, |u2| after 20 s <= %.4f m, "
              "energy balance %.2e J of %.2e J, %.2f s wall\n",
              with.peak, with.t_peak, with.late_max, s1.energy_error, s1.energy_scale, s1.result.stats.wall_seconds);
  REQUIRE(s1.result.status == IntegrationStatus::Completed);
  // Peak against the quasi-static estimate at t = T/2 (docs/validation.md): the hub's angular
  // acceleration 2 Omega_s/T loads the beam with rho A x dOmega/dt, tip deflection
  // 11 q_L L^4/(120 EI), stiffened in the plane of rotation by (K - 1) Omega^2 at Omega = Omega_s/2.
  // The estimate neglects the beam's dynamic response (the forcing period, 15 s, is 9 times the first
  // period): 15% is its accuracy, not a fit.
  const double L = 10.0, EI = 1.4e4, rhoA = 1.2, Omega_s = 6.0, T = 15.0, omega0 = 3.7977, K = 1.193;
  const double q_L = rhoA * L * 2.0 * Omega_s / T;
  const double Om = 0.5 * Omega_s;
  const double estimate = 11.0 * q_L * std::pow(L, 4) / (120.0 * EI) / (1.0 + (K - 1.0) * Om * Om / (omega0 * omega0));
  std::printf("quasi-static estimate of the peak: %.4f m\n", estimate);
  CHECK(std::abs(with.peak / estimate - 1.0) < 0.15);
  // Bounded: small oscillations about zero after the spin-up (the quasi-static deflection under the
  // hub's angular acceleration is gone once the rate is constant).
  CHECK(with.late_max < 0.1 * with.peak);
  CHECK(s1.energy_error <= 1e-6 * s1.energy_scale);

  const SimulationSummary s2 = run_kane("spin_up_6_no_stiffening", without, 30.0);
  std::printf("without stiffening: %s\n", s2.diagnosis().c_str());
  CHECK(s2.result.status != IntegrationStatus::Completed);
  CHECK(s2.diagnosis().find("small-deformation") != std::string::npos);
}
