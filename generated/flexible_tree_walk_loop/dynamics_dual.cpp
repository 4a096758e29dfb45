// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: flexible_tree_walk_loop
// Model content hash (SHA-256): cd9fe336818937b7a41ef5e3508b7beafcffffc9d3e2d9a4a551f1f705feb64a
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 724 (before CSE 6286), dynamics 5585
//
// Kane's equations by body over dual numbers (dynamics_impl.hpp): each result with its derivative along the
// direction the coordinates and speeds carry, for the exact Jacobian (runtime/include/kanegen/engine/jacobian.hpp).
#include "flexible_tree_walk_loop/dynamics_impl.hpp"

namespace kanegen::generated::flexible_tree_walk_loop {

template void GeneratedModel::evaluate<Dual>(double, const Dual*, const Dual*, const EvalOptions&, DynamicsT<Dual>&) const;

}  // namespace kanegen::generated::flexible_tree_walk_loop
