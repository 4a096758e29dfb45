// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: flexible_tree_walk_loop
// Model content hash (SHA-256): cd9fe336818937b7a41ef5e3508b7beafcffffc9d3e2d9a4a551f1f705feb64a
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 724 (before CSE 6286), dynamics 5585
//
// Registers this model's generated code in kanegen::GeneratedRegistry, as an Evaluator whose view
// maps this code's fixed-size workspace (kanegen/engine/generated_evaluator.hpp).
#include "flexible_tree_walk_loop/kinematics.hpp"
#include "kanegen/engine/generated_evaluator.hpp"

namespace kanegen::generated::flexible_tree_walk_loop {

namespace {

const bool registered = [] {
  GeneratedRegistry::instance().add(
      {kModelName, kContentHash, &make_generated_evaluator<GeneratedModel, Dynamics>});
  return true;
}();

}  // namespace

}  // namespace kanegen::generated::flexible_tree_walk_loop
