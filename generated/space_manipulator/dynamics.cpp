// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: space_manipulator
// Model content hash (SHA-256): 2b1b0102d19b054fe57209066b386e14f2c62da25f58afd9661d88124fd39995
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 107 (before CSE 176), dynamics 2041
//
// Kane's equations by body in double precision (dynamics_impl.hpp).
#include "space_manipulator/dynamics_impl.hpp"

namespace kanegen::generated::space_manipulator {

template void GeneratedModel::evaluate<double>(double, const double*, const double*, const EvalOptions&, DynamicsT<double>&) const;

}  // namespace kanegen::generated::space_manipulator
