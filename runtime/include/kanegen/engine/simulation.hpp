#pragma once
// A model as an ODE x' = F(t, x), x = [q; y; W] (coordinates, free speeds, work of the prescribed
// motion, loads and damping), and the simulation driver: integration with the run monitors
// (energy balance, small-deformation limit, conditioning of b, Euler-parameter drift), observers
// plugged in, and cancellation through a StopToken the caller owns. The driver writes nothing and
// touches no process-wide state: files, progress bars and signal handling are observers and the
// caller's (the command line's).
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "kanegen/engine/evaluator.hpp"
#include "kanegen/engine/observer.hpp"
#include "kanegen/engine/stop_token.hpp"
#include "kanegen/integrate/integrator.hpp"
#include "kanegen/model/model.hpp"

namespace kanegen {

class StateJacobian;
class QuasiStaticAxial;

// Right-hand side of the equations of motion from an evaluator (either engine). rhs() allocates
// nothing.
class MultibodySystem {
 public:
  // `ev` must outlive the system. A stop requested through `stop` makes rhs() fail with "stop requested".
  MultibodySystem(Evaluator& ev, EvalOptions opt, StopToken stop = {});
  ~MultibodySystem();
  MultibodySystem(const MultibodySystem&) = delete;
  MultibodySystem& operator=(const MultibodySystem&) = delete;
  int state_size() const { return qs_ ? reduced_size_ : model_.nq + model_.ny + 1; }
  Eigen::VectorXd initial_state() const;
  // Drops the axial coordinates and speeds of the beams whose axial dynamics is quasi-static
  // (EvalOptions::axial_dynamics or the model file) from the state: they follow their equilibrium
  // (engine/quasi_static_axial.hpp). Returns whether any did. Only the simulation driver calls it;
  // linearize and campbell keep the full state. Throws std::invalid_argument for a membrane energy
  // other than the condensed one with stiffening on.
  bool reduce_quasi_static_axial();
  bool reduced() const { return qs_ != nullptr; }
  // The full state [q; y; W] of the state x of the last rhs() call: x itself, or, reduced, x with the
  // quasi-static axial coordinates and speeds filled in (what outputs and monitors read).
  Eigen::Ref<const Eigen::VectorXd> full_state(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  // x' = F(t, x); false (with failure()) if b is not positive definite or the state is not finite.
  // The evaluation has all the energies; ode()'s right-hand side, the same x', leaves out the kinetic
  // energy (EvalOptions::kinetic_energy).
  // Called again at the same t and the same bits of x as the last rhs() call, with no evaluation through
  // this system in between, rhs() and ode()'s right-hand side return its x' and leave the evaluation
  // (view(), lambda()) as it is: an output row at a step's end and the next step's first stage cost one
  // evaluation between them. A caller that evaluates through evaluator() in between calls
  // forget_evaluation() first.
  bool rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot);
  void forget_evaluation() { remembered_.valid = false; }
  const std::string& failure() const { return failure_; }
  const MultibodyModel& model() const { return model_; }
  // The evaluation of the last rhs() call. Reduced, it is the evaluator's at the membrane guess of the
  // axial coordinates, as the right-hand side used it (QuasiStaticAxial::Refresh::Linearised), with the
  // strain energy the model has there (QuasiStaticAxial::strain_energy_added()).
  const EvaluationView& view() const { return qs_ ? *reduced_view_ : ev_.view(); }
  const Eigen::VectorXd& ydot() const { return ydot_; }
  // Generalized forces at the prescribed DOFs and their power, at the last rhs() call.
  const Eigen::VectorXd& lambda() const { return lambda_; }
  double power_prescribed() const { return power_prescribed_; }
  // Condition estimate (1-norm) of b at the last rhs() call (a few solves: for output times).
  double condition_estimate() const { return ev_.condition_estimate(); }
  // The ODE: rhs, and the exact Jacobian (StateJacobian, JacobianMethod::Exact) where the evaluator
  // has an exact derivative (the generated engine); CVODE uses it unless IntegratorOptions::jacobian
  // says "difference".
  OdeSystem ode();

  Evaluator& evaluator() { return ev_; }
  const EvalOptions& eval_options() const { return opt_; }
  // The derivative of the coordinate rates along (dq, du) at q and the speeds of the last rhs()
  // call: q' is linear in u and, for Euler parameters, bilinear in (u, q).
  void rates_of_coordinates_tangent(const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& dq,
                                    const Eigen::Ref<const Eigen::VectorXd>& du, Eigen::Ref<Eigen::VectorXd> dqdot) const;

 private:
  void rates_of_coordinates(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> qdot) const;
  // OdeSystem::second_order of the state: its number of coordinates if each is the integral of the
  // speed of the same index (no Euler parameters), else 0.
  int second_order_states() const;
  // rhs() evaluated with `opt` (opt_ or opt_integration_), or the remembered x' (rhs()).
  bool derivative(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot,
                  const EvalOptions& opt);
  // False, with failure() "non-finite state" if x is not finite (else the failure already set): the
  // diagnosis of a failed evaluation, which a non-finite x causes without being tested up front.
  bool fail_naming_state(const Eigen::Ref<const Eigen::VectorXd>& x);
  // derivative() of the full state, after its stop test.
  bool derivative_full(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot,
                       const EvalOptions& opt);
  // derivative() of the reduced state, after its stop test (defined in quasi_static_axial.cpp).
  bool derivative_reduced(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot,
                          const EvalOptions& opt);

  const MultibodyModel& model_;
  Evaluator& ev_;
  EvalOptions opt_;
  EvalOptions opt_integration_;  // opt_ without the kinetic energy: ode()'s evaluations
  StopToken stop_;
  Eigen::VectorXd ydot_, lambda_;
  // coordinate_rates() flattened once: q'[coord] = u[speed] for angles, translations and modes, and
  // the bodies with Euler parameters; a small model's rhs is otherwise dominated by the tree walk.
  std::vector<std::pair<int, int>> rate_copies_;
  std::vector<const BodyModel*> quaternion_bodies_;
  double power_prescribed_ = 0;
  std::string failure_;
  std::unique_ptr<StateJacobian> jacobian_;  // made by ode() where the evaluator has an exact derivative
  std::unique_ptr<QuasiStaticAxial> qs_;      // set by reduce_quasi_static_axial()
  int reduced_size_ = 0;
  Eigen::VectorXd x_full_, xdot_full_;        // reduced: the full state and its rate at the last rhs()
  Energies reduced_energies_;                 // reduced: the evaluator's, with the model's strain energy
  std::optional<EvaluationView> reduced_view_;  // reduced: the evaluator's view onto reduced_energies_
  // The last evaluation with all the energies, while it is the evaluator's last (rhs()); sized with the state.
  struct Remembered {
    bool valid = false;
    double t = 0;
    Eigen::VectorXd x, xdot;
  } remembered_;
};

// What a run does, apart from which engine evaluates and who observes. The defaults here are the
// defaults of a scenario that leaves an entry out (scenario_options()).
struct SimulationOptions {
  double t_end = 10.0;     // s
  double output_dt = 0.01;  // s
  IntegratorOptions integrator;
  EvalOptions eval;
  double deflection_limit = 0.1;  // largest |u| / beam length before the small-deformation assumption fails
  // The estimate of cond(b) at every output time (SimulationSummary::max_condition). It only reports, it never
  // stops a run (a singular b fails the solve itself), so a caller that does not read it can leave it out: the
  // study does, which saves 1,550 instructions per output row, 2.8 % of the manipulator's spin-up.
  bool monitor_condition = true;
};

// The one mapping from a model file's scenario (its end time, output interval, integrator,
// tolerances, stiffening) and the model's options (stiffening, membrane energy) to a run's options.
// An empty name: no scenario, the defaults with the model's options. Throws ModelError for an
// unknown scenario name.
SimulationOptions scenario_options(const Model& m, const std::string& scenario = "");

// What a caller (the command line, the Python module) changes of a scenario's run options; unset
// entries keep the scenario's.
struct RunOverrides {
  std::optional<double> t_end, output_dt, rtol, atol, max_step, fixed_step, deflection_limit, rho_inf;
  std::string integrator;  // empty: the scenario's
  int max_order = 0;       // 0: the scenario's (the method's own)
  std::optional<bool> geometric_stiffening;
  std::optional<MembraneEnergy> membrane;
  std::optional<AxialDynamics> axial_dynamics;  // every beam with axial modes (EvalOptions::axial_dynamics)
};
SimulationOptions scenario_options(const Model& m, const std::string& scenario, const RunOverrides& o);

struct SimulationSummary {
  IntegrationResult result;
  double energy_error = 0;        // max |T + U - W - E0| over the output times, J
  double energy_scale = 0;        // max of |T|, |U|, |W| seen, J (for a relative figure)
  double quaternion_drift = 0;    // max | |q| - 1 |
  double max_condition = 1;       // largest condition estimate of b seen at output times; 0 if not monitored
  double max_relative_deflection = 0;
  long outputs = 0;               // output times observed (t0 included)
  std::string stop_reason;        // set when a monitor, an observer or a stop request ended the run
  bool completed() const { return result.status == IntegrationStatus::Completed; }
  double relative_energy_error() const { return energy_scale > 0 ? energy_error / energy_scale : 0.0; }
  std::string diagnosis() const;  // stop_reason, or result.diagnosis
};

// Column names of the output rows (OutputSample::row, the CSV files), in order.
std::vector<std::string> output_columns(const MultibodyModel& model);

// Integrates opt.t_end seconds from the model's initial state with `ev`, calling the observers at t0
// and at every output time. Stops early, with the time and cause in the summary, when the
// integrator fails, b is singular, a beam exceeds the small-deformation limit, an observer returns
// false, or `stop` is requested.
SimulationSummary simulate(Evaluator& ev, const SimulationOptions& opt,
                           const std::vector<SimulationObserver*>& observers = {}, const StopToken& stop = {});

}  // namespace kanegen
