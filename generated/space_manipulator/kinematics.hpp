// GENERATED FILE: do not edit. Regenerate with `python3 -m kanegen_gen generate` (generator/README.md).
// Model: space_manipulator
// Model content hash (SHA-256): 2b1b0102d19b054fe57209066b386e14f2c62da25f58afd9661d88124fd39995
// Generator: kanegen_gen 0.1.0, sympy 1.11.1
// Operations (sympy.count_ops after CSE): kinematics 100 (before CSE 169), dynamics 1532
//
// Kinematics and partial velocities of every body, specialised for this model: the recursion of
// runtime/src/engine/multibody_eval.cpp unrolled at generation time (same conventions, world
// components). Numeric model data (connection-point shapes, profiles) is read at run time from the
// MultibodyModel given to the constructor, which checks that it has the structure generated for.
#pragma once
#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "kanegen/engine/dual.hpp"
#include "kanegen/engine/multibody.hpp"

namespace kanegen::generated::space_manipulator {

constexpr int kBodies = 3;
constexpr int kNq = 9;
constexpr int kNu = 12;
constexpr int kNy = 9;
constexpr int kNp = 3;
constexpr int kMaxJointSpeeds = 1;  // at least 1
constexpr int kMaxParentModes = 1;  // at least 1
constexpr const char* kModelName = "space_manipulator";
constexpr const char* kContentHash = "2b1b0102d19b054fe57209066b386e14f2c62da25f58afd9661d88124fd39995";

// Per body (index k-1), as in MultibodyData. T: double, or kanegen::Dual for the exact Jacobian
// (values and one directional derivative).
template <class T>
struct KinematicsT {
  Eigen::Matrix<T, kNu, 1> u;  // extended speeds (free from y, prescribed from profiles)
  Eigen::Matrix<T, kNp, 1> ud_p;  // prescribed accelerations
  std::array<Eigen::Matrix<T, 3, 3>, kBodies> R_WB;
  std::array<Eigen::Matrix<T, 3, 1>, kBodies> p_WBo, w_WB, v_WBo, a_bias, alpha_bias;
  // The composite recursion's inputs (MultibodyData::ParentMap, body components): S, the joint's
  // own columns in extended-speed order; R_BP, p_PoBo_P and Tm for bodies with a parent.
  std::array<Eigen::Matrix<T, 6, kMaxJointSpeeds>, kBodies> S;
  std::array<Eigen::Matrix<T, 3, 3>, kBodies> R_BP;
  std::array<Eigen::Matrix<T, 3, 1>, kBodies> p_PoBo_P;
  std::array<Eigen::Matrix<T, 6, kMaxParentModes>, kBodies> Tm;
};
using Kinematics = KinematicsT<double>;

class GeneratedModel;

// evaluate()'s workspace for the composite recursion: per body (index k-1) M_k's upper triangle and
// its generalized forces gen_k, to which each child adds its composite. Each body's part of
// evaluate() is a function of its own (dynamics_impl.hpp); these are what passes between them.
template <class T>
struct CompositeT {
  Eigen::Matrix<T, 6, 6> Mk0;
  Eigen::Matrix<T, 6, 1> gen0;
  Eigen::Matrix<T, 6, 6> Mk1;
  Eigen::Matrix<T, 6, 1> gen1;
  Eigen::Matrix<T, 15, 15> Mk2;
  Eigen::Matrix<T, 15, 1> gen2;
};

// Kane's equations over the extended speeds and the reduced system, as in MultibodyData.
template <class T>
struct DynamicsT {
  // Fixed-size: nothing to size. B's entries that the assembly never writes are zero from here on: evaluate()
  // assigns every other entry of its upper triangle on every call (none is accumulated, none is written only
  // under an option) and mirrors it, so it does not clear B each time (183 instructions a call for the
  // manipulator's 12 x 12, 1.4 % of its spin-up). b likewise, where evaluate() copies only the entries the
  // assembly writes. tests/test_generated.cpp checks a used workspace against a fresh one.
  explicit DynamicsT(const GeneratedModel&) {
    B.setZero();
    b.setZero();
  }
  KinematicsT<T> kin;
  CompositeT<T> composite;
  Eigen::Matrix<T, kNu, kNu> B;
  Eigen::Matrix<T, kNu, 1> F;
  Eigen::Matrix<T, kNy, kNy> b;
  Eigen::Matrix<T, kNy, 1> f;
  T kinetic = 0, strain = 0, potential = 0, power_damping = 0, power_loads = 0;
};
using Dynamics = DynamicsT<double>;
using DualDynamics = DynamicsT<Dual>;

class GeneratedModel {
 public:
  static constexpr int kStateNq = kNq, kStateNy = kNy;  // for code templated on the model
  // Throws std::invalid_argument if `mb` does not have the structure this code was generated for.
  // `mb` must outlive this object.
  explicit GeneratedModel(const MultibodyModel& mb);

  // R_WB, p_WBo, w_WB, v_WBo, bias accelerations and the composite inputs of every body at
  // (t, q, y). Allocates nothing. Instantiated (kinematics.cpp) for T = double and T = Dual.
  template <class T>
  void kinematics(double t, const T* q, const T* y, KinematicsT<T>& out) const;

  // Kinematics, then B, F, the reduced b, f and the energies, as kanegen::evaluate (composite
  // method) with the same options. Allocates nothing. With T = Dual, q and y carry a direction and
  // every result its derivative along it. Instantiated for double (dynamics.cpp) and Dual (dynamics_dual.cpp).
  template <class T>
  void evaluate(double t, const T* q, const T* y, const EvalOptions& opt, DynamicsT<T>& out) const;

  const MultibodyModel& model() const { return mb_; }

  // b's structural pattern (1: the assembly above can write the entry; symmetric). The entries it
  // cannot write stay zero, so the solve of b y' = f factorises over this pattern only
  // (kanegen/engine/sparse_ldlt.hpp: the elimination order and fill are worked out at compile time).
  static constexpr std::array<std::array<bool, kNy>, kNy> kMassPattern{{
      {{1, 0, 0, 0, 0, 0, 0, 0, 0}},
      {{0, 1, 0, 0, 0, 0, 0, 0, 0}},
      {{0, 0, 1, 0, 0, 0, 0, 0, 0}},
      {{0, 0, 0, 1, 0, 0, 0, 0, 0}},
      {{0, 0, 0, 0, 1, 0, 0, 0, 0}},
      {{0, 0, 0, 0, 0, 1, 0, 0, 0}},
      {{0, 0, 0, 0, 0, 0, 1, 0, 0}},
      {{0, 0, 0, 0, 0, 0, 0, 1, 0}},
      {{0, 0, 0, 0, 0, 0, 0, 0, 1}},
  }};

  // Whether b is the same at every state, time and option: its entries are the inertia invariants'
  // alone (generator/kanegen_gen/dynamics.py, constant_mass()). GeneratedEvaluator factorises it once.
  static constexpr bool kConstantMass = true;

  // The membrane guess's products of quasi-static axial coordinates (Evaluator::membrane_products()):
  // for beam `body`'s j-th axial mode, eta^T G_j eta, eta'^T G_j eta and G_j eta on G_j's rows, unrolled
  // over G_j's pattern (body 3). Defined in dynamics.cpp.
  bool membrane_products(int body, const double* eta, const double* etad, double* eta_G_eta, double* etad_G_eta,
                         double* G_eta) const;

  // kanegen::prescribed_forces() (evaluator.hpp) on an evaluation `d` and its y': lambda_p = B_py y' +
  // B_pp u'_p - F_p into lambda (np = 3) and its power, over the entries of B the recursion
  // writes, each sum in the runtime's order. Defined in dynamics.cpp.
  static double prescribed_forces(const DynamicsT<double>& d, const double* ydot, double* lambda);

  // The LDL^T of b over kMassPattern (kanegen/engine/emitted_ldlt.hpp runs it; planned by
  // generator/kanegen_gen/ldlt.py): minimum-degree order, 0 entries of L (0 of them fill),
  // 18 operations to factorise and solve, straight-line. Defined in dynamics.cpp.
  struct MassLdltKernel {
    static constexpr int kN = kNy, kStored = 9, kOperations = 18;
    static constexpr std::array<int, kNy> kOrder{8, 7, 6, 5, 4, 3, 2, 1, 0};
    static void factor(const double* b, double* out, double* inv_d);
    static double finite_probe(const double* b);
    static void solve(const double* a, const double* inv_d, double* x);
  };

  // The speeds that quasi-static axial coordinates hold when every beam's are quasi-static (its axial
  // modes, beam by beam: QuasiStaticAxial's order), and the LDL^T of b with them held (Evaluator::
  // solve_holding()), planned on kMassPattern with their rows and columns cleared to the diagonal: the
  // held speeds are eliminated alone, and no operation multiplies a cleared entry.
  static constexpr int kHeldCount = 2;
  static constexpr std::array<int, kHeldCount> kHeldSpeeds{0, 1};
  // 0 entries of L (0 of them fill), 18 operations, straight-line. Defined in dynamics.cpp.
  struct HeldLdltKernel {
    static constexpr int kN = kNy, kStored = 9, kOperations = 18;
    static constexpr std::array<int, kNy> kOrder{8, 7, 6, 5, 4, 3, 2, 1, 0};
    static void factor(const double* b, double* out, double* inv_d);
    static double finite_probe(const double* b);
    static void solve(const double* a, const double* inv_d, double* x);
  };

 private:
  const MultibodyModel& mb_;
  // The inertia invariants' entries that the bodies' steps read (pk, body by body), copied from the model at
  // construction, as their zero patterns are checked then: contiguous, where the invariants' blocks are apart
  // (X2 of 16 modes alone is 256 3 x 3 blocks) and each read follows a pointer or two.
  std::array<double, 231> inertia_pack_{};
  // The G_j of the beams whose modes share one pattern, mode-innermost (membrane_products()), copied from the
  // model at construction, as the zero patterns are checked then.
  std::array<double, 36> membrane_pack_{};
};

}  // namespace kanegen::generated::space_manipulator
