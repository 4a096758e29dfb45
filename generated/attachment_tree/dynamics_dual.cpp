// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: attachment_tree
// Model content hash (SHA-256): 644b2975a5079c3c1051fbeaef022244a3d130468c5f60706bc905c6dd5abaa9
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 1059 (before CSE 20741), dynamics 12451
//
// Kane's equations by body over dual numbers (dynamics_impl.hpp): each result with its derivative along the
// direction the coordinates and speeds carry, for the exact Jacobian (runtime/include/kanegen/engine/jacobian.hpp).
#include "attachment_tree/dynamics_impl.hpp"

namespace kanegen::generated::attachment_tree {

template void GeneratedModel::evaluate<Dual>(double, const Dual*, const Dual*, const EvalOptions&, DynamicsT<Dual>&) const;

}  // namespace kanegen::generated::attachment_tree
