// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: two_segment_beam
// Model content hash (SHA-256): 0e51961569186d3cbc34ce84d67cff7f4865f0d08ed14765f8bc5fd90b126eef
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 0 (before CSE 0), dynamics 373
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
  double a0 = b[39];
  double a12 = b[27];
  double a1 = b[26];
  double a2 = b[13];
  double a13 = b[1];
  double a3 = b[0];
  double a4 = b[143];
  double a14 = b[131];
  double a15 = b[119];
  double a16 = b[107];
  double a5 = b[130];
  double a17 = b[118];
  double a18 = b[106];
  double a6 = b[117];
  double a19 = b[105];
  double a7 = b[104];
  double a8 = b[91];
  double a20 = b[79];
  double a21 = b[67];
  double a22 = b[55];
  double a9 = b[78];
  double a23 = b[66];
  double a24 = b[54];
  double a10 = b[65];
  double a25 = b[53];
  double a11 = b[52];
  const double inv_d0 = 1.0 / a0;
  const double w12 = a12;
  a12 *= inv_d0;
  a1 -= a12 * w12;
  const double inv_d1 = 1.0 / a1;
  const double inv_d2 = 1.0 / a2;
  const double w13 = a13;
  a13 *= inv_d2;
  a3 -= a13 * w13;
  const double inv_d3 = 1.0 / a3;
  const double inv_d4 = 1.0 / a4;
  const double w14 = a14;
  a14 *= inv_d4;
  const double w15 = a15;
  a15 *= inv_d4;
  const double w16 = a16;
  a16 *= inv_d4;
  a5 -= a14 * w14;
  a17 -= a15 * w14;
  a18 -= a16 * w14;
  a6 -= a15 * w15;
  a19 -= a16 * w15;
  a7 -= a16 * w16;
  const double inv_d5 = 1.0 / a5;
  const double w17 = a17;
  a17 *= inv_d5;
  const double w18 = a18;
  a18 *= inv_d5;
  a6 -= a17 * w17;
  a19 -= a18 * w17;
  a7 -= a18 * w18;
  const double inv_d6 = 1.0 / a6;
  const double w19 = a19;
  a19 *= inv_d6;
  a7 -= a19 * w19;
  const double inv_d7 = 1.0 / a7;
  const double inv_d8 = 1.0 / a8;
  const double w20 = a20;
  a20 *= inv_d8;
  const double w21 = a21;
  a21 *= inv_d8;
  const double w22 = a22;
  a22 *= inv_d8;
  a9 -= a20 * w20;
  a23 -= a21 * w20;
  a24 -= a22 * w20;
  a10 -= a21 * w21;
  a25 -= a22 * w21;
  a11 -= a22 * w22;
  const double inv_d9 = 1.0 / a9;
  const double w23 = a23;
  a23 *= inv_d9;
  const double w24 = a24;
  a24 *= inv_d9;
  a10 -= a23 * w23;
  a25 -= a24 * w23;
  a11 -= a24 * w24;
  const double inv_d10 = 1.0 / a10;
  const double w25 = a25;
  a25 *= inv_d10;
  a11 -= a25 * w25;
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
  out[12] = a12;
  out[13] = a13;
  out[14] = a14;
  out[15] = a15;
  out[16] = a16;
  out[17] = a17;
  out[18] = a18;
  out[19] = a19;
  out[20] = a20;
  out[21] = a21;
  out[22] = a22;
  out[23] = a23;
  out[24] = a24;
  out[25] = a25;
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
  zero += 0.0 * b[39];
  zero += 0.0 * b[27];
  zero += 0.0 * b[26];
  zero += 0.0 * b[13];
  zero += 0.0 * b[1];
  zero += 0.0 * b[0];
  zero += 0.0 * b[143];
  zero += 0.0 * b[131];
  zero += 0.0 * b[119];
  zero += 0.0 * b[107];
  zero += 0.0 * b[130];
  zero += 0.0 * b[118];
  zero += 0.0 * b[106];
  zero += 0.0 * b[117];
  zero += 0.0 * b[105];
  zero += 0.0 * b[104];
  zero += 0.0 * b[91];
  zero += 0.0 * b[79];
  zero += 0.0 * b[67];
  zero += 0.0 * b[55];
  zero += 0.0 * b[78];
  zero += 0.0 * b[66];
  zero += 0.0 * b[54];
  zero += 0.0 * b[65];
  zero += 0.0 * b[53];
  zero += 0.0 * b[52];
  return zero;
}

void GeneratedModel::MassLdltKernel::solve(const double* a, const double* inv_d, double* x) {
  x[1] -= a[12] * x[0];
  x[3] -= a[13] * x[2];
  x[5] -= a[14] * x[4];
  x[6] -= a[15] * x[4];
  x[7] -= a[16] * x[4];
  x[6] -= a[17] * x[5];
  x[7] -= a[18] * x[5];
  x[7] -= a[19] * x[6];
  x[9] -= a[20] * x[8];
  x[10] -= a[21] * x[8];
  x[11] -= a[22] * x[8];
  x[10] -= a[23] * x[9];
  x[11] -= a[24] * x[9];
  x[11] -= a[25] * x[10];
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
  x[10] -= a[25] * x[11];
  x[9] -= a[24] * x[11];
  x[9] -= a[23] * x[10];
  x[8] -= a[22] * x[11];
  x[8] -= a[21] * x[10];
  x[8] -= a[20] * x[9];
  x[6] -= a[19] * x[7];
  x[5] -= a[18] * x[7];
  x[5] -= a[17] * x[6];
  x[4] -= a[16] * x[7];
  x[4] -= a[15] * x[6];
  x[4] -= a[14] * x[5];
  x[2] -= a[13] * x[3];
  x[0] -= a[12] * x[1];
}

// The held b's LDL^T (kHeldSpeeds) as straight-line code over its pattern (generator/kanegen_gen/ldlt.py): every stored
// entry a local, the results stored once at the end.
void GeneratedModel::HeldLdltKernel::factor(const double* b, double* out, double* inv_d) {
  double a0 = b[13];
  double a1 = b[0];
  double a2 = b[39];
  double a12 = b[27];
  double a3 = b[26];
  double a4 = b[143];
  double a13 = b[131];
  double a14 = b[119];
  double a15 = b[107];
  double a5 = b[130];
  double a16 = b[118];
  double a17 = b[106];
  double a6 = b[117];
  double a18 = b[105];
  double a7 = b[104];
  double a8 = b[91];
  double a19 = b[79];
  double a20 = b[67];
  double a21 = b[55];
  double a9 = b[78];
  double a22 = b[66];
  double a23 = b[54];
  double a10 = b[65];
  double a24 = b[53];
  double a11 = b[52];
  const double inv_d0 = 1.0 / a0;
  const double inv_d1 = 1.0 / a1;
  const double inv_d2 = 1.0 / a2;
  const double w12 = a12;
  a12 *= inv_d2;
  a3 -= a12 * w12;
  const double inv_d3 = 1.0 / a3;
  const double inv_d4 = 1.0 / a4;
  const double w13 = a13;
  a13 *= inv_d4;
  const double w14 = a14;
  a14 *= inv_d4;
  const double w15 = a15;
  a15 *= inv_d4;
  a5 -= a13 * w13;
  a16 -= a14 * w13;
  a17 -= a15 * w13;
  a6 -= a14 * w14;
  a18 -= a15 * w14;
  a7 -= a15 * w15;
  const double inv_d5 = 1.0 / a5;
  const double w16 = a16;
  a16 *= inv_d5;
  const double w17 = a17;
  a17 *= inv_d5;
  a6 -= a16 * w16;
  a18 -= a17 * w16;
  a7 -= a17 * w17;
  const double inv_d6 = 1.0 / a6;
  const double w18 = a18;
  a18 *= inv_d6;
  a7 -= a18 * w18;
  const double inv_d7 = 1.0 / a7;
  const double inv_d8 = 1.0 / a8;
  const double w19 = a19;
  a19 *= inv_d8;
  const double w20 = a20;
  a20 *= inv_d8;
  const double w21 = a21;
  a21 *= inv_d8;
  a9 -= a19 * w19;
  a22 -= a20 * w19;
  a23 -= a21 * w19;
  a10 -= a20 * w20;
  a24 -= a21 * w20;
  a11 -= a21 * w21;
  const double inv_d9 = 1.0 / a9;
  const double w22 = a22;
  a22 *= inv_d9;
  const double w23 = a23;
  a23 *= inv_d9;
  a10 -= a22 * w22;
  a24 -= a23 * w22;
  a11 -= a23 * w23;
  const double inv_d10 = 1.0 / a10;
  const double w24 = a24;
  a24 *= inv_d10;
  a11 -= a24 * w24;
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
  out[12] = a12;
  out[13] = a13;
  out[14] = a14;
  out[15] = a15;
  out[16] = a16;
  out[17] = a17;
  out[18] = a18;
  out[19] = a19;
  out[20] = a20;
  out[21] = a21;
  out[22] = a22;
  out[23] = a23;
  out[24] = a24;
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
  zero += 0.0 * b[13];
  zero += 0.0 * b[0];
  zero += 0.0 * b[39];
  zero += 0.0 * b[27];
  zero += 0.0 * b[26];
  zero += 0.0 * b[143];
  zero += 0.0 * b[131];
  zero += 0.0 * b[119];
  zero += 0.0 * b[107];
  zero += 0.0 * b[130];
  zero += 0.0 * b[118];
  zero += 0.0 * b[106];
  zero += 0.0 * b[117];
  zero += 0.0 * b[105];
  zero += 0.0 * b[104];
  zero += 0.0 * b[91];
  zero += 0.0 * b[79];
  zero += 0.0 * b[67];
  zero += 0.0 * b[55];
  zero += 0.0 * b[78];
  zero += 0.0 * b[66];
  zero += 0.0 * b[54];
  zero += 0.0 * b[65];
  zero += 0.0 * b[53];
  zero += 0.0 * b[52];
  return zero;
}

void GeneratedModel::HeldLdltKernel::solve(const double* a, const double* inv_d, double* x) {
  x[3] -= a[12] * x[2];
  x[5] -= a[13] * x[4];
  x[6] -= a[14] * x[4];
  x[7] -= a[15] * x[4];
  x[6] -= a[16] * x[5];
  x[7] -= a[17] * x[5];
  x[7] -= a[18] * x[6];
  x[9] -= a[19] * x[8];
  x[10] -= a[20] * x[8];
  x[11] -= a[21] * x[8];
  x[10] -= a[22] * x[9];
  x[11] -= a[23] * x[9];
  x[11] -= a[24] * x[10];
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
  x[10] -= a[24] * x[11];
  x[9] -= a[23] * x[11];
  x[9] -= a[22] * x[10];
  x[8] -= a[21] * x[11];
  x[8] -= a[20] * x[10];
  x[8] -= a[19] * x[9];
  x[6] -= a[18] * x[7];
  x[5] -= a[17] * x[7];
  x[5] -= a[16] * x[6];
  x[4] -= a[15] * x[7];
  x[4] -= a[14] * x[6];
  x[4] -= a[13] * x[5];
  x[2] -= a[12] * x[3];
}

}  // namespace kanegen::generated::two_segment_beam
