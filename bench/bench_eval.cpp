// One evaluation of B, F (and the reduced b, f) per bundled model: the generic engine (both Kane
// methods) and the model's generated code; and a full right-hand side (b, f, the solve for y' and
// the coordinate rates) with either engine; the solve of the generated b y' = f alone: dense
// LDL^T, the sparse LDL^T over the emitted pattern as unrolled straight-line code (what the
// generated evaluator uses) and as loops over the same operation lists; the modal data of a
// 100-element beam. Generated/generic ratios: bench/report.
#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <utility>
#include <string>
#include <type_traits>

#include "double_pendulum/kinematics.hpp"
#include "engine_test_models.hpp"
#include "test_beam_support.hpp"
#include "kane_beam/kinematics.hpp"
#include "space_manipulator/kinematics.hpp"
#include "two_segment_beam/kinematics.hpp"
#include "kanegen/beam/modal_data.hpp"
#include "kanegen/engine/jacobian.hpp"
#include "kanegen/engine/kane_solve.hpp"
#include "kanegen/engine/quasi_static_axial.hpp"
#include "kanegen/engine/simulation.hpp"
#include "kanegen/engine/sparse_ldlt.hpp"
#include "kanegen/model/loader.hpp"

using namespace kanegen;

namespace {

const char* kModels[] = {"double_pendulum", "kane_beam", "two_segment_beam", "space_manipulator"};

struct Fixture {
  Model model;
  MultibodyModel mb;
  Eigen::VectorXd q, y;
  explicit Fixture(const std::string& name)
      : model(load_model(std::string(KANEGEN_SOURCE_DIR) + "/models/" + name + ".yaml")), mb(build_multibody(model)) {
    std::mt19937 rng(1);
    q = test::random_coordinates(mb, rng);
    y = Eigen::VectorXd::Constant(mb.ny, 0.1);
  }
};

void BM_Evaluate(benchmark::State& state, const char* name, KaneMethod method) {
  Fixture fx(name);
  MultibodyData d(fx.mb);
  EvalOptions opt;
  opt.method = method;
  for (auto _ : state) {
    evaluate(fx.mb, d, 0.3, fx.q, fx.y, opt);
    benchmark::DoNotOptimize(d.f.data());
  }
  state.counters["nu"] = fx.mb.nu;
}

template <class Generated, class Dynamics>
void BM_EvaluateGenerated(benchmark::State& state, const char* name) {
  Fixture fx(name);
  const Generated gen(fx.mb);
  Dynamics out(gen);
  EvalOptions opt;
  for (auto _ : state) {
    gen.evaluate(0.3, fx.q.data(), fx.y.data(), opt, out);
    benchmark::DoNotOptimize(out.f.data());
  }
  state.counters["nu"] = fx.mb.nu;
}

void BM_RightHandSide(benchmark::State& state, const char* name, Engine engine) {
  Fixture fx(name);
  const std::unique_ptr<Evaluator> ev = make_evaluator(fx.mb, engine);
  MultibodySystem sys(*ev, {});
  Eigen::VectorXd x = sys.initial_state(), xd(sys.state_size());
  x.head(fx.mb.nq) = fx.q;
  for (auto _ : state) {
    sys.forget_evaluation();  // else rhs() returns the x' it remembers for the same state
    sys.rhs(0.3, x, xd);
    benchmark::DoNotOptimize(xd.data());
  }
}

// The reduced right-hand side of quasi-static axial coordinates (generated engine: one evaluation, the
// correction linearised), against "rhs/generated/", the full model's.
void BM_QuasiStaticRightHandSide(benchmark::State& state, const char* name) {
  Fixture fx(name);
  const std::unique_ptr<Evaluator> ev = make_evaluator(fx.mb, Engine::Generated);
  EvalOptions opt;
  opt.axial_dynamics = AxialDynamics::QuasiStatic;
  MultibodySystem sys(*ev, opt);
  if (!sys.reduce_quasi_static_axial()) {
    state.SkipWithError("no beam with axial modes");
    return;
  }
  Eigen::VectorXd x_full(fx.mb.nq + fx.mb.ny + 1);
  x_full << fx.q, fx.y, 0.0;
  Eigen::VectorXd x(sys.state_size()), xd(sys.state_size());
  // The reduced state: the full one without the axial coordinates and speeds (reduce() drops them).
  QuasiStaticAxial(fx.mb, quasi_static_axial_bodies(fx.mb, opt), opt).reduce(x_full, x);
  for (auto _ : state) {
    sys.forget_evaluation();
    sys.rhs(0.3, x, xd);
    benchmark::DoNotOptimize(xd.data());
  }
}

// The state Jacobian of the generated engine: exact (one F and nq + ny dual-number tangents) or
// central differences (2n + 1 F); against it "jacobian/forward_difference/" is n + 1 F, the cost of
// the one-sided difference quotients CVODE forms itself.
enum class JacobianBench { Exact, Central, ForwardDifferenceCost };

void BM_Jacobian(benchmark::State& state, const char* name, JacobianBench kind) {
  Fixture fx(name);
  const std::unique_ptr<Evaluator> ev = make_evaluator(fx.mb, Engine::Generated);
  MultibodySystem sys(*ev, {});
  StateJacobian jac(sys);
  const int n = sys.state_size();
  Eigen::VectorXd x = sys.initial_state(), xd(n);
  x.head(fx.mb.nq) = fx.q;
  x.segment(fx.mb.nq, fx.mb.ny) = fx.y;
  Eigen::MatrixXd J(n, n);
  for (auto _ : state) {
    sys.forget_evaluation();  // each Jacobian evaluates F at x as it would inside a run
    switch (kind) {
      case JacobianBench::Exact:
        jac.compute(0.3, x, J, JacobianMethod::Exact);
        break;
      case JacobianBench::Central:
        jac.compute(0.3, x, J, JacobianMethod::CentralDifference);
        break;
      case JacobianBench::ForwardDifferenceCost:
        for (int j = 0; j <= n; ++j) {
          sys.forget_evaluation();
          sys.rhs(0.3, x, xd);
          J.col(j % n) = xd;
        }
        break;
    }
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
  state.counters["n"] = n;
}

// CVODE BDF on the stiff variants (models/stiff/, generated for the benchmark only), the first
// 0.5 s of a scenario (as docs/numerics.md, "Stiff cases"): with the exact Jacobian or CVODE's
// difference quotients.
void BM_CvodeStiff(benchmark::State& state, const char* name, const char* scenario, const char* jacobian) {
  const Model m = with_scenario(load_model(std::string(KANEGEN_SOURCE_DIR) + "/models/stiff/" + name + ".yaml"), scenario);
  const MultibodyModel mb = build_multibody(m);
  const std::unique_ptr<Evaluator> ev = make_evaluator(mb, Engine::Generated);
  SimulationOptions opt = scenario_options(m, scenario);
  opt.t_end = 0.5;
  opt.integrator.method = "cvode-bdf";
  opt.integrator.jacobian = jacobian;
  SimulationSummary s;
  for (auto _ : state) {
    s = simulate(*ev, opt);
    benchmark::DoNotOptimize(s.result.t_reached);
  }
  if (!s.completed()) state.SkipWithError(s.diagnosis().c_str());
  state.counters["steps"] = static_cast<double>(s.result.stats.steps);
  state.counters["rejected"] = static_cast<double>(s.result.stats.rejected);
  state.counters["rhs_evals"] = static_cast<double>(s.result.stats.rhs_evals);
  state.counters["jac_evals"] = static_cast<double>(s.result.stats.jac_evals);
  state.counters["n"] = static_cast<double>(mb.nq + mb.ny + 1);
}

// Modal data of a 100-element beam with 24 modes: every family takes the subspace-iteration path.
void BM_ModalData100(benchmark::State& state) {
  const Body b = beam_test::beam_body("beam100", 10.0, beam_test::kane_section(), 100, BeamMassModel::Consistent,
                                      {4, 4, 8, 8});
  for (auto _ : state) {
    const BeamModalData d = build_modal_data(b);
    benchmark::DoNotOptimize(d.K.data());
  }
}

// The sparse factorisation's operation lists run by loops with run-time indices: the alternative to
// the unrolled code, measured against it.
template <class Sparse, int N>
bool loop_factor(const Eigen::Matrix<double, N, N>& b, std::array<double, Sparse::kStored>& a, std::array<double, N>& inv_d) {
  std::array<double, Sparse::kStored> w{};
  for (const detail::LdltOp& op : Sparse::kFactor) {
    switch (op.kind) {
      case detail::LdltOp::Load: a[op.target] = b(op.a, op.b); break;
      case detail::LdltOp::LoadZero: a[op.target] = 0.0; break;
      case detail::LdltOp::Pivot: inv_d[op.target] = 1.0 / a[op.target]; break;
      case detail::LdltOp::Scale:
        w[op.target] = a[op.target];
        a[op.target] *= inv_d[op.a];
        break;
      default: a[op.target] -= a[op.a] * w[op.b];
    }
  }
  bool ok = true;
  for (int j = 0; j < N; ++j) ok = ok && a[j] > 0.0;
  return ok;
}

template <class Sparse, int N>
void loop_solve(const std::array<double, Sparse::kStored>& a, const std::array<double, N>& inv_d,
                const Eigen::Matrix<double, N, 1>& f, Eigen::Matrix<double, N, 1>& out) {
  std::array<double, N> x{};
  for (int k = 0; k < N; ++k) x[k] = f[Sparse::kPlan.order[k]];
  for (const detail::LdltOp& op : Sparse::kSolve) {
    if (op.kind == detail::LdltOp::Divide)
      x[op.target] *= inv_d[op.target];
    else
      x[op.target] -= a[op.a] * x[op.b];
  }
  for (int k = 0; k < N; ++k) out[Sparse::kPlan.order[k]] = x[k];
}

enum class SolveKind { Dense, SparseUnrolled, SparseLoop };

template <class Generated, class Dynamics>
void BM_Solve(benchmark::State& state, const char* name, SolveKind kind) {
  constexpr int N = std::decay_t<decltype(Dynamics::b)>::RowsAtCompileTime;
  using Sparse = detail::SparseLdlt<N, Generated::kMassPattern>;
  Fixture fx(name);
  const Generated gen(fx.mb);
  Dynamics out(gen);
  gen.evaluate(0.3, fx.q.data(), fx.y.data(), EvalOptions{}, out);
  detail::SmallCholesky<N> dense;
  Sparse sparse;
  Eigen::VectorXd x(N);
  Eigen::Matrix<double, N, 1> xs;
  std::array<double, Sparse::kStored> a{};
  std::array<double, N> inv_d{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(out.b.data());
    switch (kind) {
      case SolveKind::Dense:
        dense.compute(out.b);
        dense.solve(out.f, x);
        benchmark::DoNotOptimize(x.data());
        break;
      case SolveKind::SparseUnrolled:
        sparse.compute(out.b);
        sparse.solve(out.f, x);
        benchmark::DoNotOptimize(x.data());
        break;
      case SolveKind::SparseLoop:
        loop_factor<Sparse, N>(out.b, a, inv_d);
        loop_solve<Sparse, N>(a, inv_d, out.f, xs);
        benchmark::DoNotOptimize(xs.data());
        break;
    }
    benchmark::ClobberMemory();
  }
  state.counters["ny"] = N;
  state.counters["nnz_L"] = Sparse::kPlan.nnz;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("modal_data/100_elements", BM_ModalData100)->Unit(benchmark::kMillisecond);
  for (const char* m : kModels) {
    benchmark::RegisterBenchmark((std::string("evaluate/element_sums/") + m).c_str(), BM_Evaluate, m, KaneMethod::ElementSums);
    benchmark::RegisterBenchmark((std::string("evaluate/invariants/") + m).c_str(), BM_Evaluate, m, KaneMethod::Invariants);
    benchmark::RegisterBenchmark((std::string("evaluate/composite/") + m).c_str(), BM_Evaluate, m, KaneMethod::Composite);
    benchmark::RegisterBenchmark((std::string("rhs/generic/") + m).c_str(), BM_RightHandSide, m, Engine::Generic);
    benchmark::RegisterBenchmark((std::string("rhs/generated/") + m).c_str(), BM_RightHandSide, m, Engine::Generated);
    if (std::string(m) != "double_pendulum")
      benchmark::RegisterBenchmark((std::string("rhs/quasi_static/") + m).c_str(), BM_QuasiStaticRightHandSide, m);
    benchmark::RegisterBenchmark((std::string("jacobian/exact/") + m).c_str(), BM_Jacobian, m, JacobianBench::Exact);
    benchmark::RegisterBenchmark((std::string("jacobian/central/") + m).c_str(), BM_Jacobian, m, JacobianBench::Central);
    benchmark::RegisterBenchmark((std::string("jacobian/forward_difference/") + m).c_str(), BM_Jacobian, m,
                                 JacobianBench::ForwardDifferenceCost);
  }
  const std::pair<const char*, const char*> stiff[] = {
      {"kane_beam_axial", "spin_up_6"},       {"kane_beam_bending10", "spin_up_6"},
      {"kane_beam_stiff1000", "spin_up_6"},   {"space_manipulator_axial", "spin_up_deploy"},
      {"space_manipulator_bending10", "spin_up_deploy"}, {"space_manipulator_stiff1000", "spin_up_deploy"}};
  for (const auto& [m, sc] : stiff)
    for (const char* jac : {"exact", "difference"})
      benchmark::RegisterBenchmark((std::string("cvode_bdf/") + jac + "/" + m).c_str(), BM_CvodeStiff, m, sc, jac)
          ->Unit(benchmark::kMillisecond);
#define KANEGEN_BENCH_EVALUATE(model)                                                                    \
  benchmark::RegisterBenchmark("evaluate/generated/" #model,                                            \
                               BM_EvaluateGenerated<generated::model::GeneratedModel, generated::model::Dynamics>, \
                               #model)
#define KANEGEN_BENCH_SOLVE(model, kind)                                                                   \
  benchmark::RegisterBenchmark("solve/" #kind "/" #model,                                                  \
                               BM_Solve<generated::model::GeneratedModel, generated::model::Dynamics>, #model, \
                               SolveKind::kind)
#define KANEGEN_BENCH_GENERATED(model) \
  KANEGEN_BENCH_EVALUATE(model);       \
  KANEGEN_BENCH_SOLVE(model, Dense);   \
  KANEGEN_BENCH_SOLVE(model, SparseUnrolled); \
  KANEGEN_BENCH_SOLVE(model, SparseLoop)
  KANEGEN_BENCH_GENERATED(double_pendulum);
  KANEGEN_BENCH_GENERATED(kane_beam);
  KANEGEN_BENCH_GENERATED(two_segment_beam);
  KANEGEN_BENCH_GENERATED(space_manipulator);
#undef KANEGEN_BENCH_GENERATED
#undef KANEGEN_BENCH_SOLVE
#undef KANEGEN_BENCH_EVALUATE
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
