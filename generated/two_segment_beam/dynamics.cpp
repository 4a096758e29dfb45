// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: two_segment_beam
// Model content hash (SHA-256): 0e51961569186d3cbc34ce84d67cff7f4865f0d08ed14765f8bc5fd90b126eef
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 0 (before CSE 0), dynamics 261
//
// Kane's equations in double precision (dynamics_impl.hpp) and the LDL^T of b (kinematics.hpp).
#include "two_segment_beam/dynamics_impl.hpp"

#include <algorithm>
#include <array>

namespace kanegen::generated::two_segment_beam {

template void GeneratedModel::evaluate<double>(double, const double*, const double*, const EvalOptions&, DynamicsT<double>&) const;

double GeneratedModel::prescribed_forces(const DynamicsT<double>&, const double*, double*) {
  double power = 0.0;
  return power;
}

// Each sum in the order of the runtime's loop over G_j's non-zeros (ascending rows, then columns).
bool GeneratedModel::membrane_products(int body, const double* eta, const double* etad, double* eta_G_eta,
                                       double* etad_G_eta, double* G_eta) const {
  switch (body) {
    case 1: {
      // The 2 modes' G_j share one pattern: the products are a loop over the modes on their entries packed
      // mode-innermost (membrane_pack_); each mode's sums keep the order of the per-mode code below.
      // eta and eta' are read before the first store into G_eta, which the compiler cannot tell apart from them.
      const double* g = membrane_pack_.data() + 0;
      const double e4 = eta[4];
      const double e5 = eta[5];
      const double e6 = eta[6];
      const double e7 = eta[7];
      const double e8 = eta[8];
      const double e9 = eta[9];
      const double e10 = eta[10];
      const double e11 = eta[11];
      const double ed4 = etad[4];
      const double ed5 = etad[5];
      const double ed6 = etad[6];
      const double ed7 = etad[7];
      const double ed8 = etad[8];
      const double ed9 = etad[9];
      const double ed10 = etad[10];
      const double ed11 = etad[11];
      // One loop over the modes with every row in it, into local arrays (which nothing else can alias, so the
      // compiler vectorises the loop whole), copied out after: a loop per row was unrolled into 8.7 KB of code
      // for kane_beam_axial's ten modes.
      std::array<double, 16> ge_out;
      std::array<double, 2> q, qd;
      for (int j = 0; j < 2; ++j) {
        const double ge4 = g[0 + j]*e4 + g[2 + j]*e5 + g[4 + j]*e6 + g[6 + j]*e7;
        const double ge5 = g[8 + j]*e4 + g[10 + j]*e5 + g[12 + j]*e6 + g[14 + j]*e7;
        const double ge6 = g[16 + j]*e4 + g[18 + j]*e5 + g[20 + j]*e6 + g[22 + j]*e7;
        const double ge7 = g[24 + j]*e4 + g[26 + j]*e5 + g[28 + j]*e6 + g[30 + j]*e7;
        const double ge8 = g[32 + j]*e8 + g[34 + j]*e9 + g[36 + j]*e10 + g[38 + j]*e11;
        const double ge9 = g[40 + j]*e8 + g[42 + j]*e9 + g[44 + j]*e10 + g[46 + j]*e11;
        const double ge10 = g[48 + j]*e8 + g[50 + j]*e9 + g[52 + j]*e10 + g[54 + j]*e11;
        const double ge11 = g[56 + j]*e8 + g[58 + j]*e9 + g[60 + j]*e10 + g[62 + j]*e11;
        ge_out[0 + j] = ge4;
        ge_out[2 + j] = ge5;
        ge_out[4 + j] = ge6;
        ge_out[6 + j] = ge7;
        ge_out[8 + j] = ge8;
        ge_out[10 + j] = ge9;
        ge_out[12 + j] = ge10;
        ge_out[14 + j] = ge11;
        q[j] = ge4*e4 + ge5*e5 + ge6*e6 + ge7*e7 + ge8*e8 + ge9*e9 + ge10*e10 + ge11*e11;
        qd[j] = ge4*ed4 + ge5*ed5 + ge6*ed6 + ge7*ed7 + ge8*ed8 + ge9*ed9 + ge10*ed10 + ge11*ed11;
      }
      std::copy_n(ge_out.data() + 0, 2, G_eta + 8);
      std::copy_n(ge_out.data() + 2, 2, G_eta + 10);
      std::copy_n(ge_out.data() + 4, 2, G_eta + 12);
      std::copy_n(ge_out.data() + 6, 2, G_eta + 14);
      std::copy_n(ge_out.data() + 8, 2, G_eta + 16);
      std::copy_n(ge_out.data() + 10, 2, G_eta + 18);
      std::copy_n(ge_out.data() + 12, 2, G_eta + 20);
      std::copy_n(ge_out.data() + 14, 2, G_eta + 22);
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
  double a0 = b[143];
  double a1 = b[130];
  double a2 = b[117];
  double a3 = b[104];
  double a4 = b[91];
  double a5 = b[78];
  double a6 = b[65];
  double a7 = b[52];
  double a8 = b[39];
  double a9 = b[26];
  double a10 = b[13];
  double a11 = b[0];
  const double inv_d0 = 1.0 / a0;
  const double inv_d1 = 1.0 / a1;
  const double inv_d2 = 1.0 / a2;
  const double inv_d3 = 1.0 / a3;
  const double inv_d4 = 1.0 / a4;
  const double inv_d5 = 1.0 / a5;
  const double inv_d6 = 1.0 / a6;
  const double inv_d7 = 1.0 / a7;
  const double inv_d8 = 1.0 / a8;
  const double inv_d9 = 1.0 / a9;
  const double inv_d10 = 1.0 / a10;
  const double inv_d11 = 1.0 / a11;
  out[0] = a0;
  out[1] = a1;
  out[2] = a2;
  out[3] = a3;
  out[4] = a4;
  out[5] = a5;
  out[6] = a6;
  out[7] = a7;
  out[8] = a8;
  out[9] = a9;
  out[10] = a10;
  out[11] = a11;
  inv_d[0] = inv_d0;
  inv_d[1] = inv_d1;
  inv_d[2] = inv_d2;
  inv_d[3] = inv_d3;
  inv_d[4] = inv_d4;
  inv_d[5] = inv_d5;
  inv_d[6] = inv_d6;
  inv_d[7] = inv_d7;
  inv_d[8] = inv_d8;
  inv_d[9] = inv_d9;
  inv_d[10] = inv_d10;
  inv_d[11] = inv_d11;
}

double GeneratedModel::MassLdltKernel::finite_probe(const double* b) {
  double zero = 0.0;
  zero += 0.0 * b[143];
  zero += 0.0 * b[130];
  zero += 0.0 * b[117];
  zero += 0.0 * b[104];
  zero += 0.0 * b[91];
  zero += 0.0 * b[78];
  zero += 0.0 * b[65];
  zero += 0.0 * b[52];
  zero += 0.0 * b[39];
  zero += 0.0 * b[26];
  zero += 0.0 * b[13];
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
  x[8] *= inv_d[8];
  x[9] *= inv_d[9];
  x[10] *= inv_d[10];
  x[11] *= inv_d[11];
}

// The held b's LDL^T (kHeldSpeeds) as straight-line code over its pattern (generator/kanegen_gen/ldlt.py): every stored
// entry a local, the results stored once at the end.
void GeneratedModel::HeldLdltKernel::factor(const double* b, double* out, double* inv_d) {
  double a0 = b[143];
  double a1 = b[130];
  double a2 = b[117];
  double a3 = b[104];
  double a4 = b[91];
  double a5 = b[78];
  double a6 = b[65];
  double a7 = b[52];
  double a8 = b[39];
  double a9 = b[26];
  double a10 = b[13];
  double a11 = b[0];
  const double inv_d0 = 1.0 / a0;
  const double inv_d1 = 1.0 / a1;
  const double inv_d2 = 1.0 / a2;
  const double inv_d3 = 1.0 / a3;
  const double inv_d4 = 1.0 / a4;
  const double inv_d5 = 1.0 / a5;
  const double inv_d6 = 1.0 / a6;
  const double inv_d7 = 1.0 / a7;
  const double inv_d8 = 1.0 / a8;
  const double inv_d9 = 1.0 / a9;
  const double inv_d10 = 1.0 / a10;
  const double inv_d11 = 1.0 / a11;
  out[0] = a0;
  out[1] = a1;
  out[2] = a2;
  out[3] = a3;
  out[4] = a4;
  out[5] = a5;
  out[6] = a6;
  out[7] = a7;
  out[8] = a8;
  out[9] = a9;
  out[10] = a10;
  out[11] = a11;
  inv_d[0] = inv_d0;
  inv_d[1] = inv_d1;
  inv_d[2] = inv_d2;
  inv_d[3] = inv_d3;
  inv_d[4] = inv_d4;
  inv_d[5] = inv_d5;
  inv_d[6] = inv_d6;
  inv_d[7] = inv_d7;
  inv_d[8] = inv_d8;
  inv_d[9] = inv_d9;
  inv_d[10] = inv_d10;
  inv_d[11] = inv_d11;
}

double GeneratedModel::HeldLdltKernel::finite_probe(const double* b) {
  double zero = 0.0;
  zero += 0.0 * b[143];
  zero += 0.0 * b[130];
  zero += 0.0 * b[117];
  zero += 0.0 * b[104];
  zero += 0.0 * b[91];
  zero += 0.0 * b[78];
  zero += 0.0 * b[65];
  zero += 0.0 * b[52];
  zero += 0.0 * b[39];
  zero += 0.0 * b[26];
  zero += 0.0 * b[13];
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
  x[8] *= inv_d[8];
  x[9] *= inv_d[9];
  x[10] *= inv_d[10];
  x[11] *= inv_d[11];
}

}  // namespace kanegen::generated::two_segment_beam
