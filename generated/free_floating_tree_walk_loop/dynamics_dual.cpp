// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: free_floating_tree_walk_loop
// Model content hash (SHA-256): 11ce701f8a8a0f50eda178ead5f59c4201b6f905a2bff71d8e0506b042a4ef74
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 477 (before CSE 1567), dynamics 2246
//
// Kane's equations by body over dual numbers (dynamics_impl.hpp): each result with its derivative along the
// direction the coordinates and speeds carry, for the exact Jacobian (runtime/include/kanegen/engine/jacobian.hpp).
#include "free_floating_tree_walk_loop/dynamics_impl.hpp"

namespace kanegen::generated::free_floating_tree_walk_loop {

template void GeneratedModel::evaluate<Dual>(double, const Dual*, const Dual*, const EvalOptions&, DynamicsT<Dual>&) const;

}  // namespace kanegen::generated::free_floating_tree_walk_loop
