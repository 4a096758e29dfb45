// The evaluation interface: the generic engine behind it, the one place where an engine is chosen,
// and what the driver computes from any engine's results (actuator forces, sensors).
#include "kanegen/engine/evaluator.hpp"

#include <sstream>
#include <stdexcept>


#include "kanegen/engine/generated_registry.hpp"
#include "kanegen/engine/kane_solve.hpp"

namespace kanegen {

const char* to_string(Engine e) { return e == Engine::Generated ? "generated" : "generic"; }

Engine engine_from_string(const std::string& name) {
  if (name == "generic") return Engine::Generic;
  if (name == "generated") return Engine::Generated;
  throw std::invalid_argument("engine must be \"generic\" or \"generated\", not \"" + name + "\"");
}

EvaluationView::EvaluationView(const MultibodyModel& model, const double* u_, const double* ud_p_, const double* B_,
                               const double* F_, const double* b_, const double* f_, const Mat3* R_WB_,
                               const Vec3* p_WBo_, const Energies* energies_)
    : u(u_, model.nu), ud_p(ud_p_, model.np), B(B_, model.nu, model.nu), F(F_, model.nu), b(b_, model.ny, model.ny),
      f(f_, model.ny), R_WB(R_WB_), p_WBo(p_WBo_), energies(energies_) {}

GenericEvaluator::GenericEvaluator(const MultibodyModel& model, MassSolve how)
    : Evaluator(model), data_(model), ldlt_(model.ny), held_b_(model.ny, model.ny), held_f_(model.ny),
      condition_(model.ny) {
  set_view(EvaluationView(model, data_.u.data(), data_.ud_p.data(), data_.B.data(), data_.F.data(), data_.b.data(),
                          data_.f.data(), data_.R_WB.data(), data_.p_WBo.data(), &data_.energies));
  articulated_ = detail::generic_articulated_solve(model, data_, how);
}

void GenericEvaluator::evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& y, const EvalOptions& opt) {
  kanegen::evaluate(model(), data_, t, q, y, opt);
  composite_evaluated_ = opt.method == KaneMethod::Composite;
}

bool GenericEvaluator::solve(Eigen::Ref<Eigen::VectorXd> ydot, std::string& failure) {
  factored_b_ = &data_.b;
  articulated_factored_ = articulated_ && composite_evaluated_;
  if (articulated_factored_) return detail::cholesky_solve(*articulated_, data_.b, data_.f, ydot, failure);
  return detail::cholesky_solve(ldlt_, data_.b, data_.f, ydot, failure);
}

bool GenericEvaluator::solve_holding(const std::vector<int>& held, Eigen::Ref<Eigen::VectorXd> ydot,
                                     std::string& failure, const Eigen::VectorXd* f_added) {
  detail::hold_speeds(data_.b, data_.f, held, held_b_, held_f_, f_added);
  factored_b_ = &held_b_;
  articulated_factored_ = false;
  return detail::cholesky_solve(ldlt_, held_b_, held_f_, ydot, failure);
}

void GenericEvaluator::solve_again(const Eigen::Ref<const Eigen::VectorXd>& rhs, Eigen::Ref<Eigen::VectorXd> x) const {
  if (articulated_factored_) {
    articulated_->solve(rhs.data(), x.data());
    return;
  }
  x = rhs;
  ldlt_.solve_in_place(x.data());
}

EvaluationTangent::EvaluationTangent(const MultibodyModel& model)
    : u(Eigen::VectorXd::Zero(model.nu)), ud_p(Eigen::VectorXd::Zero(model.np)),
      B(Eigen::MatrixXd::Zero(model.nu, model.nu)), F(Eigen::VectorXd::Zero(model.nu)),
      b(Eigen::MatrixXd::Zero(model.ny, model.ny)), f(Eigen::VectorXd::Zero(model.ny)) {}

void Evaluator::evaluate_tangent(double, const Eigen::Ref<const Eigen::VectorXd>&, const Eigen::Ref<const Eigen::VectorXd>&,
                                 const Eigen::Ref<const Eigen::VectorXd>&, const Eigen::Ref<const Eigen::VectorXd>&,
                                 const EvalOptions&, EvaluationTangent&) {
  throw std::logic_error(std::string("no exact derivative for the ") + to_string(engine()) + " engine");
}

void Evaluator::solve_again(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd>) const {
  throw std::logic_error("solve_again: not implemented by this evaluator");
}

bool Evaluator::solve_holding(const std::vector<int>&, Eigen::Ref<Eigen::VectorXd>, std::string&,
                              const Eigen::VectorXd*) {
  throw std::logic_error("solve_holding: not implemented by this evaluator");
}

bool Evaluator::mass_entry_possible(int, int) const { return true; }

double Evaluator::prescribed_forces(const Eigen::Ref<const Eigen::VectorXd>& ydot, Eigen::Ref<Eigen::VectorXd> lambda) const {
  return kanegen::prescribed_forces(model(), view(), ydot, lambda);
}

bool Evaluator::membrane_products(int, const double*, const double*, double*, double*, double*) const { return false; }

double GenericEvaluator::condition_estimate() const {
  if (articulated_factored_) return condition_.estimate(*articulated_, *factored_b_);
  return condition_.estimate(ldlt_, *factored_b_);
}

namespace {

std::unique_ptr<Evaluator> generated_for(const MultibodyModel& model) {
  const GeneratedRegistry& reg = GeneratedRegistry::instance();
  const std::string hash = model.source ? model.source->content_hash : std::string();
  const GeneratedEntry* entry = reg.find_by_hash(hash);
  if (entry) return entry->make(model);
  std::ostringstream s;
  s << "no generated code for model '" << model.name << "' (file content hash " << hash.substr(0, 12)
    << "...): generate and build it (README, 'Your own model'), or use the generic engine";
  if (reg.find_by_name(model.name)) s << "; code generated for a different version of '" << model.name << "' is linked";
  std::string names;
  for (const std::string& n : reg.model_names()) names += (names.empty() ? "" : ", ") + n;
  s << "; models with generated code: " << (names.empty() ? "none" : names);
  throw std::invalid_argument(s.str());
}

}  // namespace

std::unique_ptr<Evaluator> make_evaluator(const MultibodyModel& model, Engine engine) {
  if (engine == Engine::Generated) return generated_for(model);
  return std::make_unique<GenericEvaluator>(model);
}

double prescribed_forces(const MultibodyModel& model, const EvaluationView& v, const Eigen::Ref<const Eigen::VectorXd>& ydot,
                         Eigen::Ref<Eigen::VectorXd> lambda) {
  // Row ei of B read as its column (B is symmetric), and where the free speeds are one run of the
  // extended ones (the usual order: prescribed joints first), without their index list: 80 of the 430
  // instructions per call for the manipulator's 3 prescribed and 9 free speeds (callgrind).
  const int ny = model.ny, np = model.np;
  const int free0 = ny > 0 && model.free_speeds.back() - model.free_speeds.front() + 1 == ny ? model.free_speeds.front() : -1;
  const double* yd = ydot.data();
  const double* udp = v.ud_p.data();
  double power = 0.0;
  for (int i = 0; i < np; ++i) {
    const int ei = model.prescribed_speeds[i];
    const double* B_ei = v.B.data() + static_cast<Eigen::Index>(ei) * v.B.rows();
    double l = -v.F[ei];
    if (free0 >= 0) {
      const double* B_free = B_ei + free0;
      for (int j = 0; j < ny; ++j) l += B_free[j] * yd[j];
    } else {
      for (int j = 0; j < ny; ++j) l += B_ei[model.free_speeds[j]] * yd[j];
    }
    for (int j = 0; j < np; ++j) l += B_ei[model.prescribed_speeds[j]] * udp[j];
    lambda[i] = l;
    power += l * v.u[ei];
  }
  return power;
}

Vec3 sensor_value(const MultibodyModel& model, const EvaluationView& v, const MultibodyModel::ResolvedSensor& s,
                  const Eigen::Ref<const Eigen::VectorXd>& q) {
  const Vec3 u = beam_deflection(model, s.body, s.shape, q);
  if (s.kind == SensorKind::Deflection) return u;
  return v.p_WBo[s.body - 1] + v.R_WB[s.body - 1] * (s.point + u);
}

}  // namespace kanegen
