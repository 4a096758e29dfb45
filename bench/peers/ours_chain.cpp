#include "ours_chain.hpp"

#include <stdexcept>

#include "kanegen/model/loader.hpp"

namespace kanegen::bench {

ChainModel::ChainModel(const TreeShape& shape)
    : links(shape.links), path(std::string(KANEGEN_CHAIN_MODEL_DIR) + "/" + shape.name() + ".yaml") {
  model = std::make_unique<Model>(load_model(path));
  mb = std::make_unique<MultibodyModel>(build_multibody(*model));
  if (mb->ny != links || mb->nq != links)
    throw std::invalid_argument(path + ": expected " + std::to_string(links) + " angles and rates, the model has " +
                                std::to_string(mb->nq) + " coordinates and " + std::to_string(mb->ny) + " speeds");
}

GenericChain::GenericChain(const ChainModel& chain)
    : mb_(*chain.mb), data_(mb_), ldlt_(mb_.ny), articulated_(detail::generic_articulated_solve(mb_, data_)),
      qdd_(Eigen::VectorXd::Zero(mb_.ny)) {}

void GenericChain::bf(const double* q, const double* qd) {
  const Eigen::Map<const Eigen::VectorXd> qv(q, mb_.nq), yv(qd, mb_.ny);
  evaluate(mb_, data_, 0.0, qv, yv, opt_);
}

void GenericChain::forward(const double* q, const double* qd) {
  bf(q, qd);
  if (articulated_) {
    articulated_->compute();
    articulated_->solve(data_.f.data(), qdd_.data());
    return;
  }
  ldlt_.compute(data_.b);
  qdd_ = data_.f;
  ldlt_.solve_in_place(qdd_.data());
}

namespace {

template <class Gen>
void fill(const ChainModel& chain, const double* q, const double* qd, OursResult& r) {
  Gen gen(chain);
  gen.forward(q, qd);
  r.M_generated = gen.b();
  r.qdd_generated = gen.qdd();
}

}  // namespace

OursResult ours_at(const ChainModel& chain, const double* q, const double* qd) {
  OursResult r;
  const std::string name = chain.model->name;
  if (name == "chain3") fill<GeneratedChain3>(chain, q, qd, r);
  else if (name == "chain7") fill<GeneratedChain7>(chain, q, qd, r);
  else if (name == "chain15") fill<GeneratedChain15>(chain, q, qd, r);
  else if (name == "tree31") fill<GeneratedTree31>(chain, q, qd, r);
#ifdef KANEGEN_PEER_LARGE_CHAINS
  else if (name == "chain30") fill<GeneratedChain30>(chain, q, qd, r);
  else if (name == "chain60") fill<GeneratedChain60>(chain, q, qd, r);
#endif
  else throw std::invalid_argument("ours_at: no generated code for " + name);
  GenericChain generic(chain);
  generic.forward(q, qd);
  r.M_generic = generic.b();
  r.qdd_generic = generic.qdd();
  return r;
}

}  // namespace kanegen::bench
