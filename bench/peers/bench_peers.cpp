// Rigid trees of revolute links (chains of 3, 7, 15, with KANEGEN_BENCH_LARGE_CHAINS 30 and 60; a
// binary tree of 31): our generated code and generic engine against MuJoCo, DART and Simbody, at
// the test state of chain_spec.hpp. Nothing is timed until every
// peer has been checked to compute the same mass matrix and accelerations (peer_check.hpp).
//
// Names: peers/<tree>/<who>/<what>, <tree> = chain<N> | tree<N>, <who> = generated | generic | mujoco | dart | simbody,
// <what> = forward (full forward dynamics: ours b, f and the solve as the evaluators make it; mj_forward;
// DART's computeForwardDynamics; Simbody's realize to Acceleration) | forward_ldlt, forward_llt (ours
// with the generated LDL^T, Eigen's LLT) | bf (ours: b and f only) |
// mass_matrix (peers: the joint-space mass matrix from q). Every case alternates between the two
// states of ChainState, so that no side can return a cached result.
#include <benchmark/benchmark.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "chain_spec.hpp"
#include "ours_chain.hpp"
#include "peer.hpp"
#include "peer_check.hpp"

using namespace kanegen::bench;

namespace {

// A generated tree's type, passed as a value.
template <class G>
struct Tag {
  using type = G;
};

// The two states, alternated by iteration.
struct Alternating {
  ChainState s0, s1;
  bool odd = false;
  explicit Alternating(int links) : s0(links, 0), s1(links, 1) {}
  const ChainState& next() {
    odd = !odd;
    return odd ? s1 : s0;
  }
};

// forward: as the generated evaluator solves (the articulated-body recursion where preferred);
// forward_ldlt: the generated LDL^T; forward_llt: Eigen's LLT of the same b.
template <class Gen, void (Gen::*Forward)(const double*, const double*)>
void BM_GeneratedForward(benchmark::State& state, TreeShape shape) {
  const ChainModel chain(shape);
  Alternating states(Gen::kLinks);
  Gen gen(chain);
  for (auto _ : state) {
    const ChainState& s = states.next();
    (gen.*Forward)(s.q.data(), s.qd.data());
    benchmark::DoNotOptimize(gen.qdd().data());
    benchmark::ClobberMemory();
  }
}

template <class Gen>
void BM_GeneratedBf(benchmark::State& state, TreeShape shape) {
  const ChainModel chain(shape);
  Alternating states(Gen::kLinks);
  Gen gen(chain);
  for (auto _ : state) {
    const ChainState& s = states.next();
    gen.bf(s.q.data(), s.qd.data());
    benchmark::DoNotOptimize(gen.b().data());
    benchmark::DoNotOptimize(gen.f().data());
    benchmark::ClobberMemory();
  }
}

void BM_GenericForward(benchmark::State& state, TreeShape shape) {
  const int links = shape.links;
  const ChainModel chain(shape);
  Alternating states(links);
  GenericChain generic(chain);
  for (auto _ : state) {
    const ChainState& s = states.next();
    generic.forward(s.q.data(), s.qd.data());
    benchmark::DoNotOptimize(generic.qdd().data());
    benchmark::ClobberMemory();
  }
}

void BM_GenericBf(benchmark::State& state, TreeShape shape) {
  const int links = shape.links;
  const ChainModel chain(shape);
  Alternating states(links);
  GenericChain generic(chain);
  for (auto _ : state) {
    const ChainState& s = states.next();
    generic.bf(s.q.data(), s.qd.data());
    benchmark::DoNotOptimize(generic.b().data());
    benchmark::ClobberMemory();
  }
}

void BM_PeerForward(benchmark::State& state, TreeShape shape, int peer_index) {
  Alternating states(shape.links);
  auto peers = make_peers(shape);
  ChainPeer& peer = *peers[static_cast<size_t>(peer_index)];
  std::vector<double> qdd(static_cast<size_t>(shape.links));
  for (auto _ : state) {
    const ChainState& s = states.next();
    peer.forward(s.q.data(), s.qd.data());
    benchmark::ClobberMemory();
  }
  peer.accelerations(qdd.data());
  benchmark::DoNotOptimize(qdd[0]);
}

void BM_PeerMassMatrix(benchmark::State& state, TreeShape shape, int peer_index) {
  Alternating states(shape.links);
  auto peers = make_peers(shape);
  ChainPeer& peer = *peers[static_cast<size_t>(peer_index)];
  for (auto _ : state) {
    const ChainState& s = states.next();
    peer.mass_matrix(s.q.data());
    benchmark::ClobberMemory();
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (!check_all_chains(std::cerr)) {
      std::cerr << "bench_peers: a peer does not compute the same chain as ours: nothing timed\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "bench_peers: " << e.what() << "\n";
    return 1;
  }
  const auto name = [](const TreeShape& shape, const std::string& who, const char* what) {
    return "peers/" + shape.name() + "/" + who + "/" + what;
  };
  const auto generated = [&](auto gen, TreeShape shape) {
    using Gen = typename decltype(gen)::type;
    benchmark::RegisterBenchmark(name(shape, "generated", "forward").c_str(), BM_GeneratedForward<Gen, &Gen::forward>,
                                 shape);
    benchmark::RegisterBenchmark(name(shape, "generated", "forward_ldlt").c_str(),
                                 BM_GeneratedForward<Gen, &Gen::forward_ldlt>, shape);
    benchmark::RegisterBenchmark(name(shape, "generated", "forward_llt").c_str(),
                                 BM_GeneratedForward<Gen, &Gen::forward_llt>, shape);
    benchmark::RegisterBenchmark(name(shape, "generated", "bf").c_str(), BM_GeneratedBf<Gen>, shape);
  };
  generated(Tag<GeneratedChain3>{}, {3, false});
  generated(Tag<GeneratedChain7>{}, {7, false});
  generated(Tag<GeneratedChain15>{}, {15, false});
#ifdef KANEGEN_PEER_LARGE_CHAINS
  generated(Tag<GeneratedChain30>{}, {30, false});
  generated(Tag<GeneratedChain60>{}, {60, false});
#endif
  generated(Tag<GeneratedTree31>{}, {31, true});
  for (const TreeShape& shape : tree_shapes()) {
    benchmark::RegisterBenchmark(name(shape, "generic", "forward").c_str(), BM_GenericForward, shape);
    benchmark::RegisterBenchmark(name(shape, "generic", "bf").c_str(), BM_GenericBf, shape);
    const auto peers = make_peers(shape);
    for (int i = 0; i < static_cast<int>(peers.size()); ++i) {
      const std::string who = peers[static_cast<size_t>(i)]->name();
      benchmark::RegisterBenchmark(name(shape, who, "forward").c_str(), BM_PeerForward, shape, i);
      benchmark::RegisterBenchmark(name(shape, who, "mass_matrix").c_str(), BM_PeerMassMatrix, shape, i);
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
