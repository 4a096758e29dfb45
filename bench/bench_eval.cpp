// One evaluation of B, F (and the reduced b, f) per bundled model: the generic engine (both Kane
// methods) and the model's generated code; and a full right-hand side (b, f, the solve for y' and
// the coordinate rates) with either engine; the modal data of a 100-element beam.
// Generated/generic ratios: bench/report.
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "double_pendulum/kinematics.hpp"
#include "engine_test_models.hpp"
#include "test_beam_support.hpp"
#include "kane_beam/kinematics.hpp"
#include "space_manipulator/kinematics.hpp"
#include "two_segment_beam/kinematics.hpp"
#include "kanegen/beam/modal_data.hpp"
#include "kanegen/engine/simulation.hpp"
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

}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("modal_data/100_elements", BM_ModalData100)->Unit(benchmark::kMillisecond);
  for (const char* m : kModels) {
    benchmark::RegisterBenchmark((std::string("evaluate/element_sums/") + m).c_str(), BM_Evaluate, m, KaneMethod::ElementSums);
    benchmark::RegisterBenchmark((std::string("evaluate/invariants/") + m).c_str(), BM_Evaluate, m, KaneMethod::Invariants);
    benchmark::RegisterBenchmark((std::string("rhs/generic/") + m).c_str(), BM_RightHandSide, m, Engine::Generic);
    benchmark::RegisterBenchmark((std::string("rhs/generated/") + m).c_str(), BM_RightHandSide, m, Engine::Generated);
  }
#define KANEGEN_BENCH_GENERATED(model)                                                                   \
  benchmark::RegisterBenchmark("evaluate/generated/" #model,                                            \
                               BM_EvaluateGenerated<generated::model::GeneratedModel, generated::model::Dynamics>, \
                               #model)
  KANEGEN_BENCH_GENERATED(double_pendulum);
  KANEGEN_BENCH_GENERATED(kane_beam);
  KANEGEN_BENCH_GENERATED(two_segment_beam);
  KANEGEN_BENCH_GENERATED(space_manipulator);
#undef KANEGEN_BENCH_GENERATED
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
