// Attachment modes (issue 14): static shapes under unit loads at a beam's children (and loads),
// made orthogonal to its eigenmodes, so that a tree of beams spans the static response to the
// loads its children apply. Checked: the basis is modal, it spans the static shapes, a beam
// without them is unchanged, and a beam split into two welded bodies gives the one-beam answer.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <Eigen/LU>
#include <catch2/catch.hpp>

#include "kanegen/beam/modal_data.hpp"
#include "kanegen/engine/multibody.hpp"
#include "kanegen/engine/simulation.hpp"
#include "kanegen/model/errors.hpp"
#include "kanegen/model/loader.hpp"

using namespace kanegen;

namespace {

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

// The space manipulator's flexible-link sections (models/space_manipulator.yaml: B1 2 2/3 m with
// 4 elements, B2 5 1/3 m with 8), clamped to the ground, a force at the tip. One beam of two
// segments, or two beams welded at 2 2/3 m (all joint DOFs locked).
const char* kSegB1 =
    "{length: 2.6666666666666667, E: 6.895e10, G: 2.6519e10, rho: 2766.67, A: 3.84e-4, I2: 1.50e-7, "
    "I3: 1.50e-7, J: 2.2e-7, k2: 2.09, k3: 2.09, elements: 4}";
const char* kSegB2 =
    "{length: 5.3333333333333333, E: 6.895e10, G: 2.6519e10, rho: 2766.67, A: 3.84e-4, I2: 1.50e-7, "
    "I3: 1.50e-7, J: 2.2e-7, k2: 2.09, k3: 2.09, elements: 8}";

// n eigenmodes per family (axial and torsion at most 4: body 1 of the welded pair has 4 elements).
std::string modes_map(int n) {
  const std::string a = std::to_string(std::min(n, 4)), b = std::to_string(n);
  return "{axial: " + a + ", torsion: " + a + ", bending_12: " + b + ", bending_13: " + b + "}";
}

std::string welded_cantilever(bool two_bodies, int n, const std::string& attachment) {
  const std::string common = "    mass_model: lumped\n    attachment_modes: " + attachment +
                             "\n    modes: " + modes_map(n) + "\n";
  std::string s = "name: welded\nbodies:\n";
  if (two_bodies) {
    s += "  - name: inner\n    type: beam\n" + common + "    segments:\n      - " + kSegB1 + "\n";
    s += "  - name: outer\n    type: beam\n" + common + "    segments:\n      - " + kSegB2 + "\n";
    s += "joints:\n  - {name: clamp, parent: ground, child: inner}\n"
         "  - {name: weld, parent: inner, child: outer, at: tip}\n";
  } else {
    s += "  - name: outer\n    type: beam\n" + common + "    segments:\n      - " + kSegB1 + "\n      - " + kSegB2 + "\n";
    s += "joints:\n  - {name: clamp, parent: ground, child: outer}\n";
  }
  s += "loads:\n  - {name: push, type: force, body: outer, at: tip, value: [0.0, 1.0, 0.5]}\n"
       "sensors:\n  - {name: tip, type: position, body: outer, at: tip}\n";
  return s;
}

// Static equilibrium f(q, y = 0) = 0 of a model whose free coordinates are all modal (every
// joint locked), by Newton's method with a central-difference Jacobian. A diagonal (modal K)
// iteration does not converge: the condensed membrane energy couples the bending coordinates
// to the stiff axial ones (the tension k_r (eta_r + c_r) needs eta_r to follow the
// foreshortening c_r). f is a low-degree polynomial in eta and smooth in the weld's rotation,
// so h = 1e-6 gives the Jacobian to ~1e-12, and Newton converges to rounding in a few steps.
// Returns the tip sensor's world position.
Vec3 static_tip(const std::string& text) {
  const Model m = load_model_from_string(text, "welded.yaml");
  const MultibodyModel mb = build_multibody(m);
  REQUIRE(mb.nq == mb.ny);
  Eigen::VectorXd k(mb.ny);
  for (const BodyModel& bm : mb.bodies)
    for (int r = 0; r < bm.n_modes; ++r) {
      REQUIRE(bm.modal_coord + r == mb.speeds[bm.modal_speed + r].index_in_set);
      k[bm.modal_coord + r] = bm.modal->K(r, r);
    }
  GenericEvaluator ev(mb);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(mb.nq), y = Eigen::VectorXd::Zero(mb.ny);
  const EvalOptions opt;
  auto f_at = [&](const Eigen::VectorXd& x) {
    ev.evaluate(0.0, x, y, opt);
    return Eigen::VectorXd(ev.view().f);
  };
  Eigen::MatrixXd J(mb.ny, mb.ny);
  Eigen::VectorXd f = f_at(q);
  const double h = 1e-6;
  for (int it = 0; it < 20 && f.norm() > 1e-11 * k.cwiseProduct(q).norm(); ++it) {
    for (int j = 0; j < mb.ny; ++j) {
      Eigen::VectorXd qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      J.col(j) = (f_at(qp) - f_at(qm)) / (2 * h);
    }
    q -= J.partialPivLu().solve(f);
    f = f_at(q);
  }
  REQUIRE(f.norm() <= 1e-11 * k.cwiseProduct(q).norm());
  return sensor_value(mb, ev.view(), mb.sensors[0], q);
}

Vec3 static_deflection(bool two_bodies, int n, const std::string& attachment) {
  return static_tip(welded_cantilever(two_bodies, n, attachment)) - Vec3(8.0, 0.0, 0.0);
}

Body find_body(const Model& m, const std::string& name) { return m.bodies[m.body_number(name) - 1]; }

// One run through the simulation driver (the only call of simulate() in this file): at every
// output time, the position of sensor `sensor` in the frame of body `frame_body` at its origin
// (the link's root frame: the tip at (s + u1, u2, u3), so that u2, u3 are the deflection
// whichever body the tip belongs to), and the peak of |(u2, u3)|.
std::vector<Vec3> simulate_positions(const Model& m, double t_end, double output_dt, const std::string& sensor,
                                     double* peak_deflection = nullptr, const std::string& frame_body = "flex",
                                     const char* method = "cvode-bdf", double rtol = 1e-8) {
  const MultibodyModel mb = build_multibody(m);
  SimulationOptions opt = scenario_options(m);
  opt.t_end = t_end;
  opt.output_dt = output_dt;
  opt.integrator.method = method;
  opt.integrator.rtol = rtol;
  opt.integrator.atol = 1e-2 * rtol;
  int index = -1;
  for (int i = 0; i < static_cast<int>(mb.sensors.size()); ++i)
    if (mb.sensors[i].name == sensor) index = i;
  REQUIRE(index >= 0);
  const int k = m.body_number(frame_body);
  REQUIRE(k > 0);
  std::vector<Vec3> out;
  double peak = 0.0;
  FunctionObserver positions([&](const OutputSample& o) {
    const Eigen::VectorXd q = o.x.head(mb.nq);
    const EvaluationView& d = o.eval;
    const Vec3 p = d.R_WB[k - 1].transpose() * (sensor_value(mb, d, mb.sensors[index], q) - d.p_WBo[k - 1]);
    out.push_back(p);
    peak = std::max(peak, p.tail<2>().norm());
    return true;
  });
  GenericEvaluator ev(mb);
  const SimulationSummary s = simulate(ev, opt, {&positions});
  INFO(s.diagnosis());
  REQUIRE(s.result.status == IntegrationStatus::Completed);
  if (peak_deflection) *peak_deflection = peak;
  return out;
}

// Largest distance between two runs' transverse tip deflections (u2, u3) and axial ones (u1).
struct TipDistance {
  double transverse = 0.0, axial = 0.0;
};
TipDistance tip_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  REQUIRE(a.size() == b.size());
  TipDistance d;
  for (size_t i = 0; i < a.size(); ++i) {
    d.transverse = std::max(d.transverse, (a[i] - b[i]).tail<2>().norm());
    d.axial = std::max(d.axial, std::abs(a[i].x() - b[i].x()));
  }
  return d;
}

}  // namespace

TEST_CASE("attachment modes: the enlarged basis is modal and spans the static shapes", "[attachment]") {
  const Model m = load_model_from_string(welded_cantilever(true, 2, "children"), "welded.yaml");
  const Body inner = find_body(m, "inner");
  REQUIRE(inner.attachment_points.size() == 1);
  const BeamModalData d = build_modal_data(inner);
  // 2 eigenmodes per family plus 1 (axial, torsion) or 2 (force and moment per bending plane).
  CHECK(d.n_modes == 4 * 2 + 1 + 1 + 2 + 2);
  const int per_family[4] = {1, 1, 2, 2};
  for (int f = 0; f < 4; ++f) {
    CHECK(d.family_attachment[f] == per_family[f]);
    CHECK(d.family_count[f] == 2 + per_family[f]);
  }
  // Mass-normalised and stiffness-orthogonal to rounding. The products X^T K X sum terms up to
  // the largest stiffness of the finite-element family (~1e4 times the kept omega^2 here), so
  // their rounding is ~1e-16 of that: 1e-11 of sqrt(K_ii K_jj) bounds it with margin.
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(d.n_modes, d.n_modes);
  CHECK((d.M - I).cwiseAbs().maxCoeff() < 1e-12);
  for (int i = 0; i < d.n_modes; ++i)
    for (int j = 0; j < d.n_modes; ++j)
      if (i != j) CHECK(std::abs(d.K(i, j)) <= 1e-11 * std::sqrt(d.K(i, i) * d.K(j, j)));
  // Per family: eigenmodes first (their frequencies unchanged), then the attachment modes,
  // ascending and above every kept eigenfrequency.
  Body plain = inner;
  plain.attachment_modes = AttachmentModes::None;
  const BeamModalData e = build_modal_data(plain);
  for (int f = 0; f < 4; ++f) {
    const int off = d.family_offset[f], eoff = e.family_offset[f];
    for (int j = 0; j < d.family_count[f]; ++j) {
      const ModeInfo& mi = d.modes[off + j];
      CHECK(mi.attachment == (j >= 2));
      if (j < 2) CHECK(mi.omega == Approx(e.modes[eoff + j].omega).epsilon(1e-10));
      if (j > 0) CHECK(mi.omega > d.modes[off + j - 1].omega);
    }
  }
  // The static shapes under the unit loads at the weld lie in the span: their M-orthogonal
  // residual after projection on the basis is rounding.
  for (ModeFamily f : {ModeFamily::Axial, ModeFamily::Torsion, ModeFamily::Bending12, ModeFamily::Bending13}) {
    const Eigen::MatrixXd A = attachment_shapes(inner, f, inner.attachment_points);
    const FamilyMatrices fm = family_matrices(inner, f);
    // Basis in family DOFs from the nodal X (node-major, family components).
    const int fi = static_cast<int>(f), nd = (fi < 2) ? 1 : 2;
    const int comps[4][2] = {{0, -1}, {3, -1}, {1, 5}, {2, 4}};
    Eigen::MatrixXd V(A.rows(), d.family_count[fi]);
    for (int j = 0; j < d.family_count[fi]; ++j)
      for (int node = 1; node * nd <= A.rows(); ++node)
        for (int c = 0; c < nd; ++c) V((node - 1) * nd + c, j) = d.X(6 * node + comps[fi][c], d.family_offset[fi] + j);
    for (Eigen::Index c = 0; c < A.cols(); ++c) {
      const Eigen::VectorXd a = A.col(c);
      const Eigen::VectorXd r = a - V * (V.transpose() * (fm.M * a));
      INFO(to_string(f) << " shape " << c);
      CHECK(std::sqrt(r.dot(fm.M * r)) <= 1e-10 * std::sqrt(a.dot(fm.M * a)));
    }
  }
}

TEST_CASE("attachment modes: a beam without children or requests keeps its numbers exactly", "[attachment]") {
  // The outer beam has no child: with the default (children) nothing is added, bit for bit.
  const Model m = load_model_from_string(welded_cantilever(true, 3, "children"), "welded.yaml");
  const Body outer = find_body(m, "outer");
  CHECK(outer.attachment_points.empty());
  Body none = outer;
  none.attachment_modes = AttachmentModes::None;
  const BeamModalData a = build_modal_data(outer), b = build_modal_data(none);
  CHECK(a.X == b.X);
  CHECK(a.K == b.K);
  CHECK(a.M == b.M);
  // A child at the clamped root: its shapes are zero and dropped.
  Body root = outer;
  root.attachment_points = {0.0};
  const BeamModalData c = build_modal_data(root);
  CHECK(c.n_modes == a.n_modes);
  CHECK(c.X == a.X);
  // No kept eigenmode in a family: no attachment modes there either (the family stays rigid).
  Body partial = m.bodies[m.body_number("inner") - 1];
  partial.modes.axial = 0;
  partial.modes.torsion = 0;
  const BeamModalData p = build_modal_data(partial);
  CHECK(p.family_count[0] == 0);
  CHECK(p.family_count[1] == 0);
  CHECK(p.family_attachment[2] == 2);
}

TEST_CASE("attachment_modes key: values, default, located errors", "[attachment][loader]") {
  const Model m = load_model_from_string(welded_cantilever(true, 1, "children_and_loads"), "w.yaml");
  CHECK(find_body(m, "inner").attachment_modes == AttachmentModes::ChildrenAndLoads);
  // The inner beam's child at its tip; the outer beam's load at its tip.
  CHECK(find_body(m, "inner").attachment_points == std::vector<double>{2.6666666666666667});
  CHECK(find_body(m, "outer").attachment_points == std::vector<double>{5.3333333333333333});
  const std::string text = welded_cantilever(true, 1, "children");
  std::string no_key = replace_all(text, "    attachment_modes: children\n", "");
  const Model d = load_model_from_string(no_key, "w.yaml");
  CHECK(find_body(d, "inner").attachment_modes == AttachmentModes::Children);
  const Model none = load_model_from_string(replace_all(text, "children", "none"), "w.yaml");
  CHECK(find_body(none, "inner").attachment_points.empty());
  try {
    load_model_from_string(replace_all(text, "attachment_modes: children", "attachment_modes: chidren"), "w.yaml");
    FAIL("no ModelError");
  } catch (const ModelError& e) {
    const std::string w = e.what();
    INFO(w);
    CHECK(w.find("w.yaml:6:") != std::string::npos);
    CHECK(w.find("bodies[0].attachment_modes") != std::string::npos);
    CHECK(w.find("did you mean 'children'?") != std::string::npos);
    CHECK(w.find("'none', 'children' or 'children_and_loads'") != std::string::npos);
  }
  const std::string rigid = "bodies:\n  - {name: b, type: rigid, mass: 1, inertia: [1, 1, 1], attachment_modes: none}\n"
                            "joints:\n  - {name: j, parent: ground, child: b}\n";
  CHECK_THROWS_WITH(load_model_from_string(rigid, "r.yaml"), Catch::Contains("a beam body"));
}

TEST_CASE("welded cantilever: two beams with attachment modes give the one-beam static deflection", "[attachment]") {
  // Reference: the one-beam model with its complete static response to the tip force (its own
  // attachment mode at the load point), i.e. the finite-element static solution of both models.
  for (int n : {1, 3}) {
    const Vec3 exact = static_deflection(false, n, "children_and_loads");
    const Vec3 without = static_deflection(true, n, "none");
    const Vec3 with = static_deflection(true, n, "children_and_loads");
    const Vec3 one = static_deflection(false, n, "none");
    const double err_without = (without - exact).norm() / exact.norm();
    const double err_with = (with - exact).norm() / exact.norm();
    INFO(n << " eigenmodes per family: one beam " << one.transpose() << ", exact " << exact.transpose()
           << ", two beams without " << without.transpose() << " (" << err_without << "), with "
           << with.transpose() << " (" << err_with << ")");
    // Without attachment modes the welded pair is far off (the issue's -18.8% / -7.4%).
    CHECK(err_without > (n == 1 ? 0.1 : 0.03));
    // With them both models hold the exact static response: they differ by the geometric
    // nonlinearity of the weld's rotation (~theta^2 ~ 1e-6) and rounding; the issue asks 0.1%
    // with 1 eigenmode and 0.01% with 3.
    CHECK(err_with < (n == 1 ? 1e-3 : 1e-4));
  }
}

TEST_CASE("welded cantilever: convergence table (docs/validation.md)", "[attachment][table]") {
  std::printf("| modes per family | one beam | one beam + load att. (exact) | two beams | two beams + child att. | "
              "two beams + child and load att. |\n|---:|---:|---:|---:|---:|---:|\n");
  for (int n : {1, 2, 3, 4, 6, 8}) {
    const double exact = static_deflection(false, n, "children_and_loads").norm();
    auto cell = [&](bool two, const char* att) {
      const double v = static_deflection(two, n, att).norm();
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.6f m (%+.3f%%)", v, 100.0 * (v / exact - 1.0));
      return std::string(buf);
    };
    std::printf("| %d | %s | %.6f m | %s | %s | %s |\n", n, cell(false, "none").c_str(), exact,
                cell(true, "none").c_str(), cell(true, "children").c_str(), cell(true, "children_and_loads").c_str());
  }
}

namespace {

// models/space_manipulator.yaml with a world-position sensor at the link's tip, its flexible link
// as one body or as two welded at 2 2/3 m (the second a child of the first, all DOFs locked).
// Axial modes: the spin-up's stiffening is carried by them, and with the model's 2 the one-body
// reference is itself 0.44% of the peak away from the one-body model with 4 (measured), as much
// as the tolerance; so the spin-up compares with 4 (body 1 of the pair has 4 elements: complete).
int axial_modes(const std::string& scenario) { return scenario == "spin_up" ? 4 : 2; }
Model manipulator(bool two_bodies, const std::string& attachment, const std::string& scenario, int n_bending, int n_axial) {
  std::ifstream in(std::string(KANEGEN_SOURCE_DIR) + "/models/space_manipulator.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string tip_body = two_bodies ? "flex_b" : "flex";
  const std::string nb = std::to_string(n_bending);
  const std::string modes = "    modes: {axial: " + std::to_string(n_axial) + ", torsion: 1, bending_12: " + nb +
                            ", bending_13: " + nb + "}\n";
  text = replace_all(text, "    modes: {axial: 2, torsion: 1, bending_12: 3, bending_13: 3}\n", modes);
  text = replace_all(text, "sensors:\n", "sensors:\n  - {name: tip_pos, type: position, body: " + tip_body + ", at: tip}\n");
  if (two_bodies) {
    const size_t a = text.find("  - name: flex\n"), b = text.find("\njoints:");
    REQUIRE(a != std::string::npos);
    REQUIRE(b != std::string::npos);
    const std::string bodies = "  - name: flex\n    type: beam\n    mass_model: lumped\n    attachment_modes: " + attachment +
                               "\n" + modes + "    segments:\n      - " + kSegB1 +
                               "\n  - name: flex_b\n    type: beam\n    mass_model: lumped\n" + modes +
                               "    segments:\n      - " + kSegB2 + "\n";
    text.replace(a, b - a, bodies);
    text = replace_all(text, "\nprofiles:", "  - {name: weld, parent: flex, child: flex_b, at: tip}\n\nprofiles:");
  }
  return with_scenario(load_model_from_string(text, "manipulator.yaml"), scenario);
}

}  // namespace

TEST_CASE("manipulator link as two welded bodies follows the one-body tip motion", "[attachment][slow]") {
  // 15 s covers the manoeuvres and their peaks (deployment u2 at 10.7 s, u3 at 9.0 s; spin-up at
  // 5.9 s). Tip motion here is the tip's deflection (u2, u3) in the link's root frame; the axial u1
  // (the foreshortening, which the one-body model carries by its 2 axial modes only) is printed, not
  // checked. The undamped axial modes (4 in the spin-up) are stiff and excited: arkode-esdirk5
  // (L-stable) at rtol 1e-6 gives the four distances of CVODE BDF at rtol 1e-8 (the scenes' setting)
  // to 3 digits, far below the 0.5% of the peak (6e-4 m and 2e-3 m) that the issue asks for, in 20 s
  // instead of 385 s (BDF above order 2 is unstable near the imaginary axis, docs/numerics.md).
  const char* method = "arkode-esdirk5";
  const double rtol = 1e-6;
  for (const char* scenario : {"deployment", "spin_up"}) {
    double peak = 0.0;
    const Model one_body = manipulator(false, "none", scenario, 3, axial_modes(scenario));
    const std::vector<Vec3> one = simulate_positions(one_body, 15.0, 0.05, "tip_pos", &peak, "flex", method, rtol);
    for (const char* att : {"none", "children"}) {
      const Model two_bodies = manipulator(true, att, scenario, 3, axial_modes(scenario));
      const TipDistance d = tip_distance(simulate_positions(two_bodies, 15.0, 0.05, "tip_pos", nullptr, "flex", method, rtol), one);
      std::printf("manipulator %s, two bodies, attachment %s: max |tip deflection difference| %.3e m = %.3f%% of the "
                  "peak %.4f m (axial %.3e m)\n",
                  scenario, att, d.transverse, 100.0 * d.transverse / peak, peak, d.axial);
      INFO(scenario << ", attachment " << att << ": " << d.transverse << " m, peak " << peak << " m");
      if (std::string(att) == "children") CHECK(d.transverse <= 0.005 * peak);
      else CHECK(d.transverse > 0.005 * peak);  // the 4-8%: the test shows what the modes fix
    }
  }
}

TEST_CASE("manipulator link: convergence table (docs/validation.md)", "[attachment][table][slow]") {
  // 24 runs, about 10 minutes: a table for the docs, not a check, so only on request.
  if (!std::getenv("KANEGEN_TABLES")) {
    WARN("set KANEGEN_TABLES=1 to print the table");
    return;
  }
  // Largest distance of the tip deflection (u2, u3, link root frame) of each model from the
  // one-body model with the same modes and (in brackets) from the one-body model with 6, in % of
  // the peak deflection of the one-body model.
  for (const char* scenario : {"deployment", "spin_up"}) {
    const std::vector<Vec3> finest = simulate_positions(manipulator(false, "none", scenario, 6, axial_modes(scenario)), 15.0, 0.05, "tip_pos");
    std::printf("\n%s, first 15 s\n| bending modes per family | one body: peak | one body | two bodies | "
                "two bodies + attachment |\n|---:|---:|---:|---:|---:|\n", scenario);
    for (int n : {1, 2, 3}) {
      double peak = 0.0;
      const std::vector<Vec3> one = simulate_positions(manipulator(false, "none", scenario, n, axial_modes(scenario)), 15.0, 0.05, "tip_pos", &peak);
      auto pc = [&](const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
        return 100.0 * tip_distance(a, b).transverse / peak;
      };
      const std::vector<Vec3> none = simulate_positions(manipulator(true, "none", scenario, n, axial_modes(scenario)), 15.0, 0.05, "tip_pos");
      const std::vector<Vec3> att = simulate_positions(manipulator(true, "children", scenario, n, axial_modes(scenario)), 15.0, 0.05, "tip_pos");
      std::printf("| %d | %.4f m | - (%.3f%%) | %.3f%% (%.3f%%) | %.3f%% (%.3f%%) |\n", n, peak, pc(one, finest),
                  pc(none, one), pc(none, finest), pc(att, one), pc(att, finest));
      std::fflush(stdout);
    }
  }
}
