// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: attachment_tree
// Model content hash (SHA-256): 644b2975a5079c3c1051fbeaef022244a3d130468c5f60706bc905c6dd5abaa9
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 1059 (before CSE 20741), dynamics 12451
//
// Kane's equations in double precision (dynamics_impl.hpp) and the LDL^T of b (kinematics.hpp).
#include "attachment_tree/dynamics_impl.hpp"
#include "kanegen/engine/emitted_ldlt.hpp"

namespace kanegen::generated::attachment_tree {

template void GeneratedModel::evaluate<double>(double, const double*, const double*, const EvalOptions&, DynamicsT<double>&) const;

double GeneratedModel::prescribed_forces(const DynamicsT<double>& d, const double* ydot, double* lambda) {
  double power = 0.0;
  {
    const double l = -d.F[2] + d.B(0, 2)*ydot[0] + d.B(1, 2)*ydot[1] + d.B(3, 2)*ydot[2] + d.B(4, 2)*ydot[3] + d.B(5, 2)*ydot[4] + d.B(6, 2)*ydot[5] + d.B(7, 2)*ydot[6] + d.B(8, 2)*ydot[7] + d.B(9, 2)*ydot[8] + d.B(10, 2)*ydot[9] + d.B(11, 2)*ydot[10] + d.B(12, 2)*ydot[11] + d.B(13, 2)*ydot[12] + d.B(14, 2)*ydot[13] + d.B(15, 2)*ydot[14] + d.B(16, 2)*ydot[15] + d.B(17, 2)*ydot[16] + d.B(18, 2)*ydot[17] + d.B(19, 2)*ydot[18] + d.B(20, 2)*ydot[19] + d.B(21, 2)*ydot[20] + d.B(22, 2)*ydot[21] + d.B(23, 2)*ydot[22] + d.B(24, 2)*ydot[23] + d.B(25, 2)*ydot[24] + d.B(26, 2)*ydot[25] + d.B(27, 2)*ydot[26] + d.B(28, 2)*ydot[27] + d.B(29, 2)*ydot[28] + d.B(30, 2)*ydot[29] + d.B(31, 2)*ydot[30] + d.B(2, 2)*d.kin.ud_p[0];
    lambda[0] = l;
    power += l * d.kin.u[2];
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
        const double ge6 = Ga(6, 6)*eta[6] + Ga(6, 7)*eta[7] + Ga(6, 8)*eta[8] + Ga(6, 9)*eta[9] + Ga(6, 10)*eta[10] + Ga(6, 11)*eta[11];
        const double ge7 = Ga(7, 6)*eta[6] + Ga(7, 7)*eta[7] + Ga(7, 8)*eta[8] + Ga(7, 9)*eta[9] + Ga(7, 10)*eta[10] + Ga(7, 11)*eta[11];
        const double ge8 = Ga(8, 6)*eta[6] + Ga(8, 7)*eta[7] + Ga(8, 8)*eta[8] + Ga(8, 9)*eta[9] + Ga(8, 10)*eta[10] + Ga(8, 11)*eta[11];
        const double ge9 = Ga(9, 6)*eta[6] + Ga(9, 7)*eta[7] + Ga(9, 8)*eta[8] + Ga(9, 9)*eta[9] + Ga(9, 10)*eta[10] + Ga(9, 11)*eta[11];
        const double ge10 = Ga(10, 6)*eta[6] + Ga(10, 7)*eta[7] + Ga(10, 8)*eta[8] + Ga(10, 9)*eta[9] + Ga(10, 10)*eta[10] + Ga(10, 11)*eta[11];
        const double ge11 = Ga(11, 6)*eta[6] + Ga(11, 7)*eta[7] + Ga(11, 8)*eta[8] + Ga(11, 9)*eta[9] + Ga(11, 10)*eta[10] + Ga(11, 11)*eta[11];
        const double ge12 = Ga(12, 12)*eta[12] + Ga(12, 13)*eta[13] + Ga(12, 14)*eta[14] + Ga(12, 15)*eta[15] + Ga(12, 16)*eta[16] + Ga(12, 17)*eta[17];
        const double ge13 = Ga(13, 12)*eta[12] + Ga(13, 13)*eta[13] + Ga(13, 14)*eta[14] + Ga(13, 15)*eta[15] + Ga(13, 16)*eta[16] + Ga(13, 17)*eta[17];
        const double ge14 = Ga(14, 12)*eta[12] + Ga(14, 13)*eta[13] + Ga(14, 14)*eta[14] + Ga(14, 15)*eta[15] + Ga(14, 16)*eta[16] + Ga(14, 17)*eta[17];
        const double ge15 = Ga(15, 12)*eta[12] + Ga(15, 13)*eta[13] + Ga(15, 14)*eta[14] + Ga(15, 15)*eta[15] + Ga(15, 16)*eta[16] + Ga(15, 17)*eta[17];
        const double ge16 = Ga(16, 12)*eta[12] + Ga(16, 13)*eta[13] + Ga(16, 14)*eta[14] + Ga(16, 15)*eta[15] + Ga(16, 16)*eta[16] + Ga(16, 17)*eta[17];
        const double ge17 = Ga(17, 12)*eta[12] + Ga(17, 13)*eta[13] + Ga(17, 14)*eta[14] + Ga(17, 15)*eta[15] + Ga(17, 16)*eta[16] + Ga(17, 17)*eta[17];
        eta_G_eta[0] = ge6*eta[6] + ge7*eta[7] + ge8*eta[8] + ge9*eta[9] + ge10*eta[10] + ge11*eta[11] + ge12*eta[12] + ge13*eta[13] + ge14*eta[14] + ge15*eta[15] + ge16*eta[16] + ge17*eta[17];
        etad_G_eta[0] = ge6*etad[6] + ge7*etad[7] + ge8*etad[8] + ge9*etad[9] + ge10*etad[10] + ge11*etad[11] + ge12*etad[12] + ge13*etad[13] + ge14*etad[14] + ge15*etad[15] + ge16*etad[16] + ge17*etad[17];
        G_eta[18] = ge6;
        G_eta[21] = ge7;
        G_eta[24] = ge8;
        G_eta[27] = ge9;
        G_eta[30] = ge10;
        G_eta[33] = ge11;
        G_eta[36] = ge12;
        G_eta[39] = ge13;
        G_eta[42] = ge14;
        G_eta[45] = ge15;
        G_eta[48] = ge16;
        G_eta[51] = ge17;
      }
      {  // axial mode 1
        const Eigen::MatrixXd& Ga = md.G_axial[1];
        const double ge6 = Ga(6, 6)*eta[6] + Ga(6, 7)*eta[7] + Ga(6, 8)*eta[8] + Ga(6, 9)*eta[9] + Ga(6, 10)*eta[10] + Ga(6, 11)*eta[11];
        const double ge7 = Ga(7, 6)*eta[6] + Ga(7, 7)*eta[7] + Ga(7, 8)*eta[8] + Ga(7, 9)*eta[9] + Ga(7, 10)*eta[10] + Ga(7, 11)*eta[11];
        const double ge8 = Ga(8, 6)*eta[6] + Ga(8, 7)*eta[7] + Ga(8, 8)*eta[8] + Ga(8, 9)*eta[9] + Ga(8, 10)*eta[10] + Ga(8, 11)*eta[11];
        const double ge9 = Ga(9, 6)*eta[6] + Ga(9, 7)*eta[7] + Ga(9, 8)*eta[8] + Ga(9, 9)*eta[9] + Ga(9, 10)*eta[10] + Ga(9, 11)*eta[11];
        const double ge10 = Ga(10, 6)*eta[6] + Ga(10, 7)*eta[7] + Ga(10, 8)*eta[8] + Ga(10, 9)*eta[9] + Ga(10, 10)*eta[10] + Ga(10, 11)*eta[11];
        const double ge11 = Ga(11, 6)*eta[6] + Ga(11, 7)*eta[7] + Ga(11, 8)*eta[8] + Ga(11, 9)*eta[9] + Ga(11, 10)*eta[10] + Ga(11, 11)*eta[11];
        const double ge12 = Ga(12, 12)*eta[12] + Ga(12, 13)*eta[13] + Ga(12, 14)*eta[14] + Ga(12, 15)*eta[15] + Ga(12, 16)*eta[16] + Ga(12, 17)*eta[17];
        const double ge13 = Ga(13, 12)*eta[12] + Ga(13, 13)*eta[13] + Ga(13, 14)*eta[14] + Ga(13, 15)*eta[15] + Ga(13, 16)*eta[16] + Ga(13, 17)*eta[17];
        const double ge14 = Ga(14, 12)*eta[12] + Ga(14, 13)*eta[13] + Ga(14, 14)*eta[14] + Ga(14, 15)*eta[15] + Ga(14, 16)*eta[16] + Ga(14, 17)*eta[17];
        const double ge15 = Ga(15, 12)*eta[12] + Ga(15, 13)*eta[13] + Ga(15, 14)*eta[14] + Ga(15, 15)*eta[15] + Ga(15, 16)*eta[16] + Ga(15, 17)*eta[17];
        const double ge16 = Ga(16, 12)*eta[12] + Ga(16, 13)*eta[13] + Ga(16, 14)*eta[14] + Ga(16, 15)*eta[15] + Ga(16, 16)*eta[16] + Ga(16, 17)*eta[17];
        const double ge17 = Ga(17, 12)*eta[12] + Ga(17, 13)*eta[13] + Ga(17, 14)*eta[14] + Ga(17, 15)*eta[15] + Ga(17, 16)*eta[16] + Ga(17, 17)*eta[17];
        eta_G_eta[1] = ge6*eta[6] + ge7*eta[7] + ge8*eta[8] + ge9*eta[9] + ge10*eta[10] + ge11*eta[11] + ge12*eta[12] + ge13*eta[13] + ge14*eta[14] + ge15*eta[15] + ge16*eta[16] + ge17*eta[17];
        etad_G_eta[1] = ge6*etad[6] + ge7*etad[7] + ge8*etad[8] + ge9*etad[9] + ge10*etad[10] + ge11*etad[11] + ge12*etad[12] + ge13*etad[13] + ge14*etad[14] + ge15*etad[15] + ge16*etad[16] + ge17*etad[17];
        G_eta[19] = ge6;
        G_eta[22] = ge7;
        G_eta[25] = ge8;
        G_eta[28] = ge9;
        G_eta[31] = ge10;
        G_eta[34] = ge11;
        G_eta[37] = ge12;
        G_eta[40] = ge13;
        G_eta[43] = ge14;
        G_eta[46] = ge15;
        G_eta[49] = ge16;
        G_eta[52] = ge17;
      }
      {  // axial mode 2
        const Eigen::MatrixXd& Ga = md.G_axial[2];
        const double ge6 = Ga(6, 6)*eta[6] + Ga(6, 7)*eta[7] + Ga(6, 8)*eta[8] + Ga(6, 9)*eta[9] + Ga(6, 10)*eta[10] + Ga(6, 11)*eta[11];
        const double ge7 = Ga(7, 6)*eta[6] + Ga(7, 7)*eta[7] + Ga(7, 8)*eta[8] + Ga(7, 9)*eta[9] + Ga(7, 10)*eta[10] + Ga(7, 11)*eta[11];
        const double ge8 = Ga(8, 6)*eta[6] + Ga(8, 7)*eta[7] + Ga(8, 8)*eta[8] + Ga(8, 9)*eta[9] + Ga(8, 10)*eta[10] + Ga(8, 11)*eta[11];
        const double ge9 = Ga(9, 6)*eta[6] + Ga(9, 7)*eta[7] + Ga(9, 8)*eta[8] + Ga(9, 9)*eta[9] + Ga(9, 10)*eta[10] + Ga(9, 11)*eta[11];
        const double ge10 = Ga(10, 6)*eta[6] + Ga(10, 7)*eta[7] + Ga(10, 8)*eta[8] + Ga(10, 9)*eta[9] + Ga(10, 10)*eta[10] + Ga(10, 11)*eta[11];
        const double ge11 = Ga(11, 6)*eta[6] + Ga(11, 7)*eta[7] + Ga(11, 8)*eta[8] + Ga(11, 9)*eta[9] + Ga(11, 10)*eta[10] + Ga(11, 11)*eta[11];
        const double ge12 = Ga(12, 12)*eta[12] + Ga(12, 13)*eta[13] + Ga(12, 14)*eta[14] + Ga(12, 15)*eta[15] + Ga(12, 16)*eta[16] + Ga(12, 17)*eta[17];
        const double ge13 = Ga(13, 12)*eta[12] + Ga(13, 13)*eta[13] + Ga(13, 14)*eta[14] + Ga(13, 15)*eta[15] + Ga(13, 16)*eta[16] + Ga(13, 17)*eta[17];
        const double ge14 = Ga(14, 12)*eta[12] + Ga(14, 13)*eta[13] + Ga(14, 14)*eta[14] + Ga(14, 15)*eta[15] + Ga(14, 16)*eta[16] + Ga(14, 17)*eta[17];
        const double ge15 = Ga(15, 12)*eta[12] + Ga(15, 13)*eta[13] + Ga(15, 14)*eta[14] + Ga(15, 15)*eta[15] + Ga(15, 16)*eta[16] + Ga(15, 17)*eta[17];
        const double ge16 = Ga(16, 12)*eta[12] + Ga(16, 13)*eta[13] + Ga(16, 14)*eta[14] + Ga(16, 15)*eta[15] + Ga(16, 16)*eta[16] + Ga(16, 17)*eta[17];
        const double ge17 = Ga(17, 12)*eta[12] + Ga(17, 13)*eta[13] + Ga(17, 14)*eta[14] + Ga(17, 15)*eta[15] + Ga(17, 16)*eta[16] + Ga(17, 17)*eta[17];
        eta_G_eta[2] = ge6*eta[6] + ge7*eta[7] + ge8*eta[8] + ge9*eta[9] + ge10*eta[10] + ge11*eta[11] + ge12*eta[12] + ge13*eta[13] + ge14*eta[14] + ge15*eta[15] + ge16*eta[16] + ge17*eta[17];
        etad_G_eta[2] = ge6*etad[6] + ge7*etad[7] + ge8*etad[8] + ge9*etad[9] + ge10*etad[10] + ge11*etad[11] + ge12*etad[12] + ge13*etad[13] + ge14*etad[14] + ge15*etad[15] + ge16*etad[16] + ge17*etad[17];
        G_eta[20] = ge6;
        G_eta[23] = ge7;
        G_eta[26] = ge8;
        G_eta[29] = ge9;
        G_eta[32] = ge10;
        G_eta[35] = ge11;
        G_eta[38] = ge12;
        G_eta[41] = ge13;
        G_eta[44] = ge14;
        G_eta[47] = ge15;
        G_eta[50] = ge16;
        G_eta[53] = ge17;
      }
      return true;
    }
    case 3: {
      const BeamModalData& md = *mb_.bodies[2].modal;
      {  // axial mode 0
        const Eigen::MatrixXd& Ga = md.G_axial[0];
        const double ge4 = Ga(4, 4)*eta[4] + Ga(4, 5)*eta[5] + Ga(4, 6)*eta[6];
        const double ge5 = Ga(5, 4)*eta[4] + Ga(5, 5)*eta[5] + Ga(5, 6)*eta[6];
        const double ge6 = Ga(6, 4)*eta[4] + Ga(6, 5)*eta[5] + Ga(6, 6)*eta[6];
        const double ge7 = Ga(7, 7)*eta[7] + Ga(7, 8)*eta[8] + Ga(7, 9)*eta[9] + Ga(7, 10)*eta[10];
        const double ge8 = Ga(8, 7)*eta[7] + Ga(8, 8)*eta[8] + Ga(8, 9)*eta[9] + Ga(8, 10)*eta[10];
        const double ge9 = Ga(9, 7)*eta[7] + Ga(9, 8)*eta[8] + Ga(9, 9)*eta[9] + Ga(9, 10)*eta[10];
        const double ge10 = Ga(10, 7)*eta[7] + Ga(10, 8)*eta[8] + Ga(10, 9)*eta[9] + Ga(10, 10)*eta[10];
        eta_G_eta[0] = ge4*eta[4] + ge5*eta[5] + ge6*eta[6] + ge7*eta[7] + ge8*eta[8] + ge9*eta[9] + ge10*eta[10];
        etad_G_eta[0] = ge4*etad[4] + ge5*etad[5] + ge6*etad[6] + ge7*etad[7] + ge8*etad[8] + ge9*etad[9] + ge10*etad[10];
        G_eta[8] = ge4;
        G_eta[10] = ge5;
        G_eta[12] = ge6;
        G_eta[14] = ge7;
        G_eta[16] = ge8;
        G_eta[18] = ge9;
        G_eta[20] = ge10;
      }
      {  // axial mode 1
        const Eigen::MatrixXd& Ga = md.G_axial[1];
        const double ge4 = Ga(4, 4)*eta[4] + Ga(4, 5)*eta[5] + Ga(4, 6)*eta[6];
        const double ge5 = Ga(5, 4)*eta[4] + Ga(5, 5)*eta[5] + Ga(5, 6)*eta[6];
        const double ge6 = Ga(6, 4)*eta[4] + Ga(6, 5)*eta[5] + Ga(6, 6)*eta[6];
        const double ge7 = Ga(7, 7)*eta[7] + Ga(7, 8)*eta[8] + Ga(7, 9)*eta[9] + Ga(7, 10)*eta[10];
        const double ge8 = Ga(8, 7)*eta[7] + Ga(8, 8)*eta[8] + Ga(8, 9)*eta[9] + Ga(8, 10)*eta[10];
        const double ge9 = Ga(9, 7)*eta[7] + Ga(9, 8)*eta[8] + Ga(9, 9)*eta[9] + Ga(9, 10)*eta[10];
        const double ge10 = Ga(10, 7)*eta[7] + Ga(10, 8)*eta[8] + Ga(10, 9)*eta[9] + Ga(10, 10)*eta[10];
        eta_G_eta[1] = ge4*eta[4] + ge5*eta[5] + ge6*eta[6] + ge7*eta[7] + ge8*eta[8] + ge9*eta[9] + ge10*eta[10];
        etad_G_eta[1] = ge4*etad[4] + ge5*etad[5] + ge6*etad[6] + ge7*etad[7] + ge8*etad[8] + ge9*etad[9] + ge10*etad[10];
        G_eta[9] = ge4;
        G_eta[11] = ge5;
        G_eta[13] = ge6;
        G_eta[15] = ge7;
        G_eta[17] = ge8;
        G_eta[19] = ge9;
        G_eta[21] = ge10;
      }
      return true;
    }
    default:
      return false;
  }
}

// b's LDL^T as loops over the whole lower triangle in elimination order (above the straight-line
// limit of generator/kanegen_gen/ldlt.py): kanegen/engine/emitted_ldlt.hpp's dense kernel.
void GeneratedModel::MassLdltKernel::factor(const double* b, double* out, double* inv_d) {
  detail::dense_ldlt_factor<kNy>(b, kOrder.data(), out, inv_d);
}

double GeneratedModel::MassLdltKernel::finite_probe(const double* b) { return detail::dense_finite_probe<kNy>(b); }

void GeneratedModel::MassLdltKernel::solve(const double* a, const double* inv_d, double* x) {
  detail::dense_ldlt_solve<kNy>(a, inv_d, x);
}

// The held b's LDL^T (kHeldSpeeds) as loops over the whole lower triangle in elimination order (above the straight-line
// limit of generator/kanegen_gen/ldlt.py): kanegen/engine/emitted_ldlt.hpp's dense kernel.
void GeneratedModel::HeldLdltKernel::factor(const double* b, double* out, double* inv_d) {
  detail::dense_ldlt_factor<kNy>(b, kOrder.data(), out, inv_d);
}

double GeneratedModel::HeldLdltKernel::finite_probe(const double* b) { return detail::dense_finite_probe<kNy>(b); }

void GeneratedModel::HeldLdltKernel::solve(const double* a, const double* inv_d, double* x) {
  detail::dense_ldlt_solve<kNy>(a, inv_d, x);
}

}  // namespace kanegen::generated::attachment_tree
