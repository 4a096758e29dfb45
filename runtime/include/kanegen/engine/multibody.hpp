#pragma once
// The generic engine: partial velocities, b and f of Kane's equations (paper Secs. III-IV) for any
// tree of rigid bodies and beams, formed at run time. Pinocchio-style split: MultibodyModel holds
// constant topology and parameters (built once from a Model), MultibodyData the workspaces.
//
// Speeds. Every joint DOF that is not locked is an "extended speed" u_j: free ones are the
// generalized speeds y of Kane's equations, prescribed ones are known functions of time. The
// extended order follows the paper, eq. 11: all rotational speeds (body 1..N), all translational
// speeds, all modal speeds. Kane's equations are formed over all extended speeds,
//     B u' = F,
// then split: b = B_yy, f = F_y - B_yp u'_p (known), and the actuator forces at prescribed DOFs
// are lambda_p = B_py y' + B_pp u'_p - F_p (generalized forces the joints must supply).
//
// Rotations. A joint with three free rotations uses Euler parameters (4 coordinates, speeds =
// omega-hat components in n^{k*}, paper eq. 3). Any other joint is a body-fixed sequence of
// elementary rotations about its n^{k*} axes, each free (coordinate = angle, speed = angle rate),
// prescribed (profile) or locked (constant angle).
//
// Element rotary inertia. The paper writes the element's inertia torque as Euler's equation with
// omega^{ki}. With the element's rotation theta = psi eta linearised, that is not the derivative of
// an angular momentum, and energy is not conserved. We model the element's cross-section as a
// pseudo-rigid slab whose points move with angular velocity Omega = omega^k + psi eta' about its
// mass centre, with the inertia fixed in n^k; the exact inertia torque of that particle system is
//     tau = J Omega'_(n^k) - Omega x (Q omega^k),   Q = tr(J)/2 1 - J,
// which equals Euler's equation for a rigid body (Omega = omega^k) and conserves T exactly.
//
// Connection point on a flexible parent (paper eqs. 14, 28, 29). Its offset is s n1 + phi* eta and
// its small rotation theta* = psi* eta is applied as the exact rotation Rx(t1) Ry(t2) Rz(t3),
// whose angular velocity E(theta*) psi* eta' reduces to the paper's psi* eta' to first order and
// keeps every child velocity the exact derivative of its position (formulation note 3.1).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kanegen/beam/modal_data.hpp"
#include "kanegen/engine/body_inertia.hpp"
#include "kanegen/model/model.hpp"

namespace kanegen {

enum class SpeedKind { Rotation, Translation, Modal };

struct SpeedInfo {
  std::string name;   // e.g. "hub_joint.r3", "blade.eta3"
  SpeedKind kind = SpeedKind::Rotation;
  int body = 0;       // 1..N
  bool prescribed = false;
  int index_in_set = 0;  // index in y (free) or in the prescribed set
};

// One elementary rotation of a joint's angle sequence.
struct JointAngle {
  int axis = 0;            // 0, 1, 2: about n1, n2, n3 (of the frame rotated by the earlier angles)
  DofMode mode = DofMode::Locked;
  double locked_value = 0.0;
  int coord = -1;          // index in q (free)
  int speed = -1;          // extended speed index (free or prescribed)
  const Profile* profile = nullptr;
  std::string name;
};

struct JointTranslation {
  int axis = 0;
  DofMode mode = DofMode::Locked;
  double locked_value = 0.0;
  int coord = -1;
  int speed = -1;
  const Profile* profile = nullptr;
  std::string name;
};

struct BodyModel {
  std::string name;
  int parent = 0;                 // 0 = ground
  bool flexible = false;
  // Joint.
  bool quaternion = false;        // three free rotations: Euler parameters
  int quat_coord = -1;            // first of 4 coordinates (scalar first) when quaternion
  int quat_speed = -1;            // first of 3 extended speeds (omega-hat in n^{k*})
  std::vector<JointAngle> angles; // in sequence order, when not quaternion
  std::vector<JointTranslation> translations;
  Vec3 joint_position = Vec3::Zero();  // O_k* in the parent frame (rigid parent / ground)
  double joint_arc_length = 0.0;       // O_k* on a beam parent
  bool joint_on_beam = false;
  ShapeAt joint_shape;                 // phi*, psi* of the parent at O_k* (paper A9, A10)
  Mat3 R_PJ = Mat3::Identity();
  // The joint's extended speeds (free or prescribed): translations, then rotations, each in its
  // order; the columns of MultibodyData::joint_S.
  std::vector<int> joint_speeds;
  // Mass.
  std::vector<MassPoint> points;  // beam: modal data points; rigid: one point at the com
  std::vector<Mat3> point_Q;      // Q = tr(J)/2 1 - J of each point (slab second moments)
  int n_modes = 0;
  int modal_coord = -1;           // first modal coordinate in q
  int modal_speed = -1;           // first modal extended speed
  std::shared_ptr<const BeamModalData> modal;  // null for rigid bodies
  std::shared_ptr<const BodyInvariants> invariants;  // the same mass points, integrated once
};

// Energies and powers at an evaluated state (the power of the prescribed motion needs y' and is
// the simulation driver's: prescribed_forces() in evaluator.hpp).
struct Energies {
  double kinetic = 0, strain = 0, potential = 0;
  double power_loads = 0;    // power of the applied loads
  double power_damping = 0;  // power of the modal damping forces (<= 0)
};

struct MultibodyModel {
  std::string name;
  std::vector<BodyModel> bodies;  // bodies[k-1] is body k
  Vec3 gravity = Vec3::Zero();
  bool geometric_stiffening = true;
  int nq = 0;                     // coordinates (free angles, quaternions, translations, modal)
  int nu = 0;                     // extended speeds (free + prescribed)
  int ny = 0;                     // free speeds
  int np = 0;                     // prescribed speeds
  std::vector<SpeedInfo> speeds;  // size nu, extended order
  std::vector<int> free_speeds;   // extended indices of y, in order
  std::vector<int> prescribed_speeds;
  std::vector<std::string> coord_names;  // size nq
  Eigen::VectorXd q0, y0;         // initial state from the model file
  struct ResolvedLoad {
    int body = 0;
    LoadKind kind = LoadKind::Force;
    LoadFrame frame = LoadFrame::World;
    Vec3 point = Vec3::Zero();    // body frame, undeformed
    ShapeAt shape;                // beam body: phi, psi at the point
    Vec3 value = Vec3::Zero();
    const Profile* profile = nullptr;
  };
  std::vector<ResolvedLoad> loads;
  struct ResolvedSensor {
    std::string name;
    SensorKind kind = SensorKind::Deflection;
    int body = 0;
    Vec3 point = Vec3::Zero();  // Position: body frame, undeformed ((s,0,0) on a beam)
    ShapeAt shape;              // beam body: phi, psi at the point
  };
  std::vector<ResolvedSensor> sensors;
  const Model* source = nullptr;  // the model this was built from (must outlive it)
};

// Builds the engine model. The model's profiles are referenced, so `m` must outlive the result.
MultibodyModel build_multibody(const Model& m);

// Workspace: everything an evaluation writes. Sized once; evaluation allocates nothing.
struct MultibodyData {
  explicit MultibodyData(const MultibodyModel& model);
  int nu = 0;
  Eigen::VectorXd u;      // extended speeds (free from y, prescribed from profiles)
  Eigen::VectorXd ud_p;   // prescribed accelerations
  // Per body (index k-1), world components.
  std::vector<Mat3> R_WB;        // n^k -> n^0
  std::vector<Vec3> p_WBo;       // origin O_k
  std::vector<Vec3> w_WB, v_WBo; // angular velocity, origin velocity
  std::vector<Vec3> a_bias, alpha_bias;  // accelerations with u' = 0
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> W, V;  // partial (angular) velocities, 3 x nu:
                                                               // formed by the per-body methods only
  // Results over extended speeds.
  Eigen::MatrixXd B;      // nu x nu generalized mass
  Eigen::VectorXd F;      // nu: active - stiffness - velocity-dependent inertia forces
  // Reduced system.
  Eigen::MatrixXd b;      // ny x ny
  Eigen::VectorXd f;      // ny
  Energies energies;      // at the evaluated state
  // Per body: the inertia terms, acc, gen and nu of both invariant-based methods; P (which maps u
  // to (v, omega, eta') in body components) and P^T M for the per-body one.
  std::vector<BodyInertiaTerms> body_terms;
  std::vector<Eigen::MatrixXd> body_P, body_PtM;
  std::vector<Eigen::VectorXd> body_acc, body_force, body_nu;
  // Per body, for the composite method (composite_assembly.cpp), body components. The body's
  // (v, omega) is T (v, omega, eta')_parent + joint_S u_joint, with T = [Q, -Q [r_P x], Tm_v;
  // 0, Q, Tm_w]: Q turns parent into body components, r_P is O_parent -> O_k in the parent's.
  struct ParentMap {
    Mat3 Q = Mat3::Identity();
    Vec3 r_P = Vec3::Zero();
    Eigen::Matrix<double, 6, Eigen::Dynamic> Tm;  // 6 x (parent's modes)
  };
  std::vector<ParentMap> parent_map;
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> joint_S;  // 6 x joint_speeds
  std::vector<Eigen::MatrixXd> composite_M;  // M_k plus the children's composites, (6+M) square
  std::vector<Eigen::VectorXd> composite_F;  // the body's generalized inertia and applied forces, likewise
  Eigen::VectorXd column;                    // scratch: one column of composite_M times a partial
  Eigen::Matrix<double, 6, Eigen::Dynamic> coupling;  // scratch: 6 x (largest modes)
  // Scratch.
  Eigen::Matrix<double, 3, Eigen::Dynamic> Vp, Wp, JWp;
  Eigen::VectorXd eta_scratch, gbar_eta;
};

// How B and F are formed. ElementSums: the paper's sums over every mass point (eqs. 46-48).
// Invariants: per body B += P^T M_k P through the inertia invariants, O(N^3) over a chain.
// Composite: the same M_k assembled by a composite-body recursion (Featherstone's CRBA generalized
// to flexible bodies), O(N * depth). All three give the same numbers to rounding (tested).
enum class KaneMethod { ElementSums, Invariants, Composite };

struct EvalOptions {
  bool geometric_stiffening = true;
  MembraneEnergy membrane = MembraneEnergy::Condensed;
  KaneMethod method = KaneMethod::Composite;
  // Off: Energies::kinetic is left at 0. Integration needs only the powers (the work W' from the
  // loads, dampers and prescribed motion), outputs need the energy; MultibodySystem evaluates with it
  // only for rhs() and output rows, not for the integrator's own calls (ode()). Its cost was 2.5 % of
  // the manipulator's whole simulation (generated engine, arkode-esdirk5).
  bool kinetic_energy = true;
  // Set: every beam that keeps axial modes, as given; unset: each beam's `axial_dynamics` in the
  // model file. The engines always evaluate the full model; only the simulation driver reads this
  // (MultibodySystem::reduce_quasi_static_axial(), engine/quasi_static_axial.hpp).
  std::optional<AxialDynamics> axial_dynamics;
};

// Sets speeds from y and the prescribed profiles at t, then forms kinematics, partial velocities,
// B, F and the reduced b, f, and the energies. q: coordinates, y: free speeds. The generic
// engine's free function; GenericEvaluator (evaluator.hpp) puts it behind the common interface.
void evaluate(const MultibodyModel& model, MultibodyData& data, double t,
              const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& y,
              const EvalOptions& opt);

// Deflection u (body frame) of a beam body at arc length s (sensors).
Vec3 beam_deflection(const MultibodyModel& model, int body, const ShapeAt& shape,
                     const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace kanegen
