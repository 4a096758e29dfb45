// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: double_pendulum
// Model content hash (SHA-256): 939673d6fce1e2d09117d64f92e59cddd914e2ab4e516b67e42ec8a723055430
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 27 (before CSE 40), dynamics 69
//
// Registers this model's generated code in kanegen::GeneratedRegistry, as an Evaluator whose view
// maps this code's fixed-size workspace (kanegen/engine/generated_evaluator.hpp).
#include "double_pendulum/kinematics.hpp"
#include "kanegen/engine/generated_evaluator.hpp"

namespace kanegen::generated::double_pendulum {

namespace {

const bool registered = [] {
  GeneratedRegistry::instance().add(
      {kModelName, kContentHash, &make_generated_evaluator<GeneratedModel, Dynamics>});
  return true;
}();

}  // namespace

}  // namespace kanegen::generated::double_pendulum
