// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: flexible_tree
// Model content hash (SHA-256): 4b0f729ebdd3045178d3cc5b905257c357d868315a72161172c604e277a21523
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 680 (before CSE 4838), dynamics 5152
//
// Kane's equations by body in double precision (dynamics_impl.hpp).
#include "flexible_tree/dynamics_impl.hpp"

namespace kanegen::generated::flexible_tree {

template void GeneratedModel::evaluate<double>(double, const double*, const double*, const EvalOptions&, DynamicsT<double>&) const;

}  // namespace kanegen::generated::flexible_tree
