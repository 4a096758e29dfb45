// The equations of motion as an ODE, and the simulation driver: integration, monitors, CSV output.
#include "kanegen/engine/simulation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "kanegen/output/csv_writer.hpp"
#include "kanegen/output/interrupt.hpp"

namespace kanegen {

const char* to_string(Engine e) { return e == Engine::Generated ? "generated" : "generic"; }

GeneratedEvaluator generated_evaluator(const MultibodyModel& model) {
  const GeneratedRegistry& reg = GeneratedRegistry::instance();
  const std::string hash = model.source ? model.source->content_hash : std::string();
  const GeneratedEntry* entry = reg.find_by_hash(hash);
  if (!entry) {
    std::ostringstream s;
    s << "no generated code for model '" << model.name << "' (file content hash " << hash.substr(0, 12)
      << "...): generate and build it (README, 'Your own model'), or use the generic engine";
    const GeneratedEntry* same_name = reg.find_by_name(model.name);
    if (same_name) s << "; code generated for a different version of '" << model.name << "' is linked";
    std::string names;
    for (const std::string& n : reg.model_names()) names += (names.empty() ? "" : ", ") + n;
    s << "; models with generated code: " << (names.empty() ? "none" : names);
    throw std::invalid_argument(s.str());
  }
  return entry->make(model);
}

MultibodySystem::MultibodySystem(const MultibodyModel& model, EvalOptions opt, GeneratedEvaluator generated)
    : model_(model), opt_(opt), generated_(std::move(generated)), data_(model), llt_(model.ny),
      ydot_(Eigen::VectorXd::Zero(model.ny)) {}

Eigen::VectorXd MultibodySystem::initial_state() const {
  Eigen::VectorXd x(state_size());
  x << model_.q0, model_.y0, 0.0;
  return x;
}

bool MultibodySystem::rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot) {
  const int nq = model_.nq, ny = model_.ny;
  if (!x.allFinite()) {
    failure_ = "non-finite state";
    return false;
  }
  const auto q = x.head(nq);
  const auto y = x.segment(nq, ny);
  if (generated_)
    generated_(t, q, y, opt_, data_);
  else
    evaluate(model_, data_, t, q, y, opt_);
  if (ny > 0) {
    // A finite state can still be out of range (an explicit step past its stability limit): say so
    // rather than report the NaNs it makes in b as a singular matrix.
    if (!data_.b.allFinite() || !data_.f.allFinite()) {
      failure_ = "non-finite generalized mass matrix b or forces f: the state has grown out of range "
                 "(an unstable step or a divergent motion)";
      return false;
    }
    llt_.compute(data_.b);
    if (llt_.info() != Eigen::Success) {
      failure_ = "generalized mass matrix b is not positive definite (singular configuration or non-physical inertia)";
      return false;
    }
    // Eigen's rcond() estimate allocates, so the hot path uses the ratio of the Cholesky factor's
    // diagonal: its square is a lower bound of cond_2(b) and exposes a b singular to working precision.
    const auto L_diag = llt_.matrixLLT().diagonal();
    const double ratio = L_diag.maxCoeff() / L_diag.minCoeff();
    if (!(ratio * ratio < 1e15)) {
      std::ostringstream s;
      s << "generalized mass matrix b is singular to working precision (condition number at least " << ratio * ratio
        << ")";
      failure_ = s.str();
      return false;
    }
    ydot_ = data_.f;
    llt_.solveInPlace(ydot_);
  }
  prescribed_forces(model_, data_, ydot_);
  coordinate_rates(model_, data_, q, xdot.head(nq));
  xdot.segment(nq, ny) = ydot_;
  xdot[nq + ny] = data_.power_prescribed + data_.power_loads + data_.power_damping;
  if (!xdot.allFinite()) {
    failure_ = "non-finite derivative";
    return false;
  }
  return true;
}

OdeSystem MultibodySystem::ode() {
  OdeSystem sys;
  sys.size = state_size();
  sys.rhs = [this](double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xd) {
    return rhs(t, x, xd);
  };
  sys.last_failure = [this]() { return failure_; };
  return sys;
}

std::vector<std::string> output_columns(const MultibodyModel& model) {
  std::vector<std::string> c{"t"};
  for (const std::string& n : model.coord_names) c.push_back(n);
  for (int i = 0; i < model.ny; ++i) c.push_back(model.speeds[model.free_speeds[i]].name + "_dot");
  for (const auto& s : model.sensors) {
    if (s.kind == SensorKind::Deflection) {
      c.push_back(s.name + ".u1");
      c.push_back(s.name + ".u2");
      c.push_back(s.name + ".u3");
    } else {
      c.push_back(s.name + ".x");
      c.push_back(s.name + ".y");
      c.push_back(s.name + ".z");
    }
  }
  for (const char* n : {"kinetic_energy", "strain_energy", "potential_energy", "work", "energy_balance_error"})
    c.push_back(n);
  for (int j = 0; j < model.np; ++j) c.push_back("force." + model.speeds[model.prescribed_speeds[j]].name);
  return c;
}

std::string SimulationSummary::diagnosis() const {
  if (!stop_reason.empty()) return stop_reason;
  return result.diagnosis;
}

namespace {

void draw_progress(double t, double t_end, double wall) {
  const int width = 40;
  const double frac = t_end > 0 ? std::min(1.0, t / t_end) : 1.0;
  const int filled = static_cast<int>(frac * width);
  std::fprintf(stderr, "\r[%.*s%*s] %5.1f%%  t = %.3f s  (%.1f s)", filled,
               "########################################", width - filled, "", 100 * frac, t, wall);
  std::fflush(stderr);
}

}  // namespace

SimulationSummary simulate(const MultibodyModel& model, const SimulationOptions& opt) {
  SimulationSummary sum;
  MultibodySystem sys(model, opt.eval,
                      opt.engine == Engine::Generated ? generated_evaluator(model) : GeneratedEvaluator());
  const int nq = model.nq, ny = model.ny;
  const std::vector<std::string> cols = output_columns(model);
  std::unique_ptr<CsvRunWriter> csv;
  if (!opt.csv_path.empty()) {
    csv = std::make_unique<CsvRunWriter>(opt.csv_path, cols);
    sum.csv_path = opt.csv_path;
  }
  std::vector<double> times;
  const long n_out = std::max<long>(1, std::lround(opt.t_end / opt.output_dt));
  for (long i = 1; i <= n_out; ++i) times.push_back(std::min(opt.t_end, i * opt.output_dt));
  if (times.back() < opt.t_end) times.push_back(opt.t_end);

  std::vector<double> row(cols.size());
  Eigen::VectorXd xdot(sys.state_size());
  double E0 = 0.0;
  bool first = true;
  std::vector<double> beam_length(model.bodies.size(), 0.0);
  std::vector<ShapeAt> tip(model.bodies.size());
  for (size_t k = 0; k < model.bodies.size(); ++k)
    if (model.bodies[k].modal) {
      beam_length[k] = model.bodies[k].modal->length;
      tip[k] = model.bodies[k].modal->shape_at(beam_length[k]);
    }
  const auto wall0 = std::chrono::steady_clock::now();
  interrupt::install();

  auto observe = [&](double t, const Eigen::Ref<const Eigen::VectorXd>& x) -> bool {
    // The observer re-evaluates at the output time so that energies and actuator forces belong to it.
    if (!sys.rhs(t, x, xdot)) {
      sum.stop_reason = "evaluation failed at t = " + std::to_string(t) + " s: " + sys.failure();
      return false;
    }
    MultibodyData& d = sys.data();
    const double W = x[nq + ny];
    const double E = d.kinetic + d.strain + d.potential - W;
    if (first) {
      E0 = E;
      first = false;
    }
    sum.energy_error = std::max(sum.energy_error, std::abs(E - E0));
    sum.energy_scale = std::max({sum.energy_scale, std::abs(d.kinetic), std::abs(d.strain + d.potential), std::abs(W)});
    if (ny > 0) sum.max_condition = std::max(sum.max_condition, sys.condition_estimate());
    for (const BodyModel& bm : model.bodies)
      if (bm.quaternion) {
        const double n = x.segment<4>(bm.quat_coord).norm();
        sum.quaternion_drift = std::max(sum.quaternion_drift, std::abs(n - 1.0));
      }
    double rel = 0.0;
    for (size_t k = 0; k < model.bodies.size(); ++k)
      if (beam_length[k] > 0)
        rel = std::max(rel, beam_deflection(model, static_cast<int>(k) + 1, tip[k], x.head(nq)).norm() / beam_length[k]);
    sum.max_relative_deflection = std::max(sum.max_relative_deflection, rel);
    if (csv) {
      size_t c = 0;
      row[c++] = t;
      for (int i = 0; i < nq + ny; ++i) row[c++] = x[i];
      for (const auto& s : model.sensors) {
        const Vec3 v = sensor_value(model, d, s, x.head(nq));
        row[c++] = v.x();
        row[c++] = v.y();
        row[c++] = v.z();
      }
      row[c++] = d.kinetic;
      row[c++] = d.strain;
      row[c++] = d.potential;
      row[c++] = W;
      row[c++] = E - E0;
      for (int j = 0; j < model.np; ++j) row[c++] = d.lambda[j];
      csv->row(row.data(), row.size());
      ++sum.rows;
    }
    if (opt.on_output) opt.on_output(t, x, d);
    if (opt.progress) {
      draw_progress(t, opt.t_end, std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
    }
    if (rel > opt.deflection_limit) {
      std::ostringstream s;
      s << "small-deformation assumption violated at t = " << t << " s: tip deflection " << rel
        << " of the beam length (limit " << opt.deflection_limit << ")";
      sum.stop_reason = s.str();
      return false;
    }
    if (interrupt::requested()) {
      sum.stop_reason = "interrupted at t = " + std::to_string(t) + " s";
      return false;
    }
    return true;
  };

  sum.result = integrate(sys.ode(), sys.initial_state(), 0.0, times, opt.integrator, observe);
  if (opt.progress) std::fprintf(stderr, "\n");
  if (csv) {
    if (sum.result.status == IntegrationStatus::Completed) {
      csv->finish();
    } else {
      csv->fail(sum.diagnosis());
      sum.csv_path = csv->partial_path();
    }
  }
  return sum;
}

}  // namespace kanegen
