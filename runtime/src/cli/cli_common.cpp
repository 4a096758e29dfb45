#include "cli_common.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <stdexcept>

#include "kanegen/integrate/integrator.hpp"
#include "kanegen/model/errors.hpp"
#include "kanegen/model/loader.hpp"

namespace kanegen::cli {

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const ModelError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitRunStopped;
  }
}

// Runs argv with the extra environment entries; returns its exit status (127 if it could not start).
int run_child(const std::vector<std::string>& argv, const std::vector<std::pair<std::string, std::string>>& env) {
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    for (const auto& kv : env) setenv(kv.first.c_str(), kv.second.c_str(), 1);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    std::fprintf(stderr, "error: cannot run %s: %s\n", args[0], std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid failed: ") + std::strerror(errno));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return kExitRunStopped;  // killed by a signal
}

Model load(const std::string& path, const std::string& scenario) {
  Model m = load_model(path);
  for (const std::string& w : m.warnings) std::cerr << "warning: " << w << "\n";
  if (!scenario.empty()) m = with_scenario(m, scenario);
  return m;
}

MembraneEnergy membrane_energy(const std::string& name) {
  if (name == "cubic") return MembraneEnergy::Cubic;
  if (name == "full") return MembraneEnergy::Full;
  return MembraneEnergy::Condensed;
}

std::optional<AxialDynamics> axial_dynamics(const std::string& name) {
  if (name.empty()) return std::nullopt;
  return name == "quasi-static" ? AxialDynamics::QuasiStatic : AxialDynamics::Dynamic;
}

}  // namespace kanegen::cli
