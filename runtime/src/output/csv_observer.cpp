#include "kanegen/output/csv_observer.hpp"

#include "kanegen/engine/simulation.hpp"

namespace kanegen {

void CsvObserver::begin(const MultibodyModel& /*model*/, const std::vector<std::string>& columns) {
  writer_ = std::make_unique<CsvRunWriter>(path_, columns);
  written_ = writer_->partial_path();
}

bool CsvObserver::observe(const OutputSample& s) {
  writer_->row(s.row.data(), s.row.size());
  return true;
}

void CsvObserver::end(const SimulationSummary& summary) {
  if (summary.completed()) {
    writer_->finish();
    written_ = writer_->final_path();
  } else {
    writer_->fail(summary.diagnosis());
  }
}

}  // namespace kanegen
