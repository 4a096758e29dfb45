#pragma once
// The model: constant topology and parameters of a tree of rigid bodies and flexible beams, as read
// from a model file (models/README.md documents every key). SI units throughout.
//
// Numbering (paper Sec. II): bodies are numbered 1..N away from body 1, the only body whose joint
// parent is the ground (body 0, the inertial frame R). `Model::bodies` is stored in that order:
// bodies[k-1] is body k, and every body's parent has a smaller number. The file's order is kept in
// `Body::file_index` so messages can name the body as the user wrote it.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kanegen/model/source_location.hpp"

namespace kanegen {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// ---------------------------------------------------------------------------------------------
// Prescribed motions: a profile q(t) with exact first and second derivatives.
enum class ProfileType {
  Constant,    // q = value
  SmoothRamp,  // paper eqs. 49-51, 53: q0 + (q1-q0)/T (tau - T/(2 pi) sin(2 pi tau/T)), tau = t - t0
  SpinUp,      // paper eq. 52: rate rises smoothly from 0 to `rate` over T; q0 at t0
  Polynomial,  // q = sum_i c_i (t - t0)^i
  Sine,        // q = offset + amplitude sin(omega (t - t0) + phase)
};

struct Profile {
  std::string name;
  ProfileType type = ProfileType::Constant;
  // Parameters; which ones are used depends on `type` (see models/README.md).
  double value = 0.0;                 // Constant
  double q0 = 0.0, q1 = 0.0;          // SmoothRamp: start and end values; SpinUp: q0 start angle
  double duration = 0.0;              // SmoothRamp, SpinUp: T > 0
  double rate = 0.0;                  // SpinUp: final rate (rad/s or m/s)
  double t0 = 0.0;                    // all but Constant: start time
  std::vector<double> coefficients;   // Polynomial
  double offset = 0.0, amplitude = 0.0, omega = 0.0, phase = 0.0;  // Sine
  SourceLocation where;
};

// Value and exact derivatives of a profile at time t (runtime/src/model/profile.cpp).
struct ProfileSample {
  double q = 0.0, qd = 0.0, qdd = 0.0;
};
ProfileSample evaluate(const Profile& p, double t);

// ---------------------------------------------------------------------------------------------
// Joints: 3 rotations about the axes n1, n2, n3 of n^{k*} and 3 translations along them.
enum class DofMode { Free, Locked, Prescribed };

const char* to_string(DofMode m);  // "free", "locked", "prescribed"

struct DofSpec {
  DofMode mode = DofMode::Locked;
  double initial = 0.0;       // Free: initial value; Locked: the constant value it is locked at
  double initial_rate = 0.0;  // Free: initial rate
  std::string profile;        // Prescribed: name of the profile (the scenario may rebind it)
  SourceLocation where;
};

struct Joint {
  std::string name;
  std::string parent;  // body name, or "ground"
  std::string child;   // body name
  // Connection point O_k* on the parent: for a rigid parent (or ground) a point in the parent's
  // frame; for a beam parent, the arc length s along its centroidal axis (0 <= s <= length).
  Vec3 position = Vec3::Zero();
  double arc_length = 0.0;
  bool on_beam = false;  // true when the parent is a beam and arc_length is used
  // Orientation of n^{k*} relative to the parent's frame at the connection point (the parent's
  // local, deformed frame there for a beam): columns are n^{k*}_1..3 in parent components.
  Mat3 R_PJ = Mat3::Identity();
  // Rotation sequence: the rotational DOFs are applied in this order of axes (body-fixed,
  // intrinsic), e.g. {0,1,2} = about n1, then the new n2, then the new n3. With all three
  // rotations free the joint uses Euler parameters instead and this order only sets the meaning
  // of the initial angles.
  std::array<int, 3> rotation_order{0, 1, 2};
  std::array<DofSpec, 3> rotation;     // r1, r2, r3
  std::array<DofSpec, 3> translation;  // t1, t2, t3
  SourceLocation where;
};

// ---------------------------------------------------------------------------------------------
// Bodies.
enum class BodyKind { Rigid, Beam };
enum class BeamMassModel { Lumped, Consistent };  // Lumped: the paper's mass at element centres
// Static attachment modes added to a beam's eigenmodes (component mode synthesis): none, at the
// connection points of its children, or there and at the points of the loads acting on it.
enum class AttachmentModes { None, Children, ChildrenAndLoads };

struct BeamSegment {
  double length = 0.0;  // m
  double E = 0.0;       // Young's modulus, N/m^2
  double G = 0.0;       // shear modulus, N/m^2
  double rho = 0.0;     // density, kg/m^3
  double A = 0.0;       // area, m^2
  double I2 = 0.0;      // second moment of area about n2 (bending in the n1-n3 plane), m^4
  double I3 = 0.0;      // second moment of area about n3 (bending in the n1-n2 plane), m^4
  double J = 0.0;       // torsion constant, m^4
  double k2 = 0.0;      // shear form factor for shear along n2 (shear area A/k2); 0 = no shear
  double k3 = 0.0;      // shear form factor for shear along n3 (shear area A/k3); 0 = no shear
  int elements = 1;     // finite elements in this segment
  SourceLocation where;
};

// Whether a beam's kept axial modal coordinates are states (Dynamic) or follow their instantaneous
// equilibrium under the membrane and inertia loads (QuasiStatic: no axial frequency in the ODE;
// engine/quasi_static_axial.hpp, docs/numerics.md).
enum class AxialDynamics { Dynamic, QuasiStatic };

// Modes kept per family (formulation note 3.3).
struct ModeCounts {
  int axial = 0;      // u1
  int torsion = 0;    // theta1
  int bending12 = 0;  // bending in the n1-n2 plane: u2, theta3
  int bending13 = 0;  // bending in the n1-n3 plane: u3, theta2
  int total() const { return axial + torsion + bending12 + bending13; }
};

struct NamedPoint {
  std::string name;
  Vec3 position = Vec3::Zero();  // rigid body: in the body frame; beam: (s, 0, 0)
  SourceLocation where;
};

struct Body {
  std::string name;
  BodyKind kind = BodyKind::Rigid;
  int file_index = 0;  // position in the file's `bodies` list (0-based)
  // Rigid: the body frame n^k has its origin at the joint point O_k.
  double mass = 0.0;
  Vec3 com = Vec3::Zero();            // centre of mass in n^k
  Mat3 inertia = Mat3::Zero();        // about the centre of mass, n^k components
  // Beam: n^k at the root (x = 0), n1 along the centroidal axis, n2, n3 principal axes.
  std::vector<BeamSegment> segments;
  ModeCounts modes;
  BeamMassModel mass_model = BeamMassModel::Lumped;
  double modal_damping = 0.0;  // damping ratio applied to every kept mode (0 = none)
  AttachmentModes attachment_modes = AttachmentModes::Children;
  AxialDynamics axial_dynamics = AxialDynamics::Dynamic;
  // Arc lengths where the attachment modes apply their unit loads, filled by the loader from the
  // children's joints (and the loads); duplicates are harmless (the beam layer drops dependent
  // shapes).
  std::vector<double> attachment_points;
  std::vector<NamedPoint> points;
  SourceLocation where;

  bool is_beam() const { return kind == BodyKind::Beam; }
  double beam_length() const;  // sum of segment lengths (0 for rigid)
};

// ---------------------------------------------------------------------------------------------
// Forces.
enum class LoadKind { Force, Torque };
enum class LoadFrame { World, Body };

struct Load {
  std::string name;
  LoadKind kind = LoadKind::Force;
  std::string body;
  Vec3 point = Vec3::Zero();  // application point in the body frame (beam: (s,0,0) moves with it)
  LoadFrame frame = LoadFrame::World;
  Vec3 value = Vec3::Zero();  // N or N m
  std::string profile;        // optional: the value is multiplied by this profile's q(t)
  SourceLocation where;
};

// ---------------------------------------------------------------------------------------------
// Sensors: named outputs.
enum class SensorKind {
  Deflection,  // u1, u2, u3 of a beam at arc length s, in its body frame (outputs NAME.u1 ...)
  Position,    // position of a body point in the world frame (NAME.x, NAME.y, NAME.z)
};

struct Sensor {
  std::string name;
  SensorKind kind = SensorKind::Deflection;
  std::string body;
  double arc_length = 0.0;    // Deflection; default: the beam's tip
  Vec3 point = Vec3::Zero();  // Position
  SourceLocation where;
};

// ---------------------------------------------------------------------------------------------
// Membrane (axial-bending) part of the strain energy behind geometric stiffening.
enum class MembraneEnergy {
  // The exact membrane energy with the axial modes that are not kept condensed out (they are stiff
  // and follow quasi-statically): 1/2 sum_r k_r (eta_r + eta^T G_r eta / (2 k_r))^2 over the kept
  // axial modes r. Bounded below, energy-consistent, and accurate with few axial modes.
  Condensed,
  // U_e = EA/(2L) (du + s/2)^2 per element, s = e_b^T Gbar_e e_b: the complete membrane energy with
  // the element's axial strain constant. Its cubic part is the paper's U^G (eq. B3); the quartic
  // part keeps the energy bounded below. Exact with all axial modes kept; with few, the part of
  // the foreshortening they cannot follow acts as a spurious tension (over-stiff).
  Full,
  // Only the paper's cubic U^G (quartic terms neglected, Appendix B), with the energy-consistent
  // reaction on the axial coordinates. Unbounded below: the foreshortening of a bent slender beam
  // compresses it and buckles it at a few per cent of deflection (see docs/).
  Cubic,
};

struct Options {
  bool geometric_stiffening = true;
  MembraneEnergy membrane = MembraneEnergy::Condensed;
};

struct Scenario {
  std::string name;
  std::map<std::string, Profile> profiles;  // rebinds profiles by name for this scenario
  // Unset entries take the run's defaults (SimulationOptions, scenario_options() in the engine).
  std::optional<double> t_end;              // s
  std::optional<double> output_dt;          // s
  std::optional<bool> geometric_stiffening; // overrides Options when set
  std::string integrator;                   // empty: the default
  std::optional<double> rtol, atol;
  SourceLocation where;
};

// Tree array of the paper: gamma[i][k] = Gamma^i(k) for k = 1..N (index 0 unused), H[k] = H(k).
struct TreeArray {
  int n = 0;
  std::vector<int> parent;               // parent[k] = Gamma^1(k), 0 for body 1
  std::vector<std::vector<int>> gamma;   // gamma[i][k], i = 0..max H, 0 past the root
  std::vector<int> H;                    // H[k]: largest h with Gamma^h(k) != 0
  std::vector<std::vector<int>> children;
  std::vector<int> path(int k) const;    // k, Gamma^1(k), ..., Gamma^{H(k)}(k)
};
TreeArray make_tree_array(const std::vector<int>& parent);  // parent[k] for k=1..N, index 0 unused

struct Model {
  std::string name;
  std::string file;            // path the model was read from
  std::string content_hash;    // SHA-256 of the file's bytes (hex), for generated-code banners
  Vec3 gravity = Vec3::Zero();
  std::vector<Body> bodies;    // in paper order: bodies[k-1] is body k
  std::vector<Joint> joints;   // joints[k-1] connects body k to its parent
  std::map<std::string, Profile> profiles;
  std::vector<Load> loads;
  std::vector<Sensor> sensors;
  Options options;
  std::vector<Scenario> scenarios;
  TreeArray tree;
  bool renumbered = false;     // true when paper order differs from the file's order
  // Input that is valid but probably not what was meant, as "file:line:column: key.path: what"; the
  // loader never prints (the command line writes these to stderr).
  std::vector<std::string> warnings;

  int body_number(const std::string& name) const;  // 1..N, 0 for "ground", -1 if unknown
  const Scenario* scenario(const std::string& name) const;
};

}  // namespace kanegen
