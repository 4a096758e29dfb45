#pragma once
// Our side of the comparison: the tree's model file (made by tools/chain/make_chain.py at configure
// time), its generated code (kanegen_generate_model) and the generic engine.
//
// Full forward dynamics, ours: b and f of Kane's equations, then y' from b y' = f as the evaluators
// solve it: the articulated-body recursion where it costs fewer operations than the LDL^T of b
// (engine/articulated_solve.hpp), else the generated LDL^T over b's pattern (forward_ldlt: that
// LDL^T always; forward_llt: Eigen's fixed-size LLT, to compare) -- the same output as mj_forward's qacc.
// Speeds y are the joint angle rates, so b is the joint-space mass matrix the peers compute.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "chain15/kinematics.hpp"
#include "chain3/kinematics.hpp"
#include "chain7/kinematics.hpp"
#include "chain_spec.hpp"
#include "tree31/kinematics.hpp"
#ifdef KANEGEN_PEER_LARGE_CHAINS
#include "chain30/kinematics.hpp"
#include "chain60/kinematics.hpp"
#endif
#include "kanegen/engine/articulated_solve.hpp"
#include "kanegen/engine/emitted_ldlt.hpp"
#include "kanegen/engine/multibody.hpp"
#include "kanegen/model/model.hpp"

namespace kanegen::bench {

// The chain's model file, loaded once; the engine model refers to it, so it is held in place.
struct ChainModel {
  explicit ChainModel(const TreeShape& shape);
  ChainModel(const ChainModel&) = delete;
  ChainModel& operator=(const ChainModel&) = delete;
  int links;
  std::string path;
  std::unique_ptr<Model> model;
  std::unique_ptr<MultibodyModel> mb;
};

// The generated code of one chain, with fixed-size workspaces: nothing allocates per call.
template <class Model_, class Dynamics_, int N>
class GeneratedChain {
 public:
  static constexpr int kLinks = N;
  explicit GeneratedChain(const ChainModel& chain)
      : model_(*chain.mb), dyn_(model_),
        articulated_(detail::generated_articulated_solve(*chain.mb, dyn_.kin, Model_::MassLdltKernel::kOperations)) {}
  void bf(const double* q, const double* qd) { model_.evaluate(0.0, q, qd, opt_, dyn_); }
  void forward(const double* q, const double* qd) {
    if (!articulated_) return forward_ldlt(q, qd);
    bf(q, qd);
    articulated_->compute();
    articulated_->solve(dyn_.f.data(), qdd_.data());
  }
  void forward_ldlt(const double* q, const double* qd) {
    bf(q, qd);
    ldlt_.compute(dyn_.b);
    ldlt_.solve(dyn_.f, qdd_);
  }
  bool articulated() const { return articulated_.has_value(); }
  void forward_llt(const double* q, const double* qd) {
    bf(q, qd);
    llt_.compute(dyn_.b);
    qdd_ = llt_.solve(dyn_.f);
  }
  const Eigen::Matrix<double, N, N>& b() const { return dyn_.b; }
  const Eigen::Matrix<double, N, 1>& f() const { return dyn_.f; }
  const Eigen::Matrix<double, N, 1>& qdd() const { return qdd_; }

 private:
  Model_ model_;
  Dynamics_ dyn_;
  EvalOptions opt_;
  detail::EmittedLdlt<typename Model_::MassLdltKernel> ldlt_;
  std::optional<detail::ArticulatedSolve> articulated_;
  Eigen::LLT<Eigen::Matrix<double, N, N>> llt_;
  Eigen::Matrix<double, N, 1> qdd_ = Eigen::Matrix<double, N, 1>::Zero();
};

using GeneratedChain3 = GeneratedChain<generated::chain3::GeneratedModel, generated::chain3::Dynamics, 3>;
using GeneratedChain7 = GeneratedChain<generated::chain7::GeneratedModel, generated::chain7::Dynamics, 7>;
using GeneratedChain15 = GeneratedChain<generated::chain15::GeneratedModel, generated::chain15::Dynamics, 15>;
using GeneratedTree31 = GeneratedChain<generated::tree31::GeneratedModel, generated::tree31::Dynamics, 31>;
#ifdef KANEGEN_PEER_LARGE_CHAINS
using GeneratedChain30 = GeneratedChain<generated::chain30::GeneratedModel, generated::chain30::Dynamics, 30>;
using GeneratedChain60 = GeneratedChain<generated::chain60::GeneratedModel, generated::chain60::Dynamics, 60>;
#endif

// The trees of this build: chains of 3, 7, 15 links (and 30, 60 with KANEGEN_BENCH_LARGE_CHAINS),
// the binary tree of 31.
inline std::vector<TreeShape> tree_shapes() {
#ifdef KANEGEN_PEER_LARGE_CHAINS
  return {{3, false}, {7, false}, {15, false}, {30, false}, {60, false}, {31, true}};
#else
  return {{3, false}, {7, false}, {15, false}, {31, true}};
#endif
}

// The generic engine on the same model; workspaces sized once (the factorisation in place).
class GenericChain {
 public:
  explicit GenericChain(const ChainModel& chain);
  void bf(const double* q, const double* qd);
  void forward(const double* q, const double* qd);
  const Eigen::MatrixXd& b() const { return data_.b; }
  const Eigen::VectorXd& qdd() const { return qdd_; }

 private:
  const MultibodyModel& mb_;
  MultibodyData data_;
  EvalOptions opt_;
  detail::DenseLdlt ldlt_;  // the generic evaluator's factorisations, chosen as it chooses
  std::optional<detail::ArticulatedSolve> articulated_;
  Eigen::VectorXd qdd_;
};

// Ours at (q, qd) for any of tree_shapes(): the generated mass matrix (row-major) and
// accelerations, and the same from the generic engine. Throws std::invalid_argument for another.
struct OursResult {
  Eigen::MatrixXd M_generated, M_generic;
  Eigen::VectorXd qdd_generated, qdd_generic;
};
OursResult ours_at(const ChainModel& chain, const double* q, const double* qd);

}  // namespace kanegen::bench
