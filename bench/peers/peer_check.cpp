#include "peer_check.hpp"

#include <Eigen/Core>

#include <cstdio>

#include "chain_spec.hpp"
#include "ours_chain.hpp"
#include "peer.hpp"

namespace kanegen::bench {

std::vector<std::unique_ptr<ChainPeer>> make_peers(const TreeShape& shape) {
  std::vector<std::unique_ptr<ChainPeer>> peers;
#ifdef KANEGEN_HAVE_MUJOCO
  peers.push_back(make_mujoco_chain(shape));
#endif
#ifdef KANEGEN_HAVE_DART
  peers.push_back(make_dart_chain(shape));
#endif
#ifdef KANEGEN_HAVE_SIMBODY
  peers.push_back(make_simbody_chain(shape));
#endif
  (void)shape;
  return peers;
}

std::vector<std::string> missing_peers() {
  std::vector<std::string> missing;
#ifndef KANEGEN_HAVE_MUJOCO
  missing.push_back("mujoco (libmujoco-dev)");
#endif
#ifndef KANEGEN_HAVE_DART
  missing.push_back("dart (libdart-dev)");
#endif
#ifndef KANEGEN_HAVE_SIMBODY
  missing.push_back("simbody (libsimbody-dev)");
#endif
  return missing;
}

namespace {

double relative(const Eigen::MatrixXd& x, const Eigen::MatrixXd& ref) { return (x - ref).norm() / ref.norm(); }

}  // namespace

std::vector<PeerAgreement> check_chain(const TreeShape& shape) {
  const int links = shape.links;
  const ChainModel chain(shape);
  const ChainState s(links);
  const OursResult ours = ours_at(chain, s.q.data(), s.qd.data());
  std::vector<PeerAgreement> result;
  result.push_back({"generic", shape.name(), relative(ours.M_generic, ours.M_generated),
                    relative(ours.qdd_generic, ours.qdd_generated)});
  for (const auto& peer : make_peers(shape)) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(links, links);
    Eigen::VectorXd qdd(links);
    peer->mass_matrix(s.q.data());
    peer->mass_matrix_row_major(M.data());
    peer->forward(s.q.data(), s.qd.data());
    peer->accelerations(qdd.data());
    result.push_back({peer->name(), shape.name(), relative(M, ours.M_generated), relative(qdd, ours.qdd_generated)});
  }
  return result;
}

bool check_all_chains(std::ostream& out) {
  bool all = true;
  for (const std::string& m : missing_peers()) out << "peers-check: " << m << " not in this build: skipped\n";
  for (const TreeShape& shape : tree_shapes()) {
    for (const PeerAgreement& a : check_chain(shape)) {
      char line[200];
      std::snprintf(line, sizeof line, "peers-check: %-7s %-8s mass matrix %.2e  accelerations %.2e  %s\n",
                    a.tree.c_str(), a.peer.c_str(), a.mass_error, a.accel_error, a.ok() ? "ok" : "DIFFERS (bound 1e-10)");
      out << line;
      all = all && a.ok();
    }
  }
  return all;
}

}  // namespace kanegen::bench
