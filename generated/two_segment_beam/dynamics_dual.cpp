// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: two_segment_beam
// Model content hash (SHA-256): 0e51961569186d3cbc34ce84d67cff7f4865f0d08ed14765f8bc5fd90b126eef
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 0 (before CSE 0), dynamics 261
//
// Kane's equations by body over dual numbers (dynamics_impl.hpp): each result with its derivative along the
// direction the coordinates and speeds carry, for the exact Jacobian (runtime/include/kanegen/engine/jacobian.hpp).
#include "two_segment_beam/dynamics_impl.hpp"

namespace kanegen::generated::two_segment_beam {

template void GeneratedModel::evaluate<Dual>(double, const Dual*, const Dual*, const EvalOptions&, DynamicsT<Dual>&) const;

}  // namespace kanegen::generated::two_segment_beam
