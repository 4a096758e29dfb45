// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: double_pendulum
// Model content hash (SHA-256): 939673d6fce1e2d09117d64f92e59cddd914e2ab4e516b67e42ec8a723055430
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 27 (before CSE 40), dynamics 69
//
// Kane's equations in double precision (dynamics_impl.hpp) and the LDL^T of b (kinematics.hpp).
#include "double_pendulum/dynamics_impl.hpp"

namespace kanegen::generated::double_pendulum {

template void GeneratedModel::evaluate<double>(double, const double*, const double*, const EvalOptions&, DynamicsT<double>&) const;

double GeneratedModel::prescribed_forces(const DynamicsT<double>&, const double*, double*) {
  double power = 0.0;
  return power;
}

bool GeneratedModel::membrane_products(int, const double*, const double*, double*, double*,
                                       double*) const {
  return false;
}

// b's LDL^T as straight-line code over its pattern (generator/kanegen_gen/ldlt.py): every stored
// entry a local, the results stored once at the end.
void GeneratedModel::MassLdltKernel::factor(const double* b, double* out, double* inv_d) {
  double a0 = b[3];
  double a2 = b[1];
  double a1 = b[0];
  const double inv_d0 = 1.0 / a0;
  const double w2 = a2;
  a2 *= inv_d0;
  a1 -= a2 * w2;
  const double inv_d1 = 1.0 / a1;
  out[0] = a0;
  out[1] = a1;
  out[2] = a2;
  inv_d[0] = inv_d0;
  inv_d[1] = inv_d1;
}

double GeneratedModel::MassLdltKernel::finite_probe(const double* b) {
  double zero = 0.0;
  zero += 0.0 * b[3];
  zero += 0.0 * b[1];
  zero += 0.0 * b[0];
  return zero;
}

void GeneratedModel::MassLdltKernel::solve(const double* a, const double* inv_d, double* x) {
  x[1] -= a[2] * x[0];
  x[0] *= inv_d[0];
  x[1] *= inv_d[1];
  x[0] -= a[2] * x[1];
}

}  // namespace kanegen::generated::double_pendulum
