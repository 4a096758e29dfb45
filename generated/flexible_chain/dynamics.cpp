// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: flexible_chain
// Model content hash (SHA-256): fad2bca04aef11c59be22fd7071315d541f41033422f32b991825893989ff168
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 1508 (before CSE 16163), dynamics 17106
//
// Kane's equations in double precision (dynamics_impl.hpp) and the LDL^T of b (kinematics.hpp).
#include "flexible_chain/dynamics_impl.hpp"

#include <algorithm>
#include <array>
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
      // The 1 modes' G_j share one pattern: the products are a loop over the modes on their entries packed
      // mode-innermost (membrane_pack_); each mode's sums keep the order of the per-mode code below.
      // eta and eta' are read before the first store into G_eta, which the compiler cannot tell apart from them.
      const double* g = membrane_pack_.data() + 0;
      const double e2 = eta[2];
      const double e3 = eta[3];
      const double e4 = eta[4];
      const double e5 = eta[5];
      const double ed2 = etad[2];
      const double ed3 = etad[3];
      const double ed4 = etad[4];
      const double ed5 = etad[5];
      // One loop over the modes with every row in it, into local arrays (which nothing else can alias, so the
      // compiler vectorises the loop whole), copied out after: a loop per row was unrolled into 8.7 KB of code
      // for kane_beam_axial's ten modes.
      std::array<double, 4> ge_out;
      std::array<double, 1> q, qd;
      for (int j = 0; j < 1; ++j) {
        const double ge2 = g[0 + j]*e2 + g[1 + j]*e3;
        const double ge3 = g[2 + j]*e2 + g[3 + j]*e3;
        const double ge4 = g[4 + j]*e4 + g[5 + j]*e5;
        const double ge5 = g[6 + j]*e4 + g[7 + j]*e5;
        ge_out[0 + j] = ge2;
        ge_out[1 + j] = ge3;
        ge_out[2 + j] = ge4;
        ge_out[3 + j] = ge5;
        q[j] = ge2*e2 + ge3*e3 + ge4*e4 + ge5*e5;
        qd[j] = ge2*ed2 + ge3*ed3 + ge4*ed4 + ge5*ed5;
      }
      std::copy_n(ge_out.data() + 0, 1, G_eta + 2);
      std::copy_n(ge_out.data() + 1, 1, G_eta + 3);
      std::copy_n(ge_out.data() + 2, 1, G_eta + 4);
      std::copy_n(ge_out.data() + 3, 1, G_eta + 5);
      std::copy(q.begin(), q.end(), eta_G_eta);
      std::copy(qd.begin(), qd.end(), etad_G_eta);
      return true;
    }
    case 2: {
      // The 1 modes' G_j share one pattern: the products are a loop over the modes on their entries packed
      // mode-innermost (membrane_pack_); each mode's sums keep the order of the per-mode code below.
      // eta and eta' are read before the first store into G_eta, which the compiler cannot tell apart from them.
      const double* g = membrane_pack_.data() + 8;
      const double e2 = eta[2];
      const double e3 = eta[3];
      const double e4 = eta[4];
      const double e5 = eta[5];
      const double ed2 = etad[2];
      const double ed3 = etad[3];
      const double ed4 = etad[4];
      const double ed5 = etad[5];
      // One loop over the modes with every row in it, into local arrays (which nothing else can alias, so the
      // compiler vectorises the loop whole), copied out after: a loop per row was unrolled into 8.7 KB of code
      // for kane_beam_axial's ten modes.
      std::array<double, 4> ge_out;
      std::array<double, 1> q, qd;
      for (int j = 0; j < 1; ++j) {
        const double ge2 = g[0 + j]*e2 + g[1 + j]*e3;
        const double ge3 = g[2 + j]*e2 + g[3 + j]*e3;
        const double ge4 = g[4 + j]*e4 + g[5 + j]*e5;
        const double ge5 = g[6 + j]*e4 + g[7 + j]*e5;
        ge_out[0 + j] = ge2;
        ge_out[1 + j] = ge3;
        ge_out[2 + j] = ge4;
        ge_out[3 + j] = ge5;
        q[j] = ge2*e2 + ge3*e3 + ge4*e4 + ge5*e5;
        qd[j] = ge2*ed2 + ge3*ed3 + ge4*ed4 + ge5*ed5;
      }
      std::copy_n(ge_out.data() + 0, 1, G_eta + 2);
      std::copy_n(ge_out.data() + 1, 1, G_eta + 3);
      std::copy_n(ge_out.data() + 2, 1, G_eta + 4);
      std::copy_n(ge_out.data() + 3, 1, G_eta + 5);
      std::copy(q.begin(), q.end(), eta_G_eta);
      std::copy(qd.begin(), qd.end(), etad_G_eta);
      return true;
    }
    case 3: {
      // The 1 modes' G_j share one pattern: the products are a loop over the modes on their entries packed
      // mode-innermost (membrane_pack_); each mode's sums keep the order of the per-mode code below.
      // eta and eta' are read before the first store into G_eta, which the compiler cannot tell apart from them.
      const double* g = membrane_pack_.data() + 16;
      const double e2 = eta[2];
      const double e3 = eta[3];
      const double e4 = eta[4];
      const double e5 = eta[5];
      const double ed2 = etad[2];
      const double ed3 = etad[3];
      const double ed4 = etad[4];
      const double ed5 = etad[5];
      // One loop over the modes with every row in it, into local arrays (which nothing else can alias, so the
      // compiler vectorises the loop whole), copied out after: a loop per row was unrolled into 8.7 KB of code
      // for kane_beam_axial's ten modes.
      std::array<double, 4> ge_out;
      std::array<double, 1> q, qd;
      for (int j = 0; j < 1; ++j) {
        const double ge2 = g[0 + j]*e2 + g[1 + j]*e3;
        const double ge3 = g[2 + j]*e2 + g[3 + j]*e3;
        const double ge4 = g[4 + j]*e4 + g[5 + j]*e5;
        const double ge5 = g[6 + j]*e4 + g[7 + j]*e5;
        ge_out[0 + j] = ge2;
        ge_out[1 + j] = ge3;
        ge_out[2 + j] = ge4;
        ge_out[3 + j] = ge5;
        q[j] = ge2*e2 + ge3*e3 + ge4*e4 + ge5*e5;
        qd[j] = ge2*ed2 + ge3*ed3 + ge4*ed4 + ge5*ed5;
      }
      std::copy_n(ge_out.data() + 0, 1, G_eta + 2);
      std::copy_n(ge_out.data() + 1, 1, G_eta + 3);
      std::copy_n(ge_out.data() + 2, 1, G_eta + 4);
      std::copy_n(ge_out.data() + 3, 1, G_eta + 5);
      std::copy(q.begin(), q.end(), eta_G_eta);
      std::copy(qd.begin(), qd.end(), etad_G_eta);
      return true;
    }
    case 4: {
      // The 1 modes' G_j share one pattern: the products are a loop over the modes on their entries packed
      // mode-innermost (membrane_pack_); each mode's sums keep the order of the per-mode code below.
      // eta and eta' are read before the first store into G_eta, which the compiler cannot tell apart from them.
      const double* g = membrane_pack_.data() + 24;
      const double e2 = eta[2];
      const double e3 = eta[3];
      const double e4 = eta[4];
      const double e5 = eta[5];
      const double ed2 = etad[2];
      const double ed3 = etad[3];
      const double ed4 = etad[4];
      const double ed5 = etad[5];
      // One loop over the modes with every row in it, into local arrays (which nothing else can alias, so the
      // compiler vectorises the loop whole), copied out after: a loop per row was unrolled into 8.7 KB of code
      // for kane_beam_axial's ten modes.
      std::array<double, 4> ge_out;
      std::array<double, 1> q, qd;
      for (int j = 0; j < 1; ++j) {
        const double ge2 = g[0 + j]*e2 + g[1 + j]*e3;
        const double ge3 = g[2 + j]*e2 + g[3 + j]*e3;
        const double ge4 = g[4 + j]*e4 + g[5 + j]*e5;
        const double ge5 = g[6 + j]*e4 + g[7 + j]*e5;
        ge_out[0 + j] = ge2;
        ge_out[1 + j] = ge3;
        ge_out[2 + j] = ge4;
        ge_out[3 + j] = ge5;
        q[j] = ge2*e2 + ge3*e3 + ge4*e4 + ge5*e5;
        qd[j] = ge2*ed2 + ge3*ed3 + ge4*ed4 + ge5*ed5;
      }
      std::copy_n(ge_out.data() + 0, 1, G_eta + 2);
      std::copy_n(ge_out.data() + 1, 1, G_eta + 3);
      std::copy_n(ge_out.data() + 2, 1, G_eta + 4);
      std::copy_n(ge_out.data() + 3, 1, G_eta + 5);
      std::copy(q.begin(), q.end(), eta_G_eta);
      std::copy(qd.begin(), qd.end(), etad_G_eta);
      return true;
    }
    case 5: {
      // The 1 modes' G_j share one pattern: the products are a loop over the modes on their entries packed
      // mode-innermost (membrane_pack_); each mode's sums keep the order of the per-mode code below.
      // eta and eta' are read before the first store into G_eta, which the compiler cannot tell apart from them.
      const double* g = membrane_pack_.data() + 32;
      const double e2 = eta[2];
      const double e3 = eta[3];
      const double e4 = eta[4];
      const double e5 = eta[5];
      const double ed2 = etad[2];
      const double ed3 = etad[3];
      const double ed4 = etad[4];
      const double ed5 = etad[5];
      // One loop over the modes with every row in it, into local arrays (which nothing else can alias, so the
      // compiler vectorises the loop whole), copied out after: a loop per row was unrolled into 8.7 KB of code
      // for kane_beam_axial's ten modes.
      std::array<double, 4> ge_out;
      std::array<double, 1> q, qd;
      for (int j = 0; j < 1; ++j) {
        const double ge2 = g[0 + j]*e2 + g[1 + j]*e3;
        const double ge3 = g[2 + j]*e2 + g[3 + j]*e3;
        const double ge4 = g[4 + j]*e4 + g[5 + j]*e5;
        const double ge5 = g[6 + j]*e4 + g[7 + j]*e5;
        ge_out[0 + j] = ge2;
        ge_out[1 + j] = ge3;
        ge_out[2 + j] = ge4;
        ge_out[3 + j] = ge5;
        q[j] = ge2*e2 + ge3*e3 + ge4*e4 + ge5*e5;
        qd[j] = ge2*ed2 + ge3*ed3 + ge4*ed4 + ge5*ed5;
      }
      std::copy_n(ge_out.data() + 0, 1, G_eta + 2);
      std::copy_n(ge_out.data() + 1, 1, G_eta + 3);
      std::copy_n(ge_out.data() + 2, 1, G_eta + 4);
      std::copy_n(ge_out.data() + 3, 1, G_eta + 5);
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

}  // namespace kanegen::generated::flexible_chain
