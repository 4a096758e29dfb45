#include "progress_bar.hpp"

#include <algorithm>
#include <cstdio>

namespace kanegen::cli {

bool ProgressBar::observe(const OutputSample& s) {
  const int width = 40;
  const double frac = t_end_ > 0 ? std::min(1.0, s.t / t_end_) : 1.0;
  const int filled = static_cast<int>(frac * width);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  std::fprintf(stderr, "\r[%.*s%*s] %5.1f%%  t = %.3f s  (%.1f s)", filled, "########################################",
               width - filled, "", 100 * frac, s.t, wall);
  std::fflush(stderr);
  return true;
}

void ProgressBar::end(const SimulationSummary& /*summary*/) { std::fprintf(stderr, "\n"); }

}  // namespace kanegen::cli
