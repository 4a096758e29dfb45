// The beam layer owns the discretised beam: the membrane elements next to G_axial, and the
// shear modulus only where it is used (models/README.md: G may be omitted otherwise).
#include <catch2/catch.hpp>

#include "kanegen/beam/modal_data.hpp"
#include "kanegen/engine/multibody.hpp"
#include "kanegen/model/errors.hpp"
#include "kanegen/model/loader.hpp"
#include "test_beam_support.hpp"

using namespace kanegen;

namespace {

const char* kNoShearModulus = R"(
bodies:
  - name: blade
    type: beam
    modes: {axial: 2, bending_12: 3, bending_13: 2}
    segments:
      - {length: 2.0, E: 7e10, rho: 3000, A: 4e-4, I2: 2e-7, I3: 3e-7, elements: 4}
      - {length: 1.0, E: 7e10, rho: 3000, A: 2e-4, I2: 1e-7, I3: 1e-7, elements: 2}
joints:
  - {name: clamp, parent: ground, child: blade}
)";

}  // namespace

TEST_CASE("G may be omitted where it is unused: same modal data as with any G", "[beam][loader]") {
  const Model without = load_model_from_string(kNoShearModulus, "no_G.yaml");
  REQUIRE(without.bodies[0].segments[0].G == 0.0);
  const BeamModalData a = build_modal_data(without.bodies[0]);
  Model with = without;
  for (BeamSegment& s : with.bodies[0].segments) s.G = 2.6e10;
  const BeamModalData b = build_modal_data(with.bodies[0]);
  REQUIRE(a.n_modes == 7);
  // Neither axial nor bending (no shear) reads G: the same arithmetic, so bit-identical.
  CHECK(a.X == b.X);
  CHECK(a.K == b.K);
  CHECK(a.M == b.M);
  // The engine builds and evaluates it.
  CHECK_NOTHROW(build_multibody(without));
}

TEST_CASE("G is still required where it is used", "[beam][loader]") {
  Model m = load_model_from_string(kNoShearModulus, "no_G.yaml");
  // Shear (k2 > 0) set after loading, where the loader's own check did not see it: the beam
  // layer reports the segment's G key.
  m.bodies[0].segments[1].k2 = 2.0;
  try {
    build_modal_data(m.bodies[0]);
    FAIL("no ModelError");
  } catch (const ModelError& e) {
    CHECK(std::string(e.what()).find(".G") != std::string::npos);
  }
  // The loader catches the missing key itself, at the segment, for torsion modes and for shear.
  std::string torsion = kNoShearModulus;
  torsion.replace(torsion.find("axial: 2"), 8, "torsion: 1");
  CHECK_THROWS_AS(load_model_from_string(torsion, "t.yaml"), ModelError);
  std::string shear = kNoShearModulus;
  shear.replace(shear.find("elements: 2}"), 12, "elements: 2, k3: 2.0}");
  CHECK_THROWS_WITH(load_model_from_string(shear, "s.yaml"), Catch::Contains("segments[1].G"));
}

TEST_CASE("membrane elements: built once with G_axial, and G_axial is their sum", "[beam]") {
  using beam_test::Section;
  const Body body = beam_test::beam_body("b", 3.0, Section{}, 6, BeamMassModel::Lumped, {3, 1, 3, 2});
  const BeamModalData d = build_modal_data(body);
  REQUIRE(d.membrane.size() == 6);
  REQUIRE(d.G_axial.size() == 3);
  const int a0 = d.family_offset[static_cast<int>(ModeFamily::Axial)];
  for (int j = 0; j < 3; ++j) {
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(d.n_modes, d.n_modes);
    for (const auto& me : d.membrane) G += me.EA_over_L * me.d(a0 + j) * me.Gbar;
    // The same products summed in the same order; only the final symmetrisation differs.
    CHECK((G - d.G_axial[j]).cwiseAbs().maxCoeff() <= 1e-14 * d.G_axial[j].cwiseAbs().maxCoeff());
  }
  // The elongations of all elements sum to the tip's axial displacement of each mode.
  Eigen::VectorXd total = Eigen::VectorXd::Zero(d.n_modes);
  for (const auto& me : d.membrane) total += me.d;
  const ShapeAt tip = d.shape_at(d.length);
  CHECK((total.transpose() - tip.phi.row(0)).cwiseAbs().maxCoeff() < 1e-12 * tip.phi.row(0).cwiseAbs().maxCoeff());
  // Without geometry neither is built.
  BeamModelOptions no_geometry;
  no_geometry.include_geometric = false;
  const BeamModalData e = build_modal_data(body, no_geometry);
  CHECK(e.membrane.empty());
  CHECK(e.G_axial.empty());
}
