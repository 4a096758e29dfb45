// kanegen campbell MODEL --joint NAME.DOF --rates FROM:TO:STEP -o DIR: the Campbell diagram of a
// joint spun at constant rates (analysis/campbell.hpp), written as DIR/campbell.csv and drawn as
// DIR/campbell.png by scripts/plot_campbell.py (matplotlib; KANEGEN_PYTHON as for `kanegen plot`).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "kanegen/analysis/campbell.hpp"
#include "kanegen/engine/simulation.hpp"

namespace kanegen::cli {

namespace {

struct CampbellArgs {
  std::string model, scenario, joint, rates, out;
  int modes = 6;
  double hold_at = 0;
  bool no_stiffening = false, no_plot = false;
};

double parse_number(const std::string& s, const std::string& what) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size() || !std::isfinite(v))
    throw std::invalid_argument("--rates: " + what + " '" + s + "' is not a number (expected FROM:TO:STEP, e.g. 0:10:0.5)");
  return v;
}

// FROM:TO:STEP, TO included (to a hundredth of a step: 0:1:0.1 ends at 1).
std::vector<double> parse_rates(const std::string& spec) {
  const auto c1 = spec.find(':'), c2 = c1 == std::string::npos ? c1 : spec.find(':', c1 + 1);
  if (c1 == std::string::npos || c2 == std::string::npos || spec.find(':', c2 + 1) != std::string::npos)
    throw std::invalid_argument("--rates '" + spec + "': expected FROM:TO:STEP, e.g. 0:10:0.5");
  const double from = parse_number(spec.substr(0, c1), "FROM"), to = parse_number(spec.substr(c1 + 1, c2 - c1 - 1), "TO"),
               step = parse_number(spec.substr(c2 + 1), "STEP");
  if (!(step > 0)) throw std::invalid_argument("--rates '" + spec + "': STEP must be positive");
  if (to < from) throw std::invalid_argument("--rates '" + spec + "': TO must not be below FROM");
  const double n = std::floor((to - from) / step + 0.01) + 1;
  if (n > 10000) throw std::invalid_argument("--rates '" + spec + "': more than 10000 rates");
  std::vector<double> r;
  for (int k = 0; k < static_cast<int>(n); ++k) r.push_back(from + k * step);
  return r;
}

std::string csv_number(double v) {
  if (!std::isfinite(v)) return "nan";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

int run_campbell(const CampbellArgs& a) {
  const std::vector<double> rates = parse_rates(a.rates);
  Model m = load(a.model, a.scenario);
  const JointDof dof = find_joint_dof(m, a.joint);
  CampbellOptions opt;
  opt.rates = rates;
  opt.modes = a.modes;
  opt.hold_time = a.hold_at;
  opt.eval = scenario_options(m, a.scenario).eval;
  if (a.no_stiffening) opt.eval.geometric_stiffening = false;
  m.options.geometric_stiffening = opt.eval.geometric_stiffening;
  const CampbellDiagram cd = campbell(m, dof, opt);

  std::filesystem::create_directories(a.out);
  const std::string csv_path = a.out + "/campbell.csv", png_path = a.out + "/campbell.png";
  {
    std::ofstream csv(csv_path);
    if (!csv) throw std::runtime_error("cannot write " + csv_path);
    // One row per rate and tracked mode. The first line names the model and the swept DOF for the figure.
    csv << "# model " << m.name << ", joint " << a.joint << ", stiffening "
        << (opt.eval.geometric_stiffening ? "on" : "off") << "\n";
    csv << "rate,mode,label,damped_frequency_rad_s,natural_frequency_rad_s,omega_squared,growth_rate,damping_ratio,unstable,"
           "mac,steady,jacobian\n";
    for (const CampbellPoint& p : cd.points) {
      if (!p.steady) {
        csv << csv_number(p.rate) << ",0,,nan,nan,nan,nan,nan,0,nan,0,\n";
        continue;
      }
      for (size_t k = 0; k < p.modes.size(); ++k) {
        const Mode& md = p.modes[k];
        csv << csv_number(p.rate) << "," << k + 1 << "," << cd.labels[k] << "," << csv_number(md.damped_frequency) << ","
            << csv_number(md.natural_frequency) << "," << csv_number(md.omega_squared) << "," << csv_number(md.growth_rate)
            << "," << csv_number(md.damping_ratio) << "," << (md.unstable ? 1 : 0) << "," << csv_number(p.mac[k]) << ",1,"
            << to_string(p.method) << "\n";
      }
    }
  }
  std::printf("%s: Campbell diagram of %s over %zu rates (%g to %g), stiffening %s, generic engine, Jacobian %s\n",
              m.name.c_str(), a.joint.c_str(), rates.size(), rates.front(), rates.back(),
              opt.eval.geometric_stiffening ? "on" : "off",
              cd.points.empty() ? "-" : to_string(cd.points.front().method));
  double min_mac = 1;
  for (size_t k = 0; k < cd.labels.size(); ++k) {
    std::printf("  mode %zu: %s\n", k + 1, cd.labels[k].c_str());
    // Unstable ranges of this mode, as runs of consecutive rates.
    bool in = false;
    double start = 0, last = 0;
    for (const CampbellPoint& p : cd.points) {
      const bool u = p.steady && k < p.modes.size() && p.modes[k].unstable;
      if (p.steady && k < p.mac.size()) min_mac = std::min(min_mac, p.mac[k]);
      if (u && !in) start = p.rate, in = true;
      if (!u && in) std::printf("      unstable from %g to %g\n", start, last), in = false;
      last = p.rate;
    }
    if (in) std::printf("      unstable from %g to %g\n", start, last);
  }
  for (const CampbellPoint& p : cd.points)
    if (!p.steady) std::printf("  rate %g: no steady state (%s)\n", p.rate, p.failure.c_str());
  std::printf("  smallest MAC between consecutive rates: %.4f\nwritten: %s\n", min_mac, csv_path.c_str());
  if (a.no_plot) return kExitOk;

  const char* env_python = std::getenv("KANEGEN_PYTHON");
  const std::string python = (env_python && *env_python) ? env_python : KANEGEN_PYTHON;
  const std::string script = std::string(KANEGEN_SOURCE_DIR) + "/scripts/plot_campbell.py";
  if (access(script.c_str(), R_OK) != 0) {
    std::fprintf(stderr, "error: figure script %s not found (kanegen was built from %s)\n", script.c_str(), KANEGEN_SOURCE_DIR);
    return kExitRunStopped;
  }
  const int rc = run_child({python, script, csv_path, "-o", png_path});
  if (rc == 127) std::fprintf(stderr, "(set KANEGEN_PYTHON to a Python 3 with matplotlib)\n");
  if (rc != 0) {
    std::fprintf(stderr, "error: the figure was not drawn (%s exited %d); the CSV is kept\n", script.c_str(), rc);
    return kExitRunStopped;
  }
  std::printf("written: %s\n", png_path.c_str());
  return kExitOk;
}

}  // namespace

void add_campbell(CLI::App& app, std::function<int()>& run) {
  auto* cmd = app.add_subcommand("campbell", "Campbell diagram: the modes of the steady state of a joint spun at constant "
                                             "rates, followed by MAC (DIR/campbell.csv, DIR/campbell.png)");
  auto a = std::make_shared<CampbellArgs>();
  cmd->add_option("model", a->model, "Model file (YAML)")->required();
  cmd->add_option("--joint", a->joint, "The spun DOF, JOINT.DOF (DOF one of r1 r2 r3 t1 t2 t3)")->required();
  cmd->add_option("--rates", a->rates, "Spin rates FROM:TO:STEP (rad/s, TO included)")->required();
  cmd->add_option("--modes", a->modes, "Modes to follow (the lowest at the first rate)")->check(CLI::PositiveNumber);
  cmd->add_option("--scenario", a->scenario, "Scenario whose profiles set the other prescribed DOFs");
  cmd->add_option("--hold-at", a->hold_at, "Hold the other prescribed DOFs at their values at this time, s (default 0)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--no-stiffening", a->no_stiffening, "Without geometric stiffening");
  cmd->add_flag("--no-plot", a->no_plot, "Write the CSV only");
  cmd->add_option("-o,--out", a->out, "Directory to write campbell.csv and campbell.png into")->required();
  cmd->callback([&run, a] { run = [a] { return run_campbell(*a); }; });
}

}  // namespace kanegen::cli
