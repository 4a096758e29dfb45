// Embedding kanegen: one model's generated code and the runtime, from the installed package.
//
// The build (CMakeLists.txt) generated this model's code with kanegen_generate_model() and compiled
// it in; KANEGEN_EMBED_HEADER, KANEGEN_EMBED_NAMESPACE and KANEGEN_EMBED_MODEL_FILE say which model.
// The program
//   1. loads the model file and builds the runtime's model data (modal data of every beam),
//   2. evaluates b and f once with the generated class itself, and once with the generic engine,
//   3. integrates a scenario with simulate(), the generated engine forming b and f,
//   4. prints the sensors at the end and the run's summary (and, unless --no-generic, the same run
//      with the generic engine, so the two can be compared).
//
// Usage: kanegen_embed [--scenario NAME] [--t-end T] [--out-dir DIR] [--no-generic]
//   default scenario: the model file's first one; CSV output: DIR/<model>.<engine>.csv
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kanegen/engine/multibody.hpp"
#include "kanegen/engine/simulation.hpp"
#include "kanegen/model/errors.hpp"
#include "kanegen/model/loader.hpp"
#include "kanegen/output/csv_observer.hpp"
#include KANEGEN_EMBED_HEADER

namespace generated = kanegen::generated::KANEGEN_EMBED_NAMESPACE;

namespace {

struct Args {
  std::string scenario, out_dir = ".";
  double t_end = 0;  // 0: the scenario's
  bool generic = true;
};

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--scenario" && has_value) {
      a.scenario = argv[++i];
    } else if (arg == "--t-end" && has_value) {
      a.t_end = std::stod(argv[++i]);
    } else if (arg == "--out-dir" && has_value) {
      a.out_dir = argv[++i];
    } else if (arg == "--no-generic") {
      a.generic = false;
    } else {
      std::fprintf(stderr, "usage: %s [--scenario NAME] [--t-end T] [--out-dir DIR] [--no-generic]\n", argv[0]);
      return false;
    }
  }
  return true;
}

struct Run {
  kanegen::SimulationSummary summary;
  std::vector<double> final_row;
};

// A run written to a CSV file (an observer; a run that stops keeps <stem>.partial.csv), the last
// output row kept by a second observer.
Run run(const kanegen::MultibodyModel& mb, const kanegen::SimulationOptions& opt, kanegen::Engine engine,
        const std::string& out_dir) {
  const std::unique_ptr<kanegen::Evaluator> ev = kanegen::make_evaluator(mb, engine);
  kanegen::CsvObserver csv(out_dir + "/" + mb.name + "." + kanegen::to_string(engine) + ".csv");
  Run r;
  kanegen::FunctionObserver last([&r](const kanegen::OutputSample& s) {
    r.final_row = s.row;
    return true;
  });
  r.summary = kanegen::simulate(*ev, opt, {&csv, &last});
  const kanegen::IntegrationStats& st = r.summary.result.stats;
  std::printf("%s engine: %s at t = %.6g s; steps %ld, rejected %ld, evaluations %ld, wall %.3f s; "
              "energy balance error %.3e J of %.3e J; max deflection/length %.3e\n",
              kanegen::to_string(engine), kanegen::to_string(r.summary.result.status), r.summary.result.t_reached,
              st.steps, st.rejected, st.rhs_evals, st.wall_seconds, r.summary.energy_error, r.summary.energy_scale,
              r.summary.max_relative_deflection);
  if (r.summary.result.status != kanegen::IntegrationStatus::Completed)
    std::printf("  stopped: %s\n", r.summary.diagnosis().c_str());
  return r;
}

int embed_main(const Args& args) {
  // 1. Model file -> runtime model data. The file must be the one the code was generated from:
  //    the generated engine is found by the file's content hash.
  kanegen::Model model = kanegen::load_model(KANEGEN_EMBED_MODEL_FILE);
  std::string scenario_name = args.scenario;
  if (scenario_name.empty() && !model.scenarios.empty()) scenario_name = model.scenarios.front().name;
  if (!scenario_name.empty()) model = kanegen::with_scenario(model, scenario_name);
  const kanegen::MultibodyModel mb = kanegen::build_multibody(model);
  std::printf("model %s (%s), scenario %s: %zu bodies, %d coordinates, %d free speeds, %d prescribed\n",
              model.name.c_str(), model.file.c_str(), scenario_name.empty() ? "(none)" : scenario_name.c_str(),
              mb.bodies.size(), mb.nq, mb.ny, mb.np);

  // The scenario's run options: end time, output interval, integrator, tolerances, stiffening.
  kanegen::SimulationOptions opt = kanegen::scenario_options(model, scenario_name);
  if (args.t_end > 0) opt.t_end = args.t_end;
  opt.output_dt = std::min(opt.output_dt, opt.t_end);
  const kanegen::EvalOptions& eval = opt.eval;

  // 2. The generated class used directly: construction checks that `mb` has the structure the code
  //    was generated for; evaluate() allocates nothing, so it can sit in a control loop.
  const generated::GeneratedModel gen(mb);
  generated::Dynamics dyn(gen);
  const Eigen::VectorXd q = mb.q0, y = mb.y0;
  const double t0 = 0.5 * opt.t_end;  // mid-run, so prescribed motions are not at rest
  gen.evaluate(t0, q.data(), y.data(), eval, dyn);
  kanegen::GenericEvaluator generic(mb);
  generic.evaluate(t0, q, y, eval);
  // Same equations, two codes: they differ by rounding only, so relative to the norm ~1e-15.
  const double db = (dyn.b - generic.view().b).norm() / std::max(generic.view().b.norm(), 1e-300);
  const double df = (dyn.f - generic.view().f).norm() / std::max(generic.view().f.norm(), 1e-300);
  std::printf("generated evaluation at t = %g s (initial q, y): |b| = %.6e, |f| = %.6e, kinetic energy %.6e J\n", t0,
              dyn.b.norm(), dyn.f.norm(), dyn.kinetic);
  std::printf("generated vs generic: relative difference of b %.3e, of f %.3e\n", db, df);

  // 3. A run with the generated engine (make_evaluator() finds it in kanegen::GeneratedRegistry).
  const Run g = run(mb, opt, kanegen::Engine::Generated, args.out_dir);

  // 4. The sensors at the end of the run.
  const std::vector<std::string> columns = kanegen::output_columns(mb);
  std::vector<int> sensor_columns;
  for (size_t c = 0; c < columns.size(); ++c)
    for (const auto& s : mb.sensors)
      if (columns[c].rfind(s.name + ".", 0) == 0) sensor_columns.push_back(static_cast<int>(c));
  auto print_sensors = [&](const Run& r, const char* what) {
    if (r.final_row.size() != columns.size()) return;
    std::printf("%s at t = %.6g s:", what, r.final_row[0]);
    if (sensor_columns.empty()) std::printf(" (the model has no sensors)");
    for (int c : sensor_columns) std::printf(" %s = %.9e", columns[c].c_str(), r.final_row[c]);
    std::printf("\n");
  };
  print_sensors(g, "sensors, generated engine,");
  if (!args.generic) return g.summary.result.status == kanegen::IntegrationStatus::Completed ? 0 : 1;

  const Run r = run(mb, opt, kanegen::Engine::Generic, args.out_dir);
  print_sensors(r, "sensors, generic engine,  ");
  // The largest difference of the final sensor values, relative to the largest sensor value.
  double diff = 0, scale = 0;
  if (g.final_row.size() == columns.size() && r.final_row.size() == columns.size())
    for (int c : sensor_columns) {
      diff = std::max(diff, std::abs(g.final_row[c] - r.final_row[c]));
      scale = std::max(scale, std::abs(r.final_row[c]));
    }
  if (!sensor_columns.empty()) std::printf("generated vs generic run: final sensors differ by %.3e (relative %.3e)\n", diff, scale > 0 ? diff / scale : 0.0);
  const bool ok = g.summary.result.status == kanegen::IntegrationStatus::Completed &&
                  r.summary.result.status == kanegen::IntegrationStatus::Completed;
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    Args args;
    if (!parse(argc, argv, args)) return 2;
    return embed_main(args);
  } catch (const kanegen::ModelError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {  // a bad number (--t-end), a model without generated code
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
