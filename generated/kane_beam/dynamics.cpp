// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: kane_beam
// Model content hash (SHA-256): ca83ad7f541b13a7e43b2843afda21dcdf9ce3f6f08f50e2d122fbb507168c7b
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 3 (before CSE 5), dynamics 347
//
// Kane's equations in double precision (dynamics_impl.hpp) and the LDL^T of b (kinematics.hpp).
#include "kane_beam/dynamics_impl.hpp"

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
      const BeamModalData& md = *mb_.bodies[1].modal;
      {  // axial mode 0
        const Eigen::MatrixXd& Ga = md.G_axial[0];
        const double ge2 = Ga(2, 2)*eta[2] + Ga(2, 3)*eta[3] + Ga(2, 4)*eta[4];
        const double ge3 = Ga(3, 2)*eta[2] + Ga(3, 3)*eta[3] + Ga(3, 4)*eta[4];
        const double ge4 = Ga(4, 2)*eta[2] + Ga(4, 3)*eta[3] + Ga(4, 4)*eta[4];
        const double ge5 = Ga(5, 5)*eta[5] + Ga(5, 6)*eta[6] + Ga(5, 7)*eta[7];
        const double ge6 = Ga(6, 5)*eta[5] + Ga(6, 6)*eta[6] + Ga(6, 7)*eta[7];
        const double ge7 = Ga(7, 5)*eta[5] + Ga(7, 6)*eta[6] + Ga(7, 7)*eta[7];
        eta_G_eta[0] = ge2*eta[2] + ge3*eta[3] + ge4*eta[4] + ge5*eta[5] + ge6*eta[6] + ge7*eta[7];
        etad_G_eta[0] = ge2*etad[2] + ge3*etad[3] + ge4*etad[4] + ge5*etad[5] + ge6*etad[6] + ge7*etad[7];
        G_eta[4] = ge2;
        G_eta[6] = ge3;
        G_eta[8] = ge4;
        G_eta[10] = ge5;
        G_eta[12] = ge6;
        G_eta[14] = ge7;
      }
      {  // axial mode 1
        const Eigen::MatrixXd& Ga = md.G_axial[1];
        const double ge2 = Ga(2, 2)*eta[2] + Ga(2, 3)*eta[3] + Ga(2, 4)*eta[4];
        const double ge3 = Ga(3, 2)*eta[2] + Ga(3, 3)*eta[3] + Ga(3, 4)*eta[4];
        const double ge4 = Ga(4, 2)*eta[2] + Ga(4, 3)*eta[3] + Ga(4, 4)*eta[4];
        const double ge5 = Ga(5, 5)*eta[5] + Ga(5, 6)*eta[6] + Ga(5, 7)*eta[7];
        const double ge6 = Ga(6, 5)*eta[5] + Ga(6, 6)*eta[6] + Ga(6, 7)*eta[7];
        const double ge7 = Ga(7, 5)*eta[5] + Ga(7, 6)*eta[6] + Ga(7, 7)*eta[7];
        eta_G_eta[1] = ge2*eta[2] + ge3*eta[3] + ge4*eta[4] + ge5*eta[5] + ge6*eta[6] + ge7*eta[7];
        etad_G_eta[1] = ge2*etad[2] + ge3*etad[3] + ge4*etad[4] + ge5*etad[5] + ge6*etad[6] + ge7*etad[7];
        G_eta[5] = ge2;
        G_eta[7] = ge3;
        G_eta[9] = ge4;
        G_eta[11] = ge5;
        G_eta[13] = ge6;
        G_eta[15] = ge7;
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
