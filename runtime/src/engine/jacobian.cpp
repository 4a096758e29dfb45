// The state Jacobian: central differences, and the exact one from the evaluator's tangent.
#include "kanegen/engine/jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kanegen {

const char* to_string(JacobianMethod m) { return m == JacobianMethod::Exact ? "exact" : "central-difference"; }

StateJacobian::StateJacobian(MultibodySystem& sys)
    : sys_(sys), xp_(sys.state_size()), fp_(sys.state_size()), fm_(sys.state_size()),
      dx_(Eigen::VectorXd::Zero(sys.state_size())), tangent_(sys.model()), r_(sys.model().ny), dydot_(sys.model().ny) {}

bool StateJacobian::exact_available() const { return sys_.evaluator().exact_derivative(); }

bool StateJacobian::compute(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> J,
                            JacobianMethod method) {
  rhs_evaluations_ = 0;
  tangent_evaluations_ = 0;
  failure_.clear();
  if (method == JacobianMethod::Exact) {
    if (!exact_available()) {
      failure_ = "no exact Jacobian for this evaluator";
      return false;
    }
    return exact(t, x, J);
  }
  return central_difference(t, x, J);
}

bool StateJacobian::exact(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> J) {
  const MultibodyModel& m = sys_.model();
  const int nq = m.nq, ny = m.ny, n = sys_.state_size();
  // F at x: the values (u, y', lambda) the derivatives are taken at, and b's factorisation.
  ++rhs_evaluations_;
  if (!sys_.rhs(t, x, fp_)) return failure_ = sys_.failure(), false;
  Evaluator& ev = sys_.evaluator();
  const EvaluationView& v = ev.view();
  const Eigen::VectorXd& ydot = sys_.ydot();
  const Eigen::VectorXd& lambda = sys_.lambda();
  const auto q = x.head(nq);
  const auto y = x.segment(nq, ny);
  for (int j = 0; j < nq + ny; ++j) {
    dx_[j] = 1.0;
    ev.evaluate_tangent(t, q, y, dx_.head(nq), dx_.segment(nq, ny), sys_.eval_options(), tangent_);
    ++tangent_evaluations_;
    const EvaluationTangent& d = tangent_;
    // y' = b^-1 f: b dy' = df - db y'
    r_ = d.f;
    r_.noalias() -= d.b * ydot;
    ev.solve_again(r_, dydot_);
    // q' (the coordinate rates, with the Euler parameters' kinematics)
    sys_.rates_of_coordinates_tangent(q, dx_.head(nq), d.u, J.col(j).head(nq));
    J.col(j).segment(nq, ny) = dydot_;
    // W' = sum_i lambda_i u[p_i] + loads + damping, lambda = B_py y' + B_pp u'_p - F_p
    double dpower = d.power_loads + d.power_damping;
    for (int i = 0; i < m.np; ++i) {
      const int ei = m.prescribed_speeds[i];
      double dl = -d.F[ei];
      for (int k = 0; k < ny; ++k) {
        const int ek = m.free_speeds[k];
        dl += d.B(ei, ek) * ydot[k] + v.B(ei, ek) * dydot_[k];
      }
      for (int k = 0; k < m.np; ++k) {
        const int ek = m.prescribed_speeds[k];
        dl += d.B(ei, ek) * v.ud_p[k] + v.B(ei, ek) * d.ud_p[k];
      }
      dpower += dl * v.u[ei] + lambda[i] * d.u[ei];
    }
    J(n - 1, j) = dpower;
    dx_[j] = 0.0;
  }
  J.col(n - 1).setZero();  // nothing depends on W
  if (!J.allFinite()) return failure_ = "non-finite exact Jacobian", false;
  return true;
}

bool StateJacobian::central_difference(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                                       Eigen::Ref<Eigen::MatrixXd> J) {
  // h ~ eps^(1/3) balances the O(h^2) truncation against the O(eps/h) rounding of the quotient.
  const double h0 = std::cbrt(std::numeric_limits<double>::epsilon());
  const int n = sys_.state_size();
  xp_ = x;
  for (int j = 0; j < n; ++j) {
    const double h = h0 * std::max(1.0, std::abs(x[j]));
    xp_[j] = x[j] + h;
    const double hp = xp_[j] - x[j];  // the step actually taken, after rounding
    if (!sys_.rhs(t, xp_, fp_)) return failure_ = sys_.failure(), false;
    xp_[j] = x[j] - h;
    const double hm = x[j] - xp_[j];
    if (!sys_.rhs(t, xp_, fm_)) return failure_ = sys_.failure(), false;
    xp_[j] = x[j];
    J.col(j) = (fp_ - fm_) / (hp + hm);
    rhs_evaluations_ += 2;
  }
  ++rhs_evaluations_;
  if (!sys_.rhs(t, x, fp_)) return failure_ = sys_.failure(), false;  // the evaluator back at x
  return true;
}

}  // namespace kanegen
