// Rigid serial chains of 3, 7 and 15 revolute links: our generated code and generic engine against
// MuJoCo, DART and Simbody, at the test state of chain_spec.hpp. Nothing is timed until every
// peer has been checked to compute the same mass matrix and accelerations (peer_check.hpp).
//
// Names: peers/chain<N>/<who>/<what>, <who> = generated | generic | mujoco | dart | simbody,
// <what> = forward (full forward dynamics: ours b, f and the Cholesky solve; mj_forward; DART's
// computeForwardDynamics; Simbody's realize to Acceleration) | bf (ours: b and f only) |
// mass_matrix (peers: the joint-space mass matrix from q). Every case alternates between the two
// states of ChainState, so that no side can return a cached result.
#include <benchmark/benchmark.h>

#include <iostream>
#include <memory>
#include <string>

#include "chain_spec.hpp"
#include "ours_chain.hpp"
#include "peer.hpp"
#include "peer_check.hpp"

using namespace kanegen::bench;

namespace {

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

template <class Gen>
void BM_GeneratedForward(benchmark::State& state) {
  const ChainModel chain(Gen::kLinks);
  Alternating states(Gen::kLinks);
  Gen gen(chain);
  for (auto _ : state) {
    const ChainState& s = states.next();
    gen.forward(s.q.data(), s.qd.data());
    benchmark::DoNotOptimize(gen.qdd().data());
    benchmark::ClobberMemory();
  }
}

template <class Gen>
void BM_GeneratedBf(benchmark::State& state) {
  const ChainModel chain(Gen::kLinks);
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

void BM_GenericForward(benchmark::State& state, int links) {
  const ChainModel chain(links);
  Alternating states(links);
  GenericChain generic(chain);
  for (auto _ : state) {
    const ChainState& s = states.next();
    generic.forward(s.q.data(), s.qd.data());
    benchmark::DoNotOptimize(generic.qdd().data());
    benchmark::ClobberMemory();
  }
}

void BM_GenericBf(benchmark::State& state, int links) {
  const ChainModel chain(links);
  Alternating states(links);
  GenericChain generic(chain);
  for (auto _ : state) {
    const ChainState& s = states.next();
    generic.bf(s.q.data(), s.qd.data());
    benchmark::DoNotOptimize(generic.b().data());
    benchmark::ClobberMemory();
  }
}

void BM_PeerForward(benchmark::State& state, int links, int peer_index) {
  Alternating states(links);
  auto peers = make_peers(links);
  ChainPeer& peer = *peers[static_cast<size_t>(peer_index)];
  double qdd[32];
  for (auto _ : state) {
    const ChainState& s = states.next();
    peer.forward(s.q.data(), s.qd.data());
    benchmark::ClobberMemory();
  }
  peer.accelerations(qdd);
  benchmark::DoNotOptimize(qdd[0]);
}

void BM_PeerMassMatrix(benchmark::State& state, int links, int peer_index) {
  Alternating states(links);
  auto peers = make_peers(links);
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
  const auto name = [](int links, const std::string& who, const char* what) {
    return "peers/chain" + std::to_string(links) + "/" + who + "/" + what;
  };
  benchmark::RegisterBenchmark(name(3, "generated", "forward").c_str(), BM_GeneratedForward<GeneratedChain3>);
  benchmark::RegisterBenchmark(name(7, "generated", "forward").c_str(), BM_GeneratedForward<GeneratedChain7>);
  benchmark::RegisterBenchmark(name(15, "generated", "forward").c_str(), BM_GeneratedForward<GeneratedChain15>);
  benchmark::RegisterBenchmark(name(3, "generated", "bf").c_str(), BM_GeneratedBf<GeneratedChain3>);
  benchmark::RegisterBenchmark(name(7, "generated", "bf").c_str(), BM_GeneratedBf<GeneratedChain7>);
  benchmark::RegisterBenchmark(name(15, "generated", "bf").c_str(), BM_GeneratedBf<GeneratedChain15>);
  for (int links : {3, 7, 15}) {
    benchmark::RegisterBenchmark(name(links, "generic", "forward").c_str(), BM_GenericForward, links);
    benchmark::RegisterBenchmark(name(links, "generic", "bf").c_str(), BM_GenericBf, links);
    const auto peers = make_peers(links);
    for (int i = 0; i < static_cast<int>(peers.size()); ++i) {
      const std::string who = peers[static_cast<size_t>(i)]->name();
      benchmark::RegisterBenchmark(name(links, who, "forward").c_str(), BM_PeerForward, links, i);
      benchmark::RegisterBenchmark(name(links, who, "mass_matrix").c_str(), BM_PeerMassMatrix, links, i);
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
