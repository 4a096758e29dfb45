// integrate(): input validation, the observation at t0, dispatch to the Odeint or CVODE back end, wall time.
#include "kanegen/integrate/integrator.hpp"

#include "integrator_detail.hpp"
#include "kanegen/numeric/finite.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace kanegen {

namespace integrate_detail {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

int first_non_finite(const double* x, int n) {
  // Every state and derivative a callback is handed comes here: test them all without a branch per
  // entry (114 -> 81 instructions a call for the manipulator's 15, callgrind), and look for the first
  // bad one only when there is one.
  if (detail::all_finite(x, n)) return -1;
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(x[i])) return i;
  return -1;
}

std::string largest_component(const double* x, int n) {
  if (n <= 0) return "empty state";
  int i_max = 0;
  for (int i = 1; i < n; ++i)
    if (!(std::abs(x[i]) <= std::abs(x[i_max]))) i_max = i;  // a NaN wins: it is the interesting entry
  return "x[" + std::to_string(i_max) + "] = " + fmt(x[i_max]);
}

double collapse_limit(const IntegratorOptions& opt, double t, double span) {
  if (opt.min_step > 0) return opt.min_step;
  // 1e-14 relative to the time scale: about 50 ulps of t, where steps stop making meaningful progress.
  return 1e-14 * std::max(std::abs(t), std::abs(span));
}

std::string rhs_failed_text(const OdeSystem& sys, double t, const char* what) {
  std::string text = std::string(what) + " failed at t = " + fmt(t) + " s";
  if (sys.last_failure) {
    const std::string reason = sys.last_failure();
    if (!reason.empty()) text += ": " + reason;
  }
  return text;
}

std::string non_finite_text(const char* what, const char* name, const double* v, int i, double t) {
  return std::string("non-finite ") + what + " " + name + "[" + std::to_string(i) + "] = " + fmt(v[i]) +
         " at t = " + fmt(t) + " s";
}

}  // namespace integrate_detail

std::vector<std::string> integrator_names() {
  return {"dopri5", "cash-karp54", "rkf78", "rk4", "rk4-dense", "adams-bashforth3", "cvode-bdf", "cvode-adams", "arkode-esdirk3", "arkode-esdirk4",
          "arkode-esdirk5", "gen-alpha", "gen-alpha-fixed"};
}

std::string integrator_descriptions() {
  return "dopri5: Dormand-Prince 5(4), adaptive, dense output (Boost.Odeint)\n"
         "cash-karp54: Cash-Karp 5(4), adaptive, steps land on output times (Boost.Odeint)\n"
         "rkf78: Runge-Kutta-Fehlberg 7(8), adaptive, steps land on output times (Boost.Odeint)\n"
         "rk4: classical Runge-Kutta 4, fixed step (fixed_step), steps split at output times (Boost.Odeint)\n"
         "rk4-dense: classical Runge-Kutta 4, fixed step, outputs by its continuous extension of order 3 (no split steps)\n"
         "adams-bashforth3: explicit 3-step Adams, fixed step, one evaluation a step (the output row's, where the step is\n"
         "  the output interval); outputs by its polynomial; stable for |h omega| <= 0.72 (undamped modes)\n"
         "cvode-bdf: SUNDIALS CVODE, BDF orders 1-5, Newton with dense direct solver, for stiff systems\n"
         "cvode-adams: SUNDIALS CVODE, Adams-Moulton orders 1-12, Newton with dense direct solver\n"
         "arkode-esdirk3: SUNDIALS ARKODE, L-stable ESDIRK 3(2), 5 stages (ESDIRK325L2SA), Newton, dense solver\n"
         "arkode-esdirk4: SUNDIALS ARKODE, L-stable ESDIRK 4(3), 6 stages (ARK436L2SA), Newton, dense solver\n"
         "arkode-esdirk5: SUNDIALS ARKODE, L-stable ESDIRK 5(4), 7 stages (ESDIRK547L2SA), Newton, dense solver\n"
         "gen-alpha: generalized-alpha (first-order form), order 2, numerical damping rho_inf, adaptive step\n"
         "gen-alpha-fixed: generalized-alpha with the fixed step fixed_step, no error control\n";
}

const char* to_string(IntegrationStatus status) {
  switch (status) {
    case IntegrationStatus::Completed: return "completed";
    case IntegrationStatus::StoppedByObserver: return "stopped by observer";
    case IntegrationStatus::Failed: return "failed";
  }
  return "unknown";
}

IntegrationResult integrate(const OdeSystem& sys, Eigen::VectorXd x0, double t0, const std::vector<double>& output_times,
                            const IntegratorOptions& opt, const Observer& observe) {
  using namespace integrate_detail;
  const auto names = integrator_names();
  if (std::find(names.begin(), names.end(), opt.method) == names.end()) {
    std::string list;
    for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
    throw std::invalid_argument("unknown integration method '" + opt.method + "' (expected one of: " + list + ")");
  }
  if (!sys.rhs) throw std::invalid_argument("integrate: OdeSystem::rhs is not set");
  if (sys.size < 0 || x0.size() != sys.size)
    throw std::invalid_argument("integrate: initial state has " + std::to_string(x0.size()) +
                                " entries, the system has " + std::to_string(sys.size));
  if (!std::isfinite(t0)) throw std::invalid_argument("integrate: non-finite initial time");
  for (std::size_t k = 0; k < output_times.size(); ++k) {
    const double tk = output_times[k];
    if (!std::isfinite(tk) || tk < t0 || (k > 0 && tk < output_times[k - 1]))
      throw std::invalid_argument("integrate: output time #" + std::to_string(k) + " = " + fmt(tk) +
                                  " is not finite, before t0 = " + fmt(t0) + " or before the previous one");
  }
  if (opt.jacobian != "exact" && opt.jacobian != "difference")
    throw std::invalid_argument("integrate: unknown jacobian option '" + opt.jacobian +
                                "' (expected exact or difference)");
  if (!(opt.rtol > 0) || !(opt.atol > 0) || opt.initial_step < 0 || opt.max_step < 0 || opt.min_step < 0 ||
      opt.max_steps <= 0 || !(opt.rho_inf >= 0 && opt.rho_inf <= 1) ||
      ((opt.method == "rk4" || opt.method == "rk4-dense" || opt.method == "adams-bashforth3" ||
        opt.method == "gen-alpha-fixed") && !(opt.fixed_step > 0)))
    throw std::invalid_argument(
        "integrate: invalid options (need rtol > 0, atol > 0, step sizes >= 0, max_steps > 0, fixed_step > 0, "
        "0 <= rho_inf <= 1)");

  const auto wall_start = std::chrono::steady_clock::now();
  IntegrationResult result;
  result.t_reached = t0;
  const auto finish = [&]() -> IntegrationResult {
    result.stats.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
  };

  const int bad = first_non_finite(x0.data(), static_cast<int>(x0.size()));
  if (bad >= 0) {
    result.status = IntegrationStatus::Failed;
    result.diagnosis = non_finite_text("initial state", "x", x0.data(), bad, t0);
    return finish();
  }
  if (observe && !observe(t0, x0)) {
    result.status = IntegrationStatus::StoppedByObserver;
    return finish();
  }
  std::size_t first_output = 0;
  while (first_output < output_times.size() && output_times[first_output] == t0) ++first_output;
  if (first_output == output_times.size()) {
    result.status = IntegrationStatus::Completed;
    return finish();
  }

  Run run{sys, opt, output_times, observe, t0, output_times.back(), first_output, result};
  if (opt.method == "cvode-bdf" || opt.method == "cvode-adams")
    integrate_cvode(run, x0, opt.method == "cvode-bdf");
  else if (opt.method.rfind("arkode-esdirk", 0) == 0)
    integrate_arkode(run, x0, opt.method.back() - '0');
  else if (opt.method == "gen-alpha" || opt.method == "gen-alpha-fixed")
    integrate_generalized_alpha(run, x0, opt.method == "gen-alpha");
  else
    integrate_odeint(run, x0);
  return finish();
}

}  // namespace kanegen
