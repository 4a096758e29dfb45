// Generic engine: rigid closed forms, structure of b, kinetic energy identity.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "engine_test_models.hpp"
#include "kanegen/engine/multibody.hpp"

using namespace kanegen;
using namespace kanegen::test;

namespace {

constexpr double kEps = 2.220446049250313e-16;

// Relative agreement scaled by the norm of the reference, in multiples of machine epsilon.
double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref) {
  return (a - ref).norm() / std::max(ref.norm(), 1e-300);
}

}  // namespace

TEST_CASE("simple pendulum: b and f equal the closed form", "[engine]") {
  const double m = 2.5, l = 0.7, Iyy = 0.03, g = 9.81;
  Model model = pendulum_chain({{m, l, Iyy, 0.0}}, g);
  const MultibodyModel mb = build_multibody(model);
  REQUIRE(mb.ny == 1);
  MultibodyData d(mb);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-3, 3);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(1), y(1);
    q << U(rng);
    y << U(rng);
    evaluate(mb, d, 0.0, q, y, {});
    // (m l^2 + Iyy) q'' = m g l cos q for a rotation about n2 with the centre of mass on n1, gravity -z.
    const double b_ref = m * l * l + Iyy;
    const double f_ref = m * g * l * std::cos(q[0]);
    CHECK(std::abs(d.b(0, 0) - b_ref) <= 1e-12 * b_ref);
    CHECK(std::abs(d.f[0] - f_ref) <= 1e-12 * (m * g * l));
  }
}

TEST_CASE("double pendulum: b and f equal Lagrange's equations", "[engine]") {
  const double m1 = 1.3, c1 = 0.45, I1 = 0.02, l1 = 0.9;
  const double m2 = 0.8, c2 = 0.35, I2 = 0.011, g = 9.81;
  Model model = pendulum_chain({{m1, c1, I1, 0.0}, {m2, c2, I2, l1}}, g);
  const MultibodyModel mb = build_multibody(model);
  REQUIRE(mb.ny == 2);
  MultibodyData d(mb);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-3, 3);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(2), y(2);
    q << U(rng), U(rng);
    y << U(rng), U(rng);
    evaluate(mb, d, 0.0, q, y, {});
    // Closed form from Lagrange's equations of the planar double pendulum (derived with sympy,
    // independently of Kane's method): angles about n2, centres of mass on n1.
    const double cq2 = std::cos(q[1]), sq2 = std::sin(q[1]);
    Eigen::Matrix2d b_ref;
    b_ref(0, 0) = I1 + I2 + c1 * c1 * m1 + m2 * (c2 * c2 + 2 * c2 * l1 * cq2 + l1 * l1);
    b_ref(0, 1) = b_ref(1, 0) = I2 + c2 * m2 * (c2 + l1 * cq2);
    b_ref(1, 1) = I2 + c2 * c2 * m2;
    Eigen::Vector2d f_ref;
    f_ref[0] = c1 * g * m1 * std::cos(q[0]) + c2 * l1 * m2 * y[1] * (2 * y[0] + y[1]) * sq2 +
               g * m2 * (c2 * std::cos(q[0] + q[1]) + l1 * std::cos(q[0]));
    f_ref[1] = c2 * m2 * (g * std::cos(q[0] + q[1]) - l1 * y[0] * y[0] * sq2);
    // A few hundred flops per entry: 1e-12 relative is ~5000 eps, ample for rounding.
    CHECK(rel_err(d.b, b_ref) <= 1e-12);
    CHECK(rel_err(d.f, f_ref) <= 1e-12);
  }
}

TEST_CASE("b is symmetric positive definite and 1/2 u.B.u is the kinetic energy", "[engine]") {
  for (const Model& model : {free_floating_tree(), flexible_tree(BeamMassModel::Lumped), flexible_tree(BeamMassModel::Consistent)}) {
    const MultibodyModel mb = build_multibody(model);
    MultibodyData d(mb);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(-1, 1);
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd q = random_coordinates(mb, rng);
      Eigen::VectorXd y(mb.ny);
      for (int i = 0; i < mb.ny; ++i) y[i] = U(rng);
      evaluate(mb, d, 0.37 * trial, q, y, {});
      const double scale = d.b.norm();
      CHECK((d.b - d.b.transpose()).norm() <= 64 * kEps * scale);
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(d.b);
      CHECK(es.eigenvalues().minCoeff() > 0.0);
      // T from the element velocities directly (evaluate's kinetic) against the quadratic form of B.
      const double T_quad = 0.5 * d.u.dot(d.B * d.u);
      CHECK(std::abs(T_quad - d.energies.kinetic) <= 1e3 * kEps * std::max(1.0, d.energies.kinetic + scale * d.u.squaredNorm()));
    }
  }
}

TEST_CASE("the paper's element sums, the per-body invariants and the composite recursion give the same b and f",
          "[engine]") {
  for (const Model& model : {free_floating_tree(), flexible_tree(BeamMassModel::Lumped), flexible_tree(BeamMassModel::Consistent)}) {
    const MultibodyModel mb = build_multibody(model);
    MultibodyData sums(mb), invariants(mb), composite(mb);
    EvalOptions by_sums, by_invariants, by_composite;
    by_sums.method = KaneMethod::ElementSums;
    by_invariants.method = KaneMethod::Invariants;
    by_composite.method = KaneMethod::Composite;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(-1, 1);
    for (int trial = 0; trial < 30; ++trial) {
      const Eigen::VectorXd q = random_coordinates(mb, rng);
      Eigen::VectorXd y(mb.ny);
      for (int i = 0; i < mb.ny; ++i) y[i] = 2.0 * U(rng);
      const double t = 0.21 * trial;
      evaluate(mb, sums, t, q, y, by_sums);
      evaluate(mb, invariants, t, q, y, by_invariants);
      evaluate(mb, composite, t, q, y, by_composite);
      // All three are the same finite sums regrouped; the difference is rounding, a small multiple
      // of eps times the norm (the number of terms per entry is a few hundred: allow 1e4 eps).
      INFO(model.name << " trial " << trial);
      for (const MultibodyData* other : {&invariants, &composite}) {
        CHECK((sums.B - other->B).norm() <= 1e4 * kEps * sums.B.norm());
        CHECK((sums.F - other->F).norm() <= 1e4 * kEps * std::max(sums.F.norm(), 1.0));
        CHECK((sums.b - other->b).norm() <= 1e4 * kEps * sums.B.norm());
        CHECK((sums.f - other->f).norm() <= 1e4 * kEps * std::max(sums.F.norm() + sums.B.norm() * sums.ud_p.norm(), 1.0));
        CHECK(std::abs(sums.energies.kinetic - other->energies.kinetic) <= 1e4 * kEps * std::max(sums.energies.kinetic, 1e-300));
        CHECK(std::abs(sums.energies.potential - other->energies.potential) <= 1e4 * kEps * std::max(std::abs(sums.energies.potential), 1.0));
        CHECK(std::abs(sums.energies.power_loads - other->energies.power_loads) <= 1e4 * kEps * std::max(std::abs(sums.energies.power_loads), 1.0));
      }
    }
  }
}

TEST_CASE("condensed membrane energy equals the full one when every axial mode is kept", "[engine][stiffening]") {
  // With the complete axial basis, condensing no modes out must give the element-wise membrane energy
  // EA/(2L) (du + s/2)^2 exactly: both are the same quartic polynomial in eta.
  Model m;
  m.name = "clamped";
  m.gravity = Vec3(0, 0, -9.81);
  m.bodies.push_back(beam_body("beam", {segment(3.0, 6)}, {6, 1, 3, 3}, BeamMassModel::Lumped));
  m.joints.push_back(joint("clamp", "ground", "beam", Vec3::Zero()));
  finish(m);
  const MultibodyModel mb = build_multibody(m);
  MultibodyData a(mb), b(mb);
  EvalOptions full, condensed;
  full.membrane = MembraneEnergy::Full;
  condensed.membrane = MembraneEnergy::Condensed;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(mb.nq), y = Eigen::VectorXd::Zero(mb.ny);
    for (int i = 0; i < mb.nq; ++i) q[i] = 0.05 * U(rng);  // large enough for the quartic terms to matter
    evaluate(mb, a, 0.0, q, y, full);
    evaluate(mb, b, 0.0, q, y, condensed);
    // K is diag(omega^2) up to 1e7 here: rounding of the projections is ~1e-12 of the force norm.
    CHECK(std::abs(a.energies.strain - b.energies.strain) <= 1e-10 * std::abs(a.energies.strain));
    CHECK((a.F - b.F).norm() <= 1e-10 * a.F.norm());
  }
}
