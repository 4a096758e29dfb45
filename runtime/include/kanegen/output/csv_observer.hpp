#pragma once
// A run's output rows as a CSV file: the simulation observer around CsvRunWriter. The file appears
// under its final name only when the run completes; a run that stops keeps "<stem>.partial.csv"
// ending in the reason.
#include <memory>
#include <string>

#include "kanegen/engine/observer.hpp"
#include "kanegen/output/csv_writer.hpp"

namespace kanegen {

class CsvObserver final : public SimulationObserver {
 public:
  explicit CsvObserver(std::string path) : path_(std::move(path)) {}
  void begin(const MultibodyModel& model, const std::vector<std::string>& columns) override;
  bool observe(const OutputSample& s) override;
  void end(const SimulationSummary& summary) override;
  // The file written: the final path after a completed run, the partial one otherwise.
  const std::string& written_path() const { return written_; }
  long rows() const { return writer_ ? writer_->rows_written() : 0; }

 private:
  std::string path_, written_;
  std::unique_ptr<CsvRunWriter> writer_;
};

}  // namespace kanegen
