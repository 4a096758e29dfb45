// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: space_manipulator
// Model content hash (SHA-256): 2b1b0102d19b054fe57209066b386e14f2c62da25f58afd9661d88124fd39995
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 107 (before CSE 176), dynamics 2054
//
// Registers this model's generated code in kanegen::GeneratedRegistry, as an evaluator that fills
// MultibodyData like kanegen::evaluate.
#include <memory>

#include "space_manipulator/kinematics.hpp"
#include "kanegen/engine/generated_registry.hpp"

namespace kanegen::generated::space_manipulator {

namespace {

GeneratedEvaluator make_evaluator(const MultibodyModel& mb) {
  auto model = std::make_shared<const GeneratedModel>(mb);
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

const bool registered = [] {
  GeneratedRegistry::instance().add({kModelName, kContentHash, &make_evaluator});
  return true;
}();

}  // namespace

}  // namespace kanegen::generated::space_manipulator
