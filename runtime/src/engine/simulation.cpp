// The equations of motion as an ODE, and the simulation driver: output times, run monitors,
// observers, cancellation.
#include "kanegen/engine/simulation.hpp"

#include "kanegen/engine/jacobian.hpp"
#include "kanegen/engine/kane_solve.hpp"
#include "kanegen/engine/quasi_static_axial.hpp"
#include "kanegen/model/loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <utility>

#include <Eigen/Geometry>

namespace kanegen {

MultibodySystem::MultibodySystem(Evaluator& ev, EvalOptions opt, StopToken stop)
    : model_(ev.model()), ev_(ev), opt_(opt), opt_integration_(opt), stop_(std::move(stop)),
      ydot_(Eigen::VectorXd::Zero(model_.ny)), lambda_(Eigen::VectorXd::Zero(model_.np)) {
  opt_integration_.kinetic_energy = false;
  remembered_.x.resize(state_size());
  remembered_.xdot.resize(state_size());
  for (const BodyModel& bm : model_.bodies) {
    if (bm.quaternion) quaternion_bodies_.push_back(&bm);
    for (const JointAngle& ang : bm.angles)
      if (ang.coord >= 0) rate_copies_.emplace_back(ang.coord, ang.speed);
    for (const JointTranslation& tr : bm.translations)
      if (tr.coord >= 0) rate_copies_.emplace_back(tr.coord, tr.speed);
    for (int r = 0; r < bm.n_modes; ++r) rate_copies_.emplace_back(bm.modal_coord + r, bm.modal_speed + r);
  }
}

namespace {

// 1/2 (0, w) (x) q: the rate of Euler parameters q for the angular velocity w expressed in n^{k*} (the fixed side
// of the relative rotation). Linear in each argument, so it also gives the tangent of the rate.
Eigen::Vector4d euler_parameter_rate(const Eigen::Ref<const Eigen::VectorXd>& q, int c, const Vec3& w) {
  const Eigen::Quaterniond r = Eigen::Quaterniond(0.0, w.x(), w.y(), w.z()) *
                               Eigen::Quaterniond(q[c], q[c + 1], q[c + 2], q[c + 3]);
  return 0.5 * Eigen::Vector4d(r.w(), r.x(), r.y(), r.z());
}

}  // namespace

// The same as coordinate_rates(model, u, q, qdot), from the flattened map.
void MultibodySystem::rates_of_coordinates(const Eigen::Ref<const Eigen::VectorXd>& q,
                                           Eigen::Ref<Eigen::VectorXd> qdot) const {
  const auto& u = ev_.view().u;
  for (const auto& [coord, speed] : rate_copies_) qdot[coord] = u[speed];
  for (const BodyModel* bm : quaternion_bodies_)
    qdot.segment<4>(bm->quat_coord) = euler_parameter_rate(q, bm->quat_coord, u.segment<3>(bm->quat_speed));
}

MultibodySystem::~MultibodySystem() = default;

bool MultibodySystem::fail_naming_state(const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (!detail::all_finite(x.data(), x.size())) failure_ = "non-finite state";
  return false;
}

int MultibodySystem::second_order_states() const {
  if (!quaternion_bodies_.empty() || static_cast<int>(rate_copies_.size()) != model_.nq) return 0;
  std::vector<int> y_of_u(model_.speeds.size(), -1), y_of_q(model_.nq, -1);
  for (int i = 0; i < model_.ny; ++i) y_of_u[model_.free_speeds[i]] = i;
  for (const auto& [coord, speed] : rate_copies_) y_of_q[coord] = y_of_u[speed];
  if (qs_) {
    const std::vector<int>& kq = qs_->kept_coordinates();
    const std::vector<int>& ky = qs_->kept_speeds();
    if (kq.size() > ky.size()) return 0;
    for (size_t i = 0; i < kq.size(); ++i)
      if (y_of_q[kq[i]] != ky[i]) return 0;
    return static_cast<int>(kq.size());
  }
  if (model_.nq > model_.ny) return 0;
  for (int i = 0; i < model_.nq; ++i)
    if (y_of_q[i] != i) return 0;
  return model_.nq;
}

void MultibodySystem::rates_of_coordinates_tangent(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                   const Eigen::Ref<const Eigen::VectorXd>& dq,
                                                   const Eigen::Ref<const Eigen::VectorXd>& du,
                                                   Eigen::Ref<Eigen::VectorXd> dqdot) const {
  const auto& u = ev_.view().u;
  for (const auto& [coord, speed] : rate_copies_) dqdot[coord] = du[speed];
  for (const BodyModel* bm : quaternion_bodies_) {
    const int c = bm->quat_coord;  // d[1/2 (0, w) (x) q] = 1/2 [(0, dw) (x) q + (0, w) (x) dq]
    dqdot.segment<4>(c) = euler_parameter_rate(q, c, du.segment<3>(bm->quat_speed)) +
                          euler_parameter_rate(dq, c, u.segment<3>(bm->quat_speed));
  }
}

Eigen::VectorXd MultibodySystem::initial_state() const {
  Eigen::VectorXd x(model_.nq + model_.ny + 1);
  x << model_.q0, model_.y0, 0.0;
  if (!qs_) return x;
  Eigen::VectorXd xr(reduced_size_);
  qs_->reduce(x, xr);
  return xr;
}

bool MultibodySystem::rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot) {
  return derivative(t, x, xdot, opt_);
}

bool MultibodySystem::derivative(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot,
                                 const EvalOptions& opt) {
  if (stop_.stop_requested()) {
    failure_ = "stop requested";
    return false;
  }
  if (remembered_.valid && t == remembered_.t &&
      std::memcmp(x.data(), remembered_.x.data(), sizeof(double) * static_cast<std::size_t>(x.size())) == 0) {
    xdot = remembered_.xdot;
    return true;
  }
  remembered_.valid = false;
  if (!(qs_ ? derivative_reduced(t, x, xdot, opt) : derivative_full(t, x, xdot, opt))) return false;
  if (opt.kinetic_energy) {
    remembered_.t = t;
    remembered_.x = x;
    remembered_.xdot = xdot;
    remembered_.valid = true;
  }
  return true;
}

bool MultibodySystem::derivative_full(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                                      Eigen::Ref<Eigen::VectorXd> xdot, const EvalOptions& opt) {
  const int nq = model_.nq, ny = model_.ny;
  // A non-finite q or y reaches b, f or u and so fails the solve or the test below, where it is then
  // named as the cause (W enters no derivative; a coordinate that moves only massless bodies would not,
  // and every integrator tests the state itself). Only without free speeds is there no solve to fail.
  // Testing x up front on every call cost a fifth of rhs's own time on the double pendulum.
  if (ny == 0 && !detail::all_finite(x.data(), x.size())) return fail_naming_state(x);
  const auto q = x.head(nq);
  ev_.evaluate(t, q, x.segment(nq, ny), opt);
  if (ny > 0 && !ev_.solve(ydot_, failure_)) return fail_naming_state(x);
  const EvaluationView& v = ev_.view();
  power_prescribed_ = model_.np > 0 ? ev_.prescribed_forces(ydot_, lambda_) : 0.0;
  rates_of_coordinates(q, xdot.head(nq));
  xdot.segment(nq, ny) = ydot_;
  const double power = power_prescribed_ + v.energies->power_loads + v.energies->power_damping;
  xdot[nq + ny] = power;
  // x' is finite if y' is (the solve tested it), u is (q' copies it), the power is, and the Euler
  // parameters' rates are. Testing x' itself after its stores waited on them: a quarter of rhs's own
  // time on the double pendulum.
  bool finite = detail::all_finite(v.u.data(), v.u.size()) && std::isfinite(power);
  for (const BodyModel* bm : quaternion_bodies_) finite = finite && detail::all_finite(xdot.data() + bm->quat_coord, 4);
  if (!finite) {
    failure_ = "non-finite derivative";
    return fail_naming_state(x);
  }
  return true;
}

OdeSystem MultibodySystem::ode() {
  OdeSystem sys;
  sys.size = state_size();
  sys.rhs = [this](double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xd) {
    return derivative(t, x, xd, opt_integration_);
  };
  sys.last_failure = [this]() { return failure_; };
  sys.second_order = second_order_states();
  if (ev_.exact_derivative() && !qs_) {  // the exact Jacobian is of the full state
    if (!jacobian_) jacobian_ = std::make_unique<StateJacobian>(*this);
    sys.jacobian = [this](double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> J) {
      if (jacobian_->compute(t, x, J, JacobianMethod::Exact)) return true;
      failure_ = jacobian_->failure();
      return false;
    };
  }
  return sys;
}

SimulationOptions scenario_options(const Model& m, const std::string& scenario) {
  SimulationOptions opt;
  opt.eval.geometric_stiffening = m.options.geometric_stiffening;
  opt.eval.membrane = m.options.membrane;
  if (scenario.empty()) return opt;
  const Scenario& sc = find_scenario(m, scenario);
  if (sc.t_end) opt.t_end = *sc.t_end;
  if (sc.output_dt) opt.output_dt = *sc.output_dt;
  if (!sc.integrator.empty()) opt.integrator.method = sc.integrator;
  if (sc.rtol) opt.integrator.rtol = *sc.rtol;
  if (sc.atol) opt.integrator.atol = *sc.atol;
  if (sc.geometric_stiffening) opt.eval.geometric_stiffening = *sc.geometric_stiffening;
  return opt;
}

SimulationOptions scenario_options(const Model& m, const std::string& scenario, const RunOverrides& o) {
  SimulationOptions opt = scenario_options(m, scenario);
  if (o.t_end) opt.t_end = *o.t_end;
  if (o.output_dt) opt.output_dt = *o.output_dt;
  if (!o.integrator.empty()) opt.integrator.method = o.integrator;
  if (o.rtol) opt.integrator.rtol = *o.rtol;
  if (o.atol) opt.integrator.atol = *o.atol;
  if (o.max_step) opt.integrator.max_step = *o.max_step;
  if (o.fixed_step) opt.integrator.fixed_step = *o.fixed_step;
  if (o.max_order > 0) opt.integrator.max_order = o.max_order;
  if (o.rho_inf) opt.integrator.rho_inf = *o.rho_inf;
  if (o.geometric_stiffening) opt.eval.geometric_stiffening = *o.geometric_stiffening;
  if (o.membrane) opt.eval.membrane = *o.membrane;
  if (o.deflection_limit) opt.deflection_limit = *o.deflection_limit;
  if (o.axial_dynamics) opt.eval.axial_dynamics = *o.axial_dynamics;
  return opt;
}

std::vector<std::string> output_columns(const MultibodyModel& model) {
  std::vector<std::string> c{"t"};
  for (const std::string& n : model.coord_names) c.push_back(n);
  for (int i = 0; i < model.ny; ++i) c.push_back(model.speeds[model.free_speeds[i]].name + "_dot");
  static const char* const kDeflection[] = {".u1", ".u2", ".u3"};  // body frame
  static const char* const kPosition[] = {".x", ".y", ".z"};          // world frame
  for (const auto& s : model.sensors)
    for (const char* suffix : s.kind == SensorKind::Deflection ? kDeflection : kPosition) c.push_back(s.name + suffix);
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

// t0 + k output_dt up to t_end, t_end always the last.
std::vector<double> output_times(const SimulationOptions& opt) {
  std::vector<double> times;
  const long n_out = std::max<long>(1, std::lround(opt.t_end / opt.output_dt));
  // One allocation of the final size: grown by doubling, a long run's list peaks at three times its
  // size (old and new buffers, the new one past malloc's mmap threshold), which the long-run memory
  // test sees as growth of the resident set (tests/test_extreme.cpp).
  times.reserve(static_cast<std::size_t>(n_out) + 1);
  for (long i = 1; i <= n_out; ++i) times.push_back(std::min(opt.t_end, i * opt.output_dt));
  if (times.back() < opt.t_end) times.push_back(opt.t_end);
  return times;
}

std::string at_time(const char* what, double t) {
  std::ostringstream s;
  s << what << " at t = " << t << " s";
  return s.str();
}

// The monitors every run has: energy balance, Euler-parameter drift, conditioning of b, the
// small-deformation limit (which stops the run); and the output row they are read into.
class RunMonitor {
 public:
  RunMonitor(const MultibodyModel& model, const SimulationOptions& opt, SimulationSummary& sum)
      : model_(model), opt_(opt), sum_(sum), row_(output_columns(model).size()) {
    if (!opt.monitor_condition) sum.max_condition = 0.0;
    for (const BodyModel& bm : model.bodies)
      beams_.push_back(bm.modal ? Beam{bm.modal->length, bm.modal->shape_at(bm.modal->length)} : Beam{});
  }

  // Updates the monitors and the row at an output time; false (with sum.stop_reason) to stop.
  bool observe(double t, const Eigen::Ref<const Eigen::VectorXd>& x, const MultibodySystem& sys) {
    const Energies& e = *sys.view().energies;
    const double W = x[model_.nq + model_.ny];
    const double E = e.kinetic + e.strain + e.potential - W;
    if (sum_.outputs++ == 0) E0_ = E;
    sum_.energy_error = std::max(sum_.energy_error, std::abs(E - E0_));
    sum_.energy_scale = std::max({sum_.energy_scale, std::abs(e.kinetic), std::abs(e.strain + e.potential), std::abs(W)});
    if (opt_.monitor_condition && model_.ny > 0)
      sum_.max_condition = std::max(sum_.max_condition, sys.condition_estimate());
    for (const BodyModel& bm : model_.bodies)
      if (bm.quaternion)
        sum_.quaternion_drift = std::max(sum_.quaternion_drift, std::abs(x.segment<4>(bm.quat_coord).norm() - 1.0));
    const double rel = relative_deflection(x.head(model_.nq));
    sum_.max_relative_deflection = std::max(sum_.max_relative_deflection, rel);
    balance_ = E - E0_;
    fill_row(t, x, sys);
    if (rel > opt_.deflection_limit) {
      std::ostringstream s;
      s << "small-deformation assumption violated at t = " << t << " s: tip deflection " << rel
        << " of the beam length (limit " << opt_.deflection_limit << ")";
      sum_.stop_reason = s.str();
      return false;
    }
    return true;
  }
  const std::vector<double>& row() const { return row_; }
  double energy_balance_error() const { return balance_; }

 private:
  struct Beam {
    double length = 0;
    ShapeAt tip;
  };

  double relative_deflection(const Eigen::Ref<const Eigen::VectorXd>& q) const {
    double rel = 0.0;
    for (size_t k = 0; k < beams_.size(); ++k)
      if (beams_[k].length > 0)
        rel = std::max(rel, beam_deflection(model_, static_cast<int>(k) + 1, beams_[k].tip, q).norm() / beams_[k].length);
    return rel;
  }

  void fill_row(double t, const Eigen::Ref<const Eigen::VectorXd>& x, const MultibodySystem& sys) {
    const Energies& e = *sys.view().energies;
    size_t c = 0;
    row_[c++] = t;
    for (int i = 0; i < model_.nq + model_.ny; ++i) row_[c++] = x[i];
    for (const auto& s : model_.sensors) {
      const Vec3 v = sensor_value(model_, sys.view(), s, x.head(model_.nq));
      for (int a = 0; a < 3; ++a) row_[c++] = v[a];
    }
    for (double v : {e.kinetic, e.strain, e.potential, x[model_.nq + model_.ny], balance_}) row_[c++] = v;
    for (int j = 0; j < model_.np; ++j) row_[c++] = sys.lambda()[j];
  }

  const MultibodyModel& model_;
  const SimulationOptions& opt_;
  SimulationSummary& sum_;
  std::vector<double> row_;
  std::vector<Beam> beams_;
  double E0_ = 0.0;      // T + U - W at t0
  double balance_ = 0.0;  // its change at the last output: the energy balance error
};

}  // namespace

SimulationSummary simulate(Evaluator& ev, const SimulationOptions& opt, const std::vector<SimulationObserver*>& observers,
                           const StopToken& stop) {
  const MultibodyModel& model = ev.model();
  SimulationSummary sum;
  MultibodySystem sys(ev, opt.eval, stop);
  sys.reduce_quasi_static_axial();
  RunMonitor monitor(model, opt, sum);
  Eigen::VectorXd xdot(sys.state_size());
  const std::vector<std::string> columns = output_columns(model);
  for (SimulationObserver* o : observers) o->begin(model, columns);

  auto observe = [&](double t, const Eigen::Ref<const Eigen::VectorXd>& x) -> bool {
    // Re-evaluated at the output time so that energies and actuator forces belong to it.
    if (!sys.rhs(t, x, xdot)) {
      if (!stop.stop_requested()) sum.stop_reason = at_time("evaluation failed", t) + ": " + sys.failure();
      return false;
    }
    const Eigen::Ref<const Eigen::VectorXd> x_full = sys.full_state(x);  // outputs keep their columns
    const bool go_on = monitor.observe(t, x_full, sys);
    const OutputSample sample{t, x_full, sys.view(), sys.lambda(), monitor.energy_balance_error(), monitor.row()};
    for (SimulationObserver* o : observers)
      if (!o->observe(sample)) {
        if (sum.stop_reason.empty()) sum.stop_reason = at_time(o->stop_reason().c_str(), t);
        return false;
      }
    return go_on && !stop.stop_requested();
  };

  sum.result = integrate(sys.ode(), sys.initial_state(), 0.0, output_times(opt), opt.integrator, observe);
  if (stop.stop_requested() && !sum.completed() && sum.stop_reason.empty()) {
    sum.result.status = IntegrationStatus::StoppedByObserver;
    sum.stop_reason = at_time("stopped on request", sum.result.t_reached);
  }
  for (SimulationObserver* o : observers) o->end(sum);
  return sum;
}

}  // namespace kanegen
