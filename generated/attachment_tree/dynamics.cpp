// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: attachment_tree
// Model content hash (SHA-256): 644b2975a5079c3c1051fbeaef022244a3d130468c5f60706bc905c6dd5abaa9
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 1059 (before CSE 20741), dynamics 12451
//
// Kane's equations in double precision (dynamics_impl.hpp) and the LDL^T of b (kinematics.hpp).
#include "attachment_tree/dynamics_impl.hpp"

#include <algorithm>
#include <array>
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
      // The 3 modes' G_j share one pattern: the products are a loop over the modes on their entries packed
      // mode-innermost (membrane_pack_); each mode's sums keep the order of the per-mode code below.
      // eta and eta' are read before the first store into G_eta, which the compiler cannot tell apart from them.
      const double* g = membrane_pack_.data() + 0;
      const double e6 = eta[6];
      const double e7 = eta[7];
      const double e8 = eta[8];
      const double e9 = eta[9];
      const double e10 = eta[10];
      const double e11 = eta[11];
      const double e12 = eta[12];
      const double e13 = eta[13];
      const double e14 = eta[14];
      const double e15 = eta[15];
      const double e16 = eta[16];
      const double e17 = eta[17];
      const double ed6 = etad[6];
      const double ed7 = etad[7];
      const double ed8 = etad[8];
      const double ed9 = etad[9];
      const double ed10 = etad[10];
      const double ed11 = etad[11];
      const double ed12 = etad[12];
      const double ed13 = etad[13];
      const double ed14 = etad[14];
      const double ed15 = etad[15];
      const double ed16 = etad[16];
      const double ed17 = etad[17];
      // One loop over the modes with every row in it, into local arrays (which nothing else can alias, so the
      // compiler vectorises the loop whole), copied out after: a loop per row was unrolled into 8.7 KB of code
      // for kane_beam_axial's ten modes.
      std::array<double, 36> ge_out;
      std::array<double, 3> q, qd;
      for (int j = 0; j < 3; ++j) {
        const double ge6 = g[0 + j]*e6 + g[3 + j]*e7 + g[6 + j]*e8 + g[9 + j]*e9 + g[12 + j]*e10 + g[15 + j]*e11;
        const double ge7 = g[18 + j]*e6 + g[21 + j]*e7 + g[24 + j]*e8 + g[27 + j]*e9 + g[30 + j]*e10 + g[33 + j]*e11;
        const double ge8 = g[36 + j]*e6 + g[39 + j]*e7 + g[42 + j]*e8 + g[45 + j]*e9 + g[48 + j]*e10 + g[51 + j]*e11;
        const double ge9 = g[54 + j]*e6 + g[57 + j]*e7 + g[60 + j]*e8 + g[63 + j]*e9 + g[66 + j]*e10 + g[69 + j]*e11;
        const double ge10 = g[72 + j]*e6 + g[75 + j]*e7 + g[78 + j]*e8 + g[81 + j]*e9 + g[84 + j]*e10 + g[87 + j]*e11;
        const double ge11 = g[90 + j]*e6 + g[93 + j]*e7 + g[96 + j]*e8 + g[99 + j]*e9 + g[102 + j]*e10 + g[105 + j]*e11;
        const double ge12 = g[108 + j]*e12 + g[111 + j]*e13 + g[114 + j]*e14 + g[117 + j]*e15 + g[120 + j]*e16 + g[123 + j]*e17;
        const double ge13 = g[126 + j]*e12 + g[129 + j]*e13 + g[132 + j]*e14 + g[135 + j]*e15 + g[138 + j]*e16 + g[141 + j]*e17;
        const double ge14 = g[144 + j]*e12 + g[147 + j]*e13 + g[150 + j]*e14 + g[153 + j]*e15 + g[156 + j]*e16 + g[159 + j]*e17;
        const double ge15 = g[162 + j]*e12 + g[165 + j]*e13 + g[168 + j]*e14 + g[171 + j]*e15 + g[174 + j]*e16 + g[177 + j]*e17;
        const double ge16 = g[180 + j]*e12 + g[183 + j]*e13 + g[186 + j]*e14 + g[189 + j]*e15 + g[192 + j]*e16 + g[195 + j]*e17;
        const double ge17 = g[198 + j]*e12 + g[201 + j]*e13 + g[204 + j]*e14 + g[207 + j]*e15 + g[210 + j]*e16 + g[213 + j]*e17;
        ge_out[0 + j] = ge6;
        ge_out[3 + j] = ge7;
        ge_out[6 + j] = ge8;
        ge_out[9 + j] = ge9;
        ge_out[12 + j] = ge10;
        ge_out[15 + j] = ge11;
        ge_out[18 + j] = ge12;
        ge_out[21 + j] = ge13;
        ge_out[24 + j] = ge14;
        ge_out[27 + j] = ge15;
        ge_out[30 + j] = ge16;
        ge_out[33 + j] = ge17;
        q[j] = ge6*e6 + ge7*e7 + ge8*e8 + ge9*e9 + ge10*e10 + ge11*e11 + ge12*e12 + ge13*e13 + ge14*e14 + ge15*e15 + ge16*e16 + ge17*e17;
        qd[j] = ge6*ed6 + ge7*ed7 + ge8*ed8 + ge9*ed9 + ge10*ed10 + ge11*ed11 + ge12*ed12 + ge13*ed13 + ge14*ed14 + ge15*ed15 + ge16*ed16 + ge17*ed17;
      }
      std::copy_n(ge_out.data() + 0, 3, G_eta + 18);
      std::copy_n(ge_out.data() + 3, 3, G_eta + 21);
      std::copy_n(ge_out.data() + 6, 3, G_eta + 24);
      std::copy_n(ge_out.data() + 9, 3, G_eta + 27);
      std::copy_n(ge_out.data() + 12, 3, G_eta + 30);
      std::copy_n(ge_out.data() + 15, 3, G_eta + 33);
      std::copy_n(ge_out.data() + 18, 3, G_eta + 36);
      std::copy_n(ge_out.data() + 21, 3, G_eta + 39);
      std::copy_n(ge_out.data() + 24, 3, G_eta + 42);
      std::copy_n(ge_out.data() + 27, 3, G_eta + 45);
      std::copy_n(ge_out.data() + 30, 3, G_eta + 48);
      std::copy_n(ge_out.data() + 33, 3, G_eta + 51);
      std::copy(q.begin(), q.end(), eta_G_eta);
      std::copy(qd.begin(), qd.end(), etad_G_eta);
      return true;
    }
    case 3: {
      // The 2 modes' G_j share one pattern: the products are a loop over the modes on their entries packed
      // mode-innermost (membrane_pack_); each mode's sums keep the order of the per-mode code below.
      // eta and eta' are read before the first store into G_eta, which the compiler cannot tell apart from them.
      const double* g = membrane_pack_.data() + 216;
      const double e4 = eta[4];
      const double e5 = eta[5];
      const double e6 = eta[6];
      const double e7 = eta[7];
      const double e8 = eta[8];
      const double e9 = eta[9];
      const double e10 = eta[10];
      const double ed4 = etad[4];
      const double ed5 = etad[5];
      const double ed6 = etad[6];
      const double ed7 = etad[7];
      const double ed8 = etad[8];
      const double ed9 = etad[9];
      const double ed10 = etad[10];
      // One loop over the modes with every row in it, into local arrays (which nothing else can alias, so the
      // compiler vectorises the loop whole), copied out after: a loop per row was unrolled into 8.7 KB of code
      // for kane_beam_axial's ten modes.
      std::array<double, 14> ge_out;
      std::array<double, 2> q, qd;
      for (int j = 0; j < 2; ++j) {
        const double ge4 = g[0 + j]*e4 + g[2 + j]*e5 + g[4 + j]*e6;
        const double ge5 = g[6 + j]*e4 + g[8 + j]*e5 + g[10 + j]*e6;
        const double ge6 = g[12 + j]*e4 + g[14 + j]*e5 + g[16 + j]*e6;
        const double ge7 = g[18 + j]*e7 + g[20 + j]*e8 + g[22 + j]*e9 + g[24 + j]*e10;
        const double ge8 = g[26 + j]*e7 + g[28 + j]*e8 + g[30 + j]*e9 + g[32 + j]*e10;
        const double ge9 = g[34 + j]*e7 + g[36 + j]*e8 + g[38 + j]*e9 + g[40 + j]*e10;
        const double ge10 = g[42 + j]*e7 + g[44 + j]*e8 + g[46 + j]*e9 + g[48 + j]*e10;
        ge_out[0 + j] = ge4;
        ge_out[2 + j] = ge5;
        ge_out[4 + j] = ge6;
        ge_out[6 + j] = ge7;
        ge_out[8 + j] = ge8;
        ge_out[10 + j] = ge9;
        ge_out[12 + j] = ge10;
        q[j] = ge4*e4 + ge5*e5 + ge6*e6 + ge7*e7 + ge8*e8 + ge9*e9 + ge10*e10;
        qd[j] = ge4*ed4 + ge5*ed5 + ge6*ed6 + ge7*ed7 + ge8*ed8 + ge9*ed9 + ge10*ed10;
      }
      std::copy_n(ge_out.data() + 0, 2, G_eta + 8);
      std::copy_n(ge_out.data() + 2, 2, G_eta + 10);
      std::copy_n(ge_out.data() + 4, 2, G_eta + 12);
      std::copy_n(ge_out.data() + 6, 2, G_eta + 14);
      std::copy_n(ge_out.data() + 8, 2, G_eta + 16);
      std::copy_n(ge_out.data() + 10, 2, G_eta + 18);
      std::copy_n(ge_out.data() + 12, 2, G_eta + 20);
      std::copy(q.begin(), q.end(), eta_G_eta);
      std::copy(qd.begin(), qd.end(), etad_G_eta);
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
