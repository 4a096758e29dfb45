// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: kane_beam
// Model content hash (SHA-256): ca83ad7f541b13a7e43b2843afda21dcdf9ce3f6f08f50e2d122fbb507168c7b
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 3 (before CSE 5), dynamics 347
//
// Kane's equations in double precision (dynamics_impl.hpp) and the LDL^T of b (kinematics.hpp).
#include "kane_beam/dynamics_impl.hpp"

#include <algorithm>
#include <array>

namespace kanegen::generated::kane_beam {

template void GeneratedModel::evaluate<double>(double, const double*, const double*, const EvalOptions&, DynamicsT<double>&) const;

double GeneratedModel::prescribed_forces(const DynamicsT<double>& d, const double* ydot, double* lambda) {
  double power = 0.0;
  {
    const double l = -d.F[0] + d.B(1, 0)*ydot[0] + d.B(2, 0)*ydot[1] + d.B(3, 0)*ydot[2] + d.B(4, 0)*ydot[3] + d.B(5, 0)*ydot[4] + d.B(0, 0)*d.kin.ud_p[0];
    lambda[0] = l;
    power += l * d.kin.u[0];
  }
  return power;
}

// Each sum in the order of the runtime's loop over G_j's non-zeros (ascending rows, then columns).
bool GeneratedModel::membrane_products(int body, const double* eta, const double* etad, double* eta_G_eta,
                                       double* etad_G_eta, double* G_eta) const {
  switch (body) {
    case 2: {
      // The 2 modes' G_j share one pattern: the products are a loop over the modes on their entries packed
      // mode-innermost (membrane_pack_); each mode's sums keep the order of the per-mode code below.
      // eta and eta' are read before the first store into G_eta, which the compiler cannot tell apart from them.
      const double* g = membrane_pack_.data() + 0;
      const double e2 = eta[2];
      const double e3 = eta[3];
      const double e4 = eta[4];
      const double e5 = eta[5];
      const double e6 = eta[6];
      const double e7 = eta[7];
      const double ed2 = etad[2];
      const double ed3 = etad[3];
      const double ed4 = etad[4];
      const double ed5 = etad[5];
      const double ed6 = etad[6];
      const double ed7 = etad[7];
      // One loop over the modes with every row in it, into local arrays (which nothing else can alias, so the
      // compiler vectorises the loop whole), copied out after: a loop per row was unrolled into 8.7 KB of code
      // for kane_beam_axial's ten modes.
      std::array<double, 12> ge_out;
      std::array<double, 2> q, qd;
      for (int j = 0; j < 2; ++j) {
        const double ge2 = g[0 + j]*e2 + g[2 + j]*e3 + g[4 + j]*e4;
        const double ge3 = g[6 + j]*e2 + g[8 + j]*e3 + g[10 + j]*e4;
        const double ge4 = g[12 + j]*e2 + g[14 + j]*e3 + g[16 + j]*e4;
        const double ge5 = g[18 + j]*e5 + g[20 + j]*e6 + g[22 + j]*e7;
        const double ge6 = g[24 + j]*e5 + g[26 + j]*e6 + g[28 + j]*e7;
        const double ge7 = g[30 + j]*e5 + g[32 + j]*e6 + g[34 + j]*e7;
        ge_out[0 + j] = ge2;
        ge_out[2 + j] = ge3;
        ge_out[4 + j] = ge4;
        ge_out[6 + j] = ge5;
        ge_out[8 + j] = ge6;
        ge_out[10 + j] = ge7;
        q[j] = ge2*e2 + ge3*e3 + ge4*e4 + ge5*e5 + ge6*e6 + ge7*e7;
        qd[j] = ge2*ed2 + ge3*ed3 + ge4*ed4 + ge5*ed5 + ge6*ed6 + ge7*ed7;
      }
      std::copy_n(ge_out.data() + 0, 2, G_eta + 4);
      std::copy_n(ge_out.data() + 2, 2, G_eta + 6);
      std::copy_n(ge_out.data() + 4, 2, G_eta + 8);
      std::copy_n(ge_out.data() + 6, 2, G_eta + 10);
      std::copy_n(ge_out.data() + 8, 2, G_eta + 12);
      std::copy_n(ge_out.data() + 10, 2, G_eta + 14);
      std::copy(q.begin(), q.end(), eta_G_eta);
      std::copy(qd.begin(), qd.end(), etad_G_eta);
      return true;
    }
    default:
      return false;
  }
}

// b's LDL^T as straight-line code over its pattern (generator/kanegen_gen/ldlt.py): every stored
// entry a local, the results stored once at the end.
void GeneratedModel::MassLdltKernel::factor(const double* b, double* out, double* inv_d) {
  double a0 = b[63];
  double a1 = b[54];
  double a2 = b[45];
  double a3 = b[36];
  double a4 = b[27];
  double a5 = b[18];
  double a6 = b[9];
  double a7 = b[0];
  const double inv_d0 = 1.0 / a0;
  const double inv_d1 = 1.0 / a1;
  const double inv_d2 = 1.0 / a2;
  const double inv_d3 = 1.0 / a3;
  const double inv_d4 = 1.0 / a4;
  const double inv_d5 = 1.0 / a5;
  const double inv_d6 = 1.0 / a6;
  const double inv_d7 = 1.0 / a7;
  out[0] = a0;
  out[1] = a1;
  out[2] = a2;
  out[3] = a3;
  out[4] = a4;
  out[5] = a5;
  out[6] = a6;
  out[7] = a7;
  inv_d[0] = inv_d0;
  inv_d[1] = inv_d1;
  inv_d[2] = inv_d2;
  inv_d[3] = inv_d3;
  inv_d[4] = inv_d4;
  inv_d[5] = inv_d5;
  inv_d[6] = inv_d6;
  inv_d[7] = inv_d7;
}

double GeneratedModel::MassLdltKernel::finite_probe(const double* b) {
  double zero = 0.0;
  zero += 0.0 * b[63];
  zero += 0.0 * b[54];
  zero += 0.0 * b[45];
  zero += 0.0 * b[36];
  zero += 0.0 * b[27];
  zero += 0.0 * b[18];
  zero += 0.0 * b[9];
  zero += 0.0 * b[0];
  return zero;
}

void GeneratedModel::MassLdltKernel::solve(const double*, const double* inv_d, double* x) {
  x[0] *= inv_d[0];
  x[1] *= inv_d[1];
  x[2] *= inv_d[2];
  x[3] *= inv_d[3];
  x[4] *= inv_d[4];
  x[5] *= inv_d[5];
  x[6] *= inv_d[6];
  x[7] *= inv_d[7];
}

// The held b's LDL^T (kHeldSpeeds) as straight-line code over its pattern (generator/kanegen_gen/ldlt.py): every stored
// entry a local, the results stored once at the end.
void GeneratedModel::HeldLdltKernel::factor(const double* b, double* out, double* inv_d) {
  double a0 = b[63];
  double a1 = b[54];
  double a2 = b[45];
  double a3 = b[36];
  double a4 = b[27];
  double a5 = b[18];
  double a6 = b[9];
  double a7 = b[0];
  const double inv_d0 = 1.0 / a0;
  const double inv_d1 = 1.0 / a1;
  const double inv_d2 = 1.0 / a2;
  const double inv_d3 = 1.0 / a3;
  const double inv_d4 = 1.0 / a4;
  const double inv_d5 = 1.0 / a5;
  const double inv_d6 = 1.0 / a6;
  const double inv_d7 = 1.0 / a7;
  out[0] = a0;
  out[1] = a1;
  out[2] = a2;
  out[3] = a3;
  out[4] = a4;
  out[5] = a5;
  out[6] = a6;
  out[7] = a7;
  inv_d[0] = inv_d0;
  inv_d[1] = inv_d1;
  inv_d[2] = inv_d2;
  inv_d[3] = inv_d3;
  inv_d[4] = inv_d4;
  inv_d[5] = inv_d5;
  inv_d[6] = inv_d6;
  inv_d[7] = inv_d7;
}

double GeneratedModel::HeldLdltKernel::finite_probe(const double* b) {
  double zero = 0.0;
  zero += 0.0 * b[63];
  zero += 0.0 * b[54];
  zero += 0.0 * b[45];
  zero += 0.0 * b[36];
  zero += 0.0 * b[27];
  zero += 0.0 * b[18];
  zero += 0.0 * b[9];
  zero += 0.0 * b[0];
  return zero;
}

void GeneratedModel::HeldLdltKernel::solve(const double*, const double* inv_d, double* x) {
  x[0] *= inv_d[0];
  x[1] *= inv_d[1];
  x[2] *= inv_d[2];
  x[3] *= inv_d[3];
  x[4] *= inv_d[4];
  x[5] *= inv_d[5];
  x[6] *= inv_d[6];
  x[7] *= inv_d[7];
}

}  // namespace kanegen::generated::kane_beam
