// Integrators behind kanegen::integrate(): accuracy against closed-form solutions, exact output times, stiffness,
// counters, and failure diagnosis. Error bounds are derived in the comments, not tuned.
#include <catch2/catch.hpp>

#include "kanegen/integrate/integrator.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <cstdlib>
#include <string>
#include <vector>

using kanegen::IntegrationResult;
using kanegen::IntegrationStatus;
using kanegen::IntegratorOptions;
using kanegen::OdeSystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> uniform_times(double t_end, int n) {
  std::vector<double> times;
  for (int i = 1; i <= n; ++i) times.push_back(t_end * i / n);
  return times;
}

// x'' = -w^2 x as [x, v]; x(0) = 1, v(0) = 0: x = cos(w t), v = -w sin(w t).
OdeSystem oscillator(double w) {
  OdeSystem sys;
  sys.size = 2;
  sys.rhs = [w](double, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot) {
    xdot[0] = x[1];
    xdot[1] = -w * w * x[0];
    return true;
  };
  return sys;
}

struct OscillatorRun {
  IntegrationResult result;
  double max_error = 0;  // max over output times of |(x, v/w) - exact|_2, the norm the flow preserves
  int observed = 0;
};

OscillatorRun run_oscillator(const IntegratorOptions& opt, double w, double t_end, int n_out) {
  OscillatorRun run;
  const auto observe = [&](double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
    const double ex = x[0] - std::cos(w * t);
    const double ev = x[1] / w + std::sin(w * t);
    run.max_error = std::max(run.max_error, std::hypot(ex, ev));
    ++run.observed;
    return true;
  };
  Eigen::VectorXd x0(2);
  x0 << 1, 0;
  run.result = kanegen::integrate(oscillator(w), x0, 0, uniform_times(t_end, n_out), opt, observe);
  return run;
}

IntegratorOptions with_method(const std::string& method, double tol = 1e-8) {
  IntegratorOptions opt;
  opt.method = method;
  opt.rtol = tol;
  opt.atol = tol;
  return opt;
}

const std::vector<std::string> kAdaptive = {"dopri5", "cash-karp54", "rkf78", "cvode-bdf", "cvode-adams"};

// The number after "at t = " in a diagnosis (the first one).
double time_in(const std::string& diagnosis) {
  const auto pos = diagnosis.find("at t = ");
  if (pos == std::string::npos) return std::nan("");
  return std::strtod(diagnosis.c_str() + pos + 7, nullptr);
}

}  // namespace

TEST_CASE("integrator_names lists every method and integrate() rejects others", "[integrate]") {
  const auto names = kanegen::integrator_names();
  for (const char* m : {"dopri5", "rk4", "cvode-bdf", "cash-karp54", "rkf78", "cvode-adams"})
    CHECK(std::find(names.begin(), names.end(), m) != names.end());
  Eigen::VectorXd x0(2);
  x0 << 1, 0;
  CHECK_THROWS_AS(kanegen::integrate(oscillator(1), x0, 0, {1.0}, with_method("euler"), nullptr),
                  std::invalid_argument);
  CHECK_THROWS_AS(kanegen::integrate(oscillator(1), Eigen::VectorXd(3), 0, {1.0}, with_method("dopri5"), nullptr),
                  std::invalid_argument);
  CHECK_THROWS_AS(kanegen::integrate(oscillator(1), x0, 0, {1.0, 0.5}, with_method("dopri5"), nullptr),
                  std::invalid_argument);
}

TEST_CASE("harmonic oscillator: every adaptive method within the sum of its local error bounds", "[integrate]") {
  // w = 2 pi, five periods. The flow of the oscillator is an isometry in |(x, v/w)|, so local errors are carried
  // along without growth and the global error is at most the sum of the local errors. Each accepted step keeps its
  // (asymptotically correct) error estimate below the weights: Odeint in the max norm with weights
  // tol (1 + |x_i| + h |x_i'|), giving at most tol sqrt((2 + h w)^2 + ((1 + w + h w^2) / w)^2) in |(x, v/w)|;
  // CVODE in the weighted RMS norm with weights tol (1 + |x_i|), giving at most sqrt(2) tol sqrt(4 + ((1 + w)/w)^2).
  // For h w <= pi (the steps here are far shorter) both are below 2 (1 + w) tol, so
  //   global error <= steps * 2 (1 + w) tol,   i.e. C = 2 (1 + w) steps ~ 15 steps.
  // The local-extrapolation methods (dopri5, cash-karp54, rkf78) are usually far below this; it is a bound.
  const double w = 2 * kPi, t_end = 5, tol = 1e-8;
  for (const auto& method : kAdaptive) {
    CAPTURE(method);
    // Outputs every 0.5 s, so that the methods without dense output are not limited by landing on them.
    const OscillatorRun run = run_oscillator(with_method(method, tol), w, t_end, 10);
    REQUIRE(run.result.status == IntegrationStatus::Completed);
    CHECK(run.result.diagnosis.empty());
    CHECK(run.result.t_reached == t_end);
    CHECK(run.observed == 11);
    const double bound = static_cast<double>(run.result.stats.steps) * 2 * tol * (1 + w);
    CAPTURE(run.result.stats.steps, run.result.stats.rejected, run.result.stats.rhs_evals, run.max_error, bound);
    CHECK(run.max_error < bound);
    // The bound alone would pass a method that ignores tol but takes many steps, so the error must also respond
    // to tol: a method of order q >= 1 controlling local errors ~ h^(q+1) has global error ~ tol^(q/(q+1)), at
    // least tol^(1/2), so 100 times the tolerance gives at least 10 times the error.
    const OscillatorRun coarse = run_oscillator(with_method(method, 100 * tol), w, t_end, 10);
    REQUIRE(coarse.result.status == IntegrationStatus::Completed);
    CAPTURE(coarse.max_error);
    CHECK(coarse.max_error > 10 * run.max_error);
    CHECK(run.result.stats.steps > 0);
    CHECK(run.result.stats.rhs_evals > run.result.stats.steps);
  }
}

TEST_CASE("harmonic oscillator: dopri5 error falls like tol^1", "[integrate]") {
  // dopri5 controls its 4th-order estimate, so h ~ tol^(1/5), while the propagated 5th-order solution has global
  // error ~ h^5 ~ tol: the log-log slope of error against tol is 1 in theory; [0.7, 1.3] allows for the discrete
  // step-size sequence, which is not smooth in tol.
  const double w = 2 * kPi, t_end = 5;
  const std::vector<double> tols = {1e-6, 1e-7, 1e-8, 1e-9};
  std::vector<double> errors;
  for (double tol : tols) {
    const OscillatorRun run = run_oscillator(with_method("dopri5", tol), w, t_end, 100);
    REQUIRE(run.result.status == IntegrationStatus::Completed);
    errors.push_back(run.max_error);
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    CAPTURE(i, errors[i - 1], errors[i]);
    CHECK(errors[i] < errors[i - 1]);
  }
  // Least-squares slope of log(error) against log(tol).
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < tols.size(); ++i) {
    mx += std::log(tols[i]) / tols.size();
    my += std::log(errors[i]) / tols.size();
  }
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < tols.size(); ++i) {
    sxy += (std::log(tols[i]) - mx) * (std::log(errors[i]) - my);
    sxx += (std::log(tols[i]) - mx) * (std::log(tols[i]) - mx);
  }
  const double slope = sxy / sxx;
  CAPTURE(errors[0], errors[1], errors[2], errors[3], slope);
  CHECK(slope > 0.7);
  CHECK(slope < 1.3);
}

TEST_CASE("harmonic oscillator: rk4 global error matches its leading term and has order 4", "[integrate]") {
  // RK4 multiplies the complex amplitude x + i v/w by R(z) = sum_{k<=4} z^k/k!, z = i w h, instead of exp(z);
  // |exp(z) - R(z)| = |z|^5/120 + O(|z|^7) and the isometric flow adds these up, so after T/h steps the error is
  //   e(h) = (T / h) (w h)^5 / 120 = T w^5 h^4 / 120   to leading order (relative correction O((w h)^2) < 1e-3 here).
  // Output times are multiples of h, so no step is split.
  const double w = 2 * kPi, t_end = 5;
  std::vector<double> errors;
  for (double h : {2e-3, 1e-3}) {
    IntegratorOptions opt = with_method("rk4");
    opt.fixed_step = h;
    const OscillatorRun run = run_oscillator(opt, w, t_end, 100);
    REQUIRE(run.result.status == IntegrationStatus::Completed);
    CHECK(run.result.stats.steps == std::lround(t_end / h));
    CHECK(run.result.stats.rhs_evals == 4 * run.result.stats.steps);
    const double predicted = t_end * std::pow(w, 5) * std::pow(h, 4) / 120;
    CAPTURE(h, run.max_error, predicted);
    CHECK(run.max_error == Approx(predicted).epsilon(0.01));
    errors.push_back(run.max_error);
  }
  CHECK(errors[0] / errors[1] == Approx(16).epsilon(0.01));  // halving h divides the error by 2^4
}

TEST_CASE("harmonic oscillator: rk4-dense takes no split steps and its interpolated outputs keep order 4",
          "[integrate]") {
  // Outputs every 0.05 s with steps that do not divide it: rk4 would split every step an output falls in.
  // At a grid point the error is rk4's, e_grid(t) = t w^5 h^4 / 120 (test above). Between grid points RK4's
  // continuous extension x0 + h sum_i b_i(s) k_i is, on x' = i w x (the complex form of (x, v/w), whose modulus
  // is the 2-norm here), R_s(z) x0 with z = i w h and R_s(z) = e^{s z} + e_s z^4 + O(z^5),
  // e_s = -s^2 (1 - s)(3 - s) / 24, |e_s| <= 0.0146 on [0, 1]. So it adds (i) 0.0146 (w h)^4 on the exact
  // solution, and (ii) the error of x0 carried by R_s, |R_s(z)|^2 = 1 - s^2 (1 - s)(3 - s) (w h)^4 / 12 + O((w h)^6)
  // <= 1 + (w h)^4 for the steps below: (ii) <= e_grid (1 + (w h)^4).
  const double w = 2 * kPi, t_end = 5;
  std::vector<double> errors;
  for (double h : {0.0137, 0.00685}) {
    IntegratorOptions opt = with_method("rk4-dense");
    opt.fixed_step = h;
    const OscillatorRun run = run_oscillator(opt, w, t_end, 100);
    REQUIRE(run.result.status == IntegrationStatus::Completed);
    CHECK(run.observed == 101);
    const long grid_steps = static_cast<long>(std::ceil(t_end / h));  // the last one shortened to end at t_end
    CHECK(run.result.stats.steps == grid_steps);
    CHECK(run.result.stats.rhs_evals == 4 * grid_steps);  // the outputs need no evaluation of their own
    const double e_grid = t_end * std::pow(w, 5) * std::pow(h, 4) / 120;
    const double bound = e_grid * (1 + std::pow(w * h, 4)) + 0.0146 * std::pow(w * h, 4);
    CAPTURE(h, run.max_error, e_grid, bound);
    CHECK(run.max_error <= bound);
    CHECK(run.max_error >= 0.9 * e_grid);  // the last output is a grid point carrying the full error
    errors.push_back(run.max_error);
  }
  CHECK(errors[0] / errors[1] == Approx(16).epsilon(0.05));
  SECTION("on the grid it is rk4, bit for bit") {
    // Outputs at multiples of h split no rk4 step, so both take the same steps from the same stages.
    std::vector<std::vector<double>> states[2];
    for (int k = 0; k < 2; ++k) {
      IntegratorOptions opt = with_method(k == 0 ? "rk4" : "rk4-dense");
      opt.fixed_step = 1.0 / 64;
      const auto observe = [&](double, const Eigen::Ref<const Eigen::VectorXd>& x) {
        states[k].push_back({x[0], x[1]});
        return true;
      };
      Eigen::VectorXd x0(2);
      x0 << 1, 0;
      const IntegrationResult r = kanegen::integrate(oscillator(w), x0, 0, uniform_times(1.0, 16), opt, observe);
      REQUIRE(r.status == IntegrationStatus::Completed);
    }
    CHECK(states[0].size() == 17);
    CHECK(states[0] == states[1]);
  }
}

TEST_CASE("harmonic oscillator: adams-bashforth3 has order 3, one evaluation a step, and its stability limit",
          "[integrate]") {
  // The three-step Adams-Bashforth method has the local error C h^4 x'''' with C = 3/8; on x' = i w x it is a loss of
  // amplitude (3/8) (w h)^4 a step (the root of rho - z sigma near e^z is e^z - C z^4, z^4 = (w h)^4 real), which
  // adds up over T / h steps to e(h) = (3/8) T w^4 h^3 to leading order (relative corrections O((w h)^2); the two
  // RK4 starting steps add O(h^5)).
  const double w = 2 * kPi, t_end = 5;
  std::vector<double> errors;
  for (double h : {1e-3, 5e-4}) {
    IntegratorOptions opt = with_method("adams-bashforth3");
    opt.fixed_step = h;
    const OscillatorRun run = run_oscillator(opt, w, t_end, 100);
    REQUIRE(run.result.status == IntegrationStatus::Completed);
    CHECK(run.observed == 101);
    const long steps = std::lround(t_end / h);
    CHECK(run.result.stats.steps == steps);
    CHECK(run.result.stats.rhs_evals == steps + 6);  // one a step, and three stages in each RK4 starting step
    const double predicted = 0.375 * t_end * std::pow(w, 4) * std::pow(h, 3);
    CAPTURE(h, run.max_error, predicted);
    CHECK(run.max_error == Approx(predicted).epsilon(0.01));
    errors.push_back(run.max_error);
  }
  CHECK(errors[0] / errors[1] == Approx(8).epsilon(0.02));  // halving h divides the error by 2^3

  SECTION("outputs inside a step come from the Adams polynomial at the step's order") {
    // x(t_n + s h) = x_n + h sum_j a_j(s) f_{n-j}, with the interpolation error of the quadratic through the last
    // three derivatives integrated over [0, s]: (s^4/4 + s^3 + s^2)/6 h^4 x'''' <= (3/8) (w h)^4. The errors
    // e_grid of x_n and of the f_{n-j} = i w x_{n-j} are carried with weights 1 and w h |a_j(s)| / h <= w h (23 + 16
    // + 5) / 12: the bound is e_grid (1 + 3.67 w h) + (3/8) (w h)^4.
    const double h = 0.0137;  // outputs every 0.05 s: inside steps, never on the grid
    IntegratorOptions opt = with_method("adams-bashforth3");
    opt.fixed_step = h;
    const OscillatorRun run = run_oscillator(opt, w, t_end, 100);
    REQUIRE(run.result.status == IntegrationStatus::Completed);
    CHECK(run.observed == 101);
    const long grid_steps = static_cast<long>(std::ceil(t_end / h));  // the last one ends at t_end by the polynomial
    CHECK(run.result.stats.steps == grid_steps);
    CHECK(run.result.stats.rhs_evals == grid_steps + 6);
    const double e_grid = 1.02 * 0.375 * t_end * std::pow(w, 4) * std::pow(h, 3);
    const double bound = e_grid * (1 + 3.67 * w * h) + 0.375 * std::pow(w * h, 4);
    CAPTURE(run.max_error, e_grid, bound);
    CHECK(run.max_error <= bound);
    CHECK(run.max_error >= 0.5 * e_grid);
  }
  SECTION("a run within the two starting steps is rk4-dense's, bit for bit") {
    // The starting steps are RK4 from the same stages, the second shortened to end at t_end as rk4-dense's last
    // step is, and the outputs inside them come from the same continuous extension.
    std::vector<std::vector<double>> states[2];
    for (int k = 0; k < 2; ++k) {
      IntegratorOptions opt = with_method(k == 0 ? "rk4-dense" : "adams-bashforth3");
      opt.fixed_step = 0.1;
      const auto observe = [&](double, const Eigen::Ref<const Eigen::VectorXd>& x) {
        states[k].push_back({x[0], x[1]});
        return true;
      };
      Eigen::VectorXd x0(2);
      x0 << 1, 0;
      const IntegrationResult r = kanegen::integrate(oscillator(w), x0, 0, {0.05, 0.1, 0.13, 0.17}, opt, observe);
      REQUIRE(r.status == IntegrationStatus::Completed);
      CHECK(r.stats.steps == 2);
    }
    CHECK(states[0].size() == 5);
    CHECK(states[0] == states[1]);
  }
  SECTION("stable for |h w| <= 0.7237 on the imaginary axis, unstable beyond") {
    // For z = i 0.70 the roots of zeta^3 - (1 + 23 z / 12) zeta^2 + (16 z / 12) zeta - 5 z / 12 are inside the unit
    // circle (the largest 0.953); for z = i 0.75 one is at 1.058, which 300 steps raise to 2.5e7.
    for (const double wh : {0.70, 0.75}) {
      IntegratorOptions opt = with_method("adams-bashforth3");
      opt.fixed_step = wh;
      double amplitude = 0;
      const auto observe = [&](double, const Eigen::Ref<const Eigen::VectorXd>& x) {
        amplitude = std::hypot(x[0], x[1]);
        return amplitude < 1e3;
      };
      Eigen::VectorXd x0(2);
      x0 << 1, 0;
      const IntegrationResult r = kanegen::integrate(oscillator(1), x0, 0, uniform_times(300 * wh, 300), opt, observe);
      CAPTURE(wh, amplitude);
      if (wh < 0.7237) {
        CHECK(r.status == IntegrationStatus::Completed);
        CHECK(amplitude <= 1.0);
      } else {
        CHECK(r.status == IntegrationStatus::StoppedByObserver);
      }
    }
  }
}

TEST_CASE("output times: the observer sees exactly the requested times, t0 first, once", "[integrate]") {
  // Irregular times, a duplicate, and times that are not multiples of the rk4 step or fall on it only up to
  // rounding (0.3 = 3 * 0.1 + 4e-17).
  const std::vector<double> requested = {0.1, 0.25, 0.3, 1.0 / 3.0, 1.0 / 3.0, 0.7, 1.0};
  const double w = 2 * kPi;
  for (const auto& method : kanegen::integrator_names()) {
    CAPTURE(method);
    IntegratorOptions opt = with_method(method);
    opt.fixed_step = 0.1 / 64;  // rk4: 0.1 / 64 is exact in binary; 0.25 and 1.0 are grid points, the rest not
    std::vector<double> seen;
    double max_error = 0;
    const auto observe = [&](double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
      seen.push_back(t);
      max_error = std::max(max_error, std::hypot(x[0] - std::cos(w * t), x[1] / w + std::sin(w * t)));
      return true;
    };
    Eigen::VectorXd x0(2);
    x0 << 1, 0;
    const IntegrationResult result = kanegen::integrate(oscillator(w), x0, 0, requested, opt, observe);
    REQUIRE(result.status == IntegrationStatus::Completed);
    std::vector<double> expected = {0.0};
    expected.insert(expected.end(), requested.begin(), requested.end());
    CHECK(seen == expected);  // bit-exact times
    CHECK(result.t_reached == 1.0);
    // The states belong to those times: rk4 with h = 0.1/64 has error T w^5 h^4/120 ~ 2.4e-8 at T = 1, the
    // adaptive ones stay far below that at tol 1e-8 (bound of the oscillator test: steps * 2 tol (1 + w)).
    // gen-alpha-fixed is second order: T c w^3 h^2 = 5.2e-5 at rho = 0.8 (its own test below), with 10 % margin.
    const double rho = opt.rho_inf, c = (rho * rho - rho + 1) / (3 * (1 + rho) * (1 + rho));
    const double h = opt.fixed_step;
    // gen-alpha (order 2, adaptive) is held to the oscillator test's bound, steps * 2 tol (1 + w).
    // adams-bashforth3 is third order: (3/8) T w^4 h^3 = 2.2e-6 on the grid (its own test above), with 10 % margin
    // and what that test's section adds inside a step.
    const double e_ab3 = 1.1 * 0.375 * std::pow(w, 4) * h * h * h;
    const double bound = method == "gen-alpha-fixed"    ? 1.1 * c * w * w * w * h * h
                         : method == "gen-alpha"        ? static_cast<double>(result.stats.steps) * 2 * 1e-8 * (1 + w)
                         : method == "adams-bashforth3" ? e_ab3 * (1 + 3.67 * w * h) + 0.375 * std::pow(w * h, 4)
                                                        : 1e-6;
    CAPTURE(max_error, bound, result.stats.steps);
    CHECK(max_error < bound);
  }
  SECTION("an output time equal to t0 is observed once") {
    std::vector<double> seen;
    const auto observe = [&](double t, const Eigen::Ref<const Eigen::VectorXd>&) {
      seen.push_back(t);
      return true;
    };
    Eigen::VectorXd x0(2);
    x0 << 1, 0;
    const auto result = kanegen::integrate(oscillator(1), x0, 0.5, {0.5, 0.75, 1.0}, with_method("dopri5"), observe);
    CHECK(result.status == IntegrationStatus::Completed);
    CHECK(seen == std::vector<double>{0.5, 0.75, 1.0});
  }
}

TEST_CASE("dopri5 counters are true: rhs evaluations = 6 per attempted step + 2, rejections counted",
          "[integrate]") {
  // dopri5 is FSAL: 6 new stages per attempt (accepted or rejected); plus f(t0, x0) and the one trial
  // evaluation of the automatic starting step. An initial step of a whole period must be rejected at least once.
  IntegratorOptions opt = with_method("dopri5");
  opt.initial_step = 1.0;
  const OscillatorRun run = run_oscillator(opt, 2 * kPi, 5, 10);
  REQUIRE(run.result.status == IntegrationStatus::Completed);
  const auto& s = run.result.stats;
  CHECK(s.rejected >= 1);
  CHECK(s.rhs_evals == 6 * (s.steps + s.rejected) + 1);  // given initial step: no trial evaluation

  const OscillatorRun automatic = run_oscillator(with_method("dopri5"), 2 * kPi, 5, 10);
  const auto& a = automatic.result.stats;
  CHECK(a.rhs_evals == 6 * (a.steps + a.rejected) + 2);

  SECTION("max_step bounds the step") {
    IntegratorOptions limited = with_method("dopri5");
    limited.max_step = 0.01;
    const OscillatorRun run_limited = run_oscillator(limited, 2 * kPi, 5, 10);
    REQUIRE(run_limited.result.status == IntegrationStatus::Completed);
    CHECK(run_limited.result.stats.steps >= 500);  // 5 s / 0.01 s
  }
  SECTION("max_steps is a failure with the time") {
    IntegratorOptions few = with_method("dopri5");
    few.max_steps = 20;
    const OscillatorRun run_few = run_oscillator(few, 2 * kPi, 5, 10);
    CHECK(run_few.result.status == IntegrationStatus::Failed);
    CHECK_THAT(run_few.result.diagnosis, Catch::Contains("maximum number of steps (20)"));
    CHECK(run_few.result.stats.steps == 20);
    CHECK(run_few.result.t_reached < 5);
  }
}

namespace {

// x' = A x with A symmetric, eigenvalues -1 (eigenvector (1, 1)) and -lambda_fast (eigenvector (1, -1)).
// x(0) = (1, 0) = 0.5 (1, 1) + 0.5 (1, -1), so x(t) = 0.5 e^-t (1, 1) + 0.5 e^(-lambda_fast t) (1, -1).
constexpr double kFast = 1e6;

Eigen::Matrix2d stiff_matrix() {
  Eigen::Matrix2d A;
  A << -(1 + kFast) / 2, (kFast - 1) / 2, (kFast - 1) / 2, -(1 + kFast) / 2;
  return A;
}

OdeSystem stiff_system(bool with_jacobian, long* jacobian_calls) {
  OdeSystem sys;
  sys.size = 2;
  const Eigen::Matrix2d A = stiff_matrix();
  sys.rhs = [A](double, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot) {
    xdot.noalias() = A * x;
    return true;
  };
  if (with_jacobian) {
    sys.jacobian = [A, jacobian_calls](double, const Eigen::Ref<const Eigen::VectorXd>&,
                                       Eigen::Ref<Eigen::MatrixXd> J) {
      J = A;
      ++*jacobian_calls;
      return true;
    };
  }
  return sys;
}

Eigen::Vector2d stiff_exact(double t) {
  return 0.5 * std::exp(-t) * Eigen::Vector2d(1, 1) + 0.5 * std::exp(-kFast * t) * Eigen::Vector2d(1, -1);
}

struct StiffRun {
  IntegrationResult result;
  Eigen::Vector2d x_end;
  double max_error = 0;
};

StiffRun run_stiff(const IntegratorOptions& opt, bool with_jacobian, long* jacobian_calls, double t_end) {
  StiffRun run;
  const auto observe = [&](double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
    run.x_end = x;
    run.max_error = std::max(run.max_error, (x - stiff_exact(t)).norm());
    return true;
  };
  Eigen::VectorXd x0(2);
  x0 << 1, 0;
  run.result = kanegen::integrate(stiff_system(with_jacobian, jacobian_calls), x0, 0, uniform_times(t_end, 10), opt,
                                  observe);
  return run;
}

}  // namespace

TEST_CASE("stiff linear system: cvode-bdf takes few steps, dopri5 is bound by stability", "[integrate]") {
  // dopri5's stability region reaches about -3.3 on the negative real axis, so it needs h <= 3.3e-6 once the
  // fast mode has decayed: at least ~3e5 steps for 1 s, whatever the tolerance. BDF is A(alpha)-stable and
  // follows the slow mode e^-t with O(100) steps. The flow is contractive (symmetric negative definite A), so
  // the global error is at most the sum of the local errors. |x_i| <= 1, so CVODE's weights are <= 2 tol per
  // component: steps * sqrt(2) * 2 tol in the 2-norm. Odeint's weights add tol h |x_i'|, and h |x_i'| <= 2 here
  // (h |lambda| <= 3.3 on the fast mode of amplitude <= 0.5, h <= 1 on the slow one): steps * sqrt(2) * 4 tol.
  const double t_end = 1, tol = 1e-8;
  long jacobian_calls = 0;
  const StiffRun bdf = run_stiff(with_method("cvode-bdf", tol), true, &jacobian_calls, t_end);
  REQUIRE(bdf.result.status == IntegrationStatus::Completed);
  const StiffRun explicit_run = run_stiff(with_method("dopri5", tol), false, nullptr, t_end);
  REQUIRE(explicit_run.result.status == IntegrationStatus::Completed);
  CAPTURE(bdf.result.stats.steps, explicit_run.result.stats.steps, bdf.max_error, explicit_run.max_error);
  CHECK(bdf.result.stats.steps < 1000);
  CHECK(explicit_run.result.stats.steps > 1e6 / 3.4);
  CHECK(explicit_run.result.stats.steps > 100 * bdf.result.stats.steps);
  CHECK(bdf.max_error < bdf.result.stats.steps * std::sqrt(2.0) * 2 * tol);
  CHECK(explicit_run.max_error < explicit_run.result.stats.steps * std::sqrt(2.0) * 4 * tol);
  // The user Jacobian was used, and CVODE's counter agrees with the calls seen.
  CHECK(jacobian_calls > 0);
  CHECK(bdf.result.stats.jac_evals == jacobian_calls);

  SECTION("max_order limits CVODE's BDF order: order 1 needs many more steps than order 5") {
    // Backward Euler's local error ~ h^2 against BDF5's ~ h^6 on the smooth slow mode: at tol 1e-8 order 1
    // needs ~ tol^(-1/2) = 1e4 steps per unit time, far more than the few hundred of order 5.
    IntegratorOptions order1 = with_method("cvode-bdf", tol);
    order1.max_order = 1;
    const StiffRun low = run_stiff(order1, false, nullptr, t_end);
    REQUIRE(low.result.status == IntegrationStatus::Completed);
    CAPTURE(low.result.stats.steps, bdf.result.stats.steps);
    CHECK(low.result.stats.steps > 10 * bdf.result.stats.steps);
    CHECK(low.max_error < low.result.stats.steps * std::sqrt(2.0) * 2 * tol);
  }

  SECTION("CVODE with the user Jacobian equals CVODE with its finite-difference Jacobian to tolerance") {
    // Both approximate the same exact solution within their bounds above, so they differ by at most the sum.
    const StiffRun fd = run_stiff(with_method("cvode-bdf", tol), false, nullptr, t_end);
    REQUIRE(fd.result.status == IntegrationStatus::Completed);
    CHECK(fd.result.stats.jac_evals > 0);
    CHECK(fd.result.stats.steps < 1000);
    const double bound_user = bdf.result.stats.steps * std::sqrt(2.0) * 2 * tol;
    const double bound_fd = fd.result.stats.steps * std::sqrt(2.0) * 2 * tol;
    CAPTURE(fd.result.stats.steps, (fd.x_end - bdf.x_end).norm(), bound_user + bound_fd);
    CHECK(fd.max_error < bound_fd);
    CHECK((fd.x_end - bdf.x_end).norm() < bound_user + bound_fd);
    // Each finite-difference Jacobian costs n = 2 rhs evaluations, included in rhs_evals.
    CHECK(fd.result.stats.rhs_evals >= fd.result.stats.steps + 2 * fd.result.stats.jac_evals);
  }
}

TEST_CASE("failure diagnosis: a NaN from rhs is a failure with the time, for every method", "[integrate]") {
  OdeSystem sys;
  sys.size = 1;
  sys.rhs = [](double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot) {
    xdot[0] = t > 0.5 ? std::nan("") : -x[0];
    return true;
  };
  for (const auto& method : kanegen::integrator_names()) {
    CAPTURE(method);
    bool saw_nan = false;
    const auto observe = [&](double, const Eigen::Ref<const Eigen::VectorXd>& x) {
      saw_nan = saw_nan || !std::isfinite(x[0]);
      return true;
    };
    const IntegrationResult r =
        kanegen::integrate(sys, Eigen::VectorXd::Ones(1), 0, uniform_times(1, 10), with_method(method), observe);
    CAPTURE(r.diagnosis);
    CHECK(r.status == IntegrationStatus::Failed);
    CHECK_THAT(r.diagnosis, Catch::Contains("non-finite"));
    CHECK(time_in(r.diagnosis) > 0.5);  // the first evaluation that returned NaN
    CHECK(time_in(r.diagnosis) < 1.0);
    // The last good state precedes it. Generalized-alpha evaluates F only at t_n + alpha_f h, inside the step, so a
    // step ending past 0.5 can be accepted on evaluations before 0.5; Adams-Bashforth's state at a grid point comes
    // from the derivatives before it, so the state where the evaluation fails is itself good: for both the bound is
    // the failing evaluation.
    const bool late_bound = method.rfind("gen-alpha", 0) == 0 || method == "adams-bashforth3";
    CHECK(r.t_reached <= (late_bound ? time_in(r.diagnosis) : 0.5));
    CHECK_FALSE(saw_nan);
  }
  SECTION("a non-finite initial state is diagnosed before any step") {
    Eigen::VectorXd x0(1);
    x0[0] = std::numeric_limits<double>::infinity();
    const auto r = kanegen::integrate(sys, x0, 0, {1.0}, with_method("dopri5"), nullptr);
    CHECK(r.status == IntegrationStatus::Failed);
    CHECK_THAT(r.diagnosis, Catch::Contains("non-finite initial state"));
    CHECK(r.stats.rhs_evals == 0);
  }
}

TEST_CASE("failure diagnosis: rhs returning false quotes last_failure, for every method", "[integrate]") {
  OdeSystem sys;
  sys.size = 1;
  sys.rhs = [](double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot) {
    xdot[0] = -x[0];
    return t <= 0.5;
  };
  sys.last_failure = [] { return std::string("mass matrix singular (cond 1e17)"); };
  for (const auto& method : kanegen::integrator_names()) {
    CAPTURE(method);
    const IntegrationResult r =
        kanegen::integrate(sys, Eigen::VectorXd::Ones(1), 0, uniform_times(1, 10), with_method(method), nullptr);
    CAPTURE(r.diagnosis);
    CHECK(r.status == IntegrationStatus::Failed);
    CHECK_THAT(r.diagnosis, Catch::Contains("right-hand side failed at t = "));
    CHECK_THAT(r.diagnosis, Catch::Contains("mass matrix singular (cond 1e17)"));
    CHECK(time_in(r.diagnosis) > 0.5);
    const bool late_bound = method.rfind("gen-alpha", 0) == 0 || method == "adams-bashforth3";  // as above
    CHECK(r.t_reached <= (late_bound ? time_in(r.diagnosis) : 0.5));
  }
}

TEST_CASE("failure diagnosis: x' = x^2 from x = 1 blows up at t = 1", "[integrate]") {
  // x = 1 / (1 - t). With relative accuracy 1e-8 an integrator follows the solution to where the step size
  // collapses, so it must fail, not before t = 0.99 (x = 100: an easy region) and not after t = 1 (plus the
  // shift of the blow-up time by the relative error, far below 1e-6).
  OdeSystem sys;
  sys.size = 1;
  sys.rhs = [](double, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot) {
    xdot[0] = x[0] * x[0];
    return true;
  };
  for (const std::string method : {"dopri5", "cash-karp54", "rkf78", "cvode-bdf", "cvode-adams"}) {
    CAPTURE(method);
    const IntegrationResult r =
        kanegen::integrate(sys, Eigen::VectorXd::Ones(1), 0, uniform_times(2, 20), with_method(method), nullptr);
    CAPTURE(r.diagnosis, r.t_reached, r.stats.steps, r.stats.rejected);
    CHECK(r.status == IntegrationStatus::Failed);
    CHECK(r.t_reached > 0.99);
    CHECK(r.t_reached < 1 + 1e-6);
    CHECK_THAT(r.diagnosis, Catch::Contains("step size"));
    CHECK(time_in(r.diagnosis) > 0.99);
    CHECK(time_in(r.diagnosis) < 1 + 1e-6);
  }
}

TEST_CASE("an observer returning false stops the run at that output time", "[integrate]") {
  for (const auto& method : kanegen::integrator_names()) {
    CAPTURE(method);
    int calls = 0;
    double last_t = -1;
    const auto observe = [&](double t, const Eigen::Ref<const Eigen::VectorXd>&) {
      last_t = t;
      return ++calls < 3;  // t0, 0.1, then stop at 0.2
    };
    Eigen::VectorXd x0(2);
    x0 << 1, 0;
    const IntegrationResult r =
        kanegen::integrate(oscillator(1), x0, 0, uniform_times(1, 10), with_method(method), observe);
    CHECK(r.status == IntegrationStatus::StoppedByObserver);
    CHECK(r.diagnosis.empty());
    CHECK(calls == 3);
    CHECK(last_t == uniform_times(1, 10)[1]);
    CHECK(r.t_reached == last_t);
  }
}

TEST_CASE("failure diagnosis: a failing user Jacobian is reported with its reason (CVODE)", "[integrate]") {
  long calls = 0;
  OdeSystem sys = stiff_system(true, &calls);
  sys.jacobian = [](double, const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::MatrixXd>) { return false; };
  sys.last_failure = [] { return std::string("constraint Jacobian rank deficient"); };
  Eigen::VectorXd x0(2);
  x0 << 1, 0;
  for (const std::string method : {"cvode-bdf", "cvode-adams"}) {
    CAPTURE(method);
    const IntegrationResult r = kanegen::integrate(sys, x0, 0, {1.0}, with_method(method), nullptr);
    CAPTURE(r.diagnosis);
    CHECK(r.status == IntegrationStatus::Failed);
    // CVODE first needs the Jacobian in the first step, at the predicted time t0 + h: before any step is accepted.
    CHECK_THAT(r.diagnosis, Catch::Contains("Jacobian failed at t = "));
    CHECK_THAT(r.diagnosis, Catch::Contains(": constraint Jacobian rank deficient"));
    CHECK(time_in(r.diagnosis) >= 0);
    CHECK(time_in(r.diagnosis) < 1);
    CHECK(r.t_reached == 0);
    CHECK(r.stats.steps == 0);
  }
}

// ---- Implicit one-step methods: ARKODE ESDIRK and generalized-alpha (issue 16) ----

namespace {

// Least-squares slope of log(errors) against log(tols).
double log_log_slope(const std::vector<double>& tols, const std::vector<double>& errors) {
  double mx = 0, my = 0;
  const double m = static_cast<double>(tols.size());
  for (std::size_t i = 0; i < tols.size(); ++i) {
    mx += std::log(tols[i]) / m;
    my += std::log(errors[i]) / m;
  }
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < tols.size(); ++i) {
    sxy += (std::log(tols[i]) - mx) * (std::log(errors[i]) - my);
    sxx += (std::log(tols[i]) - mx) * (std::log(tols[i]) - mx);
  }
  return sxy / sxx;
}

}  // namespace

TEST_CASE("harmonic oscillator: the ESDIRK methods' global error follows rtol from 1e-4 to 1e-8",
          "[integrate][integrators]") {
  // An earlier ARKODE back end reached only 3e-4 at rtol 1e-8 on this problem: the error did not follow the
  // tolerance. Two properties are checked for each table, at rtol = atol = 1e-4 .. 1e-8, outputs every 0.05 s
  // (dense output between steps, so the interpolant is tested too):
  // 1. The bound of the explicit methods' test above: ARKODE's error test, like CVODE's, keeps the weighted RMS of
  //    the embedded estimate <= 1 with weights tol (1 + |x_i|); the estimate is that of the lower-order embedded
  //    method, so it bounds the propagated solution's local error asymptotically, and the isometric flow adds the
  //    local errors: global error <= steps * 2 (1 + w) tol.
  // 2. The slope: h is chosen so that the embedded (order q - 1) estimate ~ h^q ~ tol, and the order-q solution's
  //    global error ~ h^q ~ tol: slope 1 in theory, like dopri5; [0.7, 1.3] allows for the discrete step sequence.
  //    A method whose error ignores tol (the old back end) has slope ~ 0.
  const double w = 2 * kPi, t_end = 5;
  const std::vector<double> tols = {1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
  for (const std::string method : {"arkode-esdirk3", "arkode-esdirk4", "arkode-esdirk5"}) {
    CAPTURE(method);
    std::vector<double> errors;
    for (double tol : tols) {
      const OscillatorRun run = run_oscillator(with_method(method, tol), w, t_end, 100);
      REQUIRE(run.result.status == IntegrationStatus::Completed);
      CHECK(run.observed == 101);
      const double bound = static_cast<double>(run.result.stats.steps) * 2 * tol * (1 + w);
      CAPTURE(tol, run.result.stats.steps, run.result.stats.rejected, run.result.stats.rhs_evals, run.max_error, bound);
      CHECK(run.max_error < bound);
      errors.push_back(run.max_error);
    }
    const double slope = log_log_slope(tols, errors);
    CAPTURE(errors[0], errors[1], errors[2], errors[3], errors[4], slope);
    CHECK(slope > 0.7);
    CHECK(slope < 1.3);
  }
}

TEST_CASE("stiff linear system: the ESDIRK methods step over the fast mode, with the user Jacobian",
          "[integrate][integrators]") {
  // The fast mode (-1e6) is far outside any explicit stability region; an L-stable ESDIRK follows the slow mode
  // e^-t with few steps (cvode-bdf: O(100)). Bound as for CVODE in the test above (contractive flow, weighted RMS
  // error test with weights <= 2 tol): steps * sqrt(2) * 2 tol.
  const double t_end = 1, tol = 1e-8;
  for (const std::string method : {"arkode-esdirk3", "arkode-esdirk4", "arkode-esdirk5"}) {
    CAPTURE(method);
    long jacobian_calls = 0;
    const StiffRun run = run_stiff(with_method(method, tol), true, &jacobian_calls, t_end);
    REQUIRE(run.result.status == IntegrationStatus::Completed);
    CAPTURE(run.result.stats.steps, run.result.stats.rejected, run.max_error);
    CHECK(run.result.stats.steps < 1000);
    CHECK(run.max_error < run.result.stats.steps * std::sqrt(2.0) * 2 * tol);
    CHECK(jacobian_calls > 0);
    CHECK(run.result.stats.jac_evals == jacobian_calls);
    // Without the user Jacobian: ARKODE's difference quotients, the same accuracy.
    const StiffRun fd = run_stiff(with_method(method, tol), false, nullptr, t_end);
    REQUIRE(fd.result.status == IntegrationStatus::Completed);
    CHECK(fd.result.stats.jac_evals > 0);
    CHECK(fd.max_error < fd.result.stats.steps * std::sqrt(2.0) * 2 * tol);
  }
}

TEST_CASE("harmonic oscillator: gen-alpha-fixed is second order with the error of its leading term",
          "[integrate][integrators]") {
  // The principal root of the step map on x' = i w x is exp(z) + c z^3 + O(z^4), z = i w h,
  // c = (rho^2 - rho + 1) / (3 (1 + rho)^2) (generalized_alpha.cpp). c is real, so c z^3 is a phase error of
  // c (w h)^3 per step (the amplitude error is O((w h)^4)); the isometric flow adds them up over T / h steps:
  //   e(h) = T c w^3 h^2   to leading order.
  // The start xd_0 = F + delta h x'' and the spurious root (|.| < 1, excited at O(h^2)) contribute at higher order;
  // at w h <= 0.013 the relative correction is below 2 %. Output times are multiples of h.
  const double w = 2 * kPi, t_end = 5;
  for (double rho : {1.0, 0.8, 0.5}) {
    CAPTURE(rho);
    const double c = (rho * rho - rho + 1) / (3 * (1 + rho) * (1 + rho));
    std::vector<double> errors;
    for (double h : {2e-3, 1e-3}) {
      IntegratorOptions opt = with_method("gen-alpha-fixed");
      opt.fixed_step = h;
      opt.rho_inf = rho;
      const OscillatorRun run = run_oscillator(opt, w, t_end, 100);
      REQUIRE(run.result.status == IntegrationStatus::Completed);
      CHECK(run.result.stats.steps == std::lround(t_end / h));
      const double predicted = t_end * c * std::pow(w, 3) * h * h;
      CAPTURE(h, run.max_error, predicted);
      CHECK(run.max_error == Approx(predicted).epsilon(0.03));
      errors.push_back(run.max_error);
    }
    CHECK(errors[0] / errors[1] == Approx(4).epsilon(0.03));  // halving h divides the error by 2^2
  }
}

TEST_CASE("gen-alpha-fixed damps an unresolved mode by rho_inf per step", "[integrate][integrators]") {
  // x'' = -w^2 x with w h = 1e4: the step does not resolve the mode. As u = x + i v / w obeys u' = -i w u, the
  // method on the oscillator is the method on that scalar equation (it commutes with linear maps), whose step from
  // (u, wd = h u') is, from the formulas of generalized_alpha.cpp with z = -i w h,
  //   wd' = (z u + (z af (1 - g) - (1 - am)) wd) / (am - z af g),   u' = u + (1 - g) wd + g wd'.
  // 1. The code (Newton on the real 2 x 2 system, finite-difference Jacobian) must follow this recurrence: the
  //    amplitude |u| after 40 steps within 1e-3 of it (the Newton tolerance is 1 % of atol = 1e-12).
  // 2. Both roots of the recurrence tend to -rho_inf as |z| -> infinity, a double root: |u_n| ~ n rho^n, so the
  //    decay from step 20 to 40, per step, lies in [rho, rho 2^(1/20)] = [rho, 1.035 rho] (the roots at |z| = 1e4
  //    are within 0.006 of rho). rho = 1 (trapezoidal rule) does not damp; rho = 0 annihilates the mode.
  const double w = 1e4, h = 1;
  for (double rho : {0.0, 0.5, 0.8, 0.95, 1.0}) {
    CAPTURE(rho);
    const double af = 1 / (1 + rho), am = (3 - rho) / (2 * (1 + rho)), g = 0.5 + am - af;
    const std::complex<double> z(0, -w * h);
    std::complex<double> u = 1, wd = z;  // wd = h u'(0)
    std::vector<double> predicted = {1};
    for (int n = 1; n <= 40; ++n) {
      const std::complex<double> wd_new = (z * u + (z * af * (1 - g) - (1 - am)) * wd) / (am - z * af * g);
      u += (1 - g) * wd + g * wd_new;
      wd = wd_new;
      predicted.push_back(std::abs(u));
    }
    IntegratorOptions opt = with_method("gen-alpha-fixed", 1e-12);
    opt.fixed_step = h;
    opt.rho_inf = rho;
    std::vector<double> amplitude;
    const auto observe = [&](double, const Eigen::Ref<const Eigen::VectorXd>& x) {
      amplitude.push_back(std::hypot(x[0], x[1] / w));
      return true;
    };
    Eigen::VectorXd x0(2);
    x0 << 1, 0;
    const IntegrationResult r = kanegen::integrate(oscillator(w), x0, 0, uniform_times(40 * h, 40), opt, observe);
    REQUIRE(r.status == IntegrationStatus::Completed);
    REQUIRE(amplitude.size() == 41);
    for (int n : {1, 2, 5, 20, 40}) {
      CAPTURE(n, amplitude[n], predicted[n]);
      CHECK(std::abs(amplitude[n] - predicted[n]) <= 1e-3 * predicted[n] + 1e-11);
    }
    if (rho == 0) {
      CHECK(amplitude[5] < 1e-6);
      continue;
    }
    const double per_step = std::pow(amplitude[40] / amplitude[20], 1.0 / 20);
    CAPTURE(per_step);
    CHECK(per_step >= rho * (1 - 1e-3));
    CHECK(per_step <= rho * 1.036);
  }
}

TEST_CASE("gen-alpha: adaptive steps, the error follows rtol at order 2", "[integrate][integrators]") {
  // The local error estimate c h^3 x''' is kept <= 1 in the weighted RMS norm, so h ~ tol^(1/3) and the global
  // error ~ h^2 ~ tol^(2/3): slope 2/3 in theory, [0.5, 0.85] allowed. Bound as above: steps * 2 (1 + w) tol.
  const double w = 2 * kPi, t_end = 5;
  const std::vector<double> tols = {1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
  std::vector<double> errors;
  for (double tol : tols) {
    const OscillatorRun run = run_oscillator(with_method("gen-alpha", tol), w, t_end, 100);
    REQUIRE(run.result.status == IntegrationStatus::Completed);
    const double bound = static_cast<double>(run.result.stats.steps) * 2 * tol * (1 + w);
    CAPTURE(tol, run.result.stats.steps, run.result.stats.rejected, run.result.stats.rhs_evals, run.max_error, bound);
    CHECK(run.max_error < bound);
    errors.push_back(run.max_error);
  }
  const double slope = log_log_slope(tols, errors);
  CAPTURE(errors[0], errors[1], errors[2], errors[3], errors[4], slope);
  CHECK(slope > 0.5);
  CHECK(slope < 0.85);

  SECTION("on the stiff linear system it steps over the fast mode") {
    long calls = 0;
    const StiffRun run = run_stiff(with_method("gen-alpha", 1e-6), true, &calls, 1);
    REQUIRE(run.result.status == IntegrationStatus::Completed);
    CAPTURE(run.result.stats.steps, run.max_error);
    CHECK(run.result.stats.steps < 5000);
    CHECK(calls > 0);
    CHECK(run.max_error < run.result.stats.steps * std::sqrt(2.0) * 2 * 1e-6);
  }
}
