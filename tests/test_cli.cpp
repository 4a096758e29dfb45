// The command line as a user meets it: exit status, messages, and no partial output on bad input.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "cli_run.hpp"

namespace {

using Run = kanegen::test::CliRun;
Run run(const std::string& args) { return kanegen::test::run_cli(args); }

bool exists(const std::string& path) { return std::ifstream(path).good(); }

const std::string kModels = std::string(KANEGEN_SOURCE_DIR) + "/models/";
const std::string kOut = std::string(KANEGEN_TEST_OUTPUT) + "/";

}  // namespace

TEST_CASE("kanegen check and modes on a bundled model", "[cli]") {
  const Run c = run("check " + kModels + "kane_beam.yaml");
  CHECK(c.status == 0);
  CHECK(c.out.find("tree array") != std::string::npos);
  const Run m = run("modes " + kModels + "kane_beam.yaml");
  CHECK(m.status == 0);
  CHECK(m.out.find("3.79905") != std::string::npos);  // first bending frequency, 3.80 rad/s
  const Run h = run("simulate --help");
  CHECK(h.status == 0);
  CHECK(h.out.find("--scenario") != std::string::npos);
}

TEST_CASE("bad input: exit status 2, a located message, nothing written", "[cli]") {
  const std::string bad = std::string(KANEGEN_TEST_DATA) + "/models/bad/";
  const std::string csv = kOut + "bad_input.csv";
  std::remove(csv.c_str());
  const Run r = run("simulate " + bad + "unknown_key_typo.yaml --out " + csv);
  CHECK(r.status == 2);
  CHECK(r.out.find("unknown_key_typo.yaml:") != std::string::npos);
  CHECK(r.out.find("did you mean") != std::string::npos);
  CHECK_FALSE(exists(csv));
  CHECK_FALSE(exists(kOut + "bad_input.partial.csv"));
  CHECK(run("check /nonexistent/model.yaml").status == 2);
  CHECK(run("simulate " + kModels + "kane_beam.yaml --scenario no_such --out " + csv).status == 2);
  CHECK_FALSE(exists(csv));
  CHECK(run("simulate " + kModels + "kane_beam.yaml --rtol -1 --out " + csv).status == 2);
}

TEST_CASE("a run that stops keeps its rows in a partial file and exits 1", "[cli]") {
  const std::string csv = kOut + "diverging.csv";
  std::remove(csv.c_str());
  // Without stiffening the beam diverges once spun above 3.8 rad/s; a tight deflection limit stops it early.
  const Run r = run("simulate " + kModels + "kane_beam.yaml --scenario spin_up_6_no_stiffening --t-end 8 --deflection-limit 0.01 "
                    "--rtol 1e-6 --atol 1e-8 --quiet --out " + csv);
  CHECK(r.status == 1);
  CHECK(r.out.find("small-deformation assumption violated at t =") != std::string::npos);
  CHECK_FALSE(exists(csv));
  const std::string partial = kOut + "diverging.partial.csv";
  REQUIRE(exists(partial));
  std::ifstream in(partial);
  std::string header, last, line;
  std::getline(in, header);
  CHECK(header.rfind("t,", 0) == 0);
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) {
      last = line;
      break;
    }
    ++rows;
  }
  CHECK(rows > 10);
  CHECK(last.find("# failed:") == 0);
}

TEST_CASE("kanegen eval prints b, f and the energies for a state file", "[cli]") {
  const std::string state = kOut + "state.json";
  {
    std::ofstream s(state);
    s << R"({"t": 2.0, "q": {"beam.bending12_1": 0.01, "beam.axial_1": 1e-4}, "y": {"beam.bending12_1": 0.1}})";
  }
  const Run r = run("eval " + kModels + "kane_beam.yaml --scenario spin_up_6 --state " + state + " --json");
  CHECK(r.status == 0);
  CHECK(r.out.find("\"b\": [") != std::string::npos);
  CHECK(r.out.find("\"kinetic_energy\"") != std::string::npos);
  {
    std::ofstream s(state);
    s << R"({"t": 2.0, "q": {"beam.no_such_mode": 0.01}})";
  }
  const Run bad = run("eval " + kModels + "kane_beam.yaml --state " + state);
  CHECK(bad.status == 2);
  CHECK(bad.out.find("q.beam.no_such_mode") != std::string::npos);
}

TEST_CASE("kanegen eval --json: b, f and the energies of the double pendulum against its closed form", "[cli]") {
  // Two uniform rods (m = 1 kg, l = 1 m, centre c = l/2, I = the model's m l^2/12) on revolute
  // joints about y, angles th1 absolute and th2 relative, n1 turned from +x towards -z by a positive
  // angle. Lagrange's equations give b y' = f with h = m l c sin th2:
  //   b11 = 2 I + m c^2 + m (l^2 + c^2 + 2 l c cos th2), b12 = I + m (c^2 + l c cos th2), b22 = I + m c^2
  //   f1 = g m (c cos th1 + l cos th1 + c cos(th1 + th2)) + h (2 w1 w2 + w2^2)
  //   f2 = g m c cos(th1 + th2) - h w1^2
  // T = y^T b y / 2 and V = -g m (c sin th1 + l sin th1 + c sin(th1 + th2)).
  const double th1 = 0.7, th2 = -0.4, w1 = 1.3, w2 = -0.6;
  const std::string state = kOut + "state_pendulum.json";
  {
    std::ofstream s(state);
    s << "{\"t\": 0.25, \"q\": {\"shoulder.r2\": " << th1 << ", \"elbow.r2\": " << th2
      << "}, \"y\": {\"shoulder.r2\": " << w1 << ", \"elbow.r2\": " << w2 << "}}";
  }
  const Run r = run("eval " + kModels + "double_pendulum.yaml --state " + state + " --json");
  REQUIRE(r.status == 0);
  const YAML::Node j = YAML::Load(r.out);  // JSON is YAML
  const double m = 1.0, l = 1.0, c = 0.5, I = 0.0833333333333333, g = 9.81;
  const double h = m * l * c * std::sin(th2);
  const double b11 = 2 * I + m * c * c + m * (l * l + c * c + 2 * l * c * std::cos(th2));
  const double b12 = I + m * (c * c + l * c * std::cos(th2)), b22 = I + m * c * c;
  const double f1 = g * m * (c * std::cos(th1) + l * std::cos(th1) + c * std::cos(th1 + th2)) + h * (2 * w1 * w2 + w2 * w2);
  const double f2 = g * m * c * std::cos(th1 + th2) - h * w1 * w1;
  const double T = 0.5 * (b11 * w1 * w1 + 2 * b12 * w1 * w2 + b22 * w2 * w2);
  const double V = -g * m * (c * std::sin(th1) + l * std::sin(th1) + c * std::sin(th1 + th2));
  // A few dozen operations each, in another order than the engine's: 100 eps of the scale.
  const double tol = 100 * 2.2e-16;
  const double b_scale = b11, f_scale = std::abs(f1) + std::abs(f2) + b11 * (w1 * w1 + w2 * w2);
  CHECK(j["b"][0][0].as<double>() == Approx(b11).margin(tol * b_scale));
  CHECK(j["b"][0][1].as<double>() == Approx(b12).margin(tol * b_scale));
  CHECK(j["b"][1][0].as<double>() == Approx(b12).margin(tol * b_scale));
  CHECK(j["b"][1][1].as<double>() == Approx(b22).margin(tol * b_scale));
  CHECK(j["f"][0].as<double>() == Approx(f1).margin(tol * f_scale));
  CHECK(j["f"][1].as<double>() == Approx(f2).margin(tol * f_scale));
  CHECK(j["kinetic_energy"].as<double>() == Approx(T).margin(tol * T));
  CHECK(j["potential_energy"].as<double>() == Approx(V).margin(tol * std::abs(V)));
  CHECK(j["strain_energy"].as<double>() == 0.0);
  CHECK(j["speeds"][0].as<std::string>() == "shoulder.r2");
}

TEST_CASE("kanegen simulate: Ctrl-C stops the run cleanly, exit 1, the partial file says why", "[cli]") {
  namespace fs = std::filesystem;
  const std::string csv = kOut + "interrupted.csv", partial = kOut + "interrupted.partial.csv";
  fs::remove(csv);
  fs::remove(partial);
  // A run long enough to be interrupted: rkf78 at rtol 1e-12 over the 30 s spin-up.
  const std::string model = kModels + "space_manipulator.yaml";
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    execl(KANEGEN_CLI, KANEGEN_CLI, "simulate", model.c_str(), "--scenario", "spin_up", "--out", csv.c_str(),
          "--integrator", "rkf78", "--rtol", "1e-12", "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until rows are written (the writer flushes at least once a second), then interrupt.
  bool running = false;
  for (int i = 0; i < 600 && !running; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    running = fs::exists(partial) && fs::file_size(partial) > 1000;
  }
  REQUIRE(running);
  kill(pid, SIGINT);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  CHECK_FALSE(fs::exists(csv));
  std::ifstream in(partial);
  std::string line, last;
  while (std::getline(in, line)) last = line;
  CHECK(last.find("# failed: stopped on request at t = ") == 0);
}

TEST_CASE("every bad model file: kanegen check exits 2 and names the file and line", "[cli]") {
  const std::string dir = std::string(KANEGEN_TEST_DATA) + "/models/bad/";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const std::string name = entry.path().filename().string();
    const Run r = run("check " + entry.path().string());
    INFO(name << ": " << r.out);
    CHECK(r.status == 2);
    CHECK(r.out.find("error: ") == 0);
    CHECK(r.out.find(name + ":") != std::string::npos);  // file, then line and column
    CHECK(r.out.find("expected") != std::string::npos);
  }
  CHECK(files >= 70);
}

TEST_CASE("kanegen eval and simulate with the generated engine, or a refusal with exit 2", "[cli]") {
  const std::string state = kOut + "state_engine.json";
  {
    std::ofstream s(state);
    s << R"({"t": 2.0, "q": {"beam.bending12_1": 0.01}, "y": {"beam.bending12_1": 0.1}})";
  }
  const Run gen = run("eval " + kModels + "kane_beam.yaml --scenario spin_up_6 --state " + state + " --engine generated");
  CHECK(gen.status == 0);
  CHECK(gen.out.find("b =") != std::string::npos);
  const Run sim = run("simulate " + kModels + "double_pendulum.yaml --scenario swing --t-end 0.5 --quiet --engine generated --out " +
                      kOut + "engine_pendulum.csv");
  CHECK(sim.status == 0);
  CHECK(sim.out.find("generated engine") != std::string::npos);
  const std::string out = kOut + "engine_refused.csv";
  std::filesystem::remove(out);
  const Run refused = run("simulate " + std::string(KANEGEN_TEST_DATA) + "/models/good/minimal.yaml --engine generated --quiet --out " + out);
  CHECK(refused.status == 2);
  CHECK(refused.out.find("no generated code for model") != std::string::npos);
  CHECK_FALSE(exists(out));
  CHECK_FALSE(exists(kOut + "engine_refused.partial.csv"));
}
