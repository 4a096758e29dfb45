// DART: the chain as a Skeleton of RevoluteJoint/BodyNode pairs, built through the API.
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Inertia.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>

#include <memory>
#include <string>
#include <vector>

#include "chain_spec.hpp"
#include "peer.hpp"

namespace kanegen::bench {

namespace {

class DartChain final : public ChainPeer {
 public:
  explicit DartChain(const TreeShape& shape) : links_(shape.links), q_(shape.links), qd_(shape.links) {
    using namespace dart::dynamics;
    skeleton_ = Skeleton::create(shape.name());
    const std::vector<int> parent = shape.parents();
    const std::vector<double> offset = shape.offsets();
    std::vector<BodyNode*> node(parent.size(), nullptr);  // node[0]: the world
    for (int k = 1; k <= links_; ++k) {
      RevoluteJoint::Properties joint;
      joint.mName = "joint" + std::to_string(k);
      joint.mAxis = Eigen::Vector3d::UnitY();
      joint.mT_ParentBodyToJoint = Eigen::Isometry3d::Identity();
      joint.mT_ParentBodyToJoint.translation() = Eigen::Vector3d(offset[static_cast<size_t>(k)], 0, 0);
      BodyNode::Properties body;
      body.mName = "link" + std::to_string(k);
      // Moments about the mass centre in body axes (DART's Inertia convention).
      body.mInertia = Inertia(ChainSpec::kMass, Eigen::Vector3d(ChainSpec::kCom, 0, 0),
                              Eigen::Vector3d(ChainSpec::kIxx, ChainSpec::kIyy, ChainSpec::kIzz).asDiagonal());
      node[static_cast<size_t>(k)] =
          skeleton_->createJointAndBodyNodePair<RevoluteJoint>(node[static_cast<size_t>(parent[static_cast<size_t>(k)])],
                                                               joint, body).second;
    }
    skeleton_->setGravity(Eigen::Vector3d(0, 0, ChainSpec::kGravityZ));
  }
  const char* name() const override { return "dart"; }
  int links() const override { return links_; }
  // Setting positions and velocities marks DART's caches dirty, so every call recomputes.
  void forward(const double* q, const double* qd) override {
    set(q_, q);
    set(qd_, qd);
    skeleton_->setPositions(q_);
    skeleton_->setVelocities(qd_);
    skeleton_->computeForwardDynamics();
  }
  void mass_matrix(const double* q) override {
    set(q_, q);
    skeleton_->setPositions(q_);
    M_ = &skeleton_->getMassMatrix();
  }
  void accelerations(double* qdd) const override {
    const Eigen::VectorXd a = skeleton_->getAccelerations();
    for (int i = 0; i < links_; ++i) qdd[i] = a[i];
  }
  void mass_matrix_row_major(double* M) const override {
    for (int i = 0; i < links_; ++i)
      for (int j = 0; j < links_; ++j) M[i * links_ + j] = (*M_)(i, j);
  }

 private:
  static void set(Eigen::VectorXd& v, const double* x) {
    for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = x[i];
  }
  int links_;
  dart::dynamics::SkeletonPtr skeleton_;
  Eigen::VectorXd q_, qd_;
  const Eigen::MatrixXd* M_ = nullptr;
};

}  // namespace

std::unique_ptr<ChainPeer> make_dart_chain(const TreeShape& shape) { return std::make_unique<DartChain>(shape); }

}  // namespace kanegen::bench
