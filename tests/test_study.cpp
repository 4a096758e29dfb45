// Work-precision study (kanegen/study/study.hpp and `kanegen study`) on short runs.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "kanegen/model/loader.hpp"
#include "kanegen/study/study.hpp"

namespace {

namespace fs = std::filesystem;
using namespace kanegen;

const std::string kModels = std::string(KANEGEN_SOURCE_DIR) + "/models/";
const std::string kOut = std::string(KANEGEN_TEST_OUTPUT) + "/";
using kanegen::test::CliRun;
CliRun cli(const std::string& args) { return kanegen::test::run_cli(args); }


std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream f(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(f, l);) lines.push_back(l);
  return lines;
}

}  // namespace

TEST_CASE("study: the tip error falls as the tolerance tightens, down to the reference's accuracy", "[study]") {
  const Model m = with_scenario(load_model(kModels + "kane_beam.yaml"), "spin_up_6");
  const MultibodyModel mb = build_multibody(m);
  study::StudyOptions opt;
  // 3 s of the spin-up: the beam already deflects by millimetres (the rate is 0.5 rad/s at 3 s).
  opt.t_end = 3.0;
  opt.output_dt = 0.01;
  opt.repeats = 1;
  const study::Reference ref = study::reference(mb, opt);
  INFO("reference difference " << ref.difference.max << " m");
  // Two methods of different families at 1e-12 and 1e-11 must agree far better than the loosest
  // runs of the study (rtol 1e-4, errors of order 1e-4 of the deflection or more).
  CHECK(ref.difference.max < 1e-8);
  const std::vector<double> tols{1e-4, 1e-6, 1e-8};
  std::vector<study::RunSetup> plan;
  for (const char* method : {"dopri5", "rkf78"})
    for (double t : tols) plan.push_back({method, t});
  const auto runs = study::work_precision(mb, opt, plan, ref);
  REQUIRE(runs.size() == 6);
  for (size_t i = 0; i < runs.size(); ++i) {
    INFO(runs[i].setup.method << " rtol " << runs[i].setup.tolerance << ": max error " << runs[i].max_error);
    REQUIRE(runs[i].completed());
    CHECK(runs[i].max_error >= runs[i].final_error);
    CHECK(runs[i].wall_seconds > 0);
  }
  for (size_t k = 0; k < 2; ++k) {
    const study::RunRecord& loose = runs[3 * k];
    const study::RunRecord& tight = runs[3 * k + 2];
    INFO(loose.setup.method << ": " << loose.max_error << " m at 1e-4, " << tight.max_error << " m at 1e-8");
    // Four decades of tolerance: the global error of a tolerance-proportional method falls by about
    // as much; two decades is the least we accept, unless the error reached the reference's floor.
    CHECK(tight.max_error < std::max(1e-2 * loose.max_error, 10 * ref.difference.max));
    CHECK(tight.stats.steps > loose.stats.steps);
  }
}

TEST_CASE("study: kept frequencies and the rk4 steps around its stability limit", "[study]") {
  const Model m = load_model(kModels + "kane_beam.yaml");
  const MultibodyModel mb = build_multibody(m);
  const study::FrequencyRange f = study::kept_frequencies(mb);
  // kanegen modes: the first bending mode at 3.799 rad/s, the second axial mode (the highest kept) above 2000.
  CHECK(f.lowest == Approx(3.799).epsilon(1e-3));
  CHECK(f.highest > 2000);
  study::StudyOptions opt;
  opt.t_end = 1.0;
  const auto plan = study::default_plan(mb, opt, {1e-6, 1e-8}, true);
  int rk4 = 0;
  for (const auto& s : plan)
    if (s.fixed_step()) {
      ++rk4;
      CHECK(s.tolerance < 1.21 * 2.785 / f.highest);
    }
  CHECK(rk4 == 5);
  CHECK(plan.size() == 3 * 2 + 5);
}

TEST_CASE("study: the full plan's adams-bashforth3 steps, around 0.7237 / omega_max and on the outputs", "[study]") {
  const Model m = load_model(kModels + "kane_beam.yaml");
  const MultibodyModel mb = build_multibody(m);
  study::StudyOptions opt;
  opt.t_end = 1.0;
  opt.output_dt = 0.01;
  opt.eval.axial_dynamics = AxialDynamics::QuasiStatic;  // the axial modes out: omega_max is the third bending mode
  const double omega_max = study::kept_frequencies(mb, opt.eval).highest;
  REQUIRE(omega_max == Approx(65.4).epsilon(1e-2));
  std::vector<double> steps;
  for (const auto& s : study::default_plan(mb, opt, {1e-6}, false))
    if (s.method == "adams-bashforth3") steps.push_back(s.tolerance);
  // Eight factors from 1.2 down, each with its largest step ending on the outputs; 0.95 x 0.7237 / 65.4 = 0.0105 s
  // has the output interval itself as that step.
  CHECK(steps.size() >= 8);
  CHECK(std::is_sorted(steps.rbegin(), steps.rend()));
  for (double h : steps) CHECK(h <= 1.2 * 0.7237 / omega_max * (1 + 1e-12));
  CHECK(std::count(steps.begin(), steps.end(), opt.output_dt) == 1);
}

TEST_CASE("kanegen study writes study.csv and study.png and prints the table", "[study]") {
  const std::string dir = kOut + "study_cli";
  fs::remove_all(dir);
  const CliRun r = cli("study " + kModels + "kane_beam.yaml --scenario spin_up_6 --t-end 0.5 --quick --integrators dopri5,rk4 -o " + dir);
  INFO(r.out);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("stiffness ratio") != std::string::npos);
  CHECK(r.out.find("they differ by") != std::string::npos);
  const auto lines = lines_of(dir + "/study.csv");
  REQUIRE(lines.size() >= 1 + 2 + 5);  // header, two references, at least 5 tolerances of dopri5
  CHECK(lines[0].rfind("role,integrator,rtol,atol,step_s,wall_s,cpu_s,steps,rejected,rhs_evals,max_error_m", 0) == 0);
  int dopri = 0, rk4 = 0;
  for (const std::string& l : lines) {
    if (l.rfind("study,dopri5,", 0) == 0) ++dopri;
    if (l.rfind("study,rk4,", 0) == 0) ++rk4;
  }
  CHECK(dopri == 5);
  CHECK(rk4 == 5);
  CHECK(fs::file_size(dir + "/study.png") > 1000);
}

TEST_CASE("kanegen study --discretisation writes discretisation.csv and .png", "[study]") {
  const std::string dir = kOut + "study_disc";
  fs::remove_all(dir);
  const CliRun r = cli("study " + kModels + "kane_beam.yaml --scenario spin_up_6 --t-end 0.5 --quick --discretisation -o " + dir);
  INFO(r.out);
  REQUIRE(r.status == 0);
  const auto lines = lines_of(dir + "/discretisation.csv");
  REQUIRE(lines.size() >= 1 + 1 + 5);
  CHECK(lines[1].rfind("reference,", 0) == 0);
  CHECK(fs::file_size(dir + "/discretisation.png") > 1000);
}

TEST_CASE("kanegen study: bad input exits 2 and writes nothing", "[study]") {
  const std::string dir = kOut + "study_bad";
  fs::remove_all(dir);
  const CliRun unknown = cli("study " + kModels + "kane_beam.yaml --scenario no_such -o " + dir);
  CHECK(unknown.status == 2);
  CHECK(unknown.out.find("no_such") != std::string::npos);
  const CliRun missing = cli("study " + kModels + "no_such_model.yaml --scenario x -o " + dir);
  CHECK(missing.status == 2);
  // The double pendulum has position sensors only: nothing for the study to measure.
  const CliRun no_sensor = cli("study " + kModels + "double_pendulum.yaml --scenario swing -o " + dir);
  CHECK(no_sensor.status == 2);
  CHECK(no_sensor.out.find("deflection sensor") != std::string::npos);
  const CliRun bad_tol = cli("study " + kModels + "kane_beam.yaml --scenario spin_up_6 --tolerances 0 -o " + dir);
  CHECK(bad_tol.status == 2);
  const CliRun no_dir = cli("study " + kModels + "kane_beam.yaml --scenario spin_up_6");
  CHECK(no_dir.status == 2);
  CHECK_FALSE(fs::exists(dir));
}
