#pragma once
// Observers plugged into the simulation driver (Boost.Odeint style): the driver calls every
// observer at t0 and at each output time with the state, the evaluation at it and the output row
// (the columns of output_columns()). CSV files (output/csv_observer.hpp), in-memory series, progress
// bars and user monitors are observers; the driver itself knows none of them.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kanegen/engine/evaluator.hpp"

namespace kanegen {

struct SimulationSummary;

// What an observer sees at an output time. Valid only during the observe() call.
struct OutputSample {
  double t;
  const Eigen::Ref<const Eigen::VectorXd>& x;  // [q; y; W]: coordinates, free speeds, work
  const EvaluationView& eval;                  // the evaluation at (t, x)
  const Eigen::VectorXd& lambda;               // generalized forces at the prescribed DOFs
  double energy_balance_error;                 // T + U - W - (T + U - W at t0), J
  const std::vector<double>& row;              // the output row, in output_columns() order
};

class SimulationObserver {
 public:
  virtual ~SimulationObserver() = default;
  // Before the first output: the model and the names of OutputSample::row's entries.
  virtual void begin(const MultibodyModel& /*model*/, const std::vector<std::string>& /*columns*/) {}
  // At t0 and at every output time. Returning false stops the run; stop_reason() then says why.
  virtual bool observe(const OutputSample& s) = 0;
  virtual std::string stop_reason() const { return "stopped by an observer"; }
  // After the run, whether it completed or not.
  virtual void end(const SimulationSummary& /*summary*/) {}
};

// An observer from a function (tests, quick monitors).
class FunctionObserver final : public SimulationObserver {
 public:
  explicit FunctionObserver(std::function<bool(const OutputSample&)> f, std::string reason = "stopped by an observer")
      : f_(std::move(f)), reason_(std::move(reason)) {}
  bool observe(const OutputSample& s) override { return f_(s); }
  std::string stop_reason() const override { return reason_; }

 private:
  std::function<bool(const OutputSample&)> f_;
  std::string reason_;
};

// Keeps every output row in memory (row-major), for callers that want the series without a file.
class RunRecorder final : public SimulationObserver {
 public:
  void begin(const MultibodyModel& model, const std::vector<std::string>& columns) override;
  bool observe(const OutputSample& s) override;
  const std::vector<std::string>& columns() const { return columns_; }
  long rows() const { return columns_.empty() ? 0 : static_cast<long>(data_.size() / columns_.size()); }
  const std::vector<double>& data() const { return data_; }  // rows() x columns().size(), row-major
  // The column of that name (std::invalid_argument if there is none).
  std::vector<double> column(const std::string& name) const;
  // The last row (empty before the first output).
  std::vector<double> last_row() const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> data_;
};

}  // namespace kanegen
