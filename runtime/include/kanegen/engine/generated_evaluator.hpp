#pragma once
// The evaluator that a generated model registers (registry.cpp of each generated model): it runs
// the generated GeneratedModel::evaluate and copies its fixed-size results into MultibodyData, the
// fields kanegen::evaluate fills, so the simulation driver, sensors and monitors need not know which
// engine ran. One definition for every generated model.
#include <memory>

#include "kanegen/engine/generated_registry.hpp"

namespace kanegen {

template <class GeneratedModel, class Dynamics, int kBodies>
GeneratedEvaluator make_generated_evaluator(const MultibodyModel& mb) {
  auto model = std::make_shared<const GeneratedModel>(mb);  // throws if mb has another structure
  auto work = std::make_shared<Dynamics>(*model);
  return [model, work](double t, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& y,
                       const EvalOptions& opt, MultibodyData& d) {
    Dynamics& w = *work;
    model->evaluate(t, q.data(), y.data(), opt, w);
    d.u = w.kin.u;
    d.ud_p = w.kin.ud_p;
    for (int k = 0; k < kBodies; ++k) {
      d.R_WB[k] = w.kin.R_WB[k];
      d.p_WBo[k] = w.kin.p_WBo[k];
      d.w_WB[k] = w.kin.w_WB[k];
      d.v_WBo[k] = w.kin.v_WBo[k];
      d.a_bias[k] = w.kin.a_bias[k];
      d.alpha_bias[k] = w.kin.alpha_bias[k];
      d.W[k] = w.kin.W[k];
      d.V[k] = w.kin.V[k];
    }
    d.B = w.B;
    d.F = w.F;
    d.b = w.b;
    d.f = w.f;
    d.kinetic = w.kinetic;
    d.strain = w.strain;
    d.potential = w.potential;
    d.power_damping = w.power_damping;
    d.power_loads = w.power_loads;
  };
}

}  // namespace kanegen
