#pragma once
// Quasi-static axial deformation (issue 16 item 2; docs/numerics.md, "Quasi-static axial
// deformation"). The kept axial modes of a slender beam are stiff (760 and 2,319 rad/s on the Kane
// beam against 3.8 rad/s for the first bending mode) and bound every explicit step, yet they carry
// the membrane force that stiffens the beam. Under this option their coordinates eta_a are not
// states but follow their instantaneous equilibrium, computed around the engines (either one,
// unchanged) from the full model's Kane equations b y' = f:
//
//   - the axial accelerations are set to zero and the axial rows become a balance of forces: with
//     a reaction lambda on the axial rows only, b y' = f + E lambda with E^T y' = 0, so
//     lambda = -(E^T b^-1 E)^-1 E^T b^-1 f on the engine's own factorisation of b (solve_again), and
//     r = -lambda = f_a - b_ao y'_o is the net axial load (membrane, centrifugal, inertia of the
//     other accelerations, loads);
//   - the first guess is the membrane part of the equilibrium, the foreshortening
//     eta_a = -eta^T G_a eta / (2 k_a) (zero stretch, known from the bending coordinates); the stretch
//     that carries the axial force is what the corrections find. r is affine in eta_a up to the
//     centrifugal softening, with slope -K_aa (modal stiffness): eta_a <- eta_a + K_aa^-1 r,
//     `corrections` times (each one more evaluation);
//   - the axial speeds are the rate of that guess, u_a = -eta^T G_a eta' / k_a (the foreshortening
//     rate, whose Coriolis load on in-plane bending is first order in the spin: without it the Kane
//     beam's tip is off by 8 mm); the rate of the stretch, and every axial acceleration (in the hub
//     torque, b_pa u'_a), are left out: the energy balance is not closed to rounding (docs/numerics.md).
//
// The reduced rhs is a pure function of the reduced state (no history), as the implicit integrators
// and difference Jacobians need. It is built on the condensed membrane energy, whose axial force
// N_r = k_r eta_r + eta^T G_r eta / 2 is the stretch.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kanegen/engine/evaluator.hpp"

namespace kanegen {

// The bodies (1..N) whose axial coordinates are quasi-static under `opt`: opt.axial_dynamics for
// every beam with kept axial modes when set, else each beam's axial_dynamics of the model file.
std::vector<int> quasi_static_axial_bodies(const MultibodyModel& model, const EvalOptions& opt);

class QuasiStaticAxial {
 public:
  // Corrections of eta_a from the membrane guess per right-hand side (1: two evaluations). Measured
  // on the Kane beam spin_up_6 (docs/numerics.md): a second one moves the tip by 2e-5 m, a tenth of
  // the option's modelling error; none (no stretch, no stiffening) lets the beam fold.
  static constexpr int kDefaultCorrections = 1;

  // Set-up (allocates). Throws std::invalid_argument if `bodies` is empty or stiffening is on with a
  // membrane energy other than the condensed one.
  QuasiStaticAxial(const MultibodyModel& model, const std::vector<int>& bodies, const EvalOptions& opt,
                   int corrections = kDefaultCorrections);

  int full_size() const { return model_.nq + model_.ny + 1; }
  int reduced_size() const { return full_size() - 2 * static_cast<int>(axial_.size()); }
  // x_full = [q; y; W] -> the reduced state (the axial coordinates and speeds dropped), and back
  // with the axial coordinates zero and the axial speeds unset.
  void reduce(const Eigen::Ref<const Eigen::VectorXd>& x_full, Eigen::Ref<Eigen::VectorXd> x_reduced) const;
  void expand(const Eigen::Ref<const Eigen::VectorXd>& x_reduced, Eigen::Ref<Eigen::VectorXd> x_full) const;

  // Fills the axial coordinates and speeds of x_full (expanded) with their equilibrium and rate,
  // leaves `ev` evaluated at that state and y' (size ny, axial entries zero) in ydot. False, with
  // `failure`, if an evaluation cannot be solved. Allocates nothing.
  bool solve(Evaluator& ev, double t, Eigen::Ref<Eigen::VectorXd> x_full, Eigen::Ref<Eigen::VectorXd> ydot,
             std::string& failure);

  // max |K_aa^-1 r| / max(|eta_a|, tiny) at the final state of the last solve(): the correction the
  // next iteration would make, relative to eta_a (how far from equilibrium the state is left).
  double last_relative_residual() const { return last_relative_residual_; }
  int axial_count() const { return static_cast<int>(axial_.size()); }

 private:
  struct AxialMode {
    int body = 0;       // 1..N
    int eta = 0;        // index in the body's modal coordinates
    int coord = 0;      // index in q
    int speed = 0;      // index in y
    double k = 0;       // modal stiffness
  };
  void set_membrane_guess(Eigen::Ref<Eigen::VectorXd> x_full) const;
  bool constrained_solve(Evaluator& ev, Eigen::Ref<Eigen::VectorXd> ydot, std::string& failure);

  const MultibodyModel& model_;
  EvalOptions opt_;
  int corrections_;
  std::vector<AxialMode> axial_;
  std::vector<int> kept_q_, kept_y_;  // full indices of the reduced state's q and y entries
  bool rates_from_membrane_ = false;  // stiffening on: the foreshortening rate
  // Workspace.
  Eigen::VectorXd unit_;
  Eigen::MatrixXd bE_;  // ny x na: b^-1 E
  Eigen::MatrixXd S_;   // na x na: E^T b^-1 E, then its Cholesky factor
  Eigen::VectorXd lambda_;
  double last_relative_residual_ = 0;
};

}  // namespace kanegen
