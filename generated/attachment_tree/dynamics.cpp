// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: attachment_tree
// Model content hash (SHA-256): 644b2975a5079c3c1051fbeaef022244a3d130468c5f60706bc905c6dd5abaa9
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 1019 (before CSE 12083), dynamics 18362
//
// Kane's equations by body in double precision (dynamics_impl.hpp).
#include "attachment_tree/dynamics_impl.hpp"

namespace kanegen::generated::attachment_tree {

template void GeneratedModel::evaluate<double>(double, const double*, const double*, const EvalOptions&, DynamicsT<double>&) const;

}  // namespace kanegen::generated::attachment_tree
