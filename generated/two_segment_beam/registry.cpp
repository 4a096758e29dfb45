// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: two_segment_beam
// Model content hash (SHA-256): 0e51961569186d3cbc34ce84d67cff7f4865f0d08ed14765f8bc5fd90b126eef
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 0 (before CSE 0), dynamics 261
//
// Registers this model's generated code in kanegen::GeneratedRegistry, as an Evaluator whose view
// maps this code's fixed-size workspace (kanegen/engine/generated_evaluator.hpp).
#include "two_segment_beam/kinematics.hpp"
#include "kanegen/engine/generated_evaluator.hpp"

namespace kanegen::generated::two_segment_beam {

namespace {

const bool registered = [] {
  GeneratedRegistry::instance().add(
      {kModelName, kContentHash, &make_generated_evaluator<GeneratedModel, Dynamics>});
  return true;
}();

}  // namespace

}  // namespace kanegen::generated::two_segment_beam
