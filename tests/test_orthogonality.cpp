// Modal data and inertia invariants: the entries that are zero in exact arithmetic (modes orthogonal by
// construction) are exact zeros, and every other entry is the sum over the mass points it is defined by
// (kanegen/numeric/orthogonality.hpp; docs/formulation.md, "Orthogonality to rounding").
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "kanegen/engine/body_inertia.hpp"
#include "kanegen/engine/multibody.hpp"
#include "kanegen/model/loader.hpp"
#include "kanegen/numeric/orthogonality.hpp"

using namespace kanegen;

namespace {

double cosine(double g_ij, double g_ii, double g_jj) { return std::abs(g_ij) / std::sqrt(std::abs(g_ii * g_jj)); }

}  // namespace

TEST_CASE("modal stiffness, modal mass and second moments: rounding noise of orthogonal modes is zero", "[beam]") {
  // Me and X2 are recomputed here as their definitions' sums over the mass points. An entry of the model's
  // that is zero where the sum is not must be noise: cosine below kOrthogonalTo (measured at most 4.7e-13:
  // a margin of 200). Every other entry is the sum, to 4 eps times the sum of the terms' magnitudes (the
  // order of summation may differ). kane_beam_axial's ten axial modes must have lost the noise of their
  // 45 pairs in X2(0, 0), and the in-plane bending modes' X2(1, 1) (the mass without the rotary inertia,
  // not orthogonal) must keep its entries.
  const double eps = std::numeric_limits<double>::epsilon();
  struct Case {
    const char* file;
    int axial_pairs_zeroed;  // at least
  };
  for (const Case& c : {Case{"models/stiff/kane_beam_axial.yaml", 45}, Case{"models/stiff/kane_beam_bending10.yaml", 1},
                        Case{"models/stiff/space_manipulator_axial.yaml", 66}, Case{"models/two_segment_beam.yaml", 1},
                        Case{"models/space_manipulator.yaml", 1}}) {
    INFO(c.file);
    const MultibodyModel mb = build_multibody(load_model(std::string(KANEGEN_SOURCE_DIR) + "/" + c.file));
    int beams = 0;
    for (const BodyModel& bm : mb.bodies) {
      if (!bm.modal) continue;
      ++beams;
      const BeamModalData& md = *bm.modal;
      const BodyInvariants& inv = *bm.invariants;
      const int M = md.n_modes;
      for (int i = 0; i < M; ++i)
        for (int j = 0; j < M; ++j)
          if (i != j) {
            CHECK(md.K(i, j) == 0.0);
            CHECK(md.M(i, j) == 0.0);
            CHECK(inv.Me(i, j) == 0.0);
          }
      Eigen::MatrixXd Me = Eigen::MatrixXd::Zero(M, M), Me_size = Eigen::MatrixXd::Zero(M, M);
      std::vector<Mat3> X2(static_cast<size_t>(M * M), Mat3::Zero()), X2_size(X2);
      for (const MassPoint& p : md.points) {
        Me += p.mass * p.phi.transpose() * p.phi + p.psi.transpose() * p.inertia * p.psi;
        Me_size += p.mass * p.phi.cwiseAbs().transpose() * p.phi.cwiseAbs() +
                   p.psi.cwiseAbs().transpose() * p.inertia.cwiseAbs() * p.psi.cwiseAbs();
        for (int r = 0; r < M; ++r)
          for (int s = 0; s < M; ++s) {
            X2[r * M + s] += p.mass * p.phi.col(r) * p.phi.col(s).transpose();
            X2_size[r * M + s] += p.mass * p.phi.col(r).cwiseAbs() * p.phi.col(s).cwiseAbs().transpose();
          }
      }
      for (int i = 0; i < M; ++i)
        for (int j = 0; j < M; ++j) {
          if (i == j)
            CHECK(std::abs(inv.Me(i, i) - Me(i, i)) <= 4 * eps * Me_size(i, i));
          else
            CHECK(cosine(Me(i, j), Me(i, i), Me(j, j)) < detail::kOrthogonalTo);
        }
      int zeroed_axial = 0, kept_bending = 0;
      const int a0 = md.family_offset[static_cast<int>(ModeFamily::Axial)];
      const int na = md.family_count[static_cast<int>(ModeFamily::Axial)];
      const int b0 = md.family_offset[static_cast<int>(ModeFamily::Bending12)];
      const int nb = md.family_count[static_cast<int>(ModeFamily::Bending12)];
      for (int r = 0; r < M; ++r)
        for (int s = 0; s < M; ++s)
          for (int e = 0; e < 3; ++e)
            for (int f = 0; f < 3; ++f) {
              const double model = inv.X2[r * M + s](e, f), sum = X2[r * M + s](e, f);
              if (model == 0.0 && sum != 0.0) {
                CHECK(cosine(sum, X2[r * M + r](e, e), X2[s * M + s](f, f)) < detail::kOrthogonalTo);
                if (r < s && r >= a0 && s < a0 + na && e == 0 && f == 0) ++zeroed_axial;
              } else {
                CHECK(std::abs(model - sum) <= 4 * eps * X2_size[r * M + s](e, f));
                if (r != s && r >= b0 && r < b0 + nb && s >= b0 && s < b0 + nb && e == 1 && f == 1 && model != 0.0)
                  ++kept_bending;
              }
            }
      if (na > 1) CHECK(zeroed_axial >= std::min(c.axial_pairs_zeroed, na * (na - 1) / 2));
      if (nb > 1) CHECK(kept_bending == nb * (nb - 1));
    }
    CHECK(beams > 0);
  }
}
