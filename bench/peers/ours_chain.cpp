#include "ours_chain.hpp"

#include <stdexcept>

#include "kanegen/model/loader.hpp"

namespace kanegen::bench {

ChainModel::ChainModel(int links_)
    : links(links_), path(std::string(KANEGEN_CHAIN_MODEL_DIR) + "/chain" + std::to_string(links_) + ".yaml") {
  model = std::make_unique<Model>(load_model(path));
  mb = std::make_unique<MultibodyModel>(build_multibody(*model));
  if (mb->ny != links || mb->nq != links)
    throw std::invalid_argument(path + ": expected " + std::to_string(links) + " angles and rates, the model has " +
                                std::to_string(mb->nq) + " coordinates and " + std::to_string(mb->ny) + " speeds");
}

GenericChain::GenericChain(const ChainModel& chain)
    : mb_(*chain.mb), data_(mb_), llt_(mb_.ny), qdd_(Eigen::VectorXd::Zero(mb_.ny)) {}

void GenericChain::bf(const double* q, const double* qd) {
  const Eigen::Map<const Eigen::VectorXd> qv(q, mb_.nq), yv(qd, mb_.ny);
  evaluate(mb_, data_, 0.0, qv, yv, opt_);
}

void GenericChain::forward(const double* q, const double* qd) {
  bf(q, qd);
  llt_.compute(data_.b);
  qdd_ = data_.f;
  llt_.solveInPlace(qdd_);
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
  switch (chain.links) {
    case 3: fill<GeneratedChain3>(chain, q, qd, r); break;
    case 7: fill<GeneratedChain7>(chain, q, qd, r); break;
    case 15: fill<GeneratedChain15>(chain, q, qd, r); break;
    default: throw std::invalid_argument("ours_at: no generated code for a chain of " + std::to_string(chain.links) + " links");
  }
  GenericChain generic(chain);
  generic.forward(q, qd);
  r.M_generic = generic.b();
  r.qdd_generic = generic.qdd();
  return r;
}

}  // namespace kanegen::bench
