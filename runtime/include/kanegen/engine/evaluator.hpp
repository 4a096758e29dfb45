#pragma once
// One evaluation interface for both engines. An Evaluator forms Kane's equations of one model at a
// state, into its own workspace, and solves them (the factorisation is the engine's: fixed size in
// generated code), and exposes the results through an EvaluationView: read-only maps
// onto that workspace, set once when the evaluator is made. The simulation driver, the study, `eval`
// and the sensors read the view, so neither engine copies its results anywhere per call, and the
// choice of engine is made once, by make_evaluator().
//
//   generic:   GenericEvaluator, the run-time tree walk of multibody_eval.cpp (MultibodyData)
//   generated: the code generated for the model file (generated_evaluator.hpp, found in
//              GeneratedRegistry by the file's content hash), fixed-size workspaces
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kanegen/engine/articulated_solve.hpp"
#include "kanegen/engine/dense_ldlt.hpp"
#include "kanegen/engine/kane_solve.hpp"
#include "kanegen/engine/multibody.hpp"

namespace kanegen {

// Which code forms b and f.
enum class Engine { Generic, Generated };
const char* to_string(Engine e);
// "generic" or "generated"; std::invalid_argument for anything else.
Engine engine_from_string(const std::string& name);

// Views of what an evaluation leaves. Valid as long as the evaluator lives; the values are those of
// the last evaluate() call.
struct EvaluationView {
  using VectorView = Eigen::Map<const Eigen::VectorXd>;
  using MatrixView = Eigen::Map<const Eigen::MatrixXd>;  // column-major, contiguous
  EvaluationView(const MultibodyModel& model, const double* u, const double* ud_p, const double* B, const double* F,
                 const double* b, const double* f, const Mat3* R_WB, const Vec3* p_WBo, const Energies* energies);
  VectorView u;     // nu: extended speeds (free from y, prescribed from the profiles)
  VectorView ud_p;  // np: prescribed accelerations
  MatrixView B;     // nu x nu: generalized mass over the extended speeds
  VectorView F;     // nu
  MatrixView b;     // ny x ny: the reduced system b y' = f
  VectorView f;     // ny
  const Mat3* R_WB;   // per body (index k-1): n^k -> n^0
  const Vec3* p_WBo;  // per body: origin O_k, world components
  const Energies* energies;
};

// The derivatives of an evaluation's results along a direction (dq, dy) of (q, y), from an
// evaluator with an exact derivative (Evaluator::exact_derivative()). Sized by the constructor.
struct EvaluationTangent {
  explicit EvaluationTangent(const MultibodyModel& model);
  Eigen::VectorXd u, ud_p;  // nu, np
  Eigen::MatrixXd B;        // nu x nu
  Eigen::VectorXd F;        // nu
  Eigen::MatrixXd b;        // ny x ny
  Eigen::VectorXd f;        // ny
  double power_loads = 0, power_damping = 0;
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  Evaluator(const Evaluator&) = delete;
  Evaluator& operator=(const Evaluator&) = delete;

  // Forms the kinematics, B, F, the reduced b, f and the energies at (t, q, y); q has model().nq
  // entries, y model().ny. Allocates nothing.
  virtual void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& y, const EvalOptions& opt) = 0;
  // Solves b y' = f of the last evaluation (Cholesky) into ydot (size ny). False, with `failure` set,
  // if b or f is not finite, b is not positive definite or b is singular to working precision.
  // Allocates nothing unless it fails.
  virtual bool solve(Eigen::Ref<Eigen::VectorXd> ydot, std::string& failure) = 0;
  // Condition estimate (1-norm) of b at the last successful solve(), on its factorisation (a few more
  // solves: detail::ConditionEstimator). Allocates nothing.
  virtual double condition_estimate() const = 0;
  virtual Engine engine() const = 0;

  // Whether evaluate_tangent() is available: forward-mode dual numbers through the generated code
  // (exact to rounding). The generic engine has none.
  virtual bool exact_derivative() const { return false; }
  // The derivatives of B, F, b, f, u, ud_p and the load and damping powers at (t, q, y) along
  // (dq, dy), into `out`. Leaves the view (the double results of the last evaluate()) as it was.
  // Allocates nothing. Throws std::logic_error where exact_derivative() is false.
  virtual void evaluate_tangent(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::Ref<const Eigen::VectorXd>& dq,
                                const Eigen::Ref<const Eigen::VectorXd>& dy, const EvalOptions& opt,
                                EvaluationTangent& out);
  // x = b^-1 rhs with the factorisation of the last successful solve() (size ny). Allocates nothing.
  // Both engines have it; the default throws std::logic_error.
  virtual void solve_again(const Eigen::Ref<const Eigen::VectorXd>& rhs, Eigen::Ref<Eigen::VectorXd> x) const;
  // Solves b y' = f of the last evaluation with the accelerations of the speeds `held` (indices into
  // y) zero and their rows left out: b_oo y'_o = f_o, y'_held = 0 (the quasi-static axial
  // coordinates, whose rows are a balance of forces: quasi_static_axial.hpp). It factorises b with the
  // held rows and columns cleared to their diagonal entries (detail::hold_speeds()); solve_again() and
  // condition_estimate() then work on that matrix, and rhs entries at held speeds come back divided
  // by b's diagonal. The view's b and f stay as evaluated. Same failures as solve(). Allocates
  // nothing. Both engines have it; the default throws std::logic_error. f_added (size ny, zero at the
  // held speeds) is added to f for this solve only: a force known before it, as the quasi-static
  // axial correction's where no axial row is coupled to the others (quasi_static_axial.hpp).
  virtual bool solve_holding(const std::vector<int>& held, Eigen::Ref<Eigen::VectorXd> ydot, std::string& failure,
                             const Eigen::VectorXd* f_added = nullptr);

  // The membrane guess's products of quasi-static axial coordinates (quasi_static_axial.hpp) for beam
  // `body` (1..N), where the engine has them unrolled. For its j-th of n axial modes: eta^T G_j eta into
  // eta_G_eta[j], eta'^T G_j eta into etad_G_eta[j], and (G_j eta)_i into G_eta[i n + j] on the rows i
  // where G_j can be non-zero (the other entries are left as they are). eta, etad: the body's modal
  // coordinates and speeds. Each sum runs over ascending indices, as a loop over G_j's non-zeros forms
  // it. False (the default), with nothing written: not provided.
  virtual bool membrane_products(int body, const double* eta, const double* etad, double* eta_G_eta,
                                 double* etad_G_eta, double* G_eta) const;

  // Whether an evaluation can make b(i, j) non-zero; false: it is zero at every state (the generated
  // engine has b's structural pattern). The default: true.
  virtual bool mass_entry_possible(int i, int j) const;

  // kanegen::prescribed_forces() (below) on the last evaluation: lambda_p (size np) and its power. The
  // generated engine sums over B's written entries alone, in the same order.
  virtual double prescribed_forces(const Eigen::Ref<const Eigen::VectorXd>& ydot, Eigen::Ref<Eigen::VectorXd> lambda) const;

  const EvaluationView& view() const { return *view_; }  // set by every evaluator's constructor
  const MultibodyModel& model() const { return model_; }

 protected:
  explicit Evaluator(const MultibodyModel& model) : model_(model) {}
  // Called once by the derived class's constructor, when its workspace has its final addresses.
  void set_view(const EvaluationView& v) { view_.emplace(v); }

 private:
  const MultibodyModel& model_;
  std::optional<EvaluationView> view_;  // Eigen maps cannot be re-seated: built once, in place
};

// The generic engine behind the interface; data() gives the tree walk's whole workspace (partial
// velocities, bias accelerations, per-body terms) for tests and diagnostics.
class GenericEvaluator final : public Evaluator {
 public:
  // MassSolve: how solve() solves (articulated_solve.hpp); throws std::invalid_argument as it says.
  explicit GenericEvaluator(const MultibodyModel& model, MassSolve how = MassSolve::Auto);
  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& y,
                const EvalOptions& opt) override;
  bool solve(Eigen::Ref<Eigen::VectorXd> ydot, std::string& failure) override;
  double condition_estimate() const override;
  Engine engine() const override { return Engine::Generic; }
  void solve_again(const Eigen::Ref<const Eigen::VectorXd>& rhs, Eigen::Ref<Eigen::VectorXd> x) const override;
  bool solve_holding(const std::vector<int>& held, Eigen::Ref<Eigen::VectorXd> ydot, std::string& failure,
                     const Eigen::VectorXd* f_added = nullptr) override;
  const MultibodyData& data() const { return data_; }
  // Whether solve() runs the articulated-body recursion (articulated_solve.hpp) after a composite
  // evaluation: a tree of rigid bodies on which it costs fewer operations than the dense LDL^T.
  bool articulated() const { return articulated_.has_value(); }

 private:
  MultibodyData data_;
  detail::DenseLdlt ldlt_;
  // For a tree of rigid bodies on which it costs fewer operations than ldlt_ (the composite
  // method's kinematics leaves what it reads: solve() falls back to ldlt_ after the other methods).
  std::optional<detail::ArticulatedSolve> articulated_;
  bool composite_evaluated_ = false;
  bool articulated_factored_ = false;  // which factorisation the last solve made
  Eigen::MatrixXd held_b_;  // solve_holding()'s b and f
  Eigen::VectorXd held_f_;
  const Eigen::MatrixXd* factored_b_ = &data_.b;  // the b of the last solve, for condition_estimate()
  mutable detail::ConditionEstimator condition_;  // workspace of the const condition_estimate()
};

// The evaluator of `model` for `engine` (set-up: allocates). For Engine::Generated, throws
// std::invalid_argument naming the models that have generated code if none was generated and linked
// for this model file (found by its content hash), or if the linked code has another structure.
// `model` must outlive the evaluator.
std::unique_ptr<Evaluator> make_evaluator(const MultibodyModel& model, Engine engine);

// Given y' (the solution of b y' = f), the generalized forces the joints must supply at the
// prescribed DOFs, lambda_p = B_py y' + B_pp u'_p - F_p (size np), and returns their power.
double prescribed_forces(const MultibodyModel& model, const EvaluationView& v, const Eigen::Ref<const Eigen::VectorXd>& ydot,
                         Eigen::Ref<Eigen::VectorXd> lambda);

// Value of a sensor after an evaluation at coordinates q: deflection (body frame) or world position.
Vec3 sensor_value(const MultibodyModel& model, const EvaluationView& v, const MultibodyModel::ResolvedSensor& s,
                  const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace kanegen
