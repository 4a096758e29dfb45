// kanegen generate MODEL --out DIR: the code generator (generator/kanegen_gen) on one model file.
//
// The model is loaded here first, so a bad file exits 2 with the loader's message before anything
// is written. The generator then writes into a fresh folder next to DIR, and its files are moved
// into DIR only when it succeeds: a failed run leaves no partial output.
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "cli_common.hpp"

namespace kanegen::cli {

namespace fs = std::filesystem;

namespace {

struct GenerateArgs {
  std::string model, out, scenario;
  bool report = false;
};

// Where the generator package and its templates are: an installed kanegen finds them under
// <prefix>/share/kanegen (KANEGEN_DATA_FROM_BIN is that folder relative to the executable's);
// a kanegen in a build tree uses the source tree it was built from.
struct GeneratorLocation {
  fs::path generator_dir;  // holds the kanegen_gen package (PYTHONPATH)
  fs::path template_dir;
};

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the kanegen executable (/proc/self/exe): " + ec.message());
  return exe.parent_path();
}

GeneratorLocation locate_generator(const fs::path& exe_dir) {
  const fs::path installed = (exe_dir / KANEGEN_DATA_FROM_BIN).lexically_normal();
  if (fs::exists(installed / "generator" / "kanegen_gen" / "__main__.py"))
    return {installed / "generator", installed / "templates"};
  const fs::path source = KANEGEN_SOURCE_DIR;
  if (fs::exists(source / "generator" / "kanegen_gen" / "__main__.py")) return {source / "generator", source / "templates"};
  throw std::runtime_error("the code generator (kanegen_gen) is in neither " + (installed / "generator").string() + " nor " +
                           (source / "generator").string());
}

int run_generate(const GenerateArgs& a) {
  (void)load(a.model, a.scenario);  // throws ModelError (exit 2) for a bad file or scenario

  const fs::path exe_dir = executable_dir();
  const GeneratorLocation loc = locate_generator(exe_dir);
  const fs::path export_tool = exe_dir / "kanegen-export";
  if (!fs::exists(export_tool)) throw std::runtime_error("kanegen-export not found next to kanegen: " + export_tool.string());

  fs::path out = fs::absolute(a.out).lexically_normal();
  if (!out.has_filename()) out = out.parent_path();  // "dir/" names dir
  if (fs::exists(out) && !fs::is_directory(out))
    throw std::invalid_argument(out.string() + ": --out must be a folder (it is a file)");
  // The outermost folder this run creates: removed again if the generator fails.
  fs::path created = out;
  while (!fs::exists(created.parent_path())) created = created.parent_path();
  if (fs::exists(created)) created.clear();
  std::error_code ec;
  fs::create_directories(out.parent_path(), ec);
  if (ec) throw std::invalid_argument(out.parent_path().string() + ": cannot create the output folder: " + ec.message());
  std::string tmpl = (out.parent_path() / ".kanegen-generate-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) {
    const int err = errno;
    if (!created.empty()) fs::remove_all(created, ec);
    throw std::invalid_argument(out.parent_path().string() + ": cannot write there: " + std::strerror(err));
  }
  const fs::path staging = tmpl;

  std::vector<std::string> argv = {KANEGEN_PYTHON, "-m", "kanegen_gen", "generate", fs::absolute(a.model).string(),
                                   "--out", staging.string(), "--export-tool", export_tool.string()};
  if (!a.scenario.empty()) argv.insert(argv.end(), {"--scenario", a.scenario});
  if (a.report) argv.push_back("--report");
  int rc = kExitRunStopped;
  try {
    rc = run_child(argv, {{"PYTHONPATH", loc.generator_dir.string()},
                          {"KANEGEN_TEMPLATES", loc.template_dir.string()},
                          {"PYTHONHASHSEED", "0"}});
    if (rc == 0) {
      fs::create_directories(out);
      for (const auto& entry : fs::directory_iterator(staging)) fs::rename(entry.path(), out / entry.path().filename());
    }
  } catch (...) {
    fs::remove_all(staging, ec);
    if (!created.empty()) fs::remove_all(created, ec);
    throw;
  }
  fs::remove_all(staging, ec);
  if (rc != 0 && !created.empty()) fs::remove_all(created, ec);
  if (rc == 0) std::printf("written: %s\n", out.string().c_str());
  return rc;
}

}  // namespace

void add_generate(CLI::App& app, std::function<int()>& run) {
  auto* cmd = app.add_subcommand("generate", "Generate specialised C++ (kinematics, partial velocities, b and f) for a model "
                                             "file with the code generator");
  auto a = std::make_shared<GenerateArgs>();
  cmd->add_option("model", a->model, "Model file (YAML)")->required();
  cmd->add_option("--out", a->out, "Folder for the generated sources (kinematics, dynamics, registry)")->required();
  cmd->add_option("--scenario", a->scenario, "Scenario of the model file to generate for");
  cmd->add_flag("--report", a->report, "Print each output's operation count against an everything-present generation");
  cmd->callback([&run, a] { run = [a] { return run_generate(*a); }; });
}

}  // namespace kanegen::cli
