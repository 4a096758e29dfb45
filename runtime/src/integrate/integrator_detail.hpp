// Pieces shared by the Odeint and CVODE back ends of integrate(); private to runtime/src/integrate/.
#pragma once

#include "kanegen/integrate/integrator.hpp"

#include <string>
#include <utility>
#include <vector>

namespace kanegen::integrate_detail {

// Everything a back end needs besides the system: validated inputs and where the results go.
struct Run {
  const OdeSystem& sys;
  const IntegratorOptions& opt;
  const std::vector<double>& output_times;
  const Observer& observe;
  double t0 = 0;
  double t_end = 0;
  std::size_t first_output = 0;  // index of the first output time > t0 (earlier ones equal t0 and were observed)
  IntegrationResult& result;

  // Passes (t, x) to the observer (if any); false means it asked to stop, which is recorded in result.
  bool emit(double t, const double* x, int n) {
    if (!observe || observe(t, Eigen::Map<const Eigen::VectorXd>(x, n))) return true;
    result.status = IntegrationStatus::StoppedByObserver;
    result.t_reached = t;
    return false;
  }
  void fail(double t, std::string diagnosis) {
    result.status = IntegrationStatus::Failed;
    result.t_reached = t;
    result.diagnosis = std::move(diagnosis);
  }
};

// integrate() has validated the input and observed t0; a back end integrates and fills run.result
// (status, t_reached, diagnosis, stats except wall_seconds).
void integrate_odeint(Run& run, const Eigen::VectorXd& x0);
void integrate_cvode(Run& run, const Eigen::VectorXd& x0, bool bdf);
void integrate_arkode(Run& run, const Eigen::VectorXd& x0, int order);  // ESDIRK of order 3, 4 or 5
void integrate_generalized_alpha(Run& run, const Eigen::VectorXd& x0, bool adaptive);

// "%.10g": enough digits to tell neighbouring times apart in a diagnosis.
std::string fmt(double v);
// Index of the first non-finite entry of x[0..n), or -1.
int first_non_finite(const double* x, int n);
// "x[3] = 1.2e+14" for the entry of largest magnitude; helps to tell blow-up from stiffness.
std::string largest_component(const double* x, int n);
// The step size below which a step is a collapse (see IntegratorOptions::min_step).
double collapse_limit(const IntegratorOptions& opt, double t, double span);
// "right-hand side failed at t = ... s" plus ": <last_failure()>" when available.
std::string rhs_failed_text(const OdeSystem& sys, double t, const char* what = "right-hand side");
// "non-finite <what> <name>[i] = nan at t = ... s".
std::string non_finite_text(const char* what, const char* name, const double* v, int i, double t);

}  // namespace kanegen::integrate_detail
