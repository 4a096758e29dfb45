// Generalized-alpha for first-order systems x' = F(t, x) (Jansen, Whiting & Hulbert 2000, the first-order form of
// Chung & Hulbert 1993). The state here is first order, x = [q; y] with q' = g(q, y) nonlinear (Euler parameters),
// so the second-order form (q'' = acceleration) does not apply without rewriting the kinematics; the first-order
// form needs nothing but F and keeps the user's control of high-frequency damping:
//   x_{n+1}          = x_n + h ((1 - gamma) xd_n + gamma xd_{n+1})
//   xd_{n+alpha_m}   = (1 - alpha_m) xd_n + alpha_m xd_{n+1}
//   x_{n+alpha_f}    = (1 - alpha_f) x_n + alpha_f x_{n+1}
//   xd_{n+alpha_m}   = F(t_n + alpha_f h, x_{n+alpha_f})
// with alpha_f = 1 / (1 + rho), alpha_m = (3 - rho) / (2 (1 + rho)), gamma = 1/2 + alpha_m - alpha_f. For
// x' = lambda x both roots of the step map tend to -rho as h lambda -> infinity (rho = rho_inf, the spectral
// radius at infinity: rho = 1 is the trapezoidal rule, no damping; rho = 0 annihilates unresolved modes in one
// step), the method is A-stable and second order for every rho in [0, 1].
//
// xd_n is the method's own variable, not F(t_n, x_n): it approximates x'(t_n + delta h), delta = alpha_f - alpha_m
// (-0.056 at rho = 0.8). It starts as F(t0, x0) and is not shifted when h changes: a shift by delta dh x'' would
// extrapolate x'' also for modes the step does not resolve, where it is meaningless; tried, it made an unresolved
// undamped mode (w h = 1e4) grow 1.18 times per step instead of decaying by rho. The price is a local error
// delta dh (1 - gamma) h x'' at a change of h (dh), second order when h varies smoothly.
//
// Step size: adaptive by default. The principal root is exp(z) + c z^3 + O(z^4), c = (rho^2 - rho + 1) /
// (3 (1 + rho)^2) (1/12 for the trapezoidal rule), so the local error is c h^3 x'''; x''' comes from the second
// divided difference of xd over the last two steps. Steps are accepted when that estimate is <= 1 in the weighted RMS
// norm of the other methods (weights atol + rtol |x_i|). gen-alpha-fixed takes the step fixed_step instead (no error
// control), which is what the numerical-damping property is defined for.
//
// Newton: modified Newton on the increment of x_{n+1}, iteration matrix I - (alpha_f gamma h / alpha_m) J, J the user
// Jacobian or forward differences (n evaluations), kept across steps until Newton converges slowly or fails; the
// LU is redone whenever h changes (an n x n LU costs less than the n evaluations of a finite-difference Jacobian).
// Workspaces are allocated once; the step loop does not allocate.
#include "integrator_detail.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace kanegen::integrate_detail {
namespace {

struct Failure {
  std::string diagnosis;
};

class GeneralizedAlpha {
 public:
  GeneralizedAlpha(Run& run, bool adaptive)
      : run_(run), opt_(run.opt), n_(run.sys.size), adaptive_(adaptive), lu_(n_) {
    const double rho = opt_.rho_inf;
    af_ = 1 / (1 + rho);
    am_ = (3 - rho) / (2 * (1 + rho));
    gamma_ = 0.5 + am_ - af_;
    delta_ = af_ - am_;
    c3_ = (rho * rho - rho + 1) / (3 * (1 + rho) * (1 + rho));
    for (Eigen::VectorXd* v : {&x_, &xd_, &xd_start_, &x_new_, &xd_new_, &x_stage_, &f_, &f0_, &r_, &dx_, &w_, &s_,
                               &d2_})
      v->setZero(n_);
    J_.setZero(n_, n_);
    M_.setZero(n_, n_);
  }

  void run(const Eigen::VectorXd& x0) {
    IntegrationStats& stats = run_.result.stats;
    const std::vector<double>& outputs = run_.output_times;
    const double span = run_.t_end - run_.t0;
    double t = run_.t0;
    x_ = x0;
    std::size_t k = run_.first_output;
    try {
      // x''(t0) = dF/dt + J F by one directional difference along (1, F): it stands in for the previous divided
      // difference of xd in the first error estimate, and sets the first step. The increment moves x by about
      // sqrt(eps) of its scale (|x_i| + atol / rtol = 1 / (rtol w_i)).
      eval(t, x_, f0_);
      set_weights(x_);
      const double root_eps = std::sqrt(std::numeric_limits<double>::epsilon());
      const double f_norm = weighted_norm(f0_);
      const double eps = f_norm > 0 ? std::min(root_eps / (opt_.rtol * f_norm), root_eps * std::max(1.0, span))
                                    : root_eps * std::max(1.0, span);
      x_stage_ = x_ + eps * f0_;
      eval(t + eps, x_stage_, f_);
      s_ = (f_ - f0_) / eps;
      xd_ = f0_;
      update_jacobian(t);
      double h = first_step();
      double h_old = 0;  // the step xd_ belongs to (0: xd_ = F(t0, x0) exactly)
      while (k < outputs.size()) {
        if (stats.steps >= opt_.max_steps)
          return run_.fail(t, "maximum number of steps (" + std::to_string(opt_.max_steps) + ") reached at t = " +
                                  fmt(t) + " s");
        if (opt_.max_step > 0) h = std::min(h, opt_.max_step);
        const bool last = t + h >= run_.t_end - 1e-12 * span;
        if (last) h = run_.t_end - t;
        xd_start_ = xd_;
        const double limit = collapse_limit(opt_, t, span);
        if (h < limit && !last)
          return run_.fail(t, "step size collapsed to " + fmt(h) + " s at t = " + fmt(t) + " s (" +
                                  largest_component(x_.data(), n_) + "): " + collapse_reason_);
        if (!newton(t, h)) {
          ++stats.rejected;
          if (!adaptive_)
            return run_.fail(t, collapse_reason_ + " at t = " + fmt(t) + " s with the fixed step " +
                                    fmt(h) + " s (" + largest_component(x_.data(), n_) + "): reduce fixed_step");
          h *= 0.25;
          continue;
        }
        double factor = 1;
        if (adaptive_) {
          // xd_ ~ x'(t + delta h_old), xd_new_ ~ x'(t + h + delta h): their difference quotient over h is x''
          // times (h + delta (h - h_old)) / h plus x''' times about (h + h_old) / 2, the term wanted.
          d2_ = (xd_new_ - xd_start_) / h - (1 + delta_ * (h - h_old) / h) * s_;
          const double err = c3_ * h * h * h * 2 / (h + h_old) * weighted_norm(d2_);
          // Order 2: local error ~ h^3. Growth limited to 2 (the xd shift assumes smooth step sizes).
          factor = err > 0 ? std::clamp(0.9 * std::cbrt(1 / err), 0.2, 2.0) : 2.0;
          if (err > 1) {
            ++stats.rejected;
            collapse_reason_ = "local error test failed repeatedly: the solution may blow up here, or the system is "
                               "stiff or discontinuous";
            h *= std::min(factor, 0.7);
            continue;
          }
        }
        // Accepted: dense output by the cubic Hermite of (x, xd) at both ends (second order, like the method).
        ++stats.steps;
        const double t_new = last ? run_.t_end : t + h;
        for (; k < outputs.size() && outputs[k] <= t_new; ++k) {
          if (outputs[k] == t_new) {
            if (!run_.emit(outputs[k], x_new_.data(), n_)) return;
            continue;
          }
          const double th = (outputs[k] - t) / h;
          const double h00 = (1 + 2 * th) * (1 - th) * (1 - th), h10 = th * (1 - th) * (1 - th);
          const double h01 = th * th * (3 - 2 * th), h11 = th * th * (th - 1);
          x_stage_ = h00 * x_ + h10 * h * xd_start_ + h01 * x_new_ + h11 * h * xd_new_;
          if (!run_.emit(outputs[k], x_stage_.data(), n_)) return;
        }
        s_ = (xd_new_ - xd_start_) / (h + delta_ * (h - h_old));
        x_.swap(x_new_);
        xd_.swap(xd_new_);
        jacobian_fresh_ = false;
        run_.result.t_reached = t = t_new;
        h_old = h;
        if (adaptive_) h *= factor;
        else h = opt_.fixed_step;
      }
    } catch (const Failure& failure) {
      return run_.fail(t, failure.diagnosis);
    }
    run_.result.status = IntegrationStatus::Completed;
    run_.result.t_reached = t;
  }

 private:
  void eval(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) {
    ++run_.result.stats.rhs_evals;
    int bad = first_non_finite(x.data(), n_);
    if (bad >= 0) throw Failure{non_finite_text("state", "x", x.data(), bad, t)};
    if (!run_.sys.rhs(t, x, xdot)) throw Failure{rhs_failed_text(run_.sys, t)};
    bad = first_non_finite(xdot.data(), n_);
    if (bad >= 0) throw Failure{non_finite_text("right-hand side", "xdot", xdot.data(), bad, t)};
  }

  void set_weights(const Eigen::VectorXd& x) {
    for (int i = 0; i < n_; ++i) w_[i] = 1 / (opt_.atol + opt_.rtol * std::abs(x[i]));
  }
  double weighted_norm(const Eigen::VectorXd& v) const {
    return n_ == 0 ? 0 : std::sqrt(v.cwiseProduct(w_).squaredNorm() / n_);
  }

  // J at (t, x_): the user's, or forward differences with increments sqrt(eps) max(|x_j|, atol / rtol).
  void update_jacobian(double t) {
    ++run_.result.stats.jac_evals;
    set_weights(x_);
    if (opt_.use_system_jacobian(run_.sys)) {
      if (!run_.sys.jacobian(t, x_, J_)) throw Failure{rhs_failed_text(run_.sys, t, "Jacobian")};
      const int bad = first_non_finite(J_.data(), n_ * n_);
      if (bad >= 0) throw Failure{non_finite_text("Jacobian", "J", J_.data(), bad, t) + " (column-major index)"};
    } else {
      eval(t, x_, f0_);
      const double root_eps = std::sqrt(std::numeric_limits<double>::epsilon());
      x_stage_ = x_;
      for (int j = 0; j < n_; ++j) {
        const double inc = root_eps * std::max(std::abs(x_[j]), opt_.atol / opt_.rtol);
        x_stage_[j] = x_[j] + inc;
        eval(t, x_stage_, f_);
        J_.col(j) = (f_ - f0_) / inc;
        x_stage_[j] = x_[j];
      }
    }
    jacobian_fresh_ = true;
    factored_h_ = 0;
  }

  // Hairer, Norsett & Wanner's starting step (sec. II.4) for order 2, with the x''(t0) known here in place of their
  // difference quotient.
  double first_step() {
    if (!adaptive_) return opt_.fixed_step;
    if (opt_.initial_step > 0) return opt_.initial_step;
    set_weights(x_);
    const double span = run_.t_end - run_.t0;
    const double d0 = weighted_norm(x_), d1 = weighted_norm(f0_), d2 = weighted_norm(s_);
    const double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    const double d = std::max(d1, d2);
    const double h1 = d <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::cbrt(0.01 / d);
    return std::min({100 * h0, h1, span});
  }

  // Solves the step from (t, x_, xd_start_) with h into x_new_, xd_new_. False: no convergence (reason in
  // collapse_reason_).
  bool newton(double t, double h) {
    if (needs_jacobian_ && !jacobian_fresh_) update_jacobian(t);
    needs_jacobian_ = false;
    for (int attempt = 0; attempt < 2; ++attempt) {
      if (factored_h_ != h) {
        M_ = -(af_ * gamma_ * h / am_) * J_;
        M_.diagonal().array() += 1;
        lu_.compute(M_);
        factored_h_ = h;
      }
      set_weights(x_);
      // Predictor x_n + h xd_n: first order, but it uses no x'' estimate, which is meaningless for unresolved modes.
      x_new_ = x_ + h * xd_start_;
      double norm_prev = 0, rate = rate_;
      bool converged = false, diverged = false;
      for (int iter = 0; iter < kMaxIterations; ++iter) {
        xd_new_ = (x_new_ - x_ - h * (1 - gamma_) * xd_start_) / (gamma_ * h);
        x_stage_ = x_ + af_ * (x_new_ - x_);
        eval(t + af_ * h, x_stage_, f_);
        r_ = (1 - am_) * xd_start_ + am_ * xd_new_ - f_;
        dx_ = lu_.solve(r_);
        x_new_.noalias() -= (gamma_ * h / am_) * dx_;
        const double norm = weighted_norm(dx_) * gamma_ * h / am_;
        if (iter > 0) {
          rate = norm / norm_prev;
          if (rate > 0.9) {
            diverged = true;
            break;
          }
        }
        // Stop when the remaining error, estimated from the contraction rate, is below kNewtonTol of the local error
        // tolerance (1 in this norm): Newton's error then does not compete with the truncation error.
        if (norm == 0 || norm * std::min(1.0, rate / (1 - rate)) <= kNewtonTol) {
          converged = true;
          rate_ = std::max(rate, 0.05);  // the next step's first-iteration estimate
          break;
        }
        norm_prev = norm;
      }
      if (converged) {
        xd_new_ = (x_new_ - x_ - h * (1 - gamma_) * xd_start_) / (gamma_ * h);
        // Slow contraction means J is out of date: refresh it at the start of the next step.
        needs_jacobian_ = rate_ > 0.3;
        return true;
      }
      collapse_reason_ = diverged ? "Newton iteration diverged"
                                  : "Newton iteration did not converge in " + std::to_string(kMaxIterations) +
                                        " iterations";
      if (jacobian_fresh_) return false;
      update_jacobian(t);  // an outdated J is the usual cause: retry once with a fresh one at the same h
    }
    return false;
  }

  static constexpr int kMaxIterations = 6;
  static constexpr double kNewtonTol = 0.01;

  Run& run_;
  const IntegratorOptions& opt_;
  int n_;
  bool adaptive_;
  double af_ = 0, am_ = 0, gamma_ = 0, delta_ = 0, c3_ = 0;
  double rate_ = 0.5, factored_h_ = 0;
  bool jacobian_fresh_ = false, needs_jacobian_ = false;
  std::string collapse_reason_ = "Newton iteration failed";
  Eigen::VectorXd x_, xd_, xd_start_, x_new_, xd_new_, x_stage_, f_, f0_, r_, dx_, w_, s_, d2_;
  Eigen::MatrixXd J_, M_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

}  // namespace

void integrate_generalized_alpha(Run& run, const Eigen::VectorXd& x0, bool adaptive) {
  GeneralizedAlpha(run, adaptive).run(x0);
}

}  // namespace kanegen::integrate_detail
