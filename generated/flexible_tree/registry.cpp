// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: flexible_tree
// Model content hash (SHA-256): 4b0f729ebdd3045178d3cc5b905257c357d868315a72161172c604e277a21523
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 724 (before CSE 6286), dynamics 4617
//
// Registers this model's generated code in kanegen::GeneratedRegistry, as an Evaluator whose view
// maps this code's fixed-size workspace (kanegen/engine/generated_evaluator.hpp).
#include "flexible_tree/kinematics.hpp"
#include "kanegen/engine/generated_evaluator.hpp"

namespace kanegen::generated::flexible_tree {

namespace {

const bool registered = [] {
  GeneratedRegistry::instance().add(
      {kModelName, kContentHash, &make_generated_evaluator<GeneratedModel, Dynamics>});
  return true;
}();

}  // namespace

}  // namespace kanegen::generated::flexible_tree
