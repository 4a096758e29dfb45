// Quasi-static axial coordinates (engine/quasi_static_axial.hpp, issue 16 item 2): the Kane beam's
// geometric stiffening with the axial modes out of the ODE, its modelling error against the full
// model, the engines' agreement under the option, the state at rest, and the model-file option.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "kanegen/engine/quasi_static_axial.hpp"
#include "kanegen/engine/simulation.hpp"
#include "kanegen/model/errors.hpp"
#include "kanegen/model/loader.hpp"
#include "run_helpers.hpp"
#include "same_order_sums.hpp"

using namespace kanegen;

namespace {

const std::string kKaneBeam = std::string(KANEGEN_SOURCE_DIR) + "/models/kane_beam.yaml";

struct TipRun {
  SimulationSummary summary;
  std::vector<double> t, u1, u2, u3;
  double peak_u2() const {
    double p = 0;
    for (double v : u2) p = std::max(p, std::abs(v));
    return p;
  }
};

TipRun run_kane(AxialDynamics axial, Engine engine, double t_end, double rtol) {
  const Model m = with_scenario(load_model(kKaneBeam), "spin_up_6");
  const MultibodyModel mb = build_multibody(m);
  SimulationOptions opt = scenario_options(m, "spin_up_6");
  opt.t_end = t_end;
  opt.integrator.method = "dopri5";
  opt.integrator.rtol = rtol;
  opt.integrator.atol = rtol * 1e-2;
  opt.eval.axial_dynamics = axial;
  RunRecorder rec;
  TipRun r;
  r.summary = kanegen::test::run_simulation(mb, opt, {&rec}, engine);
  r.t = rec.column("t");
  r.u1 = rec.column("tip.u1");
  r.u2 = rec.column("tip.u2");
  r.u3 = rec.column("tip.u3");
  return r;
}

// The bundled models' cases, and the all-axial variants' where their generated code is linked (not in the
// sanitizer build: KANEGEN_STIFF_GENERATED).
template <class Case>
std::vector<Case> with_stiff_variants(std::vector<Case> cases, const std::vector<Case>& stiff) {
  if (KANEGEN_STIFF_GENERATED) cases.insert(cases.end(), stiff.begin(), stiff.end());
  return cases;
}

// max over the output times up to t_max of |u_a - u_b| (the study's error measure).
double max_tip_difference(const TipRun& a, const TipRun& b, double t_max) {
  REQUIRE(a.t.size() == b.t.size());
  double d = 0;
  for (size_t i = 0; i < a.t.size() && a.t[i] <= t_max + 1e-9; ++i)
    d = std::max(d, std::sqrt(std::pow(a.u1[i] - b.u1[i], 2) + std::pow(a.u2[i] - b.u2[i], 2) +
                              std::pow(a.u3[i] - b.u3[i], 2)));
  return d;
}

}  // namespace

TEST_CASE("quasi-static axial: Kane beam spin-up peak and modelling error against the full model",
          "[slow][quasi_static]") {
  // rtol 1e-9: integration errors ~1e-11 m (docs/numerics.md), far below the differences measured here.
  const TipRun full = run_kane(AxialDynamics::Dynamic, Engine::Generated, 30.0, 1e-9);
  const TipRun qs = run_kane(AxialDynamics::QuasiStatic, Engine::Generated, 30.0, 1e-9);
  REQUIRE(full.summary.completed());
  REQUIRE(qs.summary.completed());
  const double peak_rel = std::abs(qs.peak_u2() - full.peak_u2()) / full.peak_u2();
  const double diff_10 = max_tip_difference(qs, full, 10.0), diff_30 = max_tip_difference(qs, full, 30.0);
  std::printf("quasi-static axial, Kane beam spin_up_6: peak |u2| %.6f m (full model %.6f m, %.2e relative); max tip "
              "difference %.3e m over 10 s, %.3e m over 30 s; energy balance %.3e J of %.3e J\n",
              qs.peak_u2(), full.peak_u2(), peak_rel, diff_10, diff_30, qs.summary.energy_error, qs.summary.energy_scale);
  // (a) Issue 16: geometric stiffening with the option reproduces the Kane beam's peak within 0.5%.
  CHECK(peak_rel < 5e-3);
  // (b) The option's modelling error must stay below what the model already gets wrong: the element
  // discretisation error of the file's 10 elements, 2.1e-3 m, measured over the first 10 s of this
  // scenario against 40 elements (docs/numerics.md, "Discretisation").
  CHECK(diff_10 < 2.1e-3);
  CHECK(diff_30 < 2.1e-3);
  // Energy: the reduced model leaves the axial accelerations out of the hub torque, so the work of the
  // prescribed spin-up (7.2e3 J) is off by a small fraction of itself; the balance must still be far
  // below the stiffening's own energy scale. Measured 6.5e-5 of the scale (1.26e-4 when the correction
  // was evaluated again, 1.87e-4 with the rhs linearised and the output rows evaluated again: the
  // energies now belong to the model integrated): bound it at 1e-3.
  CHECK(qs.summary.relative_energy_error() < 1e-3);
}

TEST_CASE("quasi-static axial: generic and generated engines agree under the option", "[quasi_static]") {
  // Both engines evaluate the same equations to rounding (~1e-13 relative, tests/test_generated.cpp),
  // so under the same adaptive controller their difference is rounding amplified by the step
  // sequence: it must be far below the integration error of either run, which is measured here as the
  // change from rtol 1e-8 to rtol 1e-10 (the latter ~100 times more accurate).
  const double t_end = 8.0;  // through the peak deflection at 6.8 s
  const TipRun generic = run_kane(AxialDynamics::QuasiStatic, Engine::Generic, t_end, 1e-8);
  const TipRun generated = run_kane(AxialDynamics::QuasiStatic, Engine::Generated, t_end, 1e-8);
  const TipRun fine = run_kane(AxialDynamics::QuasiStatic, Engine::Generated, t_end, 1e-10);
  REQUIRE(generic.summary.completed());
  REQUIRE(generated.summary.completed());
  REQUIRE(fine.summary.completed());
  const double engines = max_tip_difference(generic, generated, t_end);
  const double integration = max_tip_difference(generated, fine, t_end);
  std::printf("quasi-static axial: generic vs generated %.3e m, integration error at rtol 1e-8 %.3e m\n", engines,
              integration);
  CHECK(integration > 0);
  CHECK(engines < 0.1 * integration);
  CHECK(generic.summary.energy_error == Approx(generated.summary.energy_error).epsilon(1e-6));
}

TEST_CASE("quasi-static axial: the linearised correction against the evaluated one along the spin-up",
          "[quasi_static]") {
  // The right-hand side moves f by the membrane force's slope in eta_a instead of evaluating again at
  // the corrected eta_a (QuasiStaticAxial::Refresh). Along the Kane beam spin-up the correction is
  // most of y' (without it there is no stiffening: |y'_evaluated - y'_guess| reaches 300 |y'|), so
  // the check is relative to it: what the linearisation leaves out (b and the velocity terms through
  // the stretch) measured 1.6e-5 to 2.2e-5 of it at every state below; bound 1e-4. A slope with a
  // wrong sign or factor leaves a difference of the order of the correction itself.
  const Model m = with_scenario(load_model(kKaneBeam), "spin_up_6");
  const MultibodyModel mb = build_multibody(m);
  SimulationOptions opt = scenario_options(m, "spin_up_6");
  opt.t_end = 10.2;
  opt.output_dt = 1.7;
  opt.eval.axial_dynamics = AxialDynamics::QuasiStatic;
  RunRecorder rec;
  REQUIRE(kanegen::test::run_simulation(mb, opt, {&rec}, Engine::Generated).completed());
  const std::vector<int> bodies = quasi_static_axial_bodies(mb, opt.eval);
  QuasiStaticAxial qs(mb, bodies, opt.eval), guess_only(mb, bodies, opt.eval, 0);
  const std::unique_ptr<Evaluator> ev = make_evaluator(mb, Engine::Generated);
  // The simulation driver's system, whose view reports the linearised model: the evaluation at the membrane
  // guess without the membrane energy (N = 0 there), the guess's k eta_a^2 / 2 taken out and the stretch's
  // k delta^2 / 2 added.
  const std::unique_ptr<Evaluator> ev_system = make_evaluator(mb, Engine::Generated);
  MultibodySystem system(*ev_system, opt.eval);
  REQUIRE(system.reduce_quasi_static_axial());
  Eigen::VectorXd xr_dot(system.state_size());
  const int n = mb.nq + mb.ny + 1;
  REQUIRE(static_cast<long>(rec.columns().size()) > n);
  Eigen::VectorXd x(n), xr(qs.reduced_size()), y_lin(mb.ny), y_eval(mb.ny), y_guess(mb.ny);
  std::string failure;
  int checked = 0;
  for (long row = 1; row < rec.rows(); ++row) {
    const double* r = rec.data().data() + row * rec.columns().size();
    const double t = r[0];
    for (int i = 0; i < n - 1; ++i) x[i] = r[1 + i];
    x[n - 1] = 0.0;
    qs.reduce(x, xr);
    Eigen::VectorXd x_lin(n), x_eval(n), x_guess(n);
    qs.expand(xr, x_lin);
    qs.expand(xr, x_eval);
    qs.expand(xr, x_guess);
    REQUIRE(qs.solve(*ev, t, x_lin, y_lin, failure, QuasiStaticAxial::Refresh::Linearised));
    REQUIRE(qs.solve(*ev, t, x_eval, y_eval, failure, QuasiStaticAxial::Refresh::Evaluated));
    const double strain_evaluated = ev->view().energies->strain;
    REQUIRE(guess_only.solve(*ev, t, x_guess, y_guess, failure));
    REQUIRE(system.rhs(t, xr, xr_dot));
    CHECK(system.full_state(xr) == x_lin);
    // Strain energy: the evaluation at the corrected state sums the same energy another way (N^2 / 2k
    // against the guess's terms plus k delta^2 / 2); measured 2.6e-14 relative over a whole run, bound 1e-12.
    CHECK(system.view().energies->strain == Approx(strain_evaluated).epsilon(1e-12));
    CHECK(system.view().energies->strain > ev->view().energies->strain);  // the guess's: no stretch
    const double correction = (y_eval - y_guess).norm(), linearisation = (y_lin - y_eval).norm();
    std::printf("t = %.1f s: |y'| %.3e, correction %.3e, linearised - evaluated %.3e (%.2e of the correction)\n", t,
                y_eval.norm(), correction, linearisation, linearisation / correction);
    CHECK(x_lin == x_eval);  // the same eta_a: only how it reaches y' differs
    CHECK(correction > 0);
    CHECK(linearisation <= 1e-4 * correction);
    ++checked;
  }
  CHECK(checked == 6);
}

TEST_CASE("quasi-static axial: both engines solve b y' = f with the axial speeds held", "[quasi_static]") {
  // Evaluator::solve_holding(): y'_a = 0 exactly, the other rows of b y' = f to rounding, b and f of
  // the view untouched, the same y' from both engines, and solve_again() on the held system (what the
  // linearised correction solves with). Residual bound 100 n eps (|b||y'| + |f|), the backward error
  // of a Cholesky solve with room; the engines' agreement 1e-12 relative, as the other engine checks.
  // The generated engine solves with every axial speed held on its own kernel (GeneratedModel::
  // HeldLdltKernel, b's pattern with those rows and columns cleared), and with some of them held on b's.
  struct Case {
    const char* file;
    const char* scenario;
    size_t axial;
  };
  for (const Case& c : with_stiff_variants<Case>({{"models/kane_beam.yaml", "spin_up_6", 2},
                                                  {"models/space_manipulator.yaml", "spin_up_deploy", 2}},
                                                 {{"models/stiff/kane_beam_axial.yaml", "spin_up_6", 10},
                                                  {"models/stiff/space_manipulator_axial.yaml", "spin_up_deploy", 12}})) {
    const Model m = with_scenario(load_model(std::string(KANEGEN_SOURCE_DIR) + "/" + c.file), c.scenario);
    const MultibodyModel mb = build_multibody(m);
    EvalOptions opt = scenario_options(m, c.scenario).eval;
    opt.axial_dynamics = AxialDynamics::QuasiStatic;
    std::vector<int> all_axial;
    for (int k : quasi_static_axial_bodies(mb, opt)) {
      const BodyModel& bm = mb.bodies[k - 1];
      const int a0 = bm.modal->family_offset[static_cast<int>(ModeFamily::Axial)];
      for (int j = 0; j < bm.modal->family_count[static_cast<int>(ModeFamily::Axial)]; ++j)
        all_axial.push_back(mb.speeds[bm.modal_speed + a0 + j].index_in_set);
    }
    REQUIRE(all_axial.size() == c.axial);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(mb.nq), y = Eigen::VectorXd::Zero(mb.ny);
    for (int i = 0; i < mb.nq; ++i) q[i] = 1e-3 * std::sin(1.0 + i);
    for (int i = 0; i < mb.ny; ++i) y[i] = 0.1 * std::cos(2.0 + i);
    for (const std::vector<int>& held : {all_axial, std::vector<int>(all_axial.begin() + 1, all_axial.end())}) {
      INFO(c.file << ", " << held.size() << " of " << all_axial.size() << " axial speeds held");
      std::vector<Eigen::VectorXd> ydots, agains;
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(mb.ny);
      for (int i = 0; i < mb.ny; ++i)
        if (std::find(held.begin(), held.end(), i) == held.end()) rhs[i] = 1.0 + i;
      for (Engine engine : {Engine::Generic, Engine::Generated}) {
        const std::unique_ptr<Evaluator> ev = make_evaluator(mb, engine);
        ev->evaluate(0.7, q, y, opt);
        const Eigen::MatrixXd b = ev->view().b;
        const Eigen::VectorXd f = ev->view().f;
        Eigen::VectorXd ydot(mb.ny);
        std::string failure;
        REQUIRE(ev->solve_holding(held, ydot, failure));
        CHECK(ev->view().b == b);
        CHECK(ev->view().f == f);
        Eigen::VectorXd residual = b * ydot - f;
        for (int i : held) {
          CHECK(ydot[i] == 0.0);
          residual[i] = 0.0;  // the held rows carry the reaction
        }
        const double eps = std::numeric_limits<double>::epsilon();
        const double bound = 100.0 * mb.ny * eps * (b.norm() * ydot.norm() + f.norm());
        INFO(to_string(engine) << ": residual " << residual.norm() << ", bound " << bound);
        CHECK(residual.norm() <= bound);
        CHECK(ydot.norm() > 0);
        // solve_again() on the held system: a right-hand side on the other rows gives b_oo^-1 of it.
        Eigen::VectorXd x(mb.ny);
        ev->solve_again(rhs, x);
        Eigen::VectorXd r2 = b * x - rhs;
        for (int i : held) {
          CHECK(x[i] == 0.0);
          r2[i] = 0.0;
        }
        CHECK(r2.norm() <= 100.0 * mb.ny * eps * (b.norm() * x.norm() + rhs.norm()));
        CHECK(std::isfinite(ev->condition_estimate()));
        CHECK(ev->condition_estimate() >= 1.0);
        ydots.push_back(ydot);
        agains.push_back(x);
      }
      CHECK((ydots[0] - ydots[1]).norm() <= 1e-12 * ydots[0].norm());
      CHECK((agains[0] - agains[1]).norm() <= 1e-12 * agains[0].norm());
    }
  }
}

TEST_CASE("quasi-static axial: at rest the axial coordinates are zero, and no axial frequency is left",
          "[quasi_static]") {
  // A cantilever clamped to the ground, no gravity, no load: nothing loads the axial modes, so their
  // equilibrium is exactly zero (every term of the axial rows vanishes at the undeformed state).
  const std::string text = R"(
name: at_rest
bodies:
  - name: beam
    type: beam
    axial_dynamics: quasi_static
    segments: [{length: 10, E: 6.9e10, G: 2.6e10, rho: 2767, A: 4.0e-4, I2: 2.0e-7, I3: 2.0e-7, elements: 8}]
    modes: {axial: 2, bending_12: 2, bending_13: 2}
joints:
  - {name: root, parent: ground, child: beam}
sensors:
  - {name: tip, type: deflection, body: beam}
)";
  const Model m = load_model_from_string(text, "at_rest.yaml");
  REQUIRE(m.bodies[0].axial_dynamics == AxialDynamics::QuasiStatic);
  const MultibodyModel mb = build_multibody(m);
  const std::unique_ptr<Evaluator> ev = make_evaluator(mb, Engine::Generic);
  MultibodySystem sys(*ev, scenario_options(m).eval);
  REQUIRE(sys.reduce_quasi_static_axial());
  CHECK(sys.state_size() == mb.nq + mb.ny + 1 - 2 * 2);
  Eigen::VectorXd xd(sys.state_size());
  const Eigen::VectorXd x0 = sys.initial_state();
  REQUIRE(sys.rhs(0.0, x0, xd));
  const Eigen::VectorXd full = sys.full_state(x0);
  CHECK(full.norm() == 0.0);
  CHECK(xd.norm() == 0.0);
  SimulationOptions opt = scenario_options(m);
  opt.t_end = 1.0;
  RunRecorder rec;
  const SimulationSummary s = kanegen::test::run_simulation(mb, opt, {&rec});
  REQUIRE(s.completed());
  for (const char* c : {"beam.axial_1", "beam.axial_2", "tip.u1", "strain_energy"})
    for (double v : rec.column(c)) CHECK(v == 0.0);
  // The reduced ODE keeps only the bending modes: the highest kept frequency is a bending one.
  SimulationOptions qs = scenario_options(m);
  qs.eval.axial_dynamics = AxialDynamics::QuasiStatic;
  CHECK(quasi_static_axial_bodies(mb, qs.eval) == std::vector<int>{1});
  qs.eval.axial_dynamics = AxialDynamics::Dynamic;
  CHECK(quasi_static_axial_bodies(mb, qs.eval).empty());
}

TEST_CASE("quasi-static axial: model-file option, errors and the axial: 0 warning", "[quasi_static][loader]") {
  const auto beam = [](const std::string& extra, const std::string& modes, const std::string& options = "") {
    return "name: b\n" + options +
           "bodies:\n"
           "  - name: beam\n"
           "    type: beam\n" +
           extra +
           "    segments: [{length: 1, E: 7e10, G: 2.6e10, rho: 2700, A: 1e-4, I2: 1e-9, I3: 1e-9, elements: 4}]\n"
           "    modes: " +
           modes +
           "\n"
           "joints:\n"
           "  - {name: root, parent: ground, child: beam}\n";
  };
  SECTION("quasi_static without axial modes is an error naming file, line and key") {
    try {
      load_model_from_string(beam("    axial_dynamics: quasi_static\n", "{axial: 0, bending_12: 2}"), "qs.yaml");
      FAIL("no ModelError");
    } catch (const ModelError& e) {
      CHECK(e.where().file == "qs.yaml");
      CHECK(e.where().line == 5);
      CHECK(e.where().key_path == "bodies[0].axial_dynamics");
      CHECK_THAT(e.what(), Catch::Contains("keeps no axial modes") && Catch::Contains("expected"));
    }
  }
  SECTION("an unknown value is an error listing the choices") {
    try {
      load_model_from_string(beam("    axial_dynamics: static\n", "{axial: 2, bending_12: 2}"), "qs.yaml");
      FAIL("no ModelError");
    } catch (const ModelError& e) {
      CHECK(e.where().key_path == "bodies[0].axial_dynamics");
      CHECK_THAT(e.what(), Catch::Contains("'dynamic'") && Catch::Contains("'quasi_static'"));
    }
  }
  SECTION("a bending beam without axial modes warns where stiffening is on, with its location") {
    const Model m = load_model_from_string(beam("", "{axial: 0, bending_12: 2}"), "w.yaml");
    REQUIRE(m.warnings.size() == 1);
    CHECK_THAT(m.warnings[0], Catch::StartsWith("w.yaml:6:") && Catch::Contains("bodies[0].modes.axial") &&
                                  Catch::Contains("no geometric stiffening"));
    CHECK(load_model_from_string(beam("", "{axial: 0, bending_12: 2}", "options: {geometric_stiffening: false}\n"),
                                 "w.yaml")
              .warnings.empty());
    CHECK(load_model_from_string(beam("", "{axial: 1, bending_12: 2}"), "w.yaml").warnings.empty());
    CHECK(load_model_from_string(beam("", "{axial: 0, torsion: 0}"), "w.yaml").warnings.empty());
  }
}

TEST_CASE("quasi-static axial: command line override, warning on stderr, bad combinations", "[quasi_static][cli]") {
  using kanegen::test::run_cli;
  const std::string out = std::string(KANEGEN_TEST_OUTPUT) + "/qs_cli.csv";
  const kanegen::test::CliRun ok =
      run_cli("simulate " + kKaneBeam + " --scenario spin_up_6 --t-end 0.5 --axial quasi-static --out " + out);
  CHECK(ok.status == 0);
  CHECK_THAT(ok.out, Catch::Contains("axial coordinates quasi-static on 1 beam(s)"));
  const kanegen::test::CliRun full_membrane = run_cli("simulate " + kKaneBeam +
                                                      " --scenario spin_up_6 --t-end 0.5 --axial quasi-static "
                                                      "--membrane full --out " + out);
  CHECK(full_membrane.status == 2);
  CHECK_THAT(full_membrane.out, Catch::Contains("condensed membrane energy"));
  // A bending beam without axial modes, stiffening on (no bundled model is one).
  const std::string warn = std::string(KANEGEN_TEST_OUTPUT) + "/qs_unstiffened.yaml";
  {
    std::FILE* f = std::fopen(warn.c_str(), "w");
    REQUIRE(f != nullptr);
    std::fputs("bodies:\n  - name: beam\n    type: beam\n"
               "    segments: [{length: 1, E: 7e10, G: 2.6e10, rho: 2700, A: 1e-4, I2: 1e-9, I3: 1e-9, elements: 4}]\n"
               "    modes: {bending_12: 2}\n"
               "joints:\n  - {name: root, parent: ground, child: beam}\n",
               f);
    std::fclose(f);
  }
  const kanegen::test::CliRun w = run_cli("check " + warn);
  CHECK_THAT(w.out, Catch::Contains("warning: ") && Catch::Contains("no geometric stiffening"));
  const kanegen::test::CliRun none = run_cli("simulate " + warn + " --t-end 0.1 --axial quasi-static --out " + out);
  CHECK(none.status == 2);
  CHECK_THAT(none.out, Catch::Contains("no beam of"));
}

namespace {

// An engine's evaluator behind the interface's defaults: what it does not forward (its membrane products,
// Evaluator::membrane_products() false) the quasi-static axial guess forms with its own loops.
class Forwarding : public Evaluator {
 public:
  explicit Forwarding(std::unique_ptr<Evaluator> inner) : Evaluator(inner->model()), inner_(std::move(inner)) {
    set_view(inner_->view());
  }
  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& y,
                const EvalOptions& opt) override {
    inner_->evaluate(t, q, y, opt);
  }
  bool solve(Eigen::Ref<Eigen::VectorXd> ydot, std::string& failure) override { return inner_->solve(ydot, failure); }
  double condition_estimate() const override { return inner_->condition_estimate(); }
  Engine engine() const override { return inner_->engine(); }
  void solve_again(const Eigen::Ref<const Eigen::VectorXd>& rhs, Eigen::Ref<Eigen::VectorXd> x) const override {
    inner_->solve_again(rhs, x);
  }
  bool solve_holding(const std::vector<int>& held, Eigen::Ref<Eigen::VectorXd> ydot, std::string& failure,
                     const Eigen::VectorXd* f_added = nullptr) override {
    return inner_->solve_holding(held, ydot, failure, f_added);
  }

 private:
  std::unique_ptr<Evaluator> inner_;
};
using WithoutMembraneProducts = Forwarding;

}  // namespace

TEST_CASE("quasi-static axial: the generated membrane products give the guess the loops give", "[quasi_static]") {
  // GeneratedModel::membrane_products() unrolls eta^T G_a eta, eta'^T G_a eta and G_a eta over G_a's
  // pattern in the order of QuasiStaticAxial's own loops, so the corrected state and y' must be the
  // same bits with and without it (same_order_sums.hpp: to 1e-13 in a build that may fuse
  // multiply-adds). Against Eigen's dense products of G_a the sums differ in order only: bound 8 n eps
  // times the sums of the terms' magnitudes.
  struct Case {
    const char* file;
    const char* scenario;
    size_t axial;
  };
  const double eps = std::numeric_limits<double>::epsilon();
  for (const Case& c : with_stiff_variants<Case>({{"models/kane_beam.yaml", "spin_up_6", 2},
                                                  {"models/space_manipulator.yaml", "spin_up_deploy", 2}},
                                                 {{"models/stiff/kane_beam_axial.yaml", "spin_up_6", 10},
                                                  {"models/stiff/space_manipulator_axial.yaml", "spin_up_deploy", 12}})) {
    INFO(c.file);
    const Model m = with_scenario(load_model(std::string(KANEGEN_SOURCE_DIR) + "/" + c.file), c.scenario);
    const MultibodyModel mb = build_multibody(m);
    EvalOptions opt = scenario_options(m, c.scenario).eval;
    opt.axial_dynamics = AxialDynamics::QuasiStatic;
    const std::vector<int> bodies = quasi_static_axial_bodies(mb, opt);
    REQUIRE(bodies.size() == 1);
    const BodyModel& bm = mb.bodies[bodies[0] - 1];
    REQUIRE(bm.modal->G_axial.size() == c.axial);
    const std::unique_ptr<Evaluator> generated = make_evaluator(mb, Engine::Generated);
    WithoutMembraneProducts loops(make_evaluator(mb, Engine::Generated));
    CHECK_FALSE(make_evaluator(mb, Engine::Generic)->membrane_products(bodies[0], nullptr, nullptr, nullptr, nullptr,
                                                                       nullptr));
    CHECK_FALSE(generated->membrane_products(1, nullptr, nullptr, nullptr, nullptr, nullptr));  // the rigid hub
    QuasiStaticAxial qs_generated(mb, bodies, opt), qs_loops(mb, bodies, opt);
    const int n = mb.nq + mb.ny + 1, M = bm.n_modes, na = static_cast<int>(c.axial);
    Eigen::VectorXd x(n), xr(qs_generated.reduced_size()), x_generated(n), x_loops(n), yd_generated(mb.ny),
        yd_loops(mb.ny), eta_G_eta(na), etad_G_eta(na), G_eta = Eigen::VectorXd::Zero(na * M);
    std::string failure;
    for (int sample = 0; sample < 8; ++sample) {
      for (int i = 0; i < n; ++i) x[i] = (i < mb.nq ? 2e-2 : 0.3) * std::sin(1.3 * i + 0.7 * sample + 0.1);
      const double t = 0.9 * sample;
      qs_generated.reduce(x, xr);
      qs_generated.expand(xr, x_generated);
      qs_loops.expand(xr, x_loops);
      REQUIRE(qs_generated.solve(*generated, t, x_generated, yd_generated, failure));
      REQUIRE(qs_loops.solve(loops, t, x_loops, yd_loops, failure));
      CHECK(kanegen::test::same_order_sums(x_generated, x_loops));
      CHECK(kanegen::test::same_order_sums(yd_generated, yd_loops));
      CHECK(kanegen::test::same_order_sums(qs_generated.strain_energy_added(), qs_loops.strain_energy_added()));
      // The products themselves, on the state with the axial coordinates zero.
      Eigen::VectorXd eta = x.segment(bm.modal_coord, M), etad(M);
      for (int r = 0; r < M; ++r) etad[r] = x[mb.nq + mb.speeds[bm.modal_speed + r].index_in_set];
      REQUIRE(generated->membrane_products(bodies[0], eta.data(), etad.data(), eta_G_eta.data(), etad_G_eta.data(),
                                           G_eta.data()));
      for (int j = 0; j < na; ++j) {
        const Eigen::MatrixXd& G = bm.modal->G_axial[static_cast<size_t>(j)];
        const Eigen::VectorXd Ge = G * eta, magnitude = G.cwiseAbs() * eta.cwiseAbs();
        const double bound = 8.0 * M * eps;
        for (int r = 0; r < M; ++r) {
          if (G.row(r).cwiseAbs().maxCoeff() == 0.0) continue;  // rows outside G_a's pattern: not written
          CHECK(std::abs(G_eta[r * na + j] - Ge[r]) <= bound * magnitude[r]);
        }
        CHECK(std::abs(eta_G_eta[j] - eta.dot(Ge)) <= 2 * bound * eta.cwiseAbs().dot(magnitude));
        CHECK(std::abs(etad_G_eta[j] - etad.dot(Ge)) <= 2 * bound * etad.cwiseAbs().dot(magnitude));
        CHECK(std::abs(eta_G_eta[j]) > 0);
      }
    }
  }
}

namespace {

// The generated engine's evaluator claiming that b has no entry off its diagonal: a false structure.
class ClaimingADiagonalB final : public Forwarding {
 public:
  using Forwarding::Forwarding;
  bool mass_entry_possible(int i, int j) const override { return i == j; }
};

}  // namespace

TEST_CASE("quasi-static axial: the reaction leaves out only b's structural zeros", "[quasi_static]") {
  // Given the evaluator whose structure it may use, QuasiStaticAxial leaves b_ao y'_o out of the reaction
  // where b's pattern has no entry between an axial speed and a speed not held: the same sum of zeros as the
  // whole column. Where no axial speed couples, it also solves once for f and the correction's force
  // together: the same eta_a bits, and y' to the rounding of the two solves it replaces (b_oo^-1 f and
  // b_oo^-1 of the force, the correction 300 times |y'| on the Kane beam): 16 ny eps cond(b_oo) times their
  // sizes. The flexible tree's axial modes do couple its joints; there a false claim of a diagonal b must
  // change the result by more (the check can fail), and the true pattern must not change it at all.
  struct Case {
    const char* file;
    const char* scenario;
    bool couples;
  };
  for (const Case& c : {Case{"models/kane_beam.yaml", "spin_up_6", false},
                        Case{"models/space_manipulator.yaml", "spin_up_deploy", false},
                        Case{"tests/data/models/generated/flexible_tree.yaml", "", true}}) {
    INFO(c.file);
    Model m = load_model(std::string(KANEGEN_SOURCE_DIR) + "/" + c.file);
    EvalOptions opt;
    if (*c.scenario) {
      m = with_scenario(m, c.scenario);
      opt = scenario_options(m, c.scenario).eval;
    }
    const MultibodyModel mb = build_multibody(m);
    opt.axial_dynamics = AxialDynamics::QuasiStatic;
    const std::vector<int> bodies = quasi_static_axial_bodies(mb, opt);
    REQUIRE_FALSE(bodies.empty());
    const std::unique_ptr<Evaluator> generated = make_evaluator(mb, Engine::Generated);
    ClaimingADiagonalB diagonal(make_evaluator(mb, Engine::Generated));
    QuasiStaticAxial whole(mb, bodies, opt), structural(mb, bodies, opt, QuasiStaticAxial::kDefaultCorrections,
                                                            generated.get()),
        claimed(mb, bodies, opt, QuasiStaticAxial::kDefaultCorrections, &diagonal), guess_only(mb, bodies, opt, 0);
    const int n = mb.nq + mb.ny + 1;
    Eigen::VectorXd x(n), xr(whole.reduced_size()), x_whole(n), x_structural(n), x_claimed(n), x_guess(n),
        yd_whole(mb.ny), yd_structural(mb.ny), yd_claimed(mb.ny), yd_guess(mb.ny);
    std::string failure;
    int differ = 0;
    for (int sample = 0; sample < 6; ++sample) {
      for (int i = 0; i < n; ++i) x[i] = (i < mb.nq ? 2e-2 : 0.3) * std::sin(1.7 * i + 0.9 * sample + 0.2);
      const double t = 0.8 * sample;
      whole.reduce(x, xr);
      whole.expand(xr, x_whole);
      whole.expand(xr, x_structural);
      whole.expand(xr, x_claimed);
      whole.expand(xr, x_guess);
      REQUIRE(guess_only.solve(*generated, t, x_guess, yd_guess, failure));
      REQUIRE(whole.solve(*generated, t, x_whole, yd_whole, failure));
      const double rounding = 16 * mb.ny * std::numeric_limits<double>::epsilon() * generated->condition_estimate() *
                              (yd_guess.norm() + (yd_whole - yd_guess).norm());
      REQUIRE(structural.solve(*generated, t, x_structural, yd_structural, failure));
      REQUIRE(claimed.solve(diagonal, t, x_claimed, yd_claimed, failure));
      CAPTURE(sample, rounding, (yd_structural - yd_whole).norm(), (yd_claimed - yd_whole).norm());
      CHECK(x_structural == x_whole);
      if (c.couples) CHECK(yd_structural == yd_whole);
      CHECK((yd_structural - yd_whole).norm() <= rounding);
      if (!(x_claimed == x_whole && (yd_claimed - yd_whole).norm() <= rounding)) ++differ;
    }
    CHECK((differ > 0) == c.couples);
  }
}
