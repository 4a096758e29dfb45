// One evaluation of B, F (and the reduced b, f) per bundled model: the generic engine (both Kane
// methods) and the model's generated code; and a full right-hand side (b, f, the solve for y' and
// the coordinate rates) with either engine; the solve of the generated b y' = f alone: dense
// LDL^T, the sparse LDL^T over the emitted pattern as unrolled straight-line code (what the
// generated evaluator uses) and as loops over the same operation lists; the modal data of a
// 100-element beam. Generated/generic ratios: bench/report.
#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <string>
#include <type_traits>

#include "double_pendulum/kinematics.hpp"
#include "engine_test_models.hpp"
#include "test_beam_support.hpp"
#include "kane_beam/kinematics.hpp"
#include "space_manipulator/kinematics.hpp"
#include "two_segment_beam/kinematics.hpp"
#include "kanegen/beam/modal_data.hpp"
#include "kanegen/engine/kane_solve.hpp"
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
    sys.rhs(0.3, x, xd);
    benchmark::DoNotOptimize(xd.data());
  }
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
    benchmark::RegisterBenchmark((std::string("rhs/generic/") + m).c_str(), BM_RightHandSide, m, Engine::Generic);
    benchmark::RegisterBenchmark((std::string("rhs/generated/") + m).c_str(), BM_RightHandSide, m, Engine::Generated);
  }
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
