// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: double_pendulum
// Model content hash (SHA-256): 939673d6fce1e2d09117d64f92e59cddd914e2ab4e516b67e42ec8a723055430
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 27 (before CSE 40), dynamics 69
//
// Kane's equations by body over dual numbers (dynamics_impl.hpp): each result with its derivative along the
// direction the coordinates and speeds carry, for the exact Jacobian (runtime/include/kanegen/engine/jacobian.hpp).
#include "double_pendulum/dynamics_impl.hpp"

namespace kanegen::generated::double_pendulum {

template void GeneratedModel::evaluate<Dual>(double, const Dual*, const Dual*, const EvalOptions&, DynamicsT<Dual>&) const;

}  // namespace kanegen::generated::double_pendulum
