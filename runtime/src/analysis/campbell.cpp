// Campbell diagram sweep and MAC mode tracking (analysis/campbell.hpp).
#include "kanegen/analysis/campbell.hpp"

#include <cmath>
#include <stdexcept>

namespace kanegen {

std::vector<int> track_modes(const std::vector<Eigen::VectorXcd>& previous, const std::vector<Mode>& next,
                             std::vector<double>* mac_out) {
  const int np = static_cast<int>(previous.size()), nn = static_cast<int>(next.size());
  Eigen::MatrixXd M(np, nn);
  for (int a = 0; a < np; ++a)
    for (int b = 0; b < nn; ++b) M(a, b) = mac(previous[a], next[b].shape);
  std::vector<int> match(np, -1);
  if (mac_out) mac_out->assign(np, 0.0);
  std::vector<bool> row_done(np, false), col_done(nn, false);
  for (int k = 0; k < std::min(np, nn); ++k) {
    int ba = -1, bb = -1;
    double best = -1;
    for (int a = 0; a < np; ++a)
      for (int b = 0; b < nn; ++b)
        if (!row_done[a] && !col_done[b] && M(a, b) > best) best = M(a, b), ba = a, bb = b;
    row_done[ba] = col_done[bb] = true;
    match[ba] = bb;
    if (mac_out) (*mac_out)[ba] = best;
  }
  return match;
}

CampbellDiagram campbell(const Model& m, const JointDof& dof, const CampbellOptions& opt) {
  if (opt.rates.empty()) throw std::invalid_argument("no spin rates given");
  for (double r : opt.rates)
    if (!std::isfinite(r)) throw std::invalid_argument("a spin rate is not finite");
  if (opt.modes < 1) throw std::invalid_argument("--modes must be at least 1");
  CampbellDiagram out;
  std::vector<Eigen::VectorXcd> reference;  // the tracked modes' last shapes
  std::vector<double> best_share;           // the largest dominant share seen per tracked mode
  Eigen::VectorXd guess;
  for (double rate : opt.rates) {
    CampbellPoint p;
    p.rate = rate;
    // Each rate is its own model: the profiles are part of the model and MultibodyModel points to them.
    const Model spun = spin_joint(m, dof, rate, opt.hold_time);
    const MultibodyModel mb = build_multibody(spun);
    GenericEvaluator ev(mb);
    MultibodySystem sys(ev, opt.eval);
    // Continuation: the previous rate's equilibrium is a close guess when the structure is the same.
    Eigen::VectorXd x0 = sys.initial_state();
    if (guess.size() == x0.size()) x0 = guess;
    const SteadyState ss = steady_state(sys, opt.hold_time, x0, opt.steady);
    p.newton_iterations = ss.iterations;
    if (!ss.converged) {
      p.failure = ss.failure;
      out.points.push_back(std::move(p));
      continue;
    }
    guess = ss.x;
    p.steady = true;
    const Linearization lin = linearize(sys, opt.hold_time, ss.x);
    p.method = lin.method;
    p.tolerance = lin.tolerance;
    if (reference.empty()) {
      const int n = std::min<int>(opt.modes, static_cast<int>(lin.modes.size()));
      for (int k = 0; k < n; ++k) {
        p.modes.push_back(lin.modes[k]);
        p.mac.push_back(1.0);
        reference.push_back(lin.modes[k].shape);
        out.labels.push_back(lin.modes[k].label);
        best_share.push_back(lin.modes[k].dominant_share.empty() ? 0.0 : lin.modes[k].dominant_share[0]);
      }
    } else {
      std::vector<double> macs;
      const std::vector<int> match = track_modes(reference, lin.modes, &macs);
      for (size_t k = 0; k < match.size(); ++k) {
        Mode md;  // a mode not found (fewer modes than tracked) stays empty: NaN frequencies
        md.damped_frequency = md.natural_frequency = md.omega_squared = md.growth_rate = std::nan("");
        if (match[k] >= 0) {
          md = lin.modes[match[k]];
          reference[k] = md.shape;
          const double share = md.dominant_share.empty() ? 0.0 : md.dominant_share[0];
          if (share > best_share[k]) best_share[k] = share, out.labels[k] = md.label;
        }
        p.modes.push_back(md);
        p.mac.push_back(macs[k]);
      }
    }
    out.points.push_back(std::move(p));
  }
  return out;
}

}  // namespace kanegen
