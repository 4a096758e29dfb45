#pragma once
// A progress bar on stderr for runs of the command line, as a simulation observer (the library
// draws nothing on the terminal).
#include <chrono>

#include "kanegen/engine/observer.hpp"

namespace kanegen::cli {

class ProgressBar final : public SimulationObserver {
 public:
  explicit ProgressBar(double t_end) : t_end_(t_end), wall0_(std::chrono::steady_clock::now()) {}
  bool observe(const OutputSample& s) override;
  void end(const SimulationSummary& summary) override;

 private:
  double t_end_;
  std::chrono::steady_clock::time_point wall0_;
};

}  // namespace kanegen::cli
