#pragma once
// A peer's own model of a tree of chain_spec.hpp, behind one small interface so that the check
// and the benchmarks treat MuJoCo, DART and Simbody alike. Each call sets the whole state first, so
// no peer can serve a cached result; the virtual call costs nanoseconds against microseconds.
#include <memory>
#include <string>
#include <vector>

#include "chain_spec.hpp"

namespace kanegen::bench {

class ChainPeer {
 public:
  virtual ~ChainPeer() = default;
  virtual const char* name() const = 0;
  virtual int links() const = 0;
  // Full forward dynamics at (q, qd): joint accelerations, read by accelerations().
  virtual void forward(const double* q, const double* qd) = 0;
  // Joint-space mass matrix at q, read by mass_matrix_row_major().
  virtual void mass_matrix(const double* q) = 0;
  virtual void accelerations(double* qdd) const = 0;
  virtual void mass_matrix_row_major(double* M) const = 0;
};

#ifdef KANEGEN_HAVE_MUJOCO
// MJCF from a string: nested bodies, hinge about y, inertial element (no geoms, so no contacts).
std::unique_ptr<ChainPeer> make_mujoco_chain(const TreeShape& shape);
#endif
#ifdef KANEGEN_HAVE_DART
// DART Skeleton of RevoluteJoint/BodyNode pairs, built through the API.
std::unique_ptr<ChainPeer> make_dart_chain(const TreeShape& shape);
#endif
#ifdef KANEGEN_HAVE_SIMBODY
// Simbody MobilizedBody::Pin chain (the pin's z axis turned onto the parent's y axis).
std::unique_ptr<ChainPeer> make_simbody_chain(const TreeShape& shape);
#endif

// Every peer this build has, in a fixed order (MuJoCo, DART, Simbody).
std::vector<std::unique_ptr<ChainPeer>> make_peers(const TreeShape& shape);
// The peers this build lacks, for the message that says they were skipped.
std::vector<std::string> missing_peers();

}  // namespace kanegen::bench
