#pragma once
// The evaluator that a generated model registers (registry.cpp of each generated model): the
// generated GeneratedModel::evaluate behind the Evaluator interface. Its view maps straight onto the
// generated fixed-size workspace (Dynamics), so nothing is copied per call. One definition for every
// generated model.
#include <algorithm>
#include <array>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "kanegen/engine/articulated_solve.hpp"
#include "kanegen/engine/dual.hpp"
#include "kanegen/engine/evaluator.hpp"
#include "kanegen/engine/generated_registry.hpp"
#include "kanegen/engine/kane_solve.hpp"
#include "kanegen/engine/emitted_ldlt.hpp"

namespace kanegen {

namespace detail {
// DynamicsT<double> -> DynamicsT<Dual>: the generated workspace for the forward-mode derivative.
template <class D>
struct DualOf;
template <template <class> class DT>
struct DualOf<DT<double>> {
  using type = DT<Dual>;
};
}  // namespace detail

template <class GeneratedModel, class Dynamics>
class GeneratedEvaluator final : public Evaluator {
 public:
  // Throws std::invalid_argument if `mb` has another structure than the one generated for, or (as
  // MassSolve says) for MassSolve::Articulated on a model with beams.
  explicit GeneratedEvaluator(const MultibodyModel& mb, MassSolve how = MassSolve::Auto)
      : Evaluator(mb), generated_(mb), work_(std::make_unique<Dynamics>(generated_)),
        dual_(std::make_unique<DualWork>(generated_)) {
    const Dynamics& w = *work_;
    set_view(EvaluationView(mb, w.kin.u.data(), w.kin.ud_p.data(), w.B.data(), w.F.data(), w.b.data(), w.f.data(),
                            w.kin.R_WB.data(), w.kin.p_WBo.data(), &energies_));
    articulated_ = detail::generated_articulated_solve(mb, w.kin, GeneratedModel::MassLdltKernel::kOperations, how);
    if constexpr (GeneratedModel::kConstantMass) {  // sized here, so that no solve allocates
      b_factored_ = std::make_unique<decltype(Dynamics::b)>();
      held_speeds_.reserve(kNy);
    }
  }
  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& y,
                const EvalOptions& opt) override {
    Dynamics& w = *work_;
    generated_.evaluate(t, q.data(), y.data(), opt, w);
    energies_ = Energies{w.kinetic, w.strain, w.potential, w.power_loads, w.power_damping};
  }
  bool solve(Eigen::Ref<Eigen::VectorXd> ydot, std::string& failure) override {
    factored_b_ = &work_->b;
    held_factored_ = false;
    articulated_factored_ = articulated_.has_value();
    if (articulated_factored_) return detail::cholesky_solve(*articulated_, work_->b, work_->f, ydot, failure);
    if constexpr (GeneratedModel::kConstantMass) {
      if (factored_ == Factored::Plain && same_b_factored())
        return detail::solve_factored(llt_, work_->b, work_->f, ydot, failure);
    }
    const bool ok = detail::cholesky_solve(llt_, work_->b, work_->f, ydot, failure);
    remember_factored(ok ? Factored::Plain : Factored::None, {});
    return ok;
  }
  bool solve_holding(const std::vector<int>& held, Eigen::Ref<Eigen::VectorXd> ydot, std::string& failure,
                     const Eigen::VectorXd* f_added = nullptr) override {
    factored_b_ = &held_->b;
    articulated_factored_ = false;
    held_factored_ = holds_kernel_speeds(held);
    if constexpr (GeneratedModel::kConstantMass) {
      if (factored_ == Factored::Held && held == held_speeds_ &&
          (held_factored_ ? same_held_b_factored() : same_b_factored())) {
        detail::hold_forces(work_->f, held, held_->f, f_added);
        return held_factored_ ? detail::solve_factored(held_llt_, held_->b, held_->f, ydot, failure)
                              : detail::solve_factored(llt_, held_->b, held_->f, ydot, failure);
      }
    }
    detail::hold_speeds(work_->b, work_->f, held, held_->b, held_->f, f_added);
    const bool ok = held_factored_ ? detail::cholesky_solve(held_llt_, held_->b, held_->f, ydot, failure)
                                   : detail::cholesky_solve(llt_, held_->b, held_->f, ydot, failure);
    remember_factored(ok ? Factored::Held : Factored::None, held);
    return ok;
  }
  double condition_estimate() const override {
    if (articulated_factored_) return condition_.estimate(*articulated_, *factored_b_);
    if (held_factored_) return condition_.estimate(held_llt_, *factored_b_);
    return condition_.estimate(llt_, *factored_b_);
  }
  Engine engine() const override { return Engine::Generated; }
  bool exact_derivative() const override { return true; }
  void evaluate_tangent(double t, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& y,
                        const Eigen::Ref<const Eigen::VectorXd>& dq, const Eigen::Ref<const Eigen::VectorXd>& dy,
                        const EvalOptions& opt, EvaluationTangent& out) override {
    DualWork& w = *dual_;
    for (int i = 0; i < kNq; ++i) w.q[i] = Dual(q[i], dq[i]);
    for (int i = 0; i < kNy; ++i) w.y[i] = Dual(y[i], dy[i]);
    generated_.evaluate(t, w.q.data(), w.y.data(), opt, w.dyn);
    const auto& d = w.dyn;
    for (int i = 0; i < d.kin.u.size(); ++i) out.u[i] = d.kin.u[i].d;
    for (int i = 0; i < d.kin.ud_p.size(); ++i) out.ud_p[i] = d.kin.ud_p[i].d;
    for (int j = 0; j < d.B.cols(); ++j)
      for (int i = 0; i < d.B.rows(); ++i) out.B(i, j) = d.B(i, j).d;
    for (int i = 0; i < d.F.size(); ++i) out.F[i] = d.F[i].d;
    for (int j = 0; j < d.b.cols(); ++j)
      for (int i = 0; i < d.b.rows(); ++i) out.b(i, j) = d.b(i, j).d;
    for (int i = 0; i < d.f.size(); ++i) out.f[i] = d.f[i].d;
    out.power_loads = d.power_loads.d;
    out.power_damping = d.power_damping.d;
  }
  void solve_again(const Eigen::Ref<const Eigen::VectorXd>& rhs, Eigen::Ref<Eigen::VectorXd> x) const override {
    if (articulated_factored_) articulated_->solve(rhs.data(), x.data());
    else if (held_factored_) detail::factor_solve(held_llt_, rhs, x);
    else if (kNy > 0) detail::factor_solve(llt_, rhs, x);
  }
  bool mass_entry_possible(int i, int j) const override {
    if constexpr (kNy == 0) return false;
    else return GeneratedModel::kMassPattern[static_cast<size_t>(i)][static_cast<size_t>(j)];
  }
  double prescribed_forces(const Eigen::Ref<const Eigen::VectorXd>& ydot, Eigen::Ref<Eigen::VectorXd> lambda) const override {
    return GeneratedModel::prescribed_forces(*work_, ydot.data(), lambda.data());
  }
  bool membrane_products(int body, const double* eta, const double* etad, double* eta_G_eta, double* etad_G_eta,
                         double* G_eta) const override {
    return generated_.membrane_products(body, eta, etad, eta_G_eta, etad_G_eta, G_eta);
  }
  // Whether solve() runs the articulated-body recursion (a tree of rigid bodies on which it costs
  // fewer operations than the LDL^T of b); solve_holding() always factorises the held b.
  bool articulated() const { return articulated_.has_value(); }
  // The generated workspace (kinematics, partial velocities, B, F), for tests.
  const Dynamics& dynamics() const { return *work_; }

 private:
  static constexpr int kNq = GeneratedModel::kStateNq, kNy = GeneratedModel::kStateNy;
  using DualDynamics = typename detail::DualOf<Dynamics>::type;
  struct DualWork {
    explicit DualWork(const GeneratedModel& g) : dyn(g) {}
    std::array<Dual, kNq> q{};
    std::array<Dual, kNy> y{};
    DualDynamics dyn;
  };
  GeneratedModel generated_;
  std::unique_ptr<Dynamics> work_;  // on the heap: fixed-size and large for big trees
  std::unique_ptr<DualWork> dual_;  // the same for the dual numbers of evaluate_tangent()
  struct HeldSystem {  // solve_holding()'s b and f
    decltype(Dynamics::b) b;
    decltype(Dynamics::f) f;
  };
  std::unique_ptr<HeldSystem> held_ = std::make_unique<HeldSystem>();
  const decltype(Dynamics::b)* factored_b_ = &work_->b;  // the b of the last solve, for condition_estimate()
  Energies energies_;
  // Over b's structural pattern, which the generator emits with the assembly that writes b.
  detail::EmittedLdlt<typename GeneratedModel::MassLdltKernel> llt_;
  // The held b's when the held speeds are GeneratedModel::kHeldSpeeds (every beam's axial coordinates
  // quasi-static), over its pattern with their rows and columns cleared: kane_beam_axial's 16 x 16 b
  // with 10 of its speeds held solves as its 6 x 6 b_oo does.
  detail::EmittedLdlt<typename GeneratedModel::HeldLdltKernel> held_llt_;
  bool held_factored_ = false;  // the last solve factorised held_llt_
  static bool holds_kernel_speeds(const std::vector<int>& held) {
    if constexpr (GeneratedModel::kHeldCount == 0) {
      return false;
    } else {
      return held.size() == GeneratedModel::kHeldSpeeds.size() &&
             std::equal(held.begin(), held.end(), GeneratedModel::kHeldSpeeds.begin());
    }
  }
  std::optional<detail::ArticulatedSolve> articulated_;
  bool articulated_factored_ = false;  // which factorisation the last solve made
  // With kConstantMass, b (or b with held_speeds_ held) is the same at every evaluation, so the factorisation
  // that a solve made and checked serves every later solve of the same kind, to the bit: the held b's copy,
  // its factorisation and the pivots' test were 330 of the manipulator's 12,500 instructions per quasi-static
  // right-hand side (callgrind; docs/numerics.md). b is compared with the one factorised, bit for bit (130 of
  // them back), so the generator's analysis is a hint: were it wrong, b would be factorised again.
  enum class Factored { None, Plain, Held };
  Factored factored_ = Factored::None;
  std::vector<int> held_speeds_;
  std::unique_ptr<decltype(Dynamics::b)> b_factored_;  // kConstantMass: the b of llt_
  // The entries of b that a factorisation reads: kMassPattern's lower triangle (the held kernel reads a
  // part of it; the entries off the pattern are zero at every evaluation). Comparing these alone, bit for
  // bit, in a loop is cheaper than memcmp of the whole b where they are few: the manipulator's 16 of 81
  // (callgrind: the run 148.1 -> 147.2 M instructions), the Kane beam's 15 of 64; memcmp's vector
  // compares win for the all-axial variants' 67 of 256 and 91 of 361 (73.6 against 72.7 M, 300.0
  // against 297.2 M).
  static constexpr int kLowerPatternLoopLimit = 32;
  static constexpr int lower_pattern_size() {
    int n = 0;
    for (int j = 0; j < kNy; ++j)
      for (int i = j; i < kNy; ++i) n += GeneratedModel::kMassPattern[static_cast<size_t>(i)][static_cast<size_t>(j)] ? 1 : 0;
    return n;
  }
  static constexpr std::array<int, lower_pattern_size()> kLowerPattern = [] {
    std::array<int, lower_pattern_size()> at{};
    size_t k = 0;
    for (int j = 0; j < kNy; ++j)
      for (int i = j; i < kNy; ++i)
        if (GeneratedModel::kMassPattern[static_cast<size_t>(i)][static_cast<size_t>(j)]) at[k++] = i + kNy * j;
    return at;
  }();
  bool same_b_factored() const {
    const double* now = work_->b.data();
    const double* then = b_factored_->data();
    if constexpr (kNy == 0) {
      return true;  // no data to compare (memcmp of null pointers is undefined)
    } else if constexpr (lower_pattern_size() <= kLowerPatternLoopLimit) {
      for (const int i : kLowerPattern)
        if (std::memcmp(now + i, then + i, sizeof(double)) != 0) return false;
      return true;
    } else {
      return std::memcmp(now, then, sizeof(double) * kNy * kNy) == 0;
    }
  }
  // With every axial speed held on its own kernel (holds_kernel_speeds()), what the factorisation and the held b
  // (the condition estimate's) depend on is the held speeds' diagonal and kMassPattern's lower triangle among the
  // others: kane_beam_axial's 22 entries of 256, where the memcmp of the whole b was 360 instructions per
  // quasi-static right-hand side (callgrind).
  static constexpr bool held_by_kernel(int i) {
    if constexpr (GeneratedModel::kHeldCount == 0) {
      return false;
    } else {
      for (const int h : GeneratedModel::kHeldSpeeds)
        if (h == i) return true;
      return false;
    }
  }
  static constexpr bool held_entry_read(int i, int j) {
    return i == j || (!held_by_kernel(i) && !held_by_kernel(j) &&
                      GeneratedModel::kMassPattern[static_cast<size_t>(i)][static_cast<size_t>(j)]);
  }
  static constexpr int held_lower_pattern_size() {
    int n = 0;
    for (int j = 0; j < kNy; ++j)
      for (int i = j; i < kNy; ++i) n += held_entry_read(i, j) ? 1 : 0;
    return n;
  }
  static constexpr std::array<int, held_lower_pattern_size()> kHeldLowerPattern = [] {
    std::array<int, held_lower_pattern_size()> at{};
    size_t k = 0;
    for (int j = 0; j < kNy; ++j)
      for (int i = j; i < kNy; ++i)
        if (held_entry_read(i, j)) at[k++] = i + kNy * j;
    return at;
  }();
  bool same_held_b_factored() const {
    const double* now = work_->b.data();
    const double* then = b_factored_->data();
    for (const int i : kHeldLowerPattern)
      if (std::memcmp(now + i, then + i, sizeof(double)) != 0) return false;
    return true;
  }
  void remember_factored(Factored kind, const std::vector<int>& held) {
    if constexpr (GeneratedModel::kConstantMass) {
      factored_ = kind;
      if (kind == Factored::None) return;
      *b_factored_ = work_->b;
      held_speeds_ = held;  // within the reserved kNy: a list of held speeds has no repeats
    }
  }
  mutable detail::ConditionEstimator condition_{kNy};  // workspace of the const condition_estimate()
};

template <class GeneratedModel, class Dynamics>
std::unique_ptr<Evaluator> make_generated_evaluator(const MultibodyModel& mb) {
  return std::make_unique<GeneratedEvaluator<GeneratedModel, Dynamics>>(mb);
}

}  // namespace kanegen
