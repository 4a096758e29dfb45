// Quasi-static axial coordinates around either engine (quasi_static_axial.hpp), and the reduced
// right-hand side of MultibodySystem.
#include "kanegen/engine/quasi_static_axial.hpp"

#include <algorithm>
#include <stdexcept>

#include "kanegen/engine/jacobian.hpp"
#include "kanegen/engine/kane_solve.hpp"
#include "kanegen/engine/simulation.hpp"

namespace kanegen {

namespace {

int axial_modes_of(const BodyModel& bm) {
  return bm.modal ? bm.modal->family_count[static_cast<int>(ModeFamily::Axial)] : 0;
}

}  // namespace

std::vector<int> quasi_static_axial_bodies(const MultibodyModel& model, const EvalOptions& opt) {
  std::vector<int> bodies;
  for (size_t i = 0; i < model.bodies.size(); ++i) {
    if (axial_modes_of(model.bodies[i]) == 0) continue;
    const AxialDynamics d = opt.axial_dynamics ? *opt.axial_dynamics
                            : model.source     ? model.source->bodies[i].axial_dynamics
                                               : AxialDynamics::Dynamic;
    if (d == AxialDynamics::QuasiStatic) bodies.push_back(static_cast<int>(i) + 1);
  }
  return bodies;
}

QuasiStaticAxial::QuasiStaticAxial(const MultibodyModel& model, const std::vector<int>& bodies, const EvalOptions& opt,
                                   int corrections, const Evaluator* structure)
    : model_(model), opt_(opt), corrections_(std::max(0, corrections)), structure_(structure) {
  if (bodies.empty()) throw std::invalid_argument("quasi-static axial coordinates: no beam with axial modes given");
  const bool stiffening = opt.geometric_stiffening && model.geometric_stiffening;
  if (stiffening && opt.membrane != MembraneEnergy::Condensed)
    throw std::invalid_argument(
        "quasi-static axial coordinates are built on the condensed membrane energy (whose axial force is the "
        "stretch); use membrane: condensed, or axial dynamics 'dynamic'");
  rates_from_membrane_ = stiffening;
  for (int k : bodies) {
    MembraneBody mbody = membrane_body(k, stiffening);
    if (mbody.count > 0) membrane_bodies_.push_back(std::move(mbody));
    const BodyModel& bm = model.bodies[k - 1];
    for (int j = 0; j < axial_modes_of(bm); ++j) axial_.push_back(axial_mode(k, j, stiffening));
  }
  lay_out_reduced_state();
  size_workspaces();
  find_couplings();
  int guessed = 0;
  for (const MembraneBody& m : membrane_bodies_) guessed += m.count;
  guess_writes_all_ = rates_from_membrane_ && guessed == axial_count();
}

// Beam k's modes for the membrane guess: their speeds, the workspaces of membrane_products(), and the rows
// where some G_a is non-zero. count 0 without stiffening.
QuasiStaticAxial::MembraneBody QuasiStaticAxial::membrane_body(int k, bool stiffening) const {
  const BodyModel& bm = model_.bodies[k - 1];
  MembraneBody mbody;
  mbody.body = k;
  mbody.first = static_cast<int>(axial_.size());
  mbody.count = stiffening ? std::min(axial_modes_of(bm), static_cast<int>(bm.modal->G_axial.size())) : 0;
  mbody.modes = bm.n_modes;
  mbody.coord0 = bm.modal_coord;
  for (int c = 0; c < bm.n_modes; ++c) mbody.speeds.push_back(model_.speeds[bm.modal_speed + c].index_in_set);
  bool consecutive = true;
  for (int c = 1; c < bm.n_modes; ++c) consecutive = consecutive && mbody.speeds[c] == mbody.speeds[0] + c;
  mbody.speed0 = consecutive && bm.n_modes > 0 ? mbody.speeds[0] : -1;
  mbody.etad.assign(static_cast<size_t>(bm.n_modes), 0.0);
  mbody.eta_G_eta.assign(static_cast<size_t>(mbody.count), 0.0);
  mbody.etad_G_eta.assign(static_cast<size_t>(mbody.count), 0.0);
  mbody.G_eta.assign(static_cast<size_t>(mbody.count * bm.n_modes), 0.0);
  mbody.row0 = bm.n_modes;
  int row_end = 0;
  for (int j = 0; j < mbody.count; ++j)
    for (int c = 0; c < bm.n_modes; ++c)
      if (bm.modal->G_axial[static_cast<size_t>(j)].row(c).cwiseAbs().maxCoeff() > 0.0) {
        mbody.row0 = std::min(mbody.row0, c);
        row_end = std::max(row_end, c + 1);
      }
  mbody.rows = std::max(0, row_end - mbody.row0);
  return mbody;
}

// Beam k's j-th axial mode: where it is in q and y, its stiffness, and with stiffening G_a's non-zero rows.
QuasiStaticAxial::AxialMode QuasiStaticAxial::axial_mode(int k, int j, bool stiffening) const {
  const BodyModel& bm = model_.bodies[k - 1];
  AxialMode a;
  a.body = k;
  a.eta = bm.modal->family_offset[static_cast<int>(ModeFamily::Axial)] + j;
  a.coord = bm.modal_coord + a.eta;
  a.speed = model_.speeds[bm.modal_speed + a.eta].index_in_set;
  a.k = bm.modal->K(a.eta, a.eta);
  a.compliance = 1.0 / a.k;
  if (!stiffening || j >= static_cast<int>(bm.modal->G_axial.size())) return a;
  // G_a's non-zero rows (the bending blocks), indexed by q and y; the zeros cost as much as
  // the rest in a dense product at this size.
  const Eigen::MatrixXd& G = bm.modal->G_axial[j];
  for (int c = 0; c < bm.n_modes; ++c) {
    MembraneRow row{bm.modal_coord + c, model_.speeds[bm.modal_speed + c].index_in_set, {}};
    for (int e = 0; e < bm.n_modes; ++e) {
      if (G(c, e) == 0.0) continue;
      // The membrane guess and the force's slope take eta_a out of G_a eta.
      if (bm.modal->modes[c].family == ModeFamily::Axial || bm.modal->modes[e].family == ModeFamily::Axial)
        throw std::logic_error("quasi-static axial coordinates: G_axial couples an axial mode");
      row.entries.emplace_back(bm.modal_coord + e, G(c, e));
    }
    if (!row.entries.empty()) a.G_rows.push_back(std::move(row));
  }
  return a;
}

// The reduced state's entries (the axial coordinates and speeds dropped) and the runs that copy them.
void QuasiStaticAxial::lay_out_reduced_state() {
  std::vector<bool> drop_q(model_.nq, false), drop_y(model_.ny, false);
  for (const AxialMode& a : axial_) drop_q[a.coord] = drop_y[a.speed] = true;
  for (int i = 0; i < model_.nq; ++i)
    if (!drop_q[i]) kept_q_.push_back(i);
  for (int i = 0; i < model_.ny; ++i)
    if (!drop_y[i]) kept_y_.push_back(i);
  std::vector<int> full_of_reduced(kept_q_);
  for (int i : kept_y_) full_of_reduced.push_back(model_.nq + i);
  full_of_reduced.push_back(model_.nq + model_.ny);  // W
  for (int r = 0; r < static_cast<int>(full_of_reduced.size()); ++r) {
    if (!runs_.empty() && runs_.back().full + runs_.back().length == full_of_reduced[r])
      ++runs_.back().length;
    else
      runs_.push_back(Run{full_of_reduced[r], r, 1});
  }
}

void QuasiStaticAxial::size_workspaces() {
  const int na = axial_count();
  for (const AxialMode& a : axial_) axial_speeds_.push_back(a.speed);
  lambda_ = Eigen::VectorXd::Zero(na);
  shift_ = Eigen::VectorXd::Zero(na);
  guess_ = Eigen::VectorXd::Zero(na);
  free_ = Eigen::VectorXd::Zero(model_.ny);
  correction_force_ = Eigen::VectorXd::Zero(model_.ny);
  correction_ = Eigen::VectorXd::Zero(model_.ny);
  delta_ = Eigen::VectorXd::Zero(na);
}

// couples_ and none_couples_ from structure_'s b pattern (every axial row coupled without one).
void QuasiStaticAxial::find_couplings() {
  couples_.assign(axial_.size(), 1);
  if (structure_)
    for (size_t i = 0; i < axial_.size(); ++i) {
      couples_[i] = 0;
      for (int o = 0; o < model_.ny; ++o)
        if (std::find(axial_speeds_.begin(), axial_speeds_.end(), o) == axial_speeds_.end() &&
            structure_->mass_entry_possible(o, axial_[i].speed))
          couples_[i] = 1;
    }
  none_couples_ = structure_ && std::find(couples_.begin(), couples_.end(), 1) == couples_.end();
}

void QuasiStaticAxial::reduce(const Eigen::Ref<const Eigen::VectorXd>& x_full,
                              Eigen::Ref<Eigen::VectorXd> x_reduced) const {
  for (const Run& r : runs_) std::copy_n(x_full.data() + r.full, r.length, x_reduced.data() + r.reduced);
}

void QuasiStaticAxial::expand(const Eigen::Ref<const Eigen::VectorXd>& x_reduced,
                              Eigen::Ref<Eigen::VectorXd> x_full) const {
  const int nq = model_.nq;
  for (const Run& r : runs_) std::copy_n(x_reduced.data() + r.reduced, r.length, x_full.data() + r.full);
  for (const AxialMode& a : axial_) x_full[a.coord] = x_full[nq + a.speed] = 0.0;
}

// The membrane part of the equilibrium and its rate: eta_a = -eta^T G_a eta / (2 k_a) (the
// foreshortening; what is left is the stretch, 1e-3 of it on the Kane beam) and
// u_a = -eta^T G_a eta' / k_a. G_a is non-zero only in the bending blocks, so the axial entries of eta
// (being solved for) do not enter. Without stiffening there is no foreshortening in the model: zero.
// On the way, G_a eta is kept for membrane_correction_force(): the condensed
// membrane energy sum_r N_r^2 / (2 k_r), N_r = k_r eta_r + eta^T G_r eta / 2, has the force
// -(N_r / k_r)(k_r e_r + G_r eta) there, so with G_r free of axial entries its slope in eta_r is
// exactly -(k_r e_r + G_r eta) (the k_r e_r part, on the axial row, is the shift in reaction()).
void QuasiStaticAxial::set_membrane_guess(const Evaluator& ev, Eigen::Ref<Eigen::VectorXd> x_full) {
  const int nq = model_.nq;
  if (!guess_writes_all_)
    for (const AxialMode& a : axial_) x_full[a.coord] = x_full[nq + a.speed] = 0.0;
  if (!rates_from_membrane_) return;
  // The axial modes without a MembraneBody have no G_a: their guess is the zero above.
  for (MembraneBody& m : membrane_bodies_) {
    const double* etad = m.etad.data();
    if (m.speed0 >= 0) {
      etad = x_full.data() + nq + m.speed0;
    } else {
      for (int c = 0; c < m.modes; ++c) m.etad[static_cast<size_t>(c)] = x_full[nq + m.speeds[static_cast<size_t>(c)]];
    }
    if (ev.membrane_products(m.body, x_full.data() + m.coord0, etad, m.eta_G_eta.data(), m.etad_G_eta.data(),
                             m.G_eta.data())) {
      for (int j = 0; j < m.count; ++j) {
        const AxialMode& a = axial_[static_cast<size_t>(m.first + j)];
        x_full[a.coord] = -0.5 * m.eta_G_eta[static_cast<size_t>(j)] * a.compliance;
        x_full[nq + a.speed] = -m.etad_G_eta[static_cast<size_t>(j)] * a.compliance;
      }
      continue;
    }
    for (int i = m.first; i < m.first + m.count; ++i) {
      const AxialMode& a = axial_[static_cast<size_t>(i)];
      double* G_eta = m.G_eta.data() + (i - m.first);
      double q = 0.0, qdot_half = 0.0;
      for (const MembraneRow& row : a.G_rows) {
        double Ge_c = 0.0;
        for (const auto& [coord, g] : row.entries) Ge_c += g * x_full[coord];
        q += Ge_c * x_full[row.coord];
        qdot_half += Ge_c * x_full[nq + row.speed];
        G_eta[(row.coord - m.coord0) * m.count] = Ge_c;
      }
      x_full[a.coord] = -0.5 * q * a.compliance;
      x_full[nq + a.speed] = -qdot_half * a.compliance;
    }
  }
}

// Over the rows [row0, row0 + rows) of the modes, where the G_a are non-zero: correction_force_ is zero on the
// others (set so in the constructor, written nowhere else). Rows within that range where G_a is zero have
// the zero G_eta was sized with. Each row's sum runs over the modes in order, as a sum of the modes'
// force vectors would.
void QuasiStaticAxial::membrane_correction_force(const Eigen::VectorXd& delta) {
  for (const MembraneBody& m : membrane_bodies_) {
    const double* d = delta.data() + m.first;
    int r = m.row0;
    // Two rows at a time: one pass over the modes' corrections for both (kane_beam_axial: 82 instructions
    // fewer per right-hand side, callgrind).
    for (; r + 1 < m.row0 + m.rows; r += 2) {
      const double* G0 = m.G_eta.data() + static_cast<size_t>(r * m.count);
      const double* G1 = G0 + m.count;
      double force0 = 0.0, force1 = 0.0;
      for (int j = 0; j < m.count; ++j) {
        force0 -= d[j] * G0[j];
        force1 -= d[j] * G1[j];
      }
      correction_force_[m.speeds[static_cast<size_t>(r)]] = force0;
      correction_force_[m.speeds[static_cast<size_t>(r + 1)]] = force1;
    }
    for (; r < m.row0 + m.rows; ++r) {
      const double* G_eta = m.G_eta.data() + static_cast<size_t>(r * m.count);
      double force = 0.0;
      for (int j = 0; j < m.count; ++j) force -= d[j] * G_eta[j];
      correction_force_[m.speeds[static_cast<size_t>(r)]] = force;
    }
  }
}

// lambda_ = b_ao y'_o - f_a + k_a shift_a: the reaction on the axial rows that keeps their
// accelerations zero, for y'_o = free_ (whose axial entries are zero) and f moved by the linearised
// corrections shift_ from the evaluation. b is symmetric: the rows are read as its columns.
void QuasiStaticAxial::reaction(const EvaluationView& v, bool structural) {
  for (int i = 0; i < axial_count(); ++i) {
    const AxialMode& a = axial_[static_cast<size_t>(i)];
    const double coupling = structural && !couples_[static_cast<size_t>(i)] ? 0.0 : v.b.col(a.speed).dot(free_);
    lambda_[i] = coupling - v.f[a.speed] + a.k * shift_[i];
  }
}

bool QuasiStaticAxial::solve(Evaluator& ev, double t, Eigen::Ref<Eigen::VectorXd> x_full,
                             Eigen::Ref<Eigen::VectorXd> ydot, std::string& failure, Refresh refresh,
                             bool kinetic_energy) {
  const int nq = model_.nq, ny = model_.ny, na = axial_count();
  const bool structural = &ev == structure_;
  set_membrane_guess(ev, x_full);
  for (int i = 0; i < na; ++i) guess_[i] = x_full[axial_[i].coord];
  EvalOptions opt = opt_;
  opt.kinetic_energy = kinetic_energy;
  // At the membrane guess every axial force N_r is zero, so the condensed membrane energy adds nothing to f's
  // bending rows and -N_r = 0 to its axial rows, whose stiffness force -k_r eta_r it replaces. The evaluation
  // at the guess leaves it out (on kane_beam_axial that was 1,100 of 9,500 instructions per right-hand side,
  // rounding noise around zero), and the axial rows' force there is f_r + k_r eta_r of that evaluation. The
  // corrected states (Refresh::Evaluated) have N_r != 0: they are evaluated with it. Without corrections the
  // evaluation at the guess is what solve() reports: with it.
  membrane_left_out_ = rates_from_membrane_ && corrections_ > 0;
  EvalOptions opt_at_guess = opt;
  if (membrane_left_out_) opt_at_guess.geometric_stiffening = false;
  if (structural && none_couples_ && corrections_ == 1 && refresh == Refresh::Linearised) {
    // No axial row coupled to the others: the reaction before the correction is -f_a alone, so the correction
    // delta_a = f_a / k_a and its force on the bending rows are known before the solve, and one solve with
    // that force added to f gives what the general path's two do (b_oo^-1 f, then b_oo^-1 of the force) up
    // to rounding. The manipulator's and the Kane beam's right-hand sides take this path.
    ev.evaluate(t, x_full.head(nq), x_full.segment(nq, ny), opt_at_guess);
    const Eigen::VectorXd& f = ev.view().f;
    for (int i = 0; i < na; ++i) {
      const AxialMode& a = axial_[static_cast<size_t>(i)];
      const double delta = (membrane_left_out_ ? f[a.speed] + a.k * guess_[i] : f[a.speed]) * a.compliance;
      x_full[a.coord] += delta;
      delta_[i] = delta;
    }
    if (rates_from_membrane_) membrane_correction_force(delta_);
    if (!ev.solve_holding(axial_speeds_, free_, failure, rates_from_membrane_ ? &correction_force_ : nullptr))
      return false;
  } else if (!solve_general(ev, t, x_full, failure, refresh, structural, opt_at_guess, opt)) {
    return false;
  }
  ydot = free_;
  // The membrane guess has no stretch (N_r = 0), so the strain energy of a stretch delta_r is k_r delta_r^2 / 2
  // exactly; an evaluation without the membrane energy counted k_r eta_r^2 / 2 of the guess in its place (the
  // modal stiffness is diagonal among the axial modes and has no entry between them and the other families);
  // evaluated again, the evaluator has it.
  strain_energy_added_ = 0.0;
  if (refresh == Refresh::Linearised)
    for (int i = 0; i < na; ++i) {
      const double delta = x_full[axial_[i].coord] - guess_[i];
      const double guess_energy_counted = membrane_left_out_ ? guess_[i] * guess_[i] : 0.0;
      strain_energy_added_ += 0.5 * axial_[i].k * (delta * delta - guess_energy_counted);
    }
  return true;
}

// solve()'s general path: the evaluation, the held solve and the reaction, then each correction. free_ = y' with
// the axial accelerations zero and lambda_ its reaction, at the current x_full.
bool QuasiStaticAxial::solve_general(Evaluator& ev, double t, Eigen::Ref<Eigen::VectorXd> x_full, std::string& failure,
                                     Refresh refresh, bool structural, const EvalOptions& opt_at_guess,
                                     const EvalOptions& opt) {
  const int nq = model_.nq, ny = model_.ny, na = axial_count();
  const auto evaluate = [&](bool at_guess) {
    ev.evaluate(t, x_full.head(nq), x_full.segment(nq, ny), at_guess ? opt_at_guess : opt);
    if (!ev.solve_holding(axial_speeds_, free_, failure)) return false;
    // Without the membrane energy the axial rows have -k_a eta_a where the model has -N_a, zero at the guess:
    // as if the guess were the shift -eta_a from an axial force of zero.
    if (at_guess && membrane_left_out_)
      shift_ = -guess_;
    else
      shift_.setZero();
    reaction(ev.view(), structural);
    return true;
  };
  if (!evaluate(true)) return false;
  for (int it = 0; it < corrections_; ++it) {
    // r = -lambda has slope -K_aa in eta_a up to the centrifugal softening (~Omega^2/omega_a^2): from
    // the membrane guess, one correction leaves 1e-5 of the stretch it corrects (Kane beam, 6 rad/s).
    // Linearised, a correction delta moves f by delta (-G_a eta - k_a e_a): the axial part only
    // shifts the reaction, the bending part moves y'_o by b_oo^-1 of it, one solve on the same
    // factorisation for all the axial modes together.
    for (int i = 0; i < na; ++i) {
      const double delta = -lambda_[i] * axial_[i].compliance;
      x_full[axial_[i].coord] += delta;
      if (refresh == Refresh::Linearised) {
        shift_[i] += delta;
        delta_[i] = delta;
      }
    }
    if (refresh == Refresh::Evaluated) {
      if (!evaluate(false)) return false;
      continue;
    }
    if (rates_from_membrane_) {
      membrane_correction_force(delta_);
      ev.solve_again(correction_force_, correction_);
      free_ += correction_;
    }
    if (it + 1 < corrections_) reaction(ev.view(), structural);
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// MultibodySystem's reduced state.

bool MultibodySystem::reduce_quasi_static_axial() {
  const std::vector<int> bodies = quasi_static_axial_bodies(model_, opt_);
  if (bodies.empty()) return false;
  qs_ = std::make_unique<QuasiStaticAxial>(model_, bodies, opt_, QuasiStaticAxial::kDefaultCorrections, &ev_);
  reduced_size_ = qs_->reduced_size();
  remembered_.valid = false;
  remembered_.x.resize(reduced_size_);
  remembered_.xdot.resize(reduced_size_);
  x_full_ = Eigen::VectorXd::Zero(qs_->full_size());
  xdot_full_ = Eigen::VectorXd::Zero(qs_->full_size());
  jacobian_.reset();
  reduced_view_.emplace(ev_.view());
  reduced_view_->energies = &reduced_energies_;
  return true;
}

Eigen::Ref<const Eigen::VectorXd> MultibodySystem::full_state(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (!qs_) return x;
  return x_full_;
}

bool MultibodySystem::derivative_reduced(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                                         Eigen::Ref<Eigen::VectorXd> xdot, const EvalOptions& opt) {
  const int nq = model_.nq, ny = model_.ny;
  // As in derivative(): a non-finite x fails the solve or the test of x' below, and is then named as the
  // cause; every integrator tests the state itself, so testing it first here was a second test of each x.
  qs_->expand(x, x_full_);
  if (!qs_->solve(ev_, t, x_full_, ydot_, failure_, QuasiStaticAxial::Refresh::Linearised, opt.kinetic_energy))
    return fail_naming_state(x);
  const EvaluationView& v = ev_.view();
  reduced_energies_ = *v.energies;
  reduced_energies_.strain += qs_->strain_energy_added();
  power_prescribed_ = ev_.prescribed_forces(ydot_, lambda_);
  rates_of_coordinates(x_full_.head(nq), xdot_full_.head(nq));
  xdot_full_.segment(nq, ny) = ydot_;
  xdot_full_[nq + ny] = power_prescribed_ + v.energies->power_loads + v.energies->power_damping;
  qs_->reduce(xdot_full_, xdot);
  if (!detail::all_finite(xdot.data(), xdot.size())) {
    failure_ = "non-finite derivative";
    return fail_naming_state(x);
  }
  return true;
}

}  // namespace kanegen
