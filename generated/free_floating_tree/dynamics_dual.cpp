// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: free_floating_tree
// Model content hash (SHA-256): f14156c00e3c377c60ae67640875dd999a9c734937a241183fe1a76b1756bc46
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 477 (before CSE 1567), dynamics 1944
//
// Kane's equations by body over dual numbers (dynamics_impl.hpp): each result with its derivative along the
// direction the coordinates and speeds carry, for the exact Jacobian (runtime/include/kanegen/engine/jacobian.hpp).
#include "free_floating_tree/dynamics_impl.hpp"

namespace kanegen::generated::free_floating_tree {

template void GeneratedModel::evaluate<Dual>(double, const Dual*, const Dual*, const EvalOptions&, DynamicsT<Dual>&) const;

}  // namespace kanegen::generated::free_floating_tree
