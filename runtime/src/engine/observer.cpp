// Observers the library provides besides the CSV writer.
#include "kanegen/engine/observer.hpp"

#include <algorithm>
#include <stdexcept>

namespace kanegen {

void RunRecorder::begin(const MultibodyModel& /*model*/, const std::vector<std::string>& columns) {
  columns_ = columns;
  data_.clear();
}

bool RunRecorder::observe(const OutputSample& s) {
  data_.insert(data_.end(), s.row.begin(), s.row.end());
  return true;
}

std::vector<double> RunRecorder::column(const std::string& name) const {
  const auto it = std::find(columns_.begin(), columns_.end(), name);
  if (it == columns_.end()) throw std::invalid_argument("no output column '" + name + "'");
  const size_t c = static_cast<size_t>(it - columns_.begin());
  std::vector<double> v;
  v.reserve(static_cast<size_t>(rows()));
  for (size_t r = 0; r < static_cast<size_t>(rows()); ++r) v.push_back(data_[r * columns_.size() + c]);
  return v;
}

std::vector<double> RunRecorder::last_row() const {
  if (rows() == 0) return {};
  return std::vector<double>(data_.end() - static_cast<long>(columns_.size()), data_.end());
}

}  // namespace kanegen
