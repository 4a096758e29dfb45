#pragma once
// Rounding noise where exact arithmetic gives zero: the off-diagonal entries of Gram matrices of modes
// that are orthogonal by construction. The modes of a family are mass-normalised eigenvectors (and Ritz
// vectors) of a symmetric-definite pencil, so their modal stiffness and mass are diagonal, and two axial
// modes' sum over the mass points of m phi_r1 phi_s1 (the inertia invariant X2_rs(0, 0)) is their modal
// mass, zero. Computed, those entries are noise: up to 4.7e-13 of their Cauchy-Schwarz bound
// sqrt(G_ii G_jj) over every model in models/ and tests/data/models/generated/ (docs/formulation.md,
// "Orthogonality to rounding"). Left in, they are terms of the generated code (kane_beam_axial: the modal
// stiffness's whole 10 x 10 axial block instead of its diagonal), and its constructor's zero-pattern check
// would depend on which of them happen to round to 0. An entry whose cosine |G_ij| / sqrt(G_ii G_jj) is
// below kOrthogonalTo is taken as the exact zero: 200 times the largest noise measured; a true entry that
// small moves a result by 1e-10 of the terms it is summed with, far below any discretisation error.
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace kanegen::detail {

inline constexpr double kOrthogonalTo = 1e-10;

// Whether g_ij, an entry of a Gram matrix with diagonal entries g_ii and g_jj (>= 0), is rounding noise.
inline bool orthogonal_to_rounding(double g_ij, double g_ii, double g_jj) {
  return std::abs(g_ij) <= kOrthogonalTo * std::sqrt(std::abs(g_ii) * std::abs(g_jj));
}

// The off-diagonal entries of the symmetric Gram matrix G that are rounding noise, set to zero in pairs.
template <class Matrix>
void zero_orthogonal_to_rounding(Matrix& G) {
  for (Eigen::Index j = 0; j < G.cols(); ++j)
    for (Eigen::Index i = j + 1; i < G.rows(); ++i)
      if (orthogonal_to_rounding(std::max(std::abs(G(i, j)), std::abs(G(j, i))), G(i, i), G(j, j)))
        G(i, j) = G(j, i) = 0.0;
}

}  // namespace kanegen::detail
