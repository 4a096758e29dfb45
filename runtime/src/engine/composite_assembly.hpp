#pragma once
// The composite-body recursion for B and F (KaneMethod::Composite), internal to the generic engine.
#include "kanegen/engine/multibody.hpp"

namespace kanegen::detail {

// From the leaves to the root: each body's composite (its M_k plus its children's composites
// mapped through their parent maps) and composite forces; B's blocks between a body's own speeds
// and those of itself and its ancestors; F at the own speeds. Needs, per body, joint_S, parent_map,
// composite_M = M_k and composite_F = gen (with the loads), as evaluate() leaves them; adds to F
// (which holds the structural forces) and writes B, which must be zero where no block is written.
void composite_assembly(const MultibodyModel& model, MultibodyData& d);

}  // namespace kanegen::detail
