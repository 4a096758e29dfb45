// The Boost.Odeint back end: dopri5 (dense output), cash-karp54 and rkf78 (adaptive, landing on output times),
// rk4 and rk4-dense (fixed step). The step loops are ours, on top of Odeint's try_step/do_step, so that accepted and rejected
// steps are counted truthfully and a collapsing step size is caught with the time at which it happens.
#include "integrator_detail.hpp"

#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_cash_karp54.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace kanegen::integrate_detail {
namespace {

namespace odeint = boost::numeric::odeint;
// std::vector state: Odeint's range algebra works on it directly, and Eigen::Map views it without copies.
using State = std::vector<double>;

// Thrown out of Odeint's step from inside the right-hand side; only on the failure path.
struct StepFailure {
  std::string diagnosis;
};

class RhsEvaluator {
 public:
  RhsEvaluator(const OdeSystem& sys, IntegrationStats& stats) : sys_(sys), n_(sys.size), stats_(stats) {}

  void eval(const double* x, double* xdot, double t) {
    ++stats_.rhs_evals;
    int bad = first_non_finite(x, n_);
    if (bad >= 0) throw StepFailure{non_finite_text("state", "x", x, bad, t)};
    const Eigen::Map<const Eigen::VectorXd> x_map(x, n_);
    Eigen::Map<Eigen::VectorXd> xdot_map(xdot, n_);
    if (!sys_.rhs(t, x_map, xdot_map)) throw StepFailure{rhs_failed_text(sys_, t)};
    bad = first_non_finite(xdot, n_);
    if (bad >= 0) throw StepFailure{non_finite_text("right-hand side", "xdot", xdot, bad, t)};
  }

 private:
  const OdeSystem& sys_;
  int n_;
  IntegrationStats& stats_;
};

// Odeint copies the system functor into every call, so it is a single pointer.
struct SystemRef {
  RhsEvaluator* evaluator;
  void operator()(const State& x, State& dxdt, double t) const { evaluator->eval(x.data(), dxdt.data(), t); }
};

// Weighted RMS norm with the weights of the error test, atol + rtol |x_i|.
double weighted_rms(const State& v, const State& x, const IntegratorOptions& opt, double scale = 1) {
  if (v.empty()) return 0;
  double sum = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double w = opt.atol + opt.rtol * std::abs(x[i]);
    const double r = scale * v[i] / w;
    sum += r * r;
  }
  return std::sqrt(sum / static_cast<double>(v.size()));
}

// Starting step of Hairer, Norsett & Wanner, Solving ODEs I, sec. II.4 (the DOPRI5 code's HINIT): one explicit Euler
// trial step estimates the second derivative, and h is chosen so that the local error of order `order` is ~0.01.
double automatic_initial_step(SystemRef system, const State& x, const State& f0, double t, const Run& run, int order) {
  const IntegratorOptions& opt = run.opt;
  const double span = run.t_end - run.t0;
  const double d0 = weighted_rms(x, x, opt);
  const double d1 = weighted_rms(f0, x, opt);
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  h0 = std::min(h0, span);
  if (opt.max_step > 0) h0 = std::min(h0, opt.max_step);
  State x1(x.size()), f1(x.size()), df(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) x1[i] = x[i] + h0 * f0[i];
  system(x1, f1, t + h0);
  for (std::size_t i = 0; i < x.size(); ++i) df[i] = f1[i] - f0[i];
  const double d2 = weighted_rms(df, x, opt, 1 / h0);
  const double d_max = std::max(d1, d2);
  const double h1 = d_max <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / d_max, 1.0 / order);
  double h = std::min({100 * h0, h1, span});
  if (opt.max_step > 0) h = std::min(h, opt.max_step);
  return h;
}

std::string collapse_text(double dt, double t, const State& x) {
  return "step size collapsed to " + fmt(dt) + " s at t = " + fmt(t) + " s (" +
         largest_component(x.data(), static_cast<int>(x.size())) +
         "): the solution may blow up here, or the system is stiff or discontinuous";
}

std::string max_steps_text(long max_steps, double t) {
  return "maximum number of steps (" + std::to_string(max_steps) + ") reached at t = " + fmt(t) + " s";
}

// Adaptive loop for a controlled Odeint stepper. kDenseFsal: the FSAL dopri5 whose calc_state interpolates within
// the last accepted step, so steps run freely to t_end; otherwise each step is shortened to land on the next output.
template <bool kDenseFsal, class Controlled>
void run_adaptive(Run& run, const Eigen::VectorXd& x0, Controlled& stepper, int order) {
  const int n = run.sys.size;
  IntegrationStats& stats = run.result.stats;
  RhsEvaluator evaluator(run.sys, stats);
  const SystemRef system{&evaluator};
  State x(x0.data(), x0.data() + n), dxdt(n), x_new(n), dxdt_new(n), x_out(n);
  const std::vector<double>& outputs = run.output_times;
  const double span = run.t_end - run.t0;
  double t = run.t0;
  try {
    system(x, dxdt, t);
    double dt = run.opt.initial_step > 0 ? run.opt.initial_step : automatic_initial_step(system, x, dxdt, t, run, order);
    std::size_t k = run.first_output;
    while (k < outputs.size()) {
      if (stats.steps >= run.opt.max_steps) return run.fail(t, max_steps_text(run.opt.max_steps, t));
      const double target = kDenseFsal ? run.t_end : outputs[k];
      double h = dt;
      if (run.opt.max_step > 0) h = std::min(h, run.opt.max_step);
      const bool lands = t + h >= target;
      if (lands) h = target - t;

      double t_try = t, h_try = h;
      odeint::controlled_step_result step_result;
      if constexpr (kDenseFsal)
        step_result = stepper.try_step(system, x, dxdt, t_try, x_new, dxdt_new, h_try);
      else
        step_result = stepper.try_step(system, x, dxdt, t_try, x_new, h_try);
      if (step_result == odeint::fail) {
        ++stats.rejected;
        dt = h_try;
        if (!(dt >= collapse_limit(run.opt, t, span)) || t + dt == t) return run.fail(t, collapse_text(dt, t, x));
        continue;
      }

      const double t_new = lands ? target : t + h;
      ++stats.steps;
      const int bad = first_non_finite(x_new.data(), n);
      if (bad >= 0) return run.fail(t, non_finite_text("state", "x", x_new.data(), bad, t_new));
      for (; k < outputs.size() && outputs[k] <= t_new; ++k) {
        const double* x_k = x_new.data();
        if constexpr (kDenseFsal) {
          if (outputs[k] < t_new) {
            stepper.stepper().calc_state(outputs[k], x_out, x, dxdt, t, x_new, dxdt_new, t_new);
            x_k = x_out.data();
          }
        }
        if (!run.emit(outputs[k], x_k, n)) return;
      }
      // After the outputs: a step that landed on one was evaluated there for its row, which a right-hand side
      // that remembers its last evaluation (MultibodySystem) returns as this next step's first stage.
      if constexpr (!kDenseFsal) system(x_new, dxdt_new, t_new);
      x.swap(x_new);
      dxdt.swap(dxdt_new);
      t = t_new;
      // A step shortened to land on a target says nothing against the longer step proposed before it.
      dt = lands ? std::max(h_try, dt) : h_try;
    }
    run.result.status = IntegrationStatus::Completed;
    run.result.t_reached = t;
  } catch (const StepFailure& failure) {
    run.fail(t, failure.diagnosis);
  }
}

// Fixed-step RK4 on the grid t0 + m h. An output time inside a grid interval splits that step so the state is
// computed exactly there (not interpolated); the grid continues unchanged afterwards.
void run_rk4(Run& run, const Eigen::VectorXd& x0) {
  const int n = run.sys.size;
  IntegrationStats& stats = run.result.stats;
  RhsEvaluator evaluator(run.sys, stats);
  const SystemRef system{&evaluator};
  odeint::runge_kutta4<State> stepper;
  State x(x0.data(), x0.data() + n), x_new(n);
  const std::vector<double>& outputs = run.output_times;
  const double h = run.opt.fixed_step;
  // An output time this close to a grid point is taken as that grid point (no sliver step of ~1e-16 h).
  const double snap = 1e-9 * h;
  double t = run.t0;
  long m = 0;  // index of the last grid point passed
  try {
    std::size_t k = run.first_output;
    while (k < outputs.size()) {
      if (stats.steps >= run.opt.max_steps) return run.fail(t, max_steps_text(run.opt.max_steps, t));
      const double t_grid = run.t0 + static_cast<double>(m + 1) * h;
      const double t_k = outputs[k];
      const bool reaches_grid = t_k >= t_grid - snap;
      const double t_new = t_k <= t_grid + snap ? t_k : t_grid;
      stepper.do_step(system, x, t, x_new, t_new - t);
      ++stats.steps;
      const int bad = first_non_finite(x_new.data(), n);
      if (bad >= 0) return run.fail(t, non_finite_text("state", "x", x_new.data(), bad, t_new));
      if (reaches_grid) ++m;
      for (; k < outputs.size() && outputs[k] <= t_new; ++k)
        if (!run.emit(outputs[k], x_new.data(), n)) return;
      x.swap(x_new);
      t = t_new;
    }
    run.result.status = IntegrationStatus::Completed;
    run.result.t_reached = t;
  } catch (const StepFailure& failure) {
    run.fail(t, failure.diagnosis);
  }
}

// Odeint's RK4 calls the system for its stages 2 to 4 in order; this one keeps their derivatives for the
// dense output.
struct StageRecorder {
  RhsEvaluator* evaluator;
  State* stages;  // k2, k3, k4
  int* next;
  void operator()(const State& x, State& dxdt, double t) const {
    evaluator->eval(x.data(), dxdt.data(), t);
    stages[(*next)++] = dxdt;
  }
};

// RK4's continuous extension (Hairer, Norsett & Wanner, Solving ODEs I, sec. II.6): x(t0 + s h) =
// x0 + h (b1(s) k1 + b2(s) (k2 + k3) + b4(s) k4), from the step's own stages, so an output row needs no
// evaluation at the step's end before it. Of order 3 (an error of O(h^4), as a cubic Hermite interpolant's),
// it keeps the outputs at the order of an RK4 step's local error; at s = 1 it is the step.
void rk4_continuous(double s, double h, const State& x0, const State& k1, const State* k234, State& out) {
  const double s2 = s * s, s3 = s2 * s;
  const double b1 = h * (s - 1.5 * s2 + 2.0 / 3.0 * s3), b23 = h * (s2 - 2.0 / 3.0 * s3),
               b4 = h * (2.0 / 3.0 * s3 - 0.5 * s2);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = x0[i] + b1 * k1[i] + b23 * (k234[0][i] + k234[1][i]) + b4 * k234[2][i];
}

// The end of the outputs [k, returned) that a step ending at t_new reaches (an output within snap of t_new
// included); t_new is moved onto the last of them when it is that close, so the step ends exactly there.
std::size_t outputs_in_step(const std::vector<double>& outputs, std::size_t k, double& t_new, double snap) {
  std::size_t k_end = k;
  while (k_end < outputs.size() && outputs[k_end] <= t_new + snap) ++k_end;
  if (k_end > k && outputs[k_end - 1] >= t_new - snap) t_new = outputs[k_end - 1];
  return k_end;
}

// Odeint's RK4 with its stages 2 to 4 kept for the continuous extension: rk4-dense's steps and adams-bashforth3's
// starting steps. The stage recorder points into it, so it stays where it was made.
class Rk4WithStages {
 public:
  Rk4WithStages(RhsEvaluator& evaluator, int n)
      : stages_{State(n), State(n), State(n)}, system_{&evaluator, stages_, &next_stage_} {}
  Rk4WithStages(const Rk4WithStages&) = delete;
  Rk4WithStages& operator=(const Rk4WithStages&) = delete;

  // One step of dt from (t, x) with x' = f0 there.
  void step(const State& x, const State& f0, double t, State& x_new, double dt) {
    next_stage_ = 0;
    stepper_.do_step(system_, x, f0, t, x_new, dt);
  }
  // The last step's continuous extension at t + s dt.
  void interpolate(double s, double dt, const State& x, const State& f0, State& out) const {
    rk4_continuous(s, dt, x, f0, stages_, out);
  }

 private:
  State stages_[3];  // k2, k3, k4
  int next_stage_ = 0;
  StageRecorder system_;
  odeint::runge_kutta4<State> stepper_;
};

// rk4-dense: RK4 on the grid t0 + m h with no split steps (only the last is shortened to end at t_end); outputs
// inside a step are interpolated with the step's stages, and a step whose end is an output time ends exactly
// there. Every output is observed before the next step's first stage is evaluated, so a right-hand side that
// remembers its last evaluation (MultibodySystem) serves an output row at a step's end and that stage with one.
// With outputs denser than the step, a third to a quarter of rk4's steps.
void run_rk4_dense(Run& run, const Eigen::VectorXd& x0) {
  const int n = run.sys.size;
  IntegrationStats& stats = run.result.stats;
  RhsEvaluator evaluator(run.sys, stats);
  Rk4WithStages rk4(evaluator, n);
  State x(x0.data(), x0.data() + n), dxdt(n), x_new(n), x_out(n);
  const std::vector<double>& outputs = run.output_times;
  const double h = run.opt.fixed_step;
  const double snap = 1e-9 * h;  // an output this close to a step's end is that end (as in rk4)
  double t = run.t0;
  long m = 0;
  try {
    std::size_t k = run.first_output;
    while (k < outputs.size()) {
      if (stats.steps >= run.opt.max_steps) return run.fail(t, max_steps_text(run.opt.max_steps, t));
      evaluator.eval(x.data(), dxdt.data(), t);
      double t_new = run.t0 + static_cast<double>(++m) * h;
      if (t_new > run.t_end - snap) t_new = run.t_end;
      const std::size_t k_end = outputs_in_step(outputs, k, t_new, snap);
      rk4.step(x, dxdt, t, x_new, t_new - t);
      ++stats.steps;
      const int bad = first_non_finite(x_new.data(), n);
      if (bad >= 0) return run.fail(t, non_finite_text("state", "x", x_new.data(), bad, t_new));
      for (; k < k_end; ++k) {
        const double* x_k = x_new.data();
        if (outputs[k] < t_new) {
          rk4.interpolate((outputs[k] - t) / (t_new - t), t_new - t, x, dxdt, x_out);
          x_k = x_out.data();
        }
        if (!run.emit(outputs[k], x_k, n)) return;
      }
      x.swap(x_new);
      t = t_new;
    }
    run.result.status = IntegrationStatus::Completed;
    run.result.t_reached = t;
  } catch (const StepFailure& failure) {
    run.fail(t, failure.diagnosis);
  }
}

// The three-step Adams-Bashforth polynomial from t_n on, in s = (t - t_n) / h: x(t_n + s h) = x_n + h (a0(s) f_n +
// a1(s) f_{n-1} + a2(s) f_{n-2}), the integral of the quadratic through the last three derivatives. At s = 1 it
// is the step (23/12, -16/12, 5/12); between, the outputs keep the step's order, from derivatives already known.
void adams_bashforth3_polynomial(double s, double h, const State& x0, const State& f0, const State& f1,
                                 const State& f2, State& out) {
  const double s2 = s * s, s3 = s2 * s;
  const double a0 = h * (s3 / 6 + 0.75 * s2 + s), a1 = -h * (s3 / 3 + s2), a2 = h * (s3 / 6 + 0.25 * s2);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = x0[i] + a0 * f0[i] + a1 * f1[i] + a2 * f2[i];
}

// adams-bashforth3: the explicit three-step Adams method on the grid t0 + m h, one new evaluation a step, started
// by two RK4 steps. Its stability interval on the imaginary axis is |h omega| <= 0.7237, against RK4's 2.83 for
// four evaluations (three where a step's first stage is an output row's): per evaluation no further than RK4. What
// it gains is that where the step is the output interval, each step's one evaluation is also its start's output
// row (the row, observed first, is remembered by MultibodySystem and served as the step's derivative), so a run
// costs little more than its rows. Outputs inside a step, and a last step short of the grid, come from the Adams
// polynomial: no evaluation past t_end.
void run_adams_bashforth3(Run& run, const Eigen::VectorXd& x0) {
  const int n = run.sys.size;
  IntegrationStats& stats = run.result.stats;
  RhsEvaluator evaluator(run.sys, stats);
  Rk4WithStages starter(evaluator, n);
  State f[3] = {State(n), State(n), State(n)};  // f_n, f_{n-1}, f_{n-2} at f[newest], f[newest - 1], f[newest - 2] (mod 3)
  int newest = 0;
  State x(x0.data(), x0.data() + n), x_new(n), x_out(n);
  const std::vector<double>& outputs = run.output_times;
  const double h = run.opt.fixed_step;
  // An output within 1e-9 h of a grid point is given the grid point's state (the step stays h, as a multistep
  // method needs), and the next step starts at the output's time, where its row was evaluated.
  const double snap = 1e-9 * h;
  double t = run.t0;
  long m = 0;
  try {
    std::size_t k = run.first_output;
    while (k < outputs.size()) {
      if (stats.steps >= run.opt.max_steps) return run.fail(t, max_steps_text(run.opt.max_steps, t));
      const State& f0 = f[newest];
      const State& f1 = f[(newest + 2) % 3];
      const State& f2 = f[(newest + 1) % 3];
      evaluator.eval(x.data(), f[newest].data(), t);
      double t_new = run.t0 + static_cast<double>(++m) * h;
      const bool last = t_new > run.t_end - snap;  // its outputs come from the polynomial or a short RK4 step
      const bool starting = m <= 2;
      if (starting && last) t_new = run.t_end;  // the starting steps end as rk4-dense's do
      const std::size_t k_end = outputs_in_step(outputs, k, t_new, snap);
      const double h_step = starting ? t_new - t : h;  // the Adams steps stay h
      // The last Adams step is not taken: its outputs, t_end among them, come from the polynomial.
      const bool step_taken = starting || !last;
      if (starting)
        starter.step(x, f0, t, x_new, h_step);
      else if (step_taken)
        adams_bashforth3_polynomial(1.0, h, x, f0, f1, f2, x_new);
      ++stats.steps;
      if (step_taken) {
        const int bad = first_non_finite(x_new.data(), n);
        if (bad >= 0) return run.fail(t, non_finite_text("state", "x", x_new.data(), bad, t + h_step));
      }
      for (; k < k_end; ++k) {
        const double* x_k = x_new.data();
        if (outputs[k] < t_new - snap || !step_taken) {
          const double s = (outputs[k] - t) / h_step;
          if (starting)
            starter.interpolate(s, h_step, x, f0, x_out);
          else
            adams_bashforth3_polynomial(s, h, x, f0, f1, f2, x_out);
          const int bad = first_non_finite(x_out.data(), n);
          if (bad >= 0) return run.fail(t, non_finite_text("state", "x", x_out.data(), bad, outputs[k]));
          x_k = x_out.data();
        }
        if (!run.emit(outputs[k], x_k, n)) return;
      }
      if (last) break;
      x.swap(x_new);
      t = t_new;
      newest = (newest + 1) % 3;
    }
    run.result.status = IntegrationStatus::Completed;
    run.result.t_reached = run.t_end;
  } catch (const StepFailure& failure) {
    run.fail(t, failure.diagnosis);
  }
}

template <class Stepper>
odeint::controlled_runge_kutta<Stepper> make_controlled_stepper(const IntegratorOptions& opt) {
  using Checker =
      odeint::default_error_checker<double, typename Stepper::algebra_type, typename Stepper::operations_type>;
  return odeint::controlled_runge_kutta<Stepper>(Checker(opt.atol, opt.rtol));
}

}  // namespace

void integrate_odeint(Run& run, const Eigen::VectorXd& x) {
  const std::string& method = run.opt.method;
  if (method == "dopri5") {
    using Stepper = odeint::runge_kutta_dopri5<State>;
    auto stepper = make_controlled_stepper<Stepper>(run.opt);
    run_adaptive<true>(run, x, stepper, Stepper::stepper_order_value);
  } else if (method == "cash-karp54") {
    using Stepper = odeint::runge_kutta_cash_karp54<State>;
    auto stepper = make_controlled_stepper<Stepper>(run.opt);
    run_adaptive<false>(run, x, stepper, Stepper::stepper_order_value);
  } else if (method == "rkf78") {
    using Stepper = odeint::runge_kutta_fehlberg78<State>;
    auto stepper = make_controlled_stepper<Stepper>(run.opt);
    run_adaptive<false>(run, x, stepper, Stepper::stepper_order_value);
  } else if (method == "rk4-dense") {
    run_rk4_dense(run, x);
  } else if (method == "adams-bashforth3") {
    run_adams_bashforth3(run, x);
  } else {
    run_rk4(run, x);
  }
}

}  // namespace kanegen::integrate_detail
