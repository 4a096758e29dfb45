#pragma once
// Runs a simulation from a test: the engine's evaluator made once, observers passed through.
#include <vector>

#include "kanegen/engine/simulation.hpp"

namespace kanegen::test {

inline SimulationSummary run_simulation(const MultibodyModel& mb, const SimulationOptions& opt,
                                        const std::vector<SimulationObserver*>& observers = {},
                                        Engine engine = Engine::Generic) {
  const std::unique_ptr<Evaluator> ev = make_evaluator(mb, engine);
  return simulate(*ev, opt, observers);
}

}  // namespace kanegen::test
