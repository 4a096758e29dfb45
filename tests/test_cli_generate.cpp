// kanegen generate: the code generator behind the command line (files, banner, report), and bad
// input (exit 2, the loader's message, nothing written).
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_run.hpp"
#include "kanegen/model/loader.hpp"

namespace {

namespace fs = std::filesystem;
using Run = kanegen::test::CliRun;
Run run(const std::string& args) { return kanegen::test::run_cli(args); }


std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

// A fresh folder under the tests' output folder.
fs::path fresh(const std::string& name) {
  const fs::path dir = fs::path(KANEGEN_TEST_OUTPUT) / name;
  fs::remove_all(dir);
  return dir;
}

}  // namespace

TEST_CASE("kanegen generate writes the model's code with its banner and the report", "[cli]") {
  const std::string model = std::string(KANEGEN_SOURCE_DIR) + "/models/double_pendulum.yaml";
  const fs::path out = fresh("cli_generate") / "double_pendulum";
  const Run r = run("generate " + model + " --out " + out.string() + " --report");
  INFO(r.out);
  REQUIRE(r.status == 0);
  CHECK(has(r.out, "kinematics: "));
  CHECK(has(r.out, "all present"));  // the --report table
  // The banner names the model and the content hash the runtime's loader computes for the file.
  const std::string hash = kanegen::load_model(model).content_hash;
  REQUIRE(hash.size() == 64);
  for (const char* file :
       {"kinematics.hpp", "kinematics.cpp", "dynamics_impl.hpp", "dynamics.cpp", "dynamics_dual.cpp", "registry.cpp"}) {
    INFO(file);
    REQUIRE(fs::exists(out / file));
    const std::string text = read(out / file);
    CHECK(text.rfind("// GENERATED FILE", 0) == 0);
    CHECK(has(text, "// Model: double_pendulum\n"));
    CHECK(has(text, "// Model content hash (SHA-256): " + hash + "\n"));
    CHECK(has(text, "// Generator: kanegen_gen "));
    CHECK(has(text, "sympy "));
    CHECK(has(text, "namespace kanegen::generated::double_pendulum"));
  }
  // Only the generated files: the staging folder the files were written to is gone.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(out.parent_path())) entries += e.path().filename() != "double_pendulum";
  CHECK(entries == 0);
}

TEST_CASE("kanegen generate on bad input: exit 2, the loader's message, no output", "[cli]") {
  const fs::path base = fresh("cli_generate_bad");
  const fs::path out = base / "nested" / "code";
  const std::string bad = std::string(KANEGEN_TEST_DATA) + "/models/bad/unknown_key_typo.yaml";
  const Run r = run("generate " + bad + " --out " + out.string());
  INFO(r.out);
  CHECK(r.status == 2);
  CHECK(has(r.out, "unknown_key_typo.yaml:"));
  CHECK(has(r.out, "did you mean"));
  CHECK_FALSE(fs::exists(base));  // not even the folders that would have held it

  const std::string model = std::string(KANEGEN_SOURCE_DIR) + "/models/double_pendulum.yaml";
  const Run s = run("generate " + model + " --scenario no_such --out " + out.string());
  CHECK(s.status == 2);
  CHECK(has(s.out, "no_such"));
  CHECK_FALSE(fs::exists(base));
  CHECK(run("generate /nonexistent/model.yaml --out " + out.string()).status == 2);
  CHECK_FALSE(fs::exists(base));

  // --out naming a file: refused, the file left alone.
  fs::create_directories(base);
  const fs::path file = base / "a_file";
  std::ofstream(file) << "keep\n";
  const Run f = run("generate " + model + " --out " + file.string());
  CHECK(f.status == 2);
  CHECK(has(f.out, "must be a folder"));
  CHECK(read(file) == "keep\n");
  CHECK(run("generate " + model).status == 2);  // --out is required
}
