// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: space_manipulator
// Model content hash (SHA-256): 2b1b0102d19b054fe57209066b386e14f2c62da25f58afd9661d88124fd39995
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 100 (before CSE 169), dynamics 1532
//
// Registers this model's generated code in kanegen::GeneratedRegistry, as an Evaluator whose view
// maps this code's fixed-size workspace (kanegen/engine/generated_evaluator.hpp).
#include "space_manipulator/kinematics.hpp"
#include "kanegen/engine/generated_evaluator.hpp"

namespace kanegen::generated::space_manipulator {

namespace {

const bool registered = [] {
  GeneratedRegistry::instance().add(
      {kModelName, kContentHash, &make_generated_evaluator<GeneratedModel, Dynamics>});
  return true;
}();

}  // namespace

}  // namespace kanegen::generated::space_manipulator
