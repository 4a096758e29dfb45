#pragma once
// A model as an ODE x' = F(t, x), x = [q; y; W] (coordinates, free speeds, work of the prescribed
// motion, loads and damping), and a simulation driver with monitors and CSV output.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "kanegen/engine/generated_registry.hpp"
#include "kanegen/engine/multibody.hpp"
#include "kanegen/integrate/integrator.hpp"

namespace kanegen {

// Which code forms b and f: the generic tree engine (kanegen::evaluate) or the code generated for
// the model file (found in GeneratedRegistry by the file's content hash).
enum class Engine { Generic, Generated };
const char* to_string(Engine e);

// The generated evaluator of `model` (set-up: allocates). Throws std::invalid_argument, naming the
// models that have generated code, if none was generated and linked for this model file.
GeneratedEvaluator generated_evaluator(const MultibodyModel& model);

// Right-hand side of the equations of motion. Owns its workspace; rhs() allocates nothing.
class MultibodySystem {
 public:
  // `generated` empty: the generic engine; else the generated evaluator of the same model.
  MultibodySystem(const MultibodyModel& model, EvalOptions opt, GeneratedEvaluator generated = {});
  int state_size() const { return model_.nq + model_.ny + 1; }
  Eigen::VectorXd initial_state() const;
  // x' = F(t, x); false (with failure()) if b is not positive definite or the state is not finite.
  bool rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot);
  const std::string& failure() const { return failure_; }
  const MultibodyModel& model() const { return model_; }
  MultibodyData& data() { return data_; }
  const Eigen::VectorXd& ydot() const { return ydot_; }
  // Condition estimate (1-norm) of b at the last rhs() call: Eigen's LLT rcond(), which allocates,
  // so for output times, not for the integration's own evaluations.
  double condition_estimate() const { return model_.ny > 0 ? 1.0 / llt_.rcond() : 1.0; }
  OdeSystem ode();

 private:
  const MultibodyModel& model_;
  EvalOptions opt_;
  GeneratedEvaluator generated_;
  MultibodyData data_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd ydot_;
  std::string failure_;
};

struct SimulationOptions {
  double t_end = 10.0;
  double output_dt = 0.01;
  IntegratorOptions integrator;
  EvalOptions eval;
  Engine engine = Engine::Generic;
  std::string csv_path;           // empty: no file
  bool progress = false;          // progress bar on stderr
  double deflection_limit = 0.1;  // largest |u| / beam length before the small-deformation assumption fails
  // Optional: called at every output time after the monitors, with the state and the evaluation at it
  // (sensor_value() reads the sensors from them), so callers need no CSV to get the time series.
  std::function<void(double t, const Eigen::Ref<const Eigen::VectorXd>& x, const MultibodyData& data)> on_output;
};

struct SimulationSummary {
  IntegrationResult result;
  double energy_error = 0;        // max |T + U - W - E0| over the output times, J
  double energy_scale = 0;        // max of |T|, |U|, |W| seen, J (for a relative figure)
  double quaternion_drift = 0;    // max | |q| - 1 |
  double max_condition = 1;       // largest condition estimate of b seen at output times
  double max_relative_deflection = 0;
  std::string csv_path;           // final (or partial) file written
  long rows = 0;
  std::string diagnosis() const;  // result.diagnosis, or the monitor that stopped the run
  std::string stop_reason;        // set when a monitor stopped the run
};

// Column names of the CSV output, in order.
std::vector<std::string> output_columns(const MultibodyModel& model);

SimulationSummary simulate(const MultibodyModel& model, const SimulationOptions& opt);

}  // namespace kanegen
