#pragma once
// The evaluator that a generated model registers (registry.cpp of each generated model): the
// generated GeneratedModel::evaluate behind the Evaluator interface. Its view maps straight onto the
// generated fixed-size workspace (Dynamics), so nothing is copied per call. One definition for every
// generated model.
#include <memory>
#include <string>
#include <type_traits>

#include "kanegen/engine/evaluator.hpp"
#include "kanegen/engine/generated_registry.hpp"
#include "kanegen/engine/kane_solve.hpp"
#include "kanegen/engine/sparse_ldlt.hpp"

namespace kanegen {

template <class GeneratedModel, class Dynamics>
class GeneratedEvaluator final : public Evaluator {
 public:
  // Throws std::invalid_argument if `mb` has another structure than the one generated for.
  explicit GeneratedEvaluator(const MultibodyModel& mb)
      : Evaluator(mb), generated_(mb), work_(std::make_unique<Dynamics>(generated_)) {
    const Dynamics& w = *work_;
    set_view(EvaluationView(mb, w.kin.u.data(), w.kin.ud_p.data(), w.B.data(), w.F.data(), w.b.data(), w.f.data(),
                            w.kin.R_WB.data(), w.kin.p_WBo.data(), &energies_));
  }
  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& y,
                const EvalOptions& opt) override {
    Dynamics& w = *work_;
    generated_.evaluate(t, q.data(), y.data(), opt, w);
    energies_ = Energies{w.kinetic, w.strain, w.potential, w.power_loads, w.power_damping};
  }
  bool solve(Eigen::Ref<Eigen::VectorXd> ydot, std::string& failure) override {
    return detail::cholesky_solve(llt_, work_->b, work_->f, ydot, failure);
  }
  // Eigen's fixed-size rcond() trips GCC's -Wmaybe-uninitialized; output times can afford a dynamic copy.
  double condition_estimate() const override {
    return model().ny > 0 ? 1.0 / Eigen::LLT<Eigen::MatrixXd>(work_->b).rcond() : 1.0;
  }
  Engine engine() const override { return Engine::Generated; }
  // The generated workspace (kinematics, partial velocities, B, F), for tests.
  const Dynamics& dynamics() const { return *work_; }

 private:
  GeneratedModel generated_;
  std::unique_ptr<Dynamics> work_;  // on the heap: fixed-size and large for big trees
  Energies energies_;
  // Over b's structural pattern, which the generator emits with the assembly that writes b.
  detail::SparseLdlt<std::decay_t<decltype(Dynamics::b)>::RowsAtCompileTime, GeneratedModel::kMassPattern> llt_;
};

template <class GeneratedModel, class Dynamics, int kBodies>
std::unique_ptr<Evaluator> make_generated_evaluator(const MultibodyModel& mb) {
  static_assert(kBodies > 0, "a generated model has at least one body");
  return std::make_unique<GeneratedEvaluator<GeneratedModel, Dynamics>>(mb);
}

}  // namespace kanegen
