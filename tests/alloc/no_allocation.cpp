// The evaluation hot path allocates nothing: every call to malloc (Eigen's dynamic matrices,
// std::vector, operator new all end there) is counted while evaluate(), the generated evaluators and
// MultibodySystem::rhs() run on every bundled model, after one warm-up call. Built without
// sanitizers only (they replace malloc themselves); exits non-zero on any allocation.
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "../engine_test_models.hpp"
#include "kanegen/engine/evaluator.hpp"
#include "kanegen/engine/jacobian.hpp"
#include "kanegen/engine/simulation.hpp"
#include "kanegen/integrate/integrator.hpp"
#include "kanegen/model/loader.hpp"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}

namespace {
bool g_counting = false;
long g_allocations = 0;
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  if (g_counting) ++g_allocations;
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  if (g_counting) ++g_allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  if (g_counting) ++g_allocations;
  return __libc_realloc(p, n);
}
}

namespace {

template <class F>
long allocations_of(F&& f) {
  f();  // warm-up: lazily sized workspaces may allocate once
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 10; ++i) f();
  g_counting = false;
  return g_allocations;
}

}  // namespace

int main() {
  using namespace kanegen;
  int failures = 0;
  for (const char* name : {"double_pendulum", "kane_beam", "two_segment_beam", "space_manipulator"}) {
    const Model m = load_model(std::string(KANEGEN_SOURCE_DIR) + "/models/" + name + ".yaml");
    const MultibodyModel mb = build_multibody(m);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(-0.1, 0.1);
    Eigen::VectorXd q = mb.q0, y = mb.y0;
    for (int i = 0; i < mb.nq; ++i) q[i] += U(rng);
    for (int i = 0; i < mb.ny; ++i) y[i] += U(rng);
    MultibodyData d(mb);
    EvalOptions opt;
    const std::unique_ptr<Evaluator> generic = make_evaluator(mb, Engine::Generic);
    const std::unique_ptr<Evaluator> generated = make_evaluator(mb, Engine::Generated);
    MultibodySystem generic_sys(*generic, opt), generated_sys(*generated, opt);
    Eigen::VectorXd x = generic_sys.initial_state(), xd(generic_sys.state_size());
    StateJacobian jac(generated_sys);
    Eigen::MatrixXd J(generated_sys.state_size(), generated_sys.state_size());
    x.head(mb.nq) = q;
    x.segment(mb.nq, mb.ny) = y;
    struct Check {
      const char* what;
      long n;
    };
    const Check checks[] = {
        {"evaluate (composite)", allocations_of([&] { evaluate(mb, d, 0.7, q, y, opt); })},
        {"evaluate (invariants)", allocations_of([&] {
           EvalOptions per_body = opt;
           per_body.method = KaneMethod::Invariants;
           evaluate(mb, d, 0.7, q, y, per_body);
         })},
        {"evaluate (element sums)", allocations_of([&] {
           EvalOptions es = opt;
           es.method = KaneMethod::ElementSums;
           evaluate(mb, d, 0.7, q, y, es);
         })},
        {"generated evaluator", allocations_of([&] { generated->evaluate(0.7, q, y, opt); })},
        {"rhs, generic engine", allocations_of([&] { generic_sys.rhs(0.7, x, xd); })},
        {"rhs, generated engine", allocations_of([&] { generated_sys.rhs(0.7, x, xd); })},
        {"exact Jacobian, generated", allocations_of([&] { jac.compute(0.7, x, J, JacobianMethod::Exact); })},
        {"central-difference Jacobian", allocations_of([&] { jac.compute(0.7, x, J, JacobianMethod::CentralDifference); })},
    };
    for (const Check& c : checks) {
      std::printf("%-18s %-26s %ld allocations in 10 calls\n", name, c.what, c.n);
      if (c.n != 0) ++failures;
    }
    // The reduced state of quasi-static axial coordinates (one evaluation, the correction linearised).
    EvalOptions qs = opt;
    qs.axial_dynamics = AxialDynamics::QuasiStatic;
    MultibodySystem generic_qs(*generic, qs), generated_qs(*generated, qs);
    if (generic_qs.reduce_quasi_static_axial() && generated_qs.reduce_quasi_static_axial()) {
      Eigen::VectorXd xr = generic_qs.initial_state(), xrd(generic_qs.state_size());
      xr.setConstant(0.05);
      for (const BodyModel& bm : mb.bodies)
        if (bm.quaternion) xr.segment<4>(bm.quat_coord) = Eigen::Vector4d(1, 0, 0, 0);  // rigid joints come first in q
      const Check reduced[] = {
          {"rhs, quasi-static, generic", allocations_of([&] { generic_qs.rhs(0.7, xr, xrd); })},
          {"rhs, quasi-static, generated", allocations_of([&] { generated_qs.rhs(0.7, xr, xrd); })},
      };
      for (const Check& c : reduced) {
        std::printf("%-18s %-26s %ld allocations in 10 calls\n", name, c.what, c.n);
        if (c.n != 0) ++failures;
      }
    }
  }
  // A rigid chain of 40 links, which the generic evaluator solves by the articulated-body recursion.
  {
    std::vector<test::LinkSpec> links(40, {1.0, 0.5, 0.08, 1.0});
    links[0].joint_x = 0.0;
    const Model m = test::pendulum_chain(links, 9.81);
    const MultibodyModel mb = build_multibody(m);
    GenericEvaluator ev(mb);
    Eigen::VectorXd q = Eigen::VectorXd::Constant(mb.nq, 0.2), y = Eigen::VectorXd::Constant(mb.ny, -0.3);
    Eigen::VectorXd ydot(mb.ny), again(mb.ny);
    std::string failure;
    double condition = 0;
    const long n = allocations_of([&] {
      ev.evaluate(0.7, q, y, EvalOptions{});
      ev.solve(ydot, failure);
      ev.solve_again(ydot, again);
      condition = ev.condition_estimate();
    });
    std::printf("%-18s %-26s %ld allocations in 10 calls (articulated: %s, cond %.3g)\n", "chain40",
                "solve, generic engine", n, ev.articulated() ? "yes" : "no", condition);
    if (n != 0 || !ev.articulated()) ++failures;
  }
  // The step loops of the implicit methods and of the explicit fixed-step ones whose stages or past derivatives are
  // kept for the outputs: a run of 1000 steps must allocate exactly as often as one of 100 (the
  // set-up allocates its workspaces, SUNDIALS its memory; the steps do not). Twelve oscillators, so that the
  // 24 x 24 Newton matrix takes Eigen's blocked LU (above 16 x 16) under CVODE and ARKODE; one output.
  {
    constexpr int pairs = 12;
    OdeSystem osc;
    osc.size = 2 * pairs;
    osc.rhs = [](double, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xd) {
      for (int k = 0; k < pairs; ++k) {
        xd[2 * k] = (1.0 + 0.1 * k) * x[2 * k + 1];
        xd[2 * k + 1] = -(1.0 + 0.1 * k) * x[2 * k];
      }
      return true;
    };
    // The Jacobian given: SUNDIALS' own difference quotients allocate a vector header per Jacobian (N_VCloneEmpty in
    // arkLsDenseDQJac and cvLsDenseDQJac), which is theirs, not the step loop's.
    osc.jacobian = [](double, const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::MatrixXd> J) {
      J.setZero();
      for (int k = 0; k < pairs; ++k) {
        J(2 * k, 2 * k + 1) = 1.0 + 0.1 * k;
        J(2 * k + 1, 2 * k) = -(1.0 + 0.1 * k);
      }
      return true;
    };
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(2 * pairs);
    for (int k = 0; k < pairs; ++k) x0[2 * k] = 1.0;
    for (const char* method : {"gen-alpha-fixed", "gen-alpha", "arkode-esdirk5", "cvode-bdf", "rk4-dense", "adams-bashforth3"}) {
      IntegratorOptions io;
      io.method = method;
      io.fixed_step = 1e-2;
      io.rtol = io.atol = 1e-6;
      // Fixed step 1e-2: 1 and 10 s are 100 and 1000 steps; the adaptive methods take 4 to 10 times more steps over
      // the longer span (printed).
      long n_short = 0, n_long = 0, steps_short = 0, steps_long = 0;
      for (int k = 0; k < 2; ++k) {  // the first round warms up
        const std::vector<double> t_short = {1.0}, t_long = {10.0};
        n_short = allocations_of([&] { steps_short = integrate(osc, x0, 0, t_short, io, nullptr).stats.steps; });
        n_long = allocations_of([&] { steps_long = integrate(osc, x0, 0, t_long, io, nullptr).stats.steps; });
      }
      std::printf("%-18s %ld allocations for %ld steps, %ld for %ld steps\n", method, n_short, steps_short, n_long,
                  steps_long);
      if (n_long != n_short) ++failures;
    }
  }
  if (failures) std::printf("FAILED: %d hot paths allocate\n", failures);
  return failures ? 1 : 0;
}
