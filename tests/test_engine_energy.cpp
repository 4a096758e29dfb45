// Conservation laws of the generic engine: energy (with and without geometric stiffening), the
// energy balance with prescribed motion, and momentum of a free-floating tree.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "engine_test_models.hpp"
#include "kanegen/engine/simulation.hpp"

using namespace kanegen;
using namespace kanegen::test;

namespace {

SimulationSummary run(const MultibodyModel& mb, double t_end, double rtol, bool stiffening,
                      const std::string& method = "dopri5") {
  SimulationOptions opt;
  opt.t_end = t_end;
  opt.output_dt = t_end / 50;
  opt.integrator.method = method;
  opt.integrator.rtol = rtol;
  opt.integrator.atol = rtol * 1e-2;
  opt.eval.geometric_stiffening = stiffening;
  GenericEvaluator ev(mb);
  return simulate(ev, opt);
}

// Bound on the energy error of a run of a conservative system. Each accepted step commits a local
// error |dx_i| <= atol + rtol |x_i| (the error test's weight; the runs use atol = rtol / 100 on
// states of order one, so rtol |x_i| dominates). T is quadratic in the speeds and U at most quartic
// in the modal coordinates (the condensed membrane energy), so by Euler's theorem on homogeneous
// functions sum_i x_i dE/dx_i <= 4 E, and a step changes E by at most about 4 rtol E_scale. The
// errors add up over the steps in the worst case.
double energy_error_bound(const SimulationSummary& s, double rtol) {
  return 4.0 * rtol * static_cast<double>(s.result.stats.steps) * s.energy_scale;
}

// The flexible tree with its prescribed translation made free: nothing does work on it.
Model unforced_flexible_tree(BeamMassModel mm) {
  Model m = flexible_tree(mm);
  m.joints[0].translation[1] = free_dof(0.0, 0.2);
  return m;
}

}  // namespace

TEST_CASE("an unforced flexible tree conserves T + U, with and without stiffening", "[engine][energy]") {
  const Model model = unforced_flexible_tree(BeamMassModel::Lumped);
  const MultibodyModel mb = build_multibody(model);
  for (bool stiffening : {true, false}) {
    double previous = INFINITY;
    for (double rtol : {1e-6, 1e-8, 1e-10}) {
      const SimulationSummary s = run(mb, 0.15, rtol, stiffening);
      INFO(s.diagnosis());
    REQUIRE(s.result.status == IntegrationStatus::Completed);
      const double rel = s.energy_error / s.energy_scale;
      std::printf("energy drift (stiffening %d, rtol %.0e): %.3e J of %.3e J (%.2e), %ld steps\n", stiffening, rtol,
                  s.energy_error, s.energy_scale, rel, s.result.stats.steps);
      // Within the bound of the integration error, and falling with the tolerance (it would not if the
      // equations were not energy-consistent: the drift would then stay at the formulation's error).
      CHECK(s.energy_error <= energy_error_bound(s, rtol));
      CHECK(s.energy_error < previous);
      previous = s.energy_error;
    }
  }
}

TEST_CASE("with prescribed motion the change of T + U equals the work of the prescribed motion", "[engine][energy]") {
  for (BeamMassModel mm : {BeamMassModel::Lumped, BeamMassModel::Consistent}) {
    const Model model = flexible_tree(mm);
    const MultibodyModel mb = build_multibody(model);
    REQUIRE(mb.np == 1);
    const SimulationSummary s = run(mb, 0.15, 1e-9, true);
    INFO(s.diagnosis());
    REQUIRE(s.result.status == IntegrationStatus::Completed);
    std::printf("energy balance with prescribed motion (mass model %d): %.3e J of %.3e J\n", static_cast<int>(mm),
                s.energy_error, s.energy_scale);
    CHECK(s.energy_error <= energy_error_bound(s, 1e-9));
  }
}

TEST_CASE("a free-floating rigid tree conserves linear and angular momentum and energy", "[engine][energy]") {
  const Model model = free_floating_tree();
  const MultibodyModel mb = build_multibody(model);
  GenericEvaluator ev(mb);
  MultibodySystem sys(ev, {});
  auto momentum = [&](const Eigen::VectorXd& x, Vec3& P, Vec3& H) {
    Eigen::VectorXd xd(sys.state_size());
    REQUIRE(sys.rhs(0.0, x, xd));
    const MultibodyData& d = ev.data();
    P.setZero();
    H.setZero();
    for (size_t k = 0; k < mb.bodies.size(); ++k) {
      const MassPoint& pt = mb.bodies[k].points[0];
      const Vec3 r = d.R_WB[k] * pt.r;
      const Vec3 p = d.p_WBo[k] + r;
      const Vec3 v = d.v_WBo[k] + d.w_WB[k].cross(r);
      P += pt.mass * v;
      H += pt.mass * p.cross(v) + d.R_WB[k] * pt.inertia * d.R_WB[k].transpose() * d.w_WB[k];
    }
  };
  IntegratorOptions io;
  io.rtol = 1e-10;
  io.atol = 1e-12;
  Eigen::VectorXd x0 = sys.initial_state(), x_end;
  Vec3 P0, H0, P1, H1;
  momentum(x0, P0, H0);
  auto res = integrate(sys.ode(), x0, 0.0, {2.0}, io, [&](double, const Eigen::Ref<const Eigen::VectorXd>& x) {
    x_end = x;
    return true;
  });
  REQUIRE(res.status == IntegrationStatus::Completed);
  momentum(x_end, P1, H1);
  // Momenta are not integrated states; their error is the integrator's, about rtol times their size.
  CHECK((P1 - P0).norm() <= 1e-7 * std::max(1.0, P0.norm()));
  CHECK((H1 - H0).norm() <= 1e-7 * std::max(1.0, H0.norm()));
  const SimulationSummary s = run(mb, 2.0, 1e-10, true);
  CHECK(s.energy_error <= 1e-8 * s.energy_scale);
  CHECK(s.quaternion_drift <= 1e-8);
}
