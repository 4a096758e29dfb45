// Clamped-free frequencies and modal data of beams against closed forms (formulation note
// section 5), the exact Timoshenko solution, fine-mesh references and internal identities.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

#include "kanegen/beam/beam_element.hpp"
#include "kanegen/beam/modal_data.hpp"
#include "kanegen/model/errors.hpp"
#include "test_beam_support.hpp"

using namespace kanegen;
using beam_test::Section;

namespace {

constexpr double kPi = 3.14159265358979323846;

double rel_err(double value, double ref) { return std::abs(value - ref) / std::abs(ref); }

// Exact Timoshenko clamped-free frequencies (shear and rotary inertia), equivalent to Huang's
// (1961) frequency equation but without transcribing it: the first-order system in
// y = (w, w', theta, theta') from  G As (w'' - theta') + rho A omega^2 w = 0  and
// EI theta'' + G As (w' - theta) + rho I omega^2 theta = 0  is propagated from the clamped root
// by its exact transfer matrix exp(A L); the free end needs EI theta' = 0 and G As (w' - theta) = 0.
double timoshenko_determinant(double omega, double L, double E, double G, double rho, double A, double I,
                              double k) {
  const double GAs = G * A / k, EI = E * I;
  Eigen::Matrix4d Asys = Eigen::Matrix4d::Zero();
  Asys(0, 1) = 1;
  Asys(1, 0) = -rho * A * omega * omega / GAs;
  Asys(1, 3) = 1;
  Asys(2, 3) = 1;
  Asys(3, 1) = -GAs / EI;
  Asys(3, 2) = GAs / EI - rho * I * omega * omega / EI;
  const Eigen::Matrix4d Y = (Asys * L).exp();
  // Unknown root values w'(0) (column 1) and theta'(0) (column 3).
  const double a11 = Y(3, 1), a12 = Y(3, 3);
  const double a21 = Y(1, 1) - Y(2, 1), a22 = Y(1, 3) - Y(2, 3);
  return a11 * a22 - a12 * a21;
}

// Rayleigh beam (Euler-Bernoulli with rotary inertia, no shear), the limit the finite elements
// converge to when k = 0 (their mass includes rho I theta^2): EI w'''' + rho I omega^2 w'' -
// rho A omega^2 w = 0 in y = (w, w', w'', w'''); free end: w'' = 0 and the shear force
// EI w''' + rho I omega^2 w' = 0 (natural conditions of T = 1/2 int rho A wdot^2 + rho I wdot'^2).
double rayleigh_determinant(double omega, double L, double E, double rho, double A, double I) {
  const double a = rho * I * omega * omega / (E * I), b = rho * A * omega * omega / (E * I);
  Eigen::Matrix4d Asys = Eigen::Matrix4d::Zero();
  Asys(0, 1) = Asys(1, 2) = Asys(2, 3) = 1;
  Asys(3, 0) = b;
  Asys(3, 2) = -a;
  const Eigen::Matrix4d Y = (Asys * L).exp();
  // Unknown root values w''(0) (column 2) and w'''(0) (column 3).
  return Y(2, 2) * (Y(3, 3) + a * Y(1, 3)) - Y(2, 3) * (Y(3, 2) + a * Y(1, 2));
}

// The first `count` roots of D(omega) above 0.05 omega_scale, by scanning and bisection.
template <class Det>
std::vector<double> frequency_roots(int count, double omega_scale, Det D) {
  std::vector<double> roots;
  // Roots are simple and spaced by more than omega_1; a step of omega_1/200 cannot skip a pair.
  const double step = omega_scale / 200;
  double w0 = 0.05 * omega_scale, d0 = D(w0);
  while (static_cast<int>(roots.size()) < count) {
    const double w1 = w0 + step, d1 = D(w1);
    if ((d0 < 0) != (d1 < 0)) {
      double lo = w0, hi = w1, dlo = d0;
      for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
        const double mid = 0.5 * (lo + hi), dm = D(mid);
        if ((dm < 0) == (dlo < 0)) {
          lo = mid;
          dlo = dm;
        } else {
          hi = mid;
        }
      }
      roots.push_back(0.5 * (lo + hi));
    }
    w0 = w1;
    d0 = d1;
  }
  return roots;
}

std::vector<double> timoshenko_exact(int count, double omega_scale, double L, double E, double G, double rho,
                                     double A, double I, double k) {
  return frequency_roots(count, omega_scale,
                         [&](double w) { return timoshenko_determinant(w, L, E, G, rho, A, I, k); });
}

// Critical compressive force of a family: K + F G singular. With K positive definite, the
// largest mu of G x = mu K x gives F_cr = -1/mu (the first F < 0 where K + F G loses definiteness).
double buckling_load(const Body& b, ModeFamily f) {
  const Eigen::MatrixXd K = family_matrices(b, f, 0.0).K;
  const Eigen::MatrixXd G = family_matrices(b, f, 1.0).K - K;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(G, K, Eigen::EigenvaluesOnly);
  return -1.0 / es.eigenvalues().maxCoeff();
}

}  // namespace

TEST_CASE("cantilever beta_n L from Newton matches the tabulated values", "[beam]") {
  // The table gives 7 significant digits: half a unit in the last digit is 5e-7.
  CHECK(std::abs(cantilever_beta_L(1) - 1.875104) < 5e-7);
  CHECK(std::abs(cantilever_beta_L(2) - 4.694091) < 5e-7);
  CHECK(std::abs(cantilever_beta_L(3) - 7.854757) < 5e-7);
  CHECK(std::abs(cantilever_beta_L(4) - 10.995541) < 5e-7);
  for (int n = 1; n <= 12; ++n) {
    const double x = cantilever_beta_L(n);
    CHECK(std::abs(std::cos(x) + 1.0 / std::cosh(x)) < 1e-14);
  }
}

TEST_CASE("analytic Euler-Bernoulli eigenfunctions: boundary values, normalisation, orthogonality", "[beam]") {
  const double L = 2.5;
  for (int n = 1; n <= 8; ++n) {
    const ModeShapeValue root = cantilever_mode_shape(n, L, 0.0), tip = cantilever_mode_shape(n, L, L);
    // Clamped root; |W(L)| = 2 for this normalisation. The stable form keeps errors at ~1e-14.
    CHECK(std::abs(root.value) < 1e-13);
    CHECK(std::abs(root.slope) < 1e-12);
    CHECK(std::abs(std::abs(tip.value) - 2.0) < 1e-12);
    // Free end: W''(L) = 0, by a one-sided difference of the slope (error ~ h W''' ~ 1e-5 b^3).
    const double b = cantilever_beta_L(n) / L, h = 1e-6 * L;
    const double curvature_tip = (tip.slope - cantilever_mode_shape(n, L, L - h).slope) / h;
    CHECK(std::abs(curvature_tip) < 1e-4 * b * b * b * L);
  }
  // integral W_m W_n dx = L delta_mn, Simpson with 4000 intervals: error ~ (b h)^4/180 << 1e-9.
  const int N = 4000;
  for (int m = 1; m <= 4; ++m)
    for (int n = m; n <= 4; ++n) {
      double s = 0;
      for (int i = 0; i <= N; ++i) {
        const double w = (i == 0 || i == N) ? 1.0 : (i % 2 ? 4.0 : 2.0), x = L * i / N;
        s += w * cantilever_mode_shape(m, L, x).value * cantilever_mode_shape(n, L, x).value;
      }
      s *= L / (3.0 * N);
      CHECK(std::abs(s - (m == n ? L : 0.0)) < 1e-9 * L);
    }
}

TEST_CASE("Euler-Bernoulli cantilever: frequencies and convergence order", "[beam]") {
  const Section s = beam_test::kane_section();
  const double L = 10.0;
  const double beta_L[4] = {1.875104, 4.694091, 7.854757, 10.995541};
  const double scale = std::sqrt(s.E * s.I3 / (s.rho * s.A * std::pow(L, 4)));
  // The elements carry the rotary inertia rho I (it lowers omega_n by ~ (beta_n r)^2/2 relative,
  // 1e-5 for mode 1, 3e-4 for mode 4, r^2 = I/A), so their limit is the Rayleigh beam: the
  // convergence order is measured against it, the 0.1% accuracy against Euler-Bernoulli.
  const std::vector<double> rayleigh = frequency_roots(4, beta_L[0] * beta_L[0] * scale, [&](double w) {
    return rayleigh_determinant(w, L, s.E, s.rho, s.A, s.I3);
  });
  auto frequencies = [&](int elements, BeamMassModel mm) {
    const Body b = beam_test::beam_body("eb", L, s, elements, mm);
    return Eigen::VectorXd(family_matrices(b, ModeFamily::Bending12, 0.0).omega.head(4));
  };
  for (BeamMassModel mm : {BeamMassModel::Lumped, BeamMassModel::Consistent}) {
    const bool lumped = mm == BeamMassModel::Lumped;
    const Eigen::VectorXd w10 = frequencies(10, mm), w20 = frequencies(20, mm), w40 = frequencies(40, mm);
    for (int n = 0; n < 4; ++n) {
      const double eb = beta_L[n] * beta_L[n] * scale;
      CHECK(rayleigh[n] < eb);
      // beta_L has 7 digits: the reference itself is uncertain by 2 * 5e-7/beta_L < 6e-7.
      const double err_eb = rel_err(w40(n), eb);
      const double e10 = rel_err(w10(n), rayleigh[n]), e20 = rel_err(w20(n), rayleigh[n]);
      const double e40 = rel_err(w40(n), rayleigh[n]);
      const double order = std::log2(e20 / e40);
      WARN((lumped ? "lumped" : "consistent") << " mode " << n + 1 << ": rel. error vs Euler-Bernoulli at 40 el "
                                              << err_eb << "; vs Rayleigh beam at 10/20/40 el " << e10 << " / "
                                              << e20 << " / " << e40 << ", observed order log2(e20/e40) "
                                              << order << ", log2(e10/e20) " << std::log2(e10 / e20));
      if (lumped) {
        // The paper's centre points: second order (midpoint rule). Its constant is larger, so
        // at 40 elements only modes 1-2 reach 0.1% (modes 3, 4: 0.14%, 0.29%, as order 2 from
        // the 20-element error predicts; the order check covers them).
        CHECK(order == Approx(2.0).margin(0.2));
        if (n < 2) CHECK(err_eb < 1e-3);
      } else {
        // Cubic Hermite with consistent mass: rel. error ~ (beta h)^4/1440, 4e-6 for mode 4 at 40
        // elements and at rounding (1e-13) for mode 1 there, so the order is taken at 10/20.
        CHECK(std::log2(e10 / e20) == Approx(4.0).margin(0.3));
        CHECK(w40(n) >= rayleigh[n] * (1 - 1e-12));  // Rayleigh-Ritz bounds from above
        CHECK(err_eb < 1e-3);
      }
    }
  }
}

TEST_CASE("axial and torsion: clamped-free closed forms and the exact discrete dispersion", "[beam]") {
  Section s = beam_test::kane_section();
  s.I2 = 2e-7;
  s.I3 = 3e-7;
  s.J = 4.5e-7;
  const double L = 3.0;
  const int E = 30;
  const double h = L / E;
  for (BeamMassModel mm : {BeamMassModel::Lumped, BeamMassModel::Consistent}) {
    const Body b = beam_test::beam_body("bar", L, s, E, mm);
    for (ModeFamily f : {ModeFamily::Axial, ModeFamily::Torsion}) {
      const Eigen::VectorXd w = family_matrices(b, f, 0.0).omega;
      const std::vector<double> exact = analytic_frequencies(b, f, 5);
      const double c = f == ModeFamily::Axial ? std::sqrt(s.E / s.rho) : std::sqrt(s.G * s.J / (s.rho * (s.I2 + s.I3)));
      for (int n = 1; n <= 5; ++n) {
        const double k = (2 * n - 1) * kPi / (2 * L);
        CHECK(exact[n - 1] == Approx(k * c).epsilon(1e-15));
        // Linear elements on a uniform clamped-free mesh: the modes are sin(k x) at nodes with the
        // exact k (the free end is the mirror of the interior stencil), and the frequencies follow
        // the stencil's dispersion relation exactly:
        //   consistent  omega = (2c/h) sin(kh/2) / sqrt(1 - (2/3) sin^2(kh/2))
        //   lumped      omega = (2c/h) tan(kh/2)   (one mass point at each element centre)
        const double sn = std::sin(k * h / 2);
        const double discrete = mm == BeamMassModel::Consistent ? (2 * c / h) * sn / std::sqrt(1 - 2.0 / 3.0 * sn * sn)
                                                                : (2 * c / h) * std::tan(k * h / 2);
        CHECK(rel_err(w(n - 1), discrete) < 1e-11);
        // Against the continuum: relative error (kh)^2/24 (consistent), (kh)^2/12 (lumped) + O(h^4).
        const double bound = (mm == BeamMassModel::Consistent ? 1.0 / 24 : 1.0 / 12) * std::pow(k * h, 2);
        CHECK(rel_err(w(n - 1), k * c) < 1.05 * bound);
      }
    }
  }
}

TEST_CASE("thick Timoshenko cantilever: below Euler-Bernoulli, at the exact Timoshenko solution", "[beam]") {
  // Rectangle with L/r = 10 (r = sqrt(I/A)), shear form factor 1.2, steel.
  const double L = 1.0, A = 0.12, I = A * 0.01;
  Section s;
  s.E = 2.1e11;
  s.G = s.E / 2.6;
  s.rho = 7850;
  s.A = A;
  s.I2 = s.I3 = I;
  s.J = 2 * I;
  s.k2 = s.k3 = 1.2;
  const int count = 3;
  const double w_eb1 = std::pow(cantilever_beta_L(1), 2) * std::sqrt(s.E * I / (s.rho * A * std::pow(L, 4)));
  const std::vector<double> exact = timoshenko_exact(count, w_eb1, L, s.E, s.G, s.rho, A, I, s.k2);
  Body b20 = beam_test::beam_body("thick", L, s, 20), b40 = beam_test::beam_body("thick", L, s, 40);
  const Eigen::VectorXd w20 = family_matrices(b20, ModeFamily::Bending12, 0.0).omega;
  const Eigen::VectorXd w40 = family_matrices(b40, ModeFamily::Bending12, 0.0).omega;
  const Eigen::VectorXd w40_13 = family_matrices(b40, ModeFamily::Bending13, 0.0).omega;
  const std::vector<double> eb = analytic_frequencies(b40, ModeFamily::Bending12, count);
  for (int n = 0; n < count; ++n) {
    WARN("Timoshenko L/r=10 mode " << n + 1 << ": EB " << eb[n] << ", exact " << exact[n] << ", FE 20 el "
                                  << w20(n) << ", FE 40 el " << w40(n) << " (rel err "
                                  << rel_err(w40(n), exact[n]) << ")");
    CHECK(exact[n] < eb[n]);
    CHECK(w40(n) < eb[n]);
    // Here the element shear parameter lambda = 12 EI k/(G A h^2) is ~600 at 40 elements: the
    // IIE functions are then close to a linear theta and a quadratic u, and the frequencies
    // converge at order 2 (measured: the 20/40 errors differ by 4). The 40-element error is
    // then about (w20 - w40)/3; allow twice that for the higher-order remainder, plus the root
    // accuracy (1e-12). Order 2 and an error of (beta h)^2 scale gives < 1e-3 for modes 1-3.
    const double richardson = std::abs(w20(n) - w40(n)) / 3;
    CHECK(std::abs(w40(n) - exact[n]) < 2 * richardson + 1e-12 * exact[n]);
    CHECK(std::abs(w40(n) - exact[n]) > 0.5 * richardson);
    CHECK(rel_err(w40(n), exact[n]) < 1e-3);
    CHECK(rel_err(w40_13(n), w40(n)) < 1e-12);  // the n1-n3 plane with equal properties
  }
  // Shear matters here: the first frequency is several percent below Euler-Bernoulli.
  CHECK(exact[0] < 0.98 * eb[0]);
}

TEST_CASE("two-segment beam converges to its fine-mesh reference", "[beam]") {
  Section a = beam_test::kane_section(), c = a;
  c.A = 2.5e-4;
  c.I2 = c.I3 = 0.8e-7;
  c.E = 6.9e10;
  c.rho = 2700;
  auto make = [&](int n1, int n2) {
    Body b = beam_test::beam_body("two", 4.0, a, n1);
    b.segments.push_back(beam_test::segment(6.0, c, n2));
    return b;
  };
  CHECK(analytic_frequencies(make(2, 3), ModeFamily::Bending12, 3).empty());  // not uniform
  const Eigen::VectorXd ref = family_matrices(make(160, 240), ModeFamily::Bending12, 0.0).omega;
  const Eigen::VectorXd w1 = family_matrices(make(4, 6), ModeFamily::Bending12, 0.0).omega;
  const Eigen::VectorXd w2 = family_matrices(make(8, 12), ModeFamily::Bending12, 0.0).omega;
  for (int n = 0; n < 3; ++n) {
    const double e1 = rel_err(w1(n), ref(n)), e2 = rel_err(w2(n), ref(n));
    WARN("two segments mode " << n + 1 << ": error 10 el " << e1 << ", 20 el " << e2 << ", order "
                              << std::log2(e1 / e2));
    // Order 4: halving h divides the error by ~16; the fine reference's own error is < 1e-4 of e2.
    CHECK(std::log2(e1 / e2) == Approx(4.0).margin(0.4));
  }
  const Eigen::VectorXd wa = family_matrices(make(160, 240), ModeFamily::Axial, 0.0).omega;
  const Eigen::VectorXd wa1 = family_matrices(make(4, 6), ModeFamily::Axial, 0.0).omega;
  const Eigen::VectorXd wa2 = family_matrices(make(8, 12), ModeFamily::Axial, 0.0).omega;
  CHECK(std::log2(rel_err(wa1(0), wa(0)) / rel_err(wa2(0), wa(0))) == Approx(2.0).margin(0.2));
}

TEST_CASE("geometric stiffness: tension stiffens, the Euler load buckles", "[beam]") {
  const Section s = beam_test::kane_section();
  const double L = 10.0;
  const Body b = beam_test::beam_body("col", L, s, 40);
  const double F_euler = kPi * kPi * s.E * s.I3 / (4 * L * L);
  const Eigen::VectorXd w0 = family_matrices(b, ModeFamily::Bending12, 0.0).omega;
  const Eigen::VectorXd wt = family_matrices(b, ModeFamily::Bending12, 0.5 * F_euler).omega;
  const Eigen::VectorXd wc = family_matrices(b, ModeFamily::Bending12, -0.5 * F_euler).omega;
  for (int n = 0; n < 4; ++n) {
    CHECK(wt(n) > w0(n));
    CHECK(wc(n) < w0(n));
  }
  // Converged FE buckling loads (order 4) are far inside 0.5% at 40 elements.
  for (ModeFamily f : {ModeFamily::Bending12, ModeFamily::Bending13}) {
    const double Fcr = buckling_load(b, f);
    WARN("buckling " << to_string(f) << ": FE " << Fcr << " N, Euler " << -F_euler << " N");
    CHECK(rel_err(-Fcr, F_euler) < 5e-3);
    // Just past the critical load the lowest frequency is imaginary (reported negative).
    CHECK(family_matrices(b, f, 1.001 * Fcr).omega(0) < 0);
    CHECK(family_matrices(b, f, 0.999 * Fcr).omega(0) > 0);
  }
  // With shear the buckling load drops (Timoshenko column: F = F_E / (1 + F_E k/(G A))).
  Section t = s;
  t.k2 = 2.0;
  t.G = 1e7;  // a soft core so the shear effect is visible
  const Body bt = beam_test::beam_body("colt", L, t, 40);
  const double Fcr_t = -buckling_load(bt, ModeFamily::Bending12);
  CHECK(Fcr_t < F_euler);
}

TEST_CASE("modal data: normalisation, diagonal stiffness, deterministic signs", "[beam]") {
  Section s = beam_test::kane_section();
  s.I3 = 3e-7;
  s.k2 = 2.0;
  s.k3 = 2.0;
  for (BeamMassModel mm : {BeamMassModel::Lumped, BeamMassModel::Consistent}) {
    Body b = beam_test::beam_body("flex", 10.0, s, 30, mm, {3, 2, 5, 4});
    b.modal_damping = 0.01;
    const BeamModalData d = build_modal_data(b);
    const int M = d.n_modes;
    REQUIRE(M == 14);
    CHECK(d.family_offset[0] == 0);
    CHECK(d.family_offset[1] == 3);
    CHECK(d.family_offset[2] == 5);
    CHECK(d.family_offset[3] == 10);
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(M, M);
    CHECK((d.M - I).cwiseAbs().maxCoeff() < 1e-12);
    // The kinetic energy the engine uses: sums over the mass points must give the same identity.
    Eigen::MatrixXd Mp = Eigen::MatrixXd::Zero(M, M);
    for (const MassPoint& p : d.points) Mp += p.mass * p.phi.transpose() * p.phi + p.psi.transpose() * p.inertia * p.psi;
    CHECK((Mp - I).cwiseAbs().maxCoeff() < 1e-12);
    double total_mass = 0;
    for (const MassPoint& p : d.points) total_mass += p.mass;
    CHECK(total_mass == Approx(s.rho * s.A * 10.0).epsilon(1e-14));
    CHECK(d.points.size() == (mm == BeamMassModel::Lumped ? 30u : 120u));

    // Off-diagonal K: the eigensolver's backward error is ~ n eps lambda_max(family); allow 100x.
    for (int fi = 0; fi < 4; ++fi) {
      const Eigen::VectorXd all = family_matrices(b, static_cast<ModeFamily>(fi), 0.0).omega;
      const double tol = 100 * all.size() * 2.2e-16 * all.maxCoeff() * all.maxCoeff();
      for (int j = 0; j < d.family_count[fi]; ++j) {
        const int r = d.family_offset[fi] + j;
        CHECK(d.modes[r].family == static_cast<ModeFamily>(fi));
        CHECK(d.modes[r].index_in_family == j);
        CHECK(d.modes[r].omega == Approx(all(j)).epsilon(1e-12));
        CHECK(std::abs(d.K(r, r) - all(j) * all(j)) < tol);
        CHECK(d.damping(r) == Approx(2 * 0.01 * d.modes[r].omega).epsilon(1e-15));
      }
    }
    Eigen::MatrixXd offdiag = d.K;
    offdiag.diagonal().setZero();
    const double max_all = family_matrices(b, ModeFamily::Bending12, 0.0).omega.maxCoeff();
    CHECK(offdiag.cwiseAbs().maxCoeff() < 100 * 60 * 2.2e-16 * max_all * max_all);

    // Root rows zero; each family only in its own rows; largest component positive.
    CHECK(d.X.topRows(6).cwiseAbs().maxCoeff() == 0.0);
    const int comp_family[6] = {0, 2, 3, 1, 3, 2};
    for (int r = 0; r < M; ++r) {
      const int fi = static_cast<int>(d.modes[r].family);
      for (int i = 0; i < d.X.rows(); ++i)
        if (comp_family[i % 6] != fi) CHECK(d.X(i, r) == 0.0);
      // The sign rule: the lowest index within 1e-9 of the largest magnitude is positive
      // (symmetric axial modes have exact ties, e.g. mode 3 at nodes 6, 18, 30 of 30).
      const double vmax = d.X.col(r).cwiseAbs().maxCoeff();
      Eigen::Index first = 0;
      while (std::abs(d.X(first, r)) < vmax * (1 - 1e-9)) ++first;
      CHECK(d.X(first, r) > 0);
    }
    // Two builds are identical to the bit.
    const BeamModalData d2 = build_modal_data(b);
    CHECK((d2.X - d.X).cwiseAbs().maxCoeff() == 0.0);
  }
}

TEST_CASE("shape_at reproduces the mass points and the nodal values", "[beam]") {
  Section s = beam_test::kane_section();
  s.k2 = 2.0;
  s.k3 = 1.5;
  Body b = beam_test::beam_body("flex", 4.0, s, 5, BeamMassModel::Consistent, {2, 2, 3, 3});
  Section s2 = s;
  s2.A = 2e-4;
  b.segments.push_back(beam_test::segment(2.0, s2, 3));
  const BeamModalData d = build_modal_data(b);
  for (const MassPoint& p : d.points) {
    const ShapeAt sa = d.shape_at(p.r.x());
    CHECK((sa.phi - p.phi).cwiseAbs().maxCoeff() < 1e-14 * (1 + p.phi.cwiseAbs().maxCoeff()));
    CHECK((sa.psi - p.psi).cwiseAbs().maxCoeff() < 1e-14 * (1 + p.psi.cwiseAbs().maxCoeff()));
  }
  for (std::size_t j = 0; j < d.node_x.size(); ++j) {
    const ShapeAt sa = d.shape_at(d.node_x[j]);
    const double scale = 1 + d.X.cwiseAbs().maxCoeff();
    CHECK((sa.phi - d.X.middleRows(6 * j, 3)).cwiseAbs().maxCoeff() < 1e-14 * scale);
    CHECK((sa.psi - d.X.middleRows(6 * j + 3, 3)).cwiseAbs().maxCoeff() < 1e-14 * scale);
  }
  // Continuity across a shared node (the segment boundary at s = 4): limits from both sides.
  const ShapeAt left = d.shape_at(4.0 - 1e-9), right = d.shape_at(4.0 + 1e-9);
  CHECK((left.phi - right.phi).cwiseAbs().maxCoeff() < 1e-6);
  CHECK_THROWS_AS(d.shape_at(6.5), std::out_of_range);
  CHECK_THROWS_AS(d.shape_at(-0.1), std::out_of_range);
}

TEST_CASE("modal geometric stiffness G_r against the element-sum strain energy", "[beam]") {
  Section s = beam_test::kane_section();
  s.I3 = 3e-7;
  s.k2 = 2.0;
  Body b = beam_test::beam_body("flex", 10.0, s, 12, BeamMassModel::Lumped, {3, 1, 4, 3});
  b.segments.push_back(beam_test::segment(2.0, beam_test::kane_section(), 4));
  const BeamModalData d = build_modal_data(b);
  REQUIRE(d.G_axial.size() == 3);
  const int b0 = d.family_offset[2];
  for (const Eigen::MatrixXd& G : d.G_axial) {
    CHECK((G - G.transpose()).cwiseAbs().maxCoeff() == 0.0);
    CHECK(G.topRows(b0).cwiseAbs().maxCoeff() == 0.0);
    CHECK(G.leftCols(b0).cwiseAbs().maxCoeff() == 0.0);
    CHECK(G.bottomRightCorner(d.n_modes - b0, d.n_modes - b0).cwiseAbs().maxCoeff() > 0.0);
  }
  // Direct: nodal e = X eta, F_e = (EA/L)(u1_B - u1_A), U^G = sum_e 1/2 F_e e^T Gbar_e e.
  const std::vector<beam::BeamElement> els = beam::discretise(b);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd eta(d.n_modes);
    for (int i = 0; i < d.n_modes; ++i) eta(i) = uni(rng);
    const Eigen::VectorXd e = d.X * eta;
    double U_direct = 0, U_scale = 0;
    for (const beam::BeamElement& el : els) {
      const Eigen::Matrix<double, 12, 1> ee = e.segment(6 * el.index, 12);
      const double F = el.EA / el.length * (ee(6) - ee(0));
      const double term = 0.5 * F * ee.dot(beam::element_geometric(el) * ee);
      U_direct += term;
      U_scale += std::abs(term);
    }
    double U_modal = 0;
    for (int j = 0; j < 3; ++j) U_modal += 0.5 * eta(d.family_offset[0] + j) * eta.dot(d.G_axial[j] * eta);
    // Same sums in a different order: rounding ~ 1e-15 of the sum of |terms|.
    CHECK(std::abs(U_modal - U_direct) < 1e-12 * U_scale);
  }
  BeamModelOptions no_g;
  no_g.include_geometric = false;
  CHECK(build_modal_data(b, no_g).G_axial.empty());
}

TEST_CASE("Kane beam: first bending frequency 3.80 rad/s", "[beam]") {
  for (BeamMassModel mm : {BeamMassModel::Lumped, BeamMassModel::Consistent}) {
    const Body b = beam_test::beam_body("kane", 10.0, beam_test::kane_section(), 20, mm, {1, 0, 2, 2});
    const BeamModalData d = build_modal_data(b);
    const double w1 = d.modes[d.family_offset[2]].omega;
    const double eb = analytic_frequencies(b, ModeFamily::Bending12, 1)[0];
    CHECK(eb == Approx(3.7977).margin(5e-5));     // the closed form, 5 digits
    CHECK(std::abs(w1 - 3.80) < 0.005);            // the paper's 3 digits
    // Lumped, 20 elements: second-order error ~0.0x% (previous test); consistent: ~1e-7.
    CHECK(rel_err(w1, eb) < 1e-3);
    CHECK(d.modes[d.family_offset[3]].omega == Approx(w1).epsilon(1e-12));  // I2 = I3
    // First axial mode about 200 times the first bending frequency (formulation note 3.4).
    CHECK(d.modes[0].omega / w1 == Approx(200).epsilon(0.05));
  }
}

TEST_CASE("too many modes in a family is a ModelError at the body's modes key", "[beam]") {
  const Body ok = beam_test::beam_body("b", 1.0, beam_test::kane_section(), 3, BeamMassModel::Lumped, {3, 3, 6, 6});
  CHECK_NOTHROW(build_modal_data(ok));
  Body bad = ok;
  bad.modes.bending13 = 7;
  try {
    build_modal_data(bad);
    FAIL("no exception");
  } catch (const ModelError& e) {
    CHECK(e.where().key_path == "bodies[0].modes.bending13");
    CHECK(e.where().file == "test.yaml");
    CHECK(e.where().line == 5);
    CHECK(std::string(e.what()).find("6") != std::string::npos);
  }
  bad = ok;
  bad.modes.axial = 4;
  CHECK_THROWS_AS(build_modal_data(bad), ModelError);
}

TEST_CASE("subspace iteration agrees with the dense eigensolver", "[beam]") {
  // 100 elements: every family has > 64 DOFs, so the default build takes the fast path.
  Section s = beam_test::kane_section();
  s.I3 = 3e-7;
  s.k2 = 2.0;
  for (BeamMassModel mm : {BeamMassModel::Lumped, BeamMassModel::Consistent}) {
    const Body b = beam_test::beam_body("fast", 10.0, s, 100, mm, {4, 4, 8, 8});
    BeamModelOptions dense;
    dense.dense_eigensolver = true;
    const BeamModalData fast = build_modal_data(b), ref = build_modal_data(b, dense);
    const int M = fast.n_modes;
    const std::vector<beam::BeamElement> els = beam::discretise(b);
    for (int r = 0; r < M; ++r) {
      // Frequencies: K's entries are assembled and stored to eps, and v^T K v = lambda cancels
      // from terms of size |v|^T |K| |v|, so any solver's lambda is uncertain by about
      // eps |v|^T |K| |v| / lambda (~1e-9 for mode 1 here); omega by half of that. Allow 10x.
      const ModeFamily f = fast.modes[r].family;
      const beam::FamilyAssembly a = beam::assemble_family(els, f, mm);
      const int nd = beam::family_dofs_per_node(f);
      const auto comps = beam::family_components(f);
      Eigen::VectorXd v(a.K.rows());
      for (int node = 1; node <= 100; ++node)
        for (int c = 0; c < nd; ++c) v((node - 1) * nd + c) = ref.X(6 * node + comps[c], r);
      const double lambda = ref.modes[r].omega * ref.modes[r].omega;
      const double uncertainty = 2.2e-16 * v.cwiseAbs().dot(a.K.cwiseAbs() * v.cwiseAbs()) / lambda;
      CHECK(rel_err(fast.modes[r].omega, ref.modes[r].omega) < 10 * 0.5 * uncertainty);
      // Vectors: the subspace iteration stops at a 1e-10 change (see modal_data.cpp); the
      // error is below that, relative to the column's largest entry.
      const double scale = ref.X.col(r).cwiseAbs().maxCoeff();
      CHECK((fast.X.col(r) - ref.X.col(r)).cwiseAbs().maxCoeff() < 1e-9 * scale);
    }
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(M, M);
    CHECK((fast.M - I).cwiseAbs().maxCoeff() < 1e-12);
    Eigen::MatrixXd Mp = Eigen::MatrixXd::Zero(M, M);
    for (const MassPoint& p : fast.points) Mp += p.mass * p.phi.transpose() * p.phi + p.psi.transpose() * p.inertia * p.psi;
    CHECK((Mp - I).cwiseAbs().maxCoeff() < 1e-12);
    // The first axial mode stretches every element (u1 rises monotonically to the tip): its G_r
    // is positive semi-definite, the geometric stiffening of a tensioned beam.
    const int b0 = fast.family_offset[2];
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(fast.G_axial[0].bottomRightCorner(M - b0, M - b0));
    CHECK(es.eigenvalues().minCoeff() > -1e-12 * es.eigenvalues().maxCoeff());
    CHECK(es.eigenvalues().maxCoeff() > 0);
  }
}

TEST_CASE("analytic-mode option: closed-form modes of a uniform beam", "[beam]") {
  const Section s = beam_test::kane_section();
  const Body b = beam_test::beam_body("kane", 10.0, s, 40, BeamMassModel::Consistent, {2, 2, 4, 4});
  BeamModelOptions opt;
  opt.analytic_modes = true;
  const BeamModalData an = build_modal_data(b, opt), fe = build_modal_data(b);
  const int M = an.n_modes;
  // The closed forms, independent of analytic_frequencies(): the roots beta_n L of
  // cos x cosh x = -1 (Blevins, Formulas for Natural Frequency and Mode Shape, table 8-1), bending
  // omega_n = (beta_n L)^2 sqrt(E I / (rho A L^4)) with I3 in the 1-2 plane and I2 in the 1-3
  // plane; bar axial and torsion omega_n = (2n - 1) pi c / (2L), c = sqrt(E/rho), sqrt(G J / (rho Ip)).
  const double L = 10.0;
  const double beta_L[4] = {1.87510406871196, 4.69409113297418, 7.85475743823761, 10.9955407348755};
  const double c_axial = std::sqrt(s.E / s.rho), c_torsion = std::sqrt(s.G * s.J / (s.rho * (s.I2 + s.I3)));
  auto closed_form = [&](ModeFamily f, int n) {
    switch (f) {
      case ModeFamily::Axial: return (2 * n - 1) * kPi * c_axial / (2 * L);
      case ModeFamily::Torsion: return (2 * n - 1) * kPi * c_torsion / (2 * L);
      case ModeFamily::Bending12: return beta_L[n - 1] * beta_L[n - 1] * std::sqrt(s.E * s.I3 / (s.rho * s.A)) / (L * L);
      default: return beta_L[n - 1] * beta_L[n - 1] * std::sqrt(s.E * s.I2 / (s.rho * s.A)) / (L * L);
    }
  };
  for (int fi = 0; fi < 4; ++fi) {
    const ModeFamily f = static_cast<ModeFamily>(fi);
    for (int j = 0; j < an.family_count[fi]; ++j) {
      const int r = an.family_offset[fi] + j;
      // The tabulated roots carry 15 digits: 2e-14 relative on their square.
      CHECK(an.modes[r].omega == Approx(closed_form(f, j + 1)).epsilon(2e-14));
      CHECK(an.K(r, r) == Approx(an.modes[r].omega * an.modes[r].omega).epsilon(1e-15));
    }
  }
  // The point-sum modal mass is the identity up to what the closed forms leave out.
  // Bending: rotary inertia rho I int W'^2 ~ (beta_n r)^2 <= (11/10)^2 I/A = 6e-4 for mode 4,
  // plus the O(h^4) Hermite interpolation error (1e-6 at 40 elements); 2e-3 bounds both.
  const int b0 = an.family_offset[2];
  CHECK((an.M.bottomRightCorner(M - b0, M - b0) - Eigen::MatrixXd::Identity(M - b0, M - b0)).cwiseAbs().maxCoeff() <
        2e-3);
  // Axial, torsion: linear interpolation of sin(kx) between exact nodal values loses
  // (kh)^2/6 of the consistent-mass integral (2.6e-4 and 2.3e-3 here), to O((kh)^4).
  const double h = 10.0 / 40;
  for (int r = 0; r < b0; ++r) {
    const double k = (2 * an.modes[r].index_in_family + 1) * kPi / (2 * 10.0);
    CHECK(an.M(r, r) - 1 == Approx(-(k * h) * (k * h) / 6).epsilon(0.02));
  }
  // The same shapes as the finite-element modes, up to those effects (and (kh)^2/24 ~ 1e-4
  // normalisation differences of the linear axial/torsion elements): 1e-2 of the largest entry.
  for (int r = 0; r < M; ++r) {
    const double scale = fe.X.col(r).cwiseAbs().maxCoeff();
    CHECK((an.X.col(r) - fe.X.col(r)).cwiseAbs().maxCoeff() < 1e-2 * scale);
  }
  Body two = b;
  Section c = s;
  c.A *= 2;
  two.segments.push_back(beam_test::segment(1.0, c, 4));
  CHECK_THROWS_AS(build_modal_data(two, opt), ModelError);
}
