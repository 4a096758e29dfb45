// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: kane_beam
// Model content hash (SHA-256): ca83ad7f541b13a7e43b2843afda21dcdf9ce3f6f08f50e2d122fbb507168c7b
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 3 (before CSE 5), dynamics 347
//
// Kane's equations by body over dual numbers (dynamics_impl.hpp): each result with its derivative along the
// direction the coordinates and speeds carry, for the exact Jacobian (runtime/include/kanegen/engine/jacobian.hpp).
#include "kane_beam/dynamics_impl.hpp"

namespace kanegen::generated::kane_beam {

template void GeneratedModel::evaluate<Dual>(double, const Dual*, const Dual*, const EvalOptions&, DynamicsT<Dual>&) const;

}  // namespace kanegen::generated::kane_beam
