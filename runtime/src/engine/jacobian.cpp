// The state Jacobian: central differences here; the exact path is the evaluator's.
#include "kanegen/engine/jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kanegen {

const char* to_string(JacobianMethod m) { return m == JacobianMethod::Exact ? "exact" : "central-difference"; }

StateJacobian::StateJacobian(MultibodySystem& sys)
    : sys_(sys), xp_(sys.state_size()), fp_(sys.state_size()), fm_(sys.state_size()) {}

bool StateJacobian::exact_available() const { return false; }

bool StateJacobian::compute(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> J,
                            JacobianMethod method) {
  rhs_evaluations_ = 0;
  failure_.clear();
  if (method == JacobianMethod::Exact) {
    failure_ = "no exact Jacobian for this evaluator";
    return false;
  }
  return central_difference(t, x, J);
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
