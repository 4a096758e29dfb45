// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: flexible_chain
// Model content hash (SHA-256): fad2bca04aef11c59be22fd7071315d541f41033422f32b991825893989ff168
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 1508 (before CSE 16163), dynamics 17106
//
// Kane's equations in double precision (dynamics_impl.hpp) and the LDL^T of b (kinematics.hpp).
#include "flexible_chain/dynamics_impl.hpp"
#include "kanegen/engine/emitted_ldlt.hpp"

namespace kanegen::generated::flexible_chain {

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
        const double ge2 = Ga(2, 2)*eta[2] + Ga(2, 3)*eta[3];
        const double ge3 = Ga(3, 2)*eta[2] + Ga(3, 3)*eta[3];
        const double ge4 = Ga(4, 4)*eta[4] + Ga(4, 5)*eta[5];
        const double ge5 = Ga(5, 4)*eta[4] + Ga(5, 5)*eta[5];
        eta_G_eta[0] = ge2*eta[2] + ge3*eta[3] + ge4*eta[4] + ge5*eta[5];
        etad_G_eta[0] = ge2*etad[2] + ge3*etad[3] + ge4*etad[4] + ge5*etad[5];
        G_eta[2] = ge2;
        G_eta[3] = ge3;
        G_eta[4] = ge4;
        G_eta[5] = ge5;
      }
      return true;
    }
    case 2: {
      const BeamModalData& md = *mb_.bodies[1].modal;
      {  // axial mode 0
        const Eigen::MatrixXd& Ga = md.G_axial[0];
        const double ge2 = Ga(2, 2)*eta[2] + Ga(2, 3)*eta[3];
        const double ge3 = Ga(3, 2)*eta[2] + Ga(3, 3)*eta[3];
        const double ge4 = Ga(4, 4)*eta[4] + Ga(4, 5)*eta[5];
        const double ge5 = Ga(5, 4)*eta[4] + Ga(5, 5)*eta[5];
        eta_G_eta[0] = ge2*eta[2] + ge3*eta[3] + ge4*eta[4] + ge5*eta[5];
        etad_G_eta[0] = ge2*etad[2] + ge3*etad[3] + ge4*etad[4] + ge5*etad[5];
        G_eta[2] = ge2;
        G_eta[3] = ge3;
        G_eta[4] = ge4;
        G_eta[5] = ge5;
      }
      return true;
    }
    case 3: {
      const BeamModalData& md = *mb_.bodies[2].modal;
      {  // axial mode 0
        const Eigen::MatrixXd& Ga = md.G_axial[0];
        const double ge2 = Ga(2, 2)*eta[2] + Ga(2, 3)*eta[3];
        const double ge3 = Ga(3, 2)*eta[2] + Ga(3, 3)*eta[3];
        const double ge4 = Ga(4, 4)*eta[4] + Ga(4, 5)*eta[5];
        const double ge5 = Ga(5, 4)*eta[4] + Ga(5, 5)*eta[5];
        eta_G_eta[0] = ge2*eta[2] + ge3*eta[3] + ge4*eta[4] + ge5*eta[5];
        etad_G_eta[0] = ge2*etad[2] + ge3*etad[3] + ge4*etad[4] + ge5*etad[5];
        G_eta[2] = ge2;
        G_eta[3] = ge3;
        G_eta[4] = ge4;
        G_eta[5] = ge5;
      }
      return true;
    }
    case 4: {
      const BeamModalData& md = *mb_.bodies[3].modal;
      {  // axial mode 0
        const Eigen::MatrixXd& Ga = md.G_axial[0];
        const double ge2 = Ga(2, 2)*eta[2] + Ga(2, 3)*eta[3];
        const double ge3 = Ga(3, 2)*eta[2] + Ga(3, 3)*eta[3];
        const double ge4 = Ga(4, 4)*eta[4] + Ga(4, 5)*eta[5];
        const double ge5 = Ga(5, 4)*eta[4] + Ga(5, 5)*eta[5];
        eta_G_eta[0] = ge2*eta[2] + ge3*eta[3] + ge4*eta[4] + ge5*eta[5];
        etad_G_eta[0] = ge2*etad[2] + ge3*etad[3] + ge4*etad[4] + ge5*etad[5];
        G_eta[2] = ge2;
        G_eta[3] = ge3;
        G_eta[4] = ge4;
        G_eta[5] = ge5;
      }
      return true;
    }
    case 5: {
      const BeamModalData& md = *mb_.bodies[4].modal;
      {  // axial mode 0
        const Eigen::MatrixXd& Ga = md.G_axial[0];
        const double ge2 = Ga(2, 2)*eta[2] + Ga(2, 3)*eta[3];
        const double ge3 = Ga(3, 2)*eta[2] + Ga(3, 3)*eta[3];
        const double ge4 = Ga(4, 4)*eta[4] + Ga(4, 5)*eta[5];
        const double ge5 = Ga(5, 4)*eta[4] + Ga(5, 5)*eta[5];
        eta_G_eta[0] = ge2*eta[2] + ge3*eta[3] + ge4*eta[4] + ge5*eta[5];
        etad_G_eta[0] = ge2*etad[2] + ge3*etad[3] + ge4*etad[4] + ge5*etad[5];
        G_eta[2] = ge2;
        G_eta[3] = ge3;
        G_eta[4] = ge4;
        G_eta[5] = ge5;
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

}  // namespace kanegen::generated::flexible_chain
