// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: space_manipulator
// Model content hash (SHA-256): 2b1b0102d19b054fe57209066b386e14f2c62da25f58afd9661d88124fd39995
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 100 (before CSE 169), dynamics 1532
//
// Kane's equations in double precision (dynamics_impl.hpp) and the LDL^T of b (kinematics.hpp).
#include "space_manipulator/dynamics_impl.hpp"

namespace kanegen::generated::space_manipulator {

template void GeneratedModel::evaluate<double>(double, const double*, const double*, const EvalOptions&, DynamicsT<double>&) const;

double GeneratedModel::prescribed_forces(const DynamicsT<double>& d, const double* ydot, double* lambda) {
  double power = 0.0;
  {
    const double l = -d.F[0] + d.B(3, 0)*ydot[0] + d.B(4, 0)*ydot[1] + d.B(5, 0)*ydot[2] + d.B(6, 0)*ydot[3] + d.B(7, 0)*ydot[4] + d.B(8, 0)*ydot[5] + d.B(9, 0)*ydot[6] + d.B(10, 0)*ydot[7] + d.B(11, 0)*ydot[8] + d.B(0, 0)*d.kin.ud_p[0] + d.B(1, 0)*d.kin.ud_p[1] + d.B(2, 0)*d.kin.ud_p[2];
    lambda[0] = l;
    power += l * d.kin.u[0];
  }
  {
    const double l = -d.F[1] + d.B(3, 1)*ydot[0] + d.B(4, 1)*ydot[1] + d.B(6, 1)*ydot[3] + d.B(7, 1)*ydot[4] + d.B(8, 1)*ydot[5] + d.B(0, 1)*d.kin.ud_p[0] + d.B(1, 1)*d.kin.ud_p[1] + d.B(2, 1)*d.kin.ud_p[2];
    lambda[1] = l;
    power += l * d.kin.u[1];
  }
  {
    const double l = -d.F[2] + d.B(3, 2)*ydot[0] + d.B(4, 2)*ydot[1] + d.B(6, 2)*ydot[3] + d.B(7, 2)*ydot[4] + d.B(8, 2)*ydot[5] + d.B(0, 2)*d.kin.ud_p[0] + d.B(1, 2)*d.kin.ud_p[1] + d.B(2, 2)*d.kin.ud_p[2];
    lambda[2] = l;
    power += l * d.kin.u[2];
  }
  return power;
}

// Each sum in the order of the runtime's loop over G_j's non-zeros (ascending rows, then columns).
bool GeneratedModel::membrane_products(int body, const double* eta, const double* etad, double* eta_G_eta,
                                       double* etad_G_eta, double* G_eta) const {
  switch (body) {
    case 3: {
      const BeamModalData& md = *mb_.bodies[2].modal;
      {  // axial mode 0
        const Eigen::MatrixXd& Ga = md.G_axial[0];
        const double ge3 = Ga(3, 3)*eta[3] + Ga(3, 4)*eta[4] + Ga(3, 5)*eta[5];
        const double ge4 = Ga(4, 3)*eta[3] + Ga(4, 4)*eta[4] + Ga(4, 5)*eta[5];
        const double ge5 = Ga(5, 3)*eta[3] + Ga(5, 4)*eta[4] + Ga(5, 5)*eta[5];
        const double ge6 = Ga(6, 6)*eta[6] + Ga(6, 7)*eta[7] + Ga(6, 8)*eta[8];
        const double ge7 = Ga(7, 6)*eta[6] + Ga(7, 7)*eta[7] + Ga(7, 8)*eta[8];
        const double ge8 = Ga(8, 6)*eta[6] + Ga(8, 7)*eta[7] + Ga(8, 8)*eta[8];
        eta_G_eta[0] = ge3*eta[3] + ge4*eta[4] + ge5*eta[5] + ge6*eta[6] + ge7*eta[7] + ge8*eta[8];
        etad_G_eta[0] = ge3*etad[3] + ge4*etad[4] + ge5*etad[5] + ge6*etad[6] + ge7*etad[7] + ge8*etad[8];
        G_eta[6] = ge3;
        G_eta[8] = ge4;
        G_eta[10] = ge5;
        G_eta[12] = ge6;
        G_eta[14] = ge7;
        G_eta[16] = ge8;
      }
      {  // axial mode 1
        const Eigen::MatrixXd& Ga = md.G_axial[1];
        const double ge3 = Ga(3, 3)*eta[3] + Ga(3, 4)*eta[4] + Ga(3, 5)*eta[5];
        const double ge4 = Ga(4, 3)*eta[3] + Ga(4, 4)*eta[4] + Ga(4, 5)*eta[5];
        const double ge5 = Ga(5, 3)*eta[3] + Ga(5, 4)*eta[4] + Ga(5, 5)*eta[5];
        const double ge6 = Ga(6, 6)*eta[6] + Ga(6, 7)*eta[7] + Ga(6, 8)*eta[8];
        const double ge7 = Ga(7, 6)*eta[6] + Ga(7, 7)*eta[7] + Ga(7, 8)*eta[8];
        const double ge8 = Ga(8, 6)*eta[6] + Ga(8, 7)*eta[7] + Ga(8, 8)*eta[8];
        eta_G_eta[1] = ge3*eta[3] + ge4*eta[4] + ge5*eta[5] + ge6*eta[6] + ge7*eta[7] + ge8*eta[8];
        etad_G_eta[1] = ge3*etad[3] + ge4*etad[4] + ge5*etad[5] + ge6*etad[6] + ge7*etad[7] + ge8*etad[8];
        G_eta[7] = ge3;
        G_eta[9] = ge4;
        G_eta[11] = ge5;
        G_eta[13] = ge6;
        G_eta[15] = ge7;
        G_eta[17] = ge8;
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
  double a0 = b[80];
  double a1 = b[70];
  double a2 = b[60];
  double a3 = b[50];
  double a4 = b[40];
  double a5 = b[30];
  double a6 = b[20];
  double a7 = b[10];
  double a8 = b[0];
  const double inv_d0 = 1.0 / a0;
  const double inv_d1 = 1.0 / a1;
  const double inv_d2 = 1.0 / a2;
  const double inv_d3 = 1.0 / a3;
  const double inv_d4 = 1.0 / a4;
  const double inv_d5 = 1.0 / a5;
  const double inv_d6 = 1.0 / a6;
  const double inv_d7 = 1.0 / a7;
  const double inv_d8 = 1.0 / a8;
  out[0] = a0;
  out[1] = a1;
  out[2] = a2;
  out[3] = a3;
  out[4] = a4;
  out[5] = a5;
  out[6] = a6;
  out[7] = a7;
  out[8] = a8;
  inv_d[0] = inv_d0;
  inv_d[1] = inv_d1;
  inv_d[2] = inv_d2;
  inv_d[3] = inv_d3;
  inv_d[4] = inv_d4;
  inv_d[5] = inv_d5;
  inv_d[6] = inv_d6;
  inv_d[7] = inv_d7;
  inv_d[8] = inv_d8;
}

double GeneratedModel::MassLdltKernel::finite_probe(const double* b) {
  double zero = 0.0;
  zero += 0.0 * b[80];
  zero += 0.0 * b[70];
  zero += 0.0 * b[60];
  zero += 0.0 * b[50];
  zero += 0.0 * b[40];
  zero += 0.0 * b[30];
  zero += 0.0 * b[20];
  zero += 0.0 * b[10];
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
}

// The held b's LDL^T (kHeldSpeeds) as straight-line code over its pattern (generator/kanegen_gen/ldlt.py): every stored
// entry a local, the results stored once at the end.
void GeneratedModel::HeldLdltKernel::factor(const double* b, double* out, double* inv_d) {
  double a0 = b[80];
  double a1 = b[70];
  double a2 = b[60];
  double a3 = b[50];
  double a4 = b[40];
  double a5 = b[30];
  double a6 = b[20];
  double a7 = b[10];
  double a8 = b[0];
  const double inv_d0 = 1.0 / a0;
  const double inv_d1 = 1.0 / a1;
  const double inv_d2 = 1.0 / a2;
  const double inv_d3 = 1.0 / a3;
  const double inv_d4 = 1.0 / a4;
  const double inv_d5 = 1.0 / a5;
  const double inv_d6 = 1.0 / a6;
  const double inv_d7 = 1.0 / a7;
  const double inv_d8 = 1.0 / a8;
  out[0] = a0;
  out[1] = a1;
  out[2] = a2;
  out[3] = a3;
  out[4] = a4;
  out[5] = a5;
  out[6] = a6;
  out[7] = a7;
  out[8] = a8;
  inv_d[0] = inv_d0;
  inv_d[1] = inv_d1;
  inv_d[2] = inv_d2;
  inv_d[3] = inv_d3;
  inv_d[4] = inv_d4;
  inv_d[5] = inv_d5;
  inv_d[6] = inv_d6;
  inv_d[7] = inv_d7;
  inv_d[8] = inv_d8;
}

double GeneratedModel::HeldLdltKernel::finite_probe(const double* b) {
  double zero = 0.0;
  zero += 0.0 * b[80];
  zero += 0.0 * b[70];
  zero += 0.0 * b[60];
  zero += 0.0 * b[50];
  zero += 0.0 * b[40];
  zero += 0.0 * b[30];
  zero += 0.0 * b[20];
  zero += 0.0 * b[10];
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
}

}  // namespace kanegen::generated::space_manipulator
