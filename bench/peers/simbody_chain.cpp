// Simbody: the chain as MobilizedBody::Pin bodies. Compiled without NDEBUG (bench/peers/CMakeLists.txt).
#include <Simbody.h>

#include <memory>
#include <vector>

#include "chain_spec.hpp"
#include "peer.hpp"

namespace kanegen::bench {

namespace {

class SimbodyChain final : public ChainPeer {
 public:
  explicit SimbodyChain(const TreeShape& shape)
      : links_(shape.links), matter_(system_), forces_(system_),
        gravity_(forces_, matter_, SimTK::Vec3(0, 0, ChainSpec::kGravityZ)), M_(shape.links, shape.links) {
    using namespace SimTK;
    // MassProperties take the inertia about the body origin: shift the central moments there.
    const Vec3 com(ChainSpec::kCom, 0, 0);
    const Inertia central(ChainSpec::kIxx, ChainSpec::kIyy, ChainSpec::kIzz);
    const Body::Rigid body(MassProperties(ChainSpec::kMass, com, central.shiftFromMassCenter(-com, ChainSpec::kMass)));
    // A pin turns about the common z axis of its frames F (on the parent) and M (on the child);
    // Rx(-pi/2) carries z onto y, so the pin turns about the parent's y axis, and M = F at zero
    // angle keeps the child aligned with the parent.
    const Rotation z_onto_y(-Pi / 2, XAxis);
    const std::vector<int> parent = shape.parents();
    const std::vector<double> offset = shape.offsets();
    std::vector<MobilizedBody> mobod(parent.size());
    mobod[0] = matter_.Ground();
    for (int k = 1; k <= links_; ++k) {
      const Vec3 at(offset[static_cast<size_t>(k)], 0, 0);
      mobod[static_cast<size_t>(k)] = MobilizedBody::Pin(mobod[static_cast<size_t>(parent[static_cast<size_t>(k)])],
                                                         Transform(z_onto_y, at), body, Transform(z_onto_y, Vec3(0)));
    }
    system_.realizeTopology();
    state_ = system_.getDefaultState();
  }
  const char* name() const override { return "simbody"; }
  int links() const override { return links_; }
  // Setting q and u invalidates the position and velocity stages: each call realizes them again.
  void forward(const double* q, const double* qd) override {
    SimTK::Vector& Q = state_.updQ();
    for (int i = 0; i < links_; ++i) Q[i] = q[i];
    SimTK::Vector& U = state_.updU();
    for (int i = 0; i < links_; ++i) U[i] = qd[i];
    system_.realize(state_, SimTK::Stage::Acceleration);
  }
  void mass_matrix(const double* q) override {
    SimTK::Vector& Q = state_.updQ();
    for (int i = 0; i < links_; ++i) Q[i] = q[i];
    system_.realize(state_, SimTK::Stage::Position);
    matter_.calcM(state_, M_);
  }
  void accelerations(double* qdd) const override {
    const SimTK::Vector& udot = state_.getUDot();
    for (int i = 0; i < links_; ++i) qdd[i] = udot[i];
  }
  void mass_matrix_row_major(double* M) const override {
    for (int i = 0; i < links_; ++i)
      for (int j = 0; j < links_; ++j) M[i * links_ + j] = M_(i, j);
  }

 private:
  int links_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::Force::UniformGravity gravity_;
  SimTK::State state_;
  SimTK::Matrix M_;
};

}  // namespace

std::unique_ptr<ChainPeer> make_simbody_chain(const TreeShape& shape) { return std::make_unique<SimbodyChain>(shape); }

}  // namespace kanegen::bench
