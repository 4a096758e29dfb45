#pragma once
// Linearisation of a model's equations of motion about an operating point, and the modes of the
// linearisation (`kanegen linearize`, `kanegen campbell`).
//
// The state of MultibodySystem is x = [q; y; W]. W (the work of the prescribed motion, loads and
// damping) never feeds back into q or y, so the state matrix of the motion is the leading
// (nq + ny) block of J = dF/dx: A = d[q'; y']/d[q; y]. J comes from StateJacobian (the exact
// method where the evaluator has it, central differences otherwise; Linearization says which).
//
// Operating points:
//   - a state of a run (the caller simulates to T and passes the state);
//   - a steady state: the free coordinates at rest (y = 0) relative to a prescribed motion held at
//     constant rate, where y' = b^-1 f = 0: for a beam on a hub spinning at a constant rate, the
//     centrifugally stretched equilibrium. hold_prescribed_rates() makes that model, steady_state()
//     finds the coordinates by Newton's method.
//
// Free functions over caller-owned objects; nothing here touches process-wide state.
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kanegen/engine/jacobian.hpp"
#include "kanegen/engine/simulation.hpp"
#include "kanegen/model/model.hpp"

namespace kanegen {

// ---------------------------------------------------------------------------------------------
// Operating models (copies of `m`; the original is untouched).

// Every prescribed DOF's profile replaced by its tangent at time T: q(t) = q(T) + q'(T) (t - T),
// so the prescribed accelerations are zero and the rates those at T. Profiles shared by several
// DOFs are replaced once (they are the same motion).
Model hold_prescribed_rates(const Model& m, double T);

// A joint DOF named "JOINT.DOF" (DOF one of r1 r2 r3 t1 t2 t3).
struct JointDof {
  int joint = -1;        // index in Model::joints
  bool rotation = true;  // r1..r3 (false: t1..t3)
  int axis = 0;          // 0, 1, 2
};
// Throws std::invalid_argument naming the joints (or the DOFs) when `name` is not one of the model's.
JointDof find_joint_dof(const Model& m, const std::string& name);

// The DOF `dof` prescribed at the constant rate `rate` from its value at time T (its profile's
// value if prescribed, its initial or locked value otherwise), and every other prescribed DOF held
// still at its value at T: the model of one point of a Campbell diagram. A free or locked DOF
// becomes prescribed, which changes the model's structure (generic engine only).
Model spin_joint(const Model& m, const JointDof& dof, double rate, double T);

// ---------------------------------------------------------------------------------------------
// Steady state.

struct SteadyStateOptions {
  int max_iterations = 30;
  // Converged when the Newton step is below step_tolerance (1 + |q|) in the max norm and the
  // residual |y'| below residual_tolerance times the residual scale (see SteadyState).
  double step_tolerance = 1e-11;
  double residual_tolerance = 1e-8;
};

struct SteadyState {
  bool converged = false;
  int iterations = 0;
  double residual = 0;        // max |y'| at the result, in the speeds' units per second
  double residual_scale = 0;  // max |y'| at the initial guess, or 1 when that is zero
  std::string failure;        // why Newton stopped without converging
  Eigen::VectorXd x;          // [q; 0; W] at the last iterate
  JacobianMethod method = JacobianMethod::CentralDifference;
};

// Newton's method on y'(q) = 0 with y = 0 at time t, from the coordinates of `x_guess` (W is kept).
// Steps are least-squares minimum-norm (a complete orthogonal decomposition of dy'/dq), so
// neutral directions (free rigid DOFs without stiffness, the norm of Euler parameters) do not
// stop it; the Euler parameters are renormalised after each step. Does not throw for a failed
// iteration: converged is false and failure says why (no equilibrium found, the evaluation failed,
// the iteration diverged).
SteadyState steady_state(MultibodySystem& sys, double t, const Eigen::VectorXd& x_guess,
                         const SteadyStateOptions& opt = {});

// ---------------------------------------------------------------------------------------------
// Linearisation and modes.

// One mode: a complex pair of eigenvalues of A (the one with Im > 0 is kept), or two real
// eigenvalues of the same shape (a non-oscillating mode; a pair +-sigma is a mode whose stiffness
// is negative), or a single real eigenvalue left over (e.g. the norm of Euler parameters).
struct Mode {
  std::complex<double> lambda;   // complex pair: the eigenvalue with Im > 0; real: the larger one
  double lambda_other = 0;       // real pair: the smaller eigenvalue (lambda.real() >= this)
  bool real = false;             // both eigenvalues real
  bool single = false;           // a single real eigenvalue (lambda_other meaningless)
  // lambda^2 + 2 zeta omega lambda + omega^2 = 0: omega_squared = |lambda|^2 for a complex pair and
  // lambda1 lambda2 for a real pair (negative: negative stiffness); 0 for a single eigenvalue.
  double omega_squared = 0;
  double natural_frequency = 0;  // sqrt(max(0, omega_squared)), rad/s
  double damped_frequency = 0;   // Im(lambda), rad/s (0 for real modes): what a Campbell diagram draws
  double damping_ratio = 0;      // -(lambda1 + lambda2) / (2 sqrt|omega_squared|); NaN when omega = 0
  double growth_rate = 0;        // max Re(lambda), 1/s
  bool unstable = false;         // growth_rate > Linearization::tolerance
  // The mode's shape over the free speeds (the coordinates' part of the eigenvector mapped onto the
  // speed each coordinate belongs to), scaled by sqrt(b_ii) so that |shape_i|^2 is coordinate i's
  // share of the kinetic energy (diagonal of b); unit norm.
  Eigen::VectorXcd shape;
  std::vector<int> dominant;            // free-speed indices, largest share first (share >= 10%, at most 3)
  std::vector<double> dominant_share;   // their shares
  std::string label;                    // e.g. "beam bending12 #1", "joint2.r3", from `dominant`
};

struct Linearization {
  double t = 0;
  Eigen::VectorXd x;     // the operating point [q; y; W]
  Eigen::MatrixXd A;     // (nq + ny) x (nq + ny)
  std::vector<std::string> state_names;  // coordinates, then speeds ("d(...)/dt" where names repeat)
  JacobianMethod method = JacobianMethod::CentralDifference;
  std::string method_note;  // e.g. why Exact was not used
  std::vector<Mode> modes;  // ascending natural frequency
  double scale = 0;      // spectral radius of A
  // Real parts below this count as zero: 1e-6 of the spectral radius. The Jacobian's error
  // (central differences: ~1e-10 relative) moves a conservative mode's real part far less.
  double tolerance = 0;
  bool unstable() const;
};

// A at (t, x): the exact Jacobian when available, else central differences. Throws
// std::runtime_error with the Jacobian's failure if F cannot be evaluated around x.
Linearization linearize(MultibodySystem& sys, double t, const Eigen::VectorXd& x);

// The modes of a state matrix A (no evaluation), with b the mass matrix of Kane's equations at the
// operating point (for the energy shares) and `model` for the labels.
std::vector<Mode> modes_of(const MultibodyModel& model, const Eigen::MatrixXd& A, const Eigen::MatrixXd& b,
                           double tolerance);

// Name of free speed i for labels: a beam's modal speed as "BODY FAMILY #n" (attachment modes
// "BODY FAMILY attachment #n"), a joint's as "JOINT.DOF".
std::string free_speed_label(const MultibodyModel& model, int i);

// Modal assurance criterion of two shapes: |a^H b|^2 / (|a|^2 |b|^2), in [0, 1].
double mac(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b);

}  // namespace kanegen
