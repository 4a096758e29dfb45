#pragma once
// Quasi-static axial deformation (issue 16 item 2; docs/numerics.md, "Quasi-static axial
// deformation"). The kept axial modes of a slender beam are stiff (760 and 2,319 rad/s on the Kane
// beam against 3.8 rad/s for the first bending mode) and bound every explicit step, yet they carry
// the membrane force that stiffens the beam. Under this option their coordinates eta_a are not
// states but follow their instantaneous equilibrium, computed around the engines (either one,
// unchanged) from the full model's Kane equations b y' = f:
//
//   - the axial accelerations are set to zero and the axial rows become a balance of forces: with
//     a reaction lambda on the axial rows only, b y' = f + E lambda with E^T y' = 0, so the other
//     rows are b_oo y'_o = f_o (the engine's factorisation of b with the axial rows and columns held:
//     Evaluator::solve_holding()), lambda = b_ao y'_o - f_a, and r = -lambda = f_a - b_ao y'_o is
//     the net axial load (membrane, centrifugal, inertia of the other accelerations, loads);
//   - the first guess is the membrane part of the equilibrium, the foreshortening
//     eta_a = -eta^T G_a eta / (2 k_a) (zero stretch, known from the bending coordinates); the stretch
//     that carries the axial force is what the corrections find. r is affine in eta_a up to the
//     centrifugal softening, with slope -K_aa (modal stiffness): eta_a <- eta_a + K_aa^-1 r,
//     `corrections` times. A correction moves f by the membrane force's slope in eta_a, which is
//     exact and cheap (-(k_r e_r + G_r eta)); it also moves b and the velocity terms, through the
//     stretch (relative order: the strain). The right-hand side updates f by that slope alone and
//     solves again on the same factorisation (Refresh::Linearised: one evaluation per call, not
//     two), and what it reports is of that model: b, f, positions and energies of the evaluation at
//     the membrane guess, with the stretch's strain energy k_r delta_r^2 / 2 added (strain_energy_added());
//     the axial coordinates are the corrected ones. On the Kane beam spin-up the linearised y' is
//     within 2e-5 of the correction's own effect on y' (which is most of y': without it there is no
//     stiffening), and the modelling error against the full model is 1.79e-4 m, against 1.65e-4 m
//     with one evaluated correction (Refresh::Evaluated) and 1.87e-4 m converged (docs/numerics.md);
//   - the axial speeds are the rate of that guess, u_a = -eta^T G_a eta' / k_a (the foreshortening
//     rate, whose Coriolis load on in-plane bending is first order in the spin: without it the Kane
//     beam's tip is off by 8 mm); the rate of the stretch, and every axial acceleration (in the hub
//     torque, b_pa u'_a), are left out: the energy balance is not closed to rounding (docs/numerics.md).
//
// The reduced rhs is a pure function of the reduced state (no history), as the implicit integrators
// and difference Jacobians need. It is built on the condensed membrane energy, whose axial force
// N_r = k_r eta_r + eta^T G_r eta / 2 is the stretch.
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "kanegen/engine/evaluator.hpp"

namespace kanegen {

// The bodies (1..N) whose axial coordinates are quasi-static under `opt`: opt.axial_dynamics for
// every beam with kept axial modes when set, else each beam's axial_dynamics of the model file.
std::vector<int> quasi_static_axial_bodies(const MultibodyModel& model, const EvalOptions& opt);

class QuasiStaticAxial {
 public:
  // Corrections of eta_a from the membrane guess per right-hand side. Linearised, the first reaches the
  // linearised f's equilibrium (more change nothing); evaluated, a second one moves the Kane beam's tip
  // by 2e-5 m (docs/numerics.md). None (no stretch, no stiffening) lets the beam fold.
  static constexpr int kDefaultCorrections = 1;

  // Set-up (allocates). Throws std::invalid_argument if `bodies` is empty or stiffening is on with a
  // membrane energy other than the condensed one. `structure`, if given (it must outlive this object):
  // the evaluator whose b's structural zeros (Evaluator::mass_entry_possible()) solve() may skip when
  // it is the one solve() is given; solve() with any other evaluator sums whole columns of b.
  QuasiStaticAxial(const MultibodyModel& model, const std::vector<int>& bodies, const EvalOptions& opt,
                   int corrections = kDefaultCorrections, const Evaluator* structure = nullptr);

  int full_size() const { return model_.nq + model_.ny + 1; }
  int reduced_size() const { return full_size() - 2 * static_cast<int>(axial_.size()); }
  // x_full = [q; y; W] -> the reduced state (the axial coordinates and speeds dropped), and back
  // with the axial coordinates zero and the axial speeds unset.
  void reduce(const Eigen::Ref<const Eigen::VectorXd>& x_full, Eigen::Ref<Eigen::VectorXd> x_reduced) const;
  void expand(const Eigen::Ref<const Eigen::VectorXd>& x_reduced, Eigen::Ref<Eigen::VectorXd> x_full) const;

  // How a correction of eta_a reaches y': by the membrane force's exact slope on the factorisation
  // already made (Linearised: one evaluation per call, what MultibodySystem uses; `ev` is left
  // evaluated at the membrane guess, without the membrane energy when there are corrections: its f's
  // axial rows have -k_r eta_r where the model's have -N_r = 0), or by evaluating again at the
  // corrected state (Evaluated: 1 + corrections evaluations; `ev` is left evaluated at the state
  // filled in).
  enum class Refresh { Linearised, Evaluated };

  // Fills the axial coordinates and speeds of x_full (expanded) with their equilibrium and rate and
  // y' (size ny, axial entries zero) into ydot. False, with `failure`, if an evaluation cannot be
  // solved. Allocates nothing. kinetic_energy: EvalOptions::kinetic_energy of the evaluations.
  bool solve(Evaluator& ev, double t, Eigen::Ref<Eigen::VectorXd> x_full, Eigen::Ref<Eigen::VectorXd> ydot,
             std::string& failure, Refresh refresh = Refresh::Linearised, bool kinetic_energy = true);

  int axial_count() const { return static_cast<int>(axial_.size()); }
  // The full indices of the reduced state's coordinates (in q) and speeds (in y), in its order.
  const std::vector<int>& kept_coordinates() const { return kept_q_; }
  const std::vector<int>& kept_speeds() const { return kept_y_; }
  // What the last solve() adds to the strain energy of `ev`'s evaluation for the model's: the stretch's
  // sum k_r delta_r^2 / 2 over the corrections delta_r from the membrane guess, less the guess's
  // sum k_r eta_r^2 / 2 that the evaluation without the membrane energy counted (Linearised); 0 (Evaluated).
  double strain_energy_added() const { return strain_energy_added_; }

 private:
  struct MembraneRow {  // row c of G_a: (coordinate of eta_e in q, G_a(c, e)) over its non-zeros
    int coord = 0;      // eta_c's index in q
    int speed = 0;      // eta_c's speed in y
    std::vector<std::pair<int, double>> entries;
  };
  struct AxialMode {
    int body = 0;       // 1..N
    int eta = 0;        // index in the body's modal coordinates
    int coord = 0;      // index in q
    int speed = 0;      // index in y
    double k = 0;       // modal stiffness
    // 1 / k: the right-hand side multiplies by it (a division each is 3 per mode and right-hand side, each
    // with the latency of a dozen multiplications).
    double compliance = 0;
    std::vector<MembraneRow> G_rows;  // stiffening on
  };
  // One beam's axial modes with G_a, axial_[first, first + count), for Evaluator::membrane_products():
  // the generated engine's products unrolled over the pattern cost the manipulator 215 instructions per
  // call (callgrind), where the whole guess by the loops over G_rows cost 606 (kane_beam_axial: 2,120).
  struct MembraneBody {
    int body = 0, first = 0, count = 0, modes = 0;
    int coord0 = 0;                 // eta_0's index in q
    std::vector<int> speeds;        // the modes' speeds (indices in y)
    int speed0 = -1;                // eta'_0's index in y where they are consecutive, else -1
    std::vector<double> etad;       // workspace (modes): eta' where they are not
    std::vector<double> eta_G_eta, etad_G_eta, G_eta;  // workspace: count, count, modes x count (row-major)
    int row0 = 0, rows = 0;         // the modes' rows where some G_a is non-zero lie in [row0, row0 + rows)
  };
  // The constructor's stages.
  MembraneBody membrane_body(int k, bool stiffening) const;
  AxialMode axial_mode(int k, int j, bool stiffening) const;
  void lay_out_reduced_state();
  void size_workspaces();
  void find_couplings();
  void set_membrane_guess(const Evaluator& ev, Eigen::Ref<Eigen::VectorXd> x_full);
  // correction_force_ = sum_a delta_a (d f / d eta_a of the membrane force, less k_a e_a) = -sum_a delta_a G_a eta
  // on the bending rows, with G_a eta of the last set_membrane_guess().
  void membrane_correction_force(const Eigen::VectorXd& delta);
  // With `structural`, b_ao y'_o is left out where couples_ says it is a sum of zeros.
  void reaction(const EvaluationView& v, bool structural);
  bool solve_general(Evaluator& ev, double t, Eigen::Ref<Eigen::VectorXd> x_full, std::string& failure, Refresh refresh,
                     bool structural, const EvalOptions& opt_at_guess, const EvalOptions& opt);

  const MultibodyModel& model_;
  EvalOptions opt_;
  int corrections_;
  std::vector<AxialMode> axial_;
  std::vector<MembraneBody> membrane_bodies_;  // stiffening on
  std::vector<int> axial_speeds_;     // axial_'s speeds, held by Evaluator::solve_holding()
  std::vector<int> kept_q_, kept_y_;  // full indices of the reduced state's q and y entries
  // The same as runs of consecutive entries of [q; y; W], full -> reduced (the axial modes are one block
  // per beam, so a few runs): reduce() and expand() copy them whole, where the copies entry by entry
  // through the index lists cost 150 to 180 instructions per call for the manipulator's 15 states.
  struct Run {
    int full, reduced, length;
  };
  std::vector<Run> runs_;
  bool rates_from_membrane_ = false;  // stiffening on: the foreshortening rate
  bool guess_writes_all_ = false;     // every axial mode has a MembraneBody: set_membrane_guess() writes each
  // Workspace.
  Eigen::VectorXd lambda_;  // na: the reaction on the axial rows (solve_general())
  // Whether b's column of each axial speed can couple a speed that is not held, by the structural
  // zeros of structure_'s b (free_ is zero at the held ones). Where none can, b_ao y'_o is a sum of
  // zeros: the manipulator's and the Kane beam's modal mass does not couple the mode families.
  const Evaluator* structure_ = nullptr;
  std::vector<char> couples_;  // na
  bool none_couples_ = false;  // structure_ set and no entry of couples_
  Eigen::VectorXd shift_;   // na: the linearised corrections since the evaluation (solve_general())
  Eigen::VectorXd guess_;   // na: eta_a of the membrane guess
  Eigen::VectorXd delta_;   // na: the last correction of eta_a
  double strain_energy_added_ = 0;
  bool membrane_left_out_ = false;  // the last solve() evaluated the membrane guess without the membrane energy
  Eigen::VectorXd free_;              // ny: y' with the axial accelerations zero, moved by the corrections
  Eigen::VectorXd correction_force_;  // ny: the corrections' move of f on the bending rows
  Eigen::VectorXd correction_;        // ny: b_oo^-1 of it
};

}  // namespace kanegen
