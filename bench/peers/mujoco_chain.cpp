// MuJoCo: the chain as an MJCF string, loaded through MuJoCo's virtual file system.
#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "chain_spec.hpp"
#include "peer.hpp"

namespace kanegen::bench {

namespace {

// Nested bodies, each with a hinge about its (= the parent's, at zero angle) y axis at its origin
// and an explicit inertial element; no geoms, so no collision or contact work in mj_forward.
// Armature, damping and friction stay at MuJoCo's defaults of zero.
// Body k and, nested in it, its children (the depth-first numbering is MuJoCo's body order).
void body_mjcf(std::ostringstream& x, const std::vector<int>& parent, const std::vector<double>& offset, int k) {
  x << "<body name=\"link" << k << "\" pos=\"" << offset[static_cast<size_t>(k)] << " 0 0\">\n"
    << "  <joint name=\"joint" << k << "\" type=\"hinge\" axis=\"0 1 0\" pos=\"0 0 0\"/>\n"
    << "  <inertial pos=\"" << ChainSpec::kCom << " 0 0\" mass=\"" << ChainSpec::kMass << "\" diaginertia=\""
    << ChainSpec::kIxx << " " << ChainSpec::kIyy << " " << ChainSpec::kIzz << "\"/>\n";
  for (size_t c = 1; c < parent.size(); ++c)
    if (parent[c] == k) body_mjcf(x, parent, offset, static_cast<int>(c));
  x << "</body>\n";
}

std::string chain_mjcf(const TreeShape& shape) {
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model=\"" << shape.name() << "\">\n"
    << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
    << "  <option gravity=\"0 0 " << ChainSpec::kGravityZ << "\"/>\n"
    << "  <worldbody>\n";
  body_mjcf(x, shape.parents(), shape.offsets(), 1);
  x << "  </worldbody>\n</mujoco>\n";
  return x.str();
}

class MujocoChain final : public ChainPeer {
 public:
  explicit MujocoChain(const TreeShape& shape)
      : links_(shape.links), M_(static_cast<size_t>(shape.links * shape.links)) {
    const std::string xml = chain_mjcf(shape);
    auto vfs = std::make_unique<mjVFS>();  // about 2 MB: not on the stack
    mj_defaultVFS(vfs.get());
    const char* file = "chain.xml";
    if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(xml.size())) != 0)
      throw std::runtime_error("MuJoCo: cannot make the in-memory model file");
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), file)], xml.data(), xml.size());
    char error[1000] = "";
    model_ = mj_loadXML(file, vfs.get(), error, sizeof error);
    mj_deleteVFS(vfs.get());
    if (!model_) throw std::runtime_error(std::string("MuJoCo: the chain's MJCF does not load: ") + error);
    if (model_->nv != links_) throw std::runtime_error("MuJoCo: the chain has the wrong number of DOFs");
    data_ = mj_makeData(model_);
  }
  ~MujocoChain() override {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }
  MujocoChain(const MujocoChain&) = delete;
  MujocoChain& operator=(const MujocoChain&) = delete;

  const char* name() const override { return "mujoco"; }
  int links() const override { return links_; }
  void forward(const double* q, const double* qd) override {
    set_state(q, qd);
    mj_forward(model_, data_);
  }
  // The position stages that form qM (mj_crb needs the composite inertias of mj_comPos), then the
  // dense copy of MuJoCo's sparse qM.
  void mass_matrix(const double* q) override {
    set_state(q, nullptr);
    mj_kinematics(model_, data_);
    mj_comPos(model_, data_);
    mj_crb(model_, data_);
    mj_fullM(model_, M_.data(), data_->qM);
  }
  void accelerations(double* qdd) const override {
    for (int i = 0; i < links_; ++i) qdd[i] = data_->qacc[i];
  }
  void mass_matrix_row_major(double* M) const override {
    for (int i = 0; i < links_ * links_; ++i) M[i] = M_[static_cast<size_t>(i)];
  }

 private:
  void set_state(const double* q, const double* qd) {
    for (int i = 0; i < links_; ++i) data_->qpos[i] = q[i];
    if (qd)
      for (int i = 0; i < links_; ++i) data_->qvel[i] = qd[i];
  }
  int links_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  std::vector<mjtNum> M_;
};

}  // namespace

std::unique_ptr<ChainPeer> make_mujoco_chain(const TreeShape& shape) { return std::make_unique<MujocoChain>(shape); }

}  // namespace kanegen::bench
