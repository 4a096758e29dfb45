// Time integration of x' = F(t, x) behind one small interface: Boost.Odeint explicit Runge-Kutta methods
// and SUNDIALS CVODE (BDF / Adams, dense Newton). This layer knows nothing about multibody dynamics.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace kanegen {

struct OdeSystem {
  int size = 0;
  // x' = F(t, x). Must not allocate. Returns false if the state is invalid (non-finite, singular mass matrix, ...);
  // the run then fails at once (for every method, also inside a trial step) with a diagnosis that includes
  // last_failure(). A non-finite xdot is a failure too ("non-finite right-hand side xdot[i] = nan at t = ...").
  std::function<bool(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot)> rhs;
  // Optional, used by the CVODE methods: dense Jacobian dF/dx, size x size (else CVODE's finite differences).
  std::function<bool(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> J)> jacobian;
  // Optional: a short reason for the last `false` from rhs/jacobian, quoted in the diagnosis.
  std::function<std::string()> last_failure;
  // Optional: k > 0 if the first k states are coordinates whose rates are the next k states, entry by entry
  // (x'_i = x_{k+i}, i < k). The implicit methods' linear solver then eliminates those rows of the Newton
  // matrix instead of factoring it whole; it checks the structure on every matrix and falls back to the whole
  // LU where it does not hold, so a wrong k costs time, never accuracy.
  int second_order = 0;
};

struct IntegratorOptions {
  // One of integrator_names(): "dopri5", "cash-karp54", "rkf78", "rk4", "rk4-dense", "adams-bashforth3", "cvode-bdf",
  // "cvode-adams", "arkode-esdirk3", "arkode-esdirk4", "arkode-esdirk5", "gen-alpha", "gen-alpha-fixed".
  std::string method = "dopri5";
  double rtol = 1e-8, atol = 1e-10;  // both > 0; the error weight of x[i] is atol + rtol * |x[i]|
  double initial_step = 0;  // 0 = automatic (Hairer's starting-step heuristic for the explicit methods)
  double max_step = 0;      // 0 = unlimited
  // A step-size collapse below this is a failure; when 0, the limit is 1e-14 * max(|t|, |t_end - t0|).
  double min_step = 0;
  double fixed_step = 1e-3;  // rk4, rk4-dense, adams-bashforth3 and gen-alpha-fixed only
  // gen-alpha only: the spectral radius of the step map for h omega -> infinity, in [0, 1]. 1 is the trapezoidal
  // rule (no numerical damping); smaller values damp modes the step does not resolve by this factor per step,
  // while modes with h omega << 1 lose amplitude only at O((h omega)^3) per step (the method is second order).
  // The default 0.8 damps an unresolved mode by 20 % per step.
  double rho_inf = 0.8;
  // CVODE only; 0 = the method's own (BDF 5, Adams 12). BDF of order 3 to 5 is unstable near the
  // imaginary axis, so stiff undamped oscillation (axial modes) forces tiny steps on it; BDF 1-2
  // are A-stable and damp it instead.
  int max_order = 0;
  long max_steps = 10'000'000;
  // The implicit methods (CVODE, ARKODE, generalized-alpha): "exact" uses OdeSystem::jacobian where
  // the system has one (else the method's difference quotients), "difference" always the method's
  // difference-quotient Jacobian.
  std::string jacobian = "exact";
  // Whether OdeSystem::jacobian is to be used (set, and not switched off by `jacobian`).
  bool use_system_jacobian(const OdeSystem& sys) const { return sys.jacobian && jacobian == "exact"; }
};

struct IntegrationStats {
  long steps = 0;      // accepted steps
  long rejected = 0;   // error-test failures (CVODE: plus nonlinear-solver convergence failures)
  long rhs_evals = 0;  // evaluations of sys.rhs (CVODE: including those for finite-difference Jacobians)
  long jac_evals = 0;  // Jacobian evaluations (user or finite-difference)
  double wall_seconds = 0;
};

enum class IntegrationStatus { Completed, StoppedByObserver, Failed };

struct IntegrationResult {
  IntegrationStatus status = IntegrationStatus::Failed;
  double t_reached = 0;  // last time at which the state is known good (last accepted step or output time)
  IntegrationStats stats;
  std::string diagnosis;  // empty on success; otherwise what failed, when, and why
};

// Called at t0 and at every output time, with exactly the requested times. Returning false stops the run.
using Observer = std::function<bool(double t, const Eigen::Ref<const Eigen::VectorXd>& x)>;

// Integrates forward from (t0, x0) to output_times.back(), calling observe(t0, x0) and then observe(t_k, x(t_k))
// for every output time (an output time equal to t0 is not repeated). Output times must be non-decreasing and
// >= t0, x0.size() == sys.size, and sys.rhs must be set (else std::invalid_argument). Never lets a non-finite
// state pass: that is a Failed result with time and cause.
//
// Output: dopri5 and the CVODE methods interpolate with their dense output (so output times do not limit the
// step size); cash-karp54 and rkf78 have no dense output and shorten the step to land on each output time;
// rk4 keeps the grid t0 + k*fixed_step and splits the step in which an output time falls (rk4-dense: interpolates;
// adams-bashforth3 keeps the grid and interpolates with its Adams polynomial).
IntegrationResult integrate(const OdeSystem& sys, Eigen::VectorXd x0, double t0, const std::vector<double>& output_times,
                            const IntegratorOptions& opt, const Observer& observe);

// The method names accepted by IntegratorOptions::method, for --help and the work-precision study.
std::vector<std::string> integrator_names();

// One line per method: "name: description", for --help.
std::string integrator_descriptions();

const char* to_string(IntegrationStatus status);

}  // namespace kanegen
