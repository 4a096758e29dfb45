#pragma once
// The Jacobian of a model's state derivative, J = dF/dx of x' = F(t, x) with x = [q; y; W]
// (MultibodySystem's state), for the implicit integrators, `kanegen linearize` and `campbell`.
//
//   Exact:             the evaluator's own derivative (forward-mode dual numbers through the
//                      generated code, Evaluator::evaluate_tangent), exact to rounding; one F at x
//                      and nq + ny tangent evaluations (the W column is zero: nothing depends on W).
//                      y' from b y' = f: dy' = b^-1 (df - db y'), on the factorisation of F at x.
//                      Available where exact_available() says so (generated evaluators)
//   CentralDifference: (F(x + h e_j) - F(x - h e_j)) / 2h, h_j = eps^(1/3) max(1, |x_j|): error
//                      O(h^2) ~ 1e-10 relative for smooth F, 2 state_size() evaluations of F
//
// The workspace is allocated once, by the constructor; compute() allocates nothing. compute() leaves
// the system's evaluator at the state x (the last call of F is at x), so its view is that of x.
#include <string>

#include <Eigen/Core>

#include "kanegen/engine/simulation.hpp"

namespace kanegen {

enum class JacobianMethod { Exact, CentralDifference };
const char* to_string(JacobianMethod m);

class StateJacobian {
 public:
  // `sys` must outlive this object.
  explicit StateJacobian(MultibodySystem& sys);
  // Whether JacobianMethod::Exact is available for the system's evaluator.
  bool exact_available() const;
  // J (state_size() x state_size()) at (t, x). False, with failure() set, if F fails at a
  // perturbed state, or if `method` is Exact and exact_available() is false.
  bool compute(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> J,
               JacobianMethod method);
  const std::string& failure() const { return failure_; }
  // Evaluations of F that the last compute() took (for the study's cost figures).
  long rhs_evaluations() const { return rhs_evaluations_; }
  // Tangent (dual-number) evaluations that the last compute() took (Exact: nq + ny).
  long tangent_evaluations() const { return tangent_evaluations_; }

 private:
  bool central_difference(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> J);
  bool exact(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> J);

  MultibodySystem& sys_;
  Eigen::VectorXd xp_, fp_, fm_;
  // Exact: the direction, the tangent of the evaluation, df - db y', dy', d lambda.
  Eigen::VectorXd dx_;
  EvaluationTangent tangent_;
  Eigen::VectorXd r_, dydot_;
  std::string failure_;
  long rhs_evaluations_ = 0;
  long tangent_evaluations_ = 0;
};

}  // namespace kanegen
