#pragma once
// Shared pieces of the command line: error handling and exit codes, model loading with a scenario.
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "kanegen/engine/evaluator.hpp"
#include "kanegen/model/model.hpp"

namespace kanegen::cli {

// Exit codes (README): 0 success, 1 a run that stopped early (diagnosis printed), 2 bad input.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRunStopped = 1;
inline constexpr int kExitBadInput = 2;

// Runs `body`, mapping ModelError and other bad-input exceptions to a message on stderr and exit 2.
int guarded(const std::function<int()>& body);

// Runs argv[0] (a path, no shell) with argv and the extra environment entries, and waits; returns its exit
// status (127 if it could not start, kExitRunStopped if a signal ended it).
int run_child(const std::vector<std::string>& argv, const std::vector<std::pair<std::string, std::string>>& env = {});

// Loads a model and applies a scenario when `scenario` is not empty.
Model load(const std::string& path, const std::string& scenario);

// The value of the --membrane option (checked by CLI11 against the same names); --engine's is
// engine_from_string() (evaluator.hpp).
MembraneEnergy membrane_energy(const std::string& name);
// The value of --axial ("dynamic" or "quasi-static", checked by CLI11); empty: unset (the model file's).
std::optional<AxialDynamics> axial_dynamics(const std::string& name);

void add_check(CLI::App& app, std::function<int()>& run);
void add_modes(CLI::App& app, std::function<int()>& run);
void add_eval(CLI::App& app, std::function<int()>& run);
void add_simulate(CLI::App& app, std::function<int()>& run);
void add_plot(CLI::App&, std::function<int()>&);
void add_study(CLI::App& app, std::function<int()>& run);
void add_generate(CLI::App& app, std::function<int()>& run);
void add_linearize(CLI::App& app, std::function<int()>& run);
void add_campbell(CLI::App& app, std::function<int()>& run);

}  // namespace kanegen::cli
