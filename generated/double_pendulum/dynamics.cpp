// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: double_pendulum
// Model content hash (SHA-256): 939673d6fce1e2d09117d64f92e59cddd914e2ab4e516b67e42ec8a723055430
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 27 (before CSE 36), dynamics 128
//
// Kane's equations by body in double precision (dynamics_impl.hpp).
#include "double_pendulum/dynamics_impl.hpp"

namespace kanegen::generated::double_pendulum {

template void GeneratedModel::evaluate<double>(double, const double*, const double*, const EvalOptions&, DynamicsT<double>&) const;

}  // namespace kanegen::generated::double_pendulum
