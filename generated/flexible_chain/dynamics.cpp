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
      // The 1 modes' G_j share one pattern: each product is a loop over the modes on their entries packed
      // mode-innermost (membrane_pack_), which the compiler vectorises; each mode's sums keep the order above.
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
      std::array<double, 1> ge, q, qd;
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[0 + j]*e2 + g[1 + j]*e3;
        G_eta[2 + j] = ge[j];
        q[j] = ge[j]*e2;
        qd[j] = ge[j]*ed2;
      }
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[2 + j]*e2 + g[3 + j]*e3;
        G_eta[3 + j] = ge[j];
        q[j] += ge[j]*e3;
        qd[j] += ge[j]*ed3;
      }
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[4 + j]*e4 + g[5 + j]*e5;
        G_eta[4 + j] = ge[j];
        q[j] += ge[j]*e4;
        qd[j] += ge[j]*ed4;
      }
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[6 + j]*e4 + g[7 + j]*e5;
        G_eta[5 + j] = ge[j];
        q[j] += ge[j]*e5;
        qd[j] += ge[j]*ed5;
      }
      std::copy(q.begin(), q.end(), eta_G_eta);
      std::copy(qd.begin(), qd.end(), etad_G_eta);
      return true;
    }
    case 2: {
      // The 1 modes' G_j share one pattern: each product is a loop over the modes on their entries packed
      // mode-innermost (membrane_pack_), which the compiler vectorises; each mode's sums keep the order above.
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
      std::array<double, 1> ge, q, qd;
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[0 + j]*e2 + g[1 + j]*e3;
        G_eta[2 + j] = ge[j];
        q[j] = ge[j]*e2;
        qd[j] = ge[j]*ed2;
      }
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[2 + j]*e2 + g[3 + j]*e3;
        G_eta[3 + j] = ge[j];
        q[j] += ge[j]*e3;
        qd[j] += ge[j]*ed3;
      }
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[4 + j]*e4 + g[5 + j]*e5;
        G_eta[4 + j] = ge[j];
        q[j] += ge[j]*e4;
        qd[j] += ge[j]*ed4;
      }
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[6 + j]*e4 + g[7 + j]*e5;
        G_eta[5 + j] = ge[j];
        q[j] += ge[j]*e5;
        qd[j] += ge[j]*ed5;
      }
      std::copy(q.begin(), q.end(), eta_G_eta);
      std::copy(qd.begin(), qd.end(), etad_G_eta);
      return true;
    }
    case 3: {
      // The 1 modes' G_j share one pattern: each product is a loop over the modes on their entries packed
      // mode-innermost (membrane_pack_), which the compiler vectorises; each mode's sums keep the order above.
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
      std::array<double, 1> ge, q, qd;
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[0 + j]*e2 + g[1 + j]*e3;
        G_eta[2 + j] = ge[j];
        q[j] = ge[j]*e2;
        qd[j] = ge[j]*ed2;
      }
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[2 + j]*e2 + g[3 + j]*e3;
        G_eta[3 + j] = ge[j];
        q[j] += ge[j]*e3;
        qd[j] += ge[j]*ed3;
      }
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[4 + j]*e4 + g[5 + j]*e5;
        G_eta[4 + j] = ge[j];
        q[j] += ge[j]*e4;
        qd[j] += ge[j]*ed4;
      }
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[6 + j]*e4 + g[7 + j]*e5;
        G_eta[5 + j] = ge[j];
        q[j] += ge[j]*e5;
        qd[j] += ge[j]*ed5;
      }
      std::copy(q.begin(), q.end(), eta_G_eta);
      std::copy(qd.begin(), qd.end(), etad_G_eta);
      return true;
    }
    case 4: {
      // The 1 modes' G_j share one pattern: each product is a loop over the modes on their entries packed
      // mode-innermost (membrane_pack_), which the compiler vectorises; each mode's sums keep the order above.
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
      std::array<double, 1> ge, q, qd;
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[0 + j]*e2 + g[1 + j]*e3;
        G_eta[2 + j] = ge[j];
        q[j] = ge[j]*e2;
        qd[j] = ge[j]*ed2;
      }
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[2 + j]*e2 + g[3 + j]*e3;
        G_eta[3 + j] = ge[j];
        q[j] += ge[j]*e3;
        qd[j] += ge[j]*ed3;
      }
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[4 + j]*e4 + g[5 + j]*e5;
        G_eta[4 + j] = ge[j];
        q[j] += ge[j]*e4;
        qd[j] += ge[j]*ed4;
      }
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[6 + j]*e4 + g[7 + j]*e5;
        G_eta[5 + j] = ge[j];
        q[j] += ge[j]*e5;
        qd[j] += ge[j]*ed5;
      }
      std::copy(q.begin(), q.end(), eta_G_eta);
      std::copy(qd.begin(), qd.end(), etad_G_eta);
      return true;
    }
    case 5: {
      // The 1 modes' G_j share one pattern: each product is a loop over the modes on their entries packed
      // mode-innermost (membrane_pack_), which the compiler vectorises; each mode's sums keep the order above.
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
      std::array<double, 1> ge, q, qd;
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[0 + j]*e2 + g[1 + j]*e3;
        G_eta[2 + j] = ge[j];
        q[j] = ge[j]*e2;
        qd[j] = ge[j]*ed2;
      }
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[2 + j]*e2 + g[3 + j]*e3;
        G_eta[3 + j] = ge[j];
        q[j] += ge[j]*e3;
        qd[j] += ge[j]*ed3;
      }
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[4 + j]*e4 + g[5 + j]*e5;
        G_eta[4 + j] = ge[j];
        q[j] += ge[j]*e4;
        qd[j] += ge[j]*ed4;
      }
      for (int j = 0; j < 1; ++j) {
        ge[j] = g[6 + j]*e4 + g[7 + j]*e5;
        G_eta[5 + j] = ge[j];
        q[j] += ge[j]*e5;
        qd[j] += ge[j]*ed5;
      }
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
