// kanegen eval MODEL --state STATE.json: b, f, energies and the speed order at one state, so that
// anyone can cross-check the equations of motion.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "cli_common.hpp"
#include "kanegen/engine/multibody.hpp"
#include "kanegen/engine/simulation.hpp"
#include "kanegen/model/errors.hpp"

namespace kanegen::cli {

namespace {

SourceLocation at(const std::string& file, const YAML::Node& n, const std::string& key) {
  SourceLocation w;
  w.file = file;
  w.line = n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
  w.column = n.Mark().column >= 0 ? n.Mark().column + 1 : 0;
  w.key_path = key;
  return w;
}

double number(const std::string& file, const YAML::Node& n, const std::string& key) {
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
    throw ModelError(at(file, n, key), "not a finite number", "a number");
  return v;
}

// Fills `out` (defaults already in it) from a list of numbers or a map name -> number.
void read_vector(const std::string& file, const YAML::Node& n, const std::string& key,
                 const std::vector<std::string>& names, Eigen::VectorXd& out) {
  if (n.IsSequence()) {
    if (n.size() != names.size())
      throw ModelError(at(file, n, key), "has " + std::to_string(n.size()) + " entries",
                       std::to_string(names.size()) + " (in the order `kanegen check` prints)");
    for (size_t i = 0; i < names.size(); ++i) out[i] = number(file, n[i], key + "[" + std::to_string(i) + "]");
  } else if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string name = kv.first.as<std::string>();
      size_t i = 0;
      while (i < names.size() && names[i] != name) ++i;
      if (i == names.size()) {
        std::string all;
        for (const auto& s : names) all += (all.empty() ? "" : ", ") + s;
        throw ModelError(at(file, kv.first, key + "." + name), "unknown name", "one of: " + all);
      }
      out[i] = number(file, kv.second, key + "." + name);
    }
  } else {
    throw ModelError(at(file, n, key), "wrong type", "a list of numbers or a map from names to numbers");
  }
}

template <class Vector>
void print_json_vector(const Vector& v) {
  std::printf("[");
  for (Eigen::Index i = 0; i < v.size(); ++i) std::printf("%s%.17g", i ? ", " : "", v[i]);
  std::printf("]");
}

int run_eval(const std::string& model_path, const std::string& state_path, const std::string& scenario, bool json,
             bool no_stiffening, const std::string& engine) {
  const Model m = load(model_path, scenario);
  const MultibodyModel mb = build_multibody(m);
  YAML::Node st;
  try {
    st = YAML::LoadFile(state_path);
  } catch (const YAML::BadFile&) {
    SourceLocation w;
    w.file = state_path;
    throw ModelError(w, "cannot read the state file", "a readable JSON (or YAML) file");
  } catch (const YAML::Exception& e) {
    SourceLocation w;
    w.file = state_path;
    w.line = e.mark.line + 1;
    w.column = e.mark.column + 1;
    throw ModelError(w, "syntax error: " + e.msg, "JSON");
  }
  if (!st.IsMap()) throw ModelError(at(state_path, st, ""), "the state is not an object", "{\"t\": ..., \"q\": ..., \"y\": ...}");
  double t = 0;
  Eigen::VectorXd q = mb.q0, y = mb.y0;
  std::vector<std::string> ynames;
  for (int i = 0; i < mb.ny; ++i) ynames.push_back(mb.speeds[mb.free_speeds[i]].name);
  for (const auto& kv : st) {
    const std::string key = kv.first.as<std::string>();
    if (key == "t")
      t = number(state_path, kv.second, "t");
    else if (key == "q")
      read_vector(state_path, kv.second, "q", mb.coord_names, q);
    else if (key == "y")
      read_vector(state_path, kv.second, "y", ynames, y);
    else
      throw ModelError(at(state_path, kv.first, key), "unknown key", "t, q or y");
  }
  EvalOptions opt = scenario_options(m, scenario).eval;
  if (no_stiffening) opt.geometric_stiffening = false;
  const std::unique_ptr<Evaluator> ev = make_evaluator(mb, engine_from_string(engine));
  ev->evaluate(t, q, y, opt);
  const EvaluationView& d = ev->view();
  const Energies& e = *d.energies;
  if (json) {
    std::printf("{\n  \"t\": %.17g,\n  \"speeds\": [", t);
    for (int i = 0; i < mb.ny; ++i) std::printf("%s\"%s\"", i ? ", " : "", ynames[i].c_str());
    std::printf("],\n  \"coordinates\": [");
    for (int i = 0; i < mb.nq; ++i) std::printf("%s\"%s\"", i ? ", " : "", mb.coord_names[i].c_str());
    std::printf("],\n  \"b\": [");
    for (int i = 0; i < mb.ny; ++i) {
      std::printf("%s\n    ", i ? "," : "");
      print_json_vector(d.b.row(i).transpose());
    }
    std::printf("],\n  \"f\": ");
    print_json_vector(d.f);
    std::printf(",\n  \"kinetic_energy\": %.17g,\n  \"strain_energy\": %.17g,\n  \"potential_energy\": %.17g\n}\n",
                e.kinetic, e.strain, e.potential);
  } else {
    std::printf("t = %.17g s\nspeeds y (row/column order of b and f):\n", t);
    for (int i = 0; i < mb.ny; ++i) std::printf("  %3d %s = %.17g\n", i, ynames[i].c_str(), y[i]);
    std::printf("b =\n");
    for (int i = 0; i < mb.ny; ++i) {
      for (int j = 0; j < mb.ny; ++j) std::printf(" %23.16e", d.b(i, j));
      std::printf("\n");
    }
    std::printf("f =\n");
    for (int i = 0; i < mb.ny; ++i) std::printf(" %23.16e\n", d.f[i]);
    std::printf("kinetic energy %.17g J\nstrain energy %.17g J\npotential energy %.17g J\n", e.kinetic, e.strain,
                e.potential);
  }
  return kExitOk;
}

}  // namespace

void add_eval(CLI::App& app, std::function<int()>& run) {
  auto* cmd = app.add_subcommand("eval", "Print b, f, the energies and the speed order at a given state");
  auto path = std::make_shared<std::string>();
  auto state = std::make_shared<std::string>();
  auto scenario = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto nostiff = std::make_shared<bool>(false);
  auto engine = std::make_shared<std::string>("generic");
  cmd->add_option("model", *path, "Model file (YAML)")->required();
  cmd->add_option("--state", *state,
                  "State file (JSON): {\"t\": s, \"q\": {name: value} or [..], \"y\": {name: value} or [..]}; "
                  "missing entries take the model's initial values")
      ->required();
  cmd->add_option("--scenario", *scenario, "Apply this scenario (its profiles) first");
  cmd->add_flag("--json", *json, "Print JSON");
  cmd->add_flag("--no-stiffening", *nostiff, "Leave out geometric stiffening");
  cmd->add_option("--engine", *engine, "generic (default) or generated (the code generated for this model file)")
      ->check(CLI::IsMember({"generic", "generated"}));
  cmd->callback([&run, path, state, scenario, json, nostiff, engine] {
    run = [=] { return run_eval(*path, *state, *scenario, *json, *nostiff, *engine); };
  });
}

}  // namespace kanegen::cli
