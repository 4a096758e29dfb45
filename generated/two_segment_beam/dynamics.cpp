// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: two_segment_beam
// Model content hash (SHA-256): 0e51961569186d3cbc34ce84d67cff7f4865f0d08ed14765f8bc5fd90b126eef
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 0 (before CSE 0), dynamics 261
//
// Kane's equations in double precision (dynamics_impl.hpp) and the LDL^T of b (kinematics.hpp).
#include "two_segment_beam/dynamics_impl.hpp"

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
      const BeamModalData& md = *mb_.bodies[0].modal;
      {  // axial mode 0
        const Eigen::MatrixXd& Ga = md.G_axial[0];
        const double ge4 = Ga(4, 4)*eta[4] + Ga(4, 5)*eta[5] + Ga(4, 6)*eta[6] + Ga(4, 7)*eta[7];
        const double ge5 = Ga(5, 4)*eta[4] + Ga(5, 5)*eta[5] + Ga(5, 6)*eta[6] + Ga(5, 7)*eta[7];
        const double ge6 = Ga(6, 4)*eta[4] + Ga(6, 5)*eta[5] + Ga(6, 6)*eta[6] + Ga(6, 7)*eta[7];
        const double ge7 = Ga(7, 4)*eta[4] + Ga(7, 5)*eta[5] + Ga(7, 6)*eta[6] + Ga(7, 7)*eta[7];
        const double ge8 = Ga(8, 8)*eta[8] + Ga(8, 9)*eta[9] + Ga(8, 10)*eta[10] + Ga(8, 11)*eta[11];
        const double ge9 = Ga(9, 8)*eta[8] + Ga(9, 9)*eta[9] + Ga(9, 10)*eta[10] + Ga(9, 11)*eta[11];
        const double ge10 = Ga(10, 8)*eta[8] + Ga(10, 9)*eta[9] + Ga(10, 10)*eta[10] + Ga(10, 11)*eta[11];
        const double ge11 = Ga(11, 8)*eta[8] + Ga(11, 9)*eta[9] + Ga(11, 10)*eta[10] + Ga(11, 11)*eta[11];
        eta_G_eta[0] = ge4*eta[4] + ge5*eta[5] + ge6*eta[6] + ge7*eta[7] + ge8*eta[8] + ge9*eta[9] + ge10*eta[10] + ge11*eta[11];
        etad_G_eta[0] = ge4*etad[4] + ge5*etad[5] + ge6*etad[6] + ge7*etad[7] + ge8*etad[8] + ge9*etad[9] + ge10*etad[10] + ge11*etad[11];
        G_eta[8] = ge4;
        G_eta[10] = ge5;
        G_eta[12] = ge6;
        G_eta[14] = ge7;
        G_eta[16] = ge8;
        G_eta[18] = ge9;
        G_eta[20] = ge10;
        G_eta[22] = ge11;
      }
      {  // axial mode 1
        const Eigen::MatrixXd& Ga = md.G_axial[1];
        const double ge4 = Ga(4, 4)*eta[4] + Ga(4, 5)*eta[5] + Ga(4, 6)*eta[6] + Ga(4, 7)*eta[7];
        const double ge5 = Ga(5, 4)*eta[4] + Ga(5, 5)*eta[5] + Ga(5, 6)*eta[6] + Ga(5, 7)*eta[7];
        const double ge6 = Ga(6, 4)*eta[4] + Ga(6, 5)*eta[5] + Ga(6, 6)*eta[6] + Ga(6, 7)*eta[7];
        const double ge7 = Ga(7, 4)*eta[4] + Ga(7, 5)*eta[5] + Ga(7, 6)*eta[6] + Ga(7, 7)*eta[7];
        const double ge8 = Ga(8, 8)*eta[8] + Ga(8, 9)*eta[9] + Ga(8, 10)*eta[10] + Ga(8, 11)*eta[11];
        const double ge9 = Ga(9, 8)*eta[8] + Ga(9, 9)*eta[9] + Ga(9, 10)*eta[10] + Ga(9, 11)*eta[11];
        const double ge10 = Ga(10, 8)*eta[8] + Ga(10, 9)*eta[9] + Ga(10, 10)*eta[10] + Ga(10, 11)*eta[11];
        const double ge11 = Ga(11, 8)*eta[8] + Ga(11, 9)*eta[9] + Ga(11, 10)*eta[10] + Ga(11, 11)*eta[11];
        eta_G_eta[1] = ge4*eta[4] + ge5*eta[5] + ge6*eta[6] + ge7*eta[7] + ge8*eta[8] + ge9*eta[9] + ge10*eta[10] + ge11*eta[11];
        etad_G_eta[1] = ge4*etad[4] + ge5*etad[5] + ge6*etad[6] + ge7*etad[7] + ge8*etad[8] + ge9*etad[9] + ge10*etad[10] + ge11*etad[11];
        G_eta[9] = ge4;
        G_eta[11] = ge5;
        G_eta[13] = ge6;
        G_eta[15] = ge7;
        G_eta[17] = ge8;
        G_eta[19] = ge9;
        G_eta[21] = ge10;
        G_eta[23] = ge11;
      }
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
