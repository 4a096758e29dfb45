// kanegen plot RUN.csv [--columns a,b] [--title T] -o FIG.png: draw a run with scripts/plot_run.py.
// The figure code is Python (matplotlib); this subcommand only finds the interpreter and the script
// (KANEGEN_PYTHON, KANEGEN_SOURCE_DIR: compile definitions of the kanegen target) and runs it
// without a shell, so titles and paths need no quoting.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"

namespace kanegen::cli {

namespace {

struct PlotArgs {
  std::vector<std::string> runs;
  std::string columns, labels, title, out;
};

bool readable(const std::string& path) { return access(path.c_str(), R_OK) == 0; }

// plot_run.py reads <stem>.partial.csv when RUN.csv is missing (a run that stopped early).
bool run_exists(const std::string& path) {
  if (readable(path)) return true;
  const std::string ext = ".csv";
  if (path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0)
    return readable(path.substr(0, path.size() - ext.size()) + ".partial.csv");
  return false;
}

int run_plot(const PlotArgs& a) {
  for (const std::string& r : a.runs)
    if (!run_exists(r)) {
      std::fprintf(stderr, "error: %s: no such run file (nor a .partial.csv of it)\n", r.c_str());
      return kExitBadInput;
    }
  const char* env_python = std::getenv("KANEGEN_PYTHON");
  const std::string python = (env_python && *env_python) ? env_python : KANEGEN_PYTHON;
  const std::string script = std::string(KANEGEN_SOURCE_DIR) + "/scripts/plot_run.py";
  if (!readable(script)) {
    std::fprintf(stderr, "error: figure script %s not found (kanegen was built from %s)\n", script.c_str(),
                 KANEGEN_SOURCE_DIR);
    return kExitRunStopped;
  }
  std::vector<std::string> args{python, script};
  args.insert(args.end(), a.runs.begin(), a.runs.end());
  if (!a.columns.empty()) args.insert(args.end(), {"--columns", a.columns});
  if (!a.labels.empty()) args.insert(args.end(), {"--labels", a.labels});
  if (!a.title.empty()) args.insert(args.end(), {"--title", a.title});
  args.insert(args.end(), {"-o", a.out});
  const int rc = run_child(args);
  if (rc == 127) std::fprintf(stderr, "(set KANEGEN_PYTHON to a Python 3 with matplotlib)\n");
  // plot_run.py (argparse) exits 2 for bad arguments or an unknown column: bad input, as everywhere.
  if (rc == 0) return kExitOk;
  return rc == 2 ? kExitBadInput : kExitRunStopped;
}

}  // namespace

void add_plot(CLI::App& app, std::function<int()>& run) {
  auto* cmd = app.add_subcommand("plot", "Draw columns of run CSVs against time as a PNG (scripts/plot_run.py, "
                                         "matplotlib); a stopped run (.partial.csv) is drawn up to its stop");
  auto a = std::make_shared<PlotArgs>();
  cmd->add_option("runs", a->runs, "Run CSV file(s) written by kanegen simulate")->required();
  cmd->add_option("--columns", a->columns, "Comma-separated columns (default: the deflection sensors' u2, u3)");
  cmd->add_option("--labels", a->labels, "Comma-separated legend labels, one per run");
  cmd->add_option("--title", a->title, "Figure title");
  cmd->add_option("-o,--out", a->out, "PNG file to write")->required();
  cmd->callback([&run, a] { run = [a] { return run_plot(*a); }; });
}

}  // namespace kanegen::cli
