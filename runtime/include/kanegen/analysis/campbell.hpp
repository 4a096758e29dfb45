#pragma once
// Campbell diagram: the modes of the steady state of a joint spun at constant rate, over a range
// of rates, each mode followed from rate to rate by the correlation of its shape (MAC), not by the
// order of the frequencies (which exchange places where modes cross or veer).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kanegen/analysis/linearize.hpp"
#include "kanegen/engine/evaluator.hpp"
#include "kanegen/model/model.hpp"

namespace kanegen {

struct CampbellOptions {
  std::vector<double> rates;  // spin rates of the joint DOF, rad/s (or m/s), in the order swept
  int modes = 6;              // modes followed: the lowest ones at the first rate with a steady state
  EvalOptions eval;           // stiffening, membrane energy
  double hold_time = 0;       // the other prescribed DOFs are held at their values at this time
  SteadyStateOptions steady;
};

struct CampbellPoint {
  double rate = 0;
  bool steady = false;       // a steady state was found (else failure says why and modes is empty)
  std::string failure;
  int newton_iterations = 0;
  JacobianMethod method = JacobianMethod::CentralDifference;
  // modes[k]: tracked mode k at this rate; mac[k]: its correlation with its shape at the previous
  // point where it was found (1 at the first point).
  std::vector<Mode> modes;
  std::vector<double> mac;
  double tolerance = 0;      // Linearization::tolerance at this rate
};

struct CampbellDiagram {
  std::vector<std::string> labels;  // per tracked mode: its label where its shape is the clearest
  std::vector<CampbellPoint> points;
};

// For each previous shape, the index of the mode of `next` it continues as: the pairs of largest
// MAC are taken first (greedy assignment), each mode of `next` used once; -1 if `next` has too few.
std::vector<int> track_modes(const std::vector<Eigen::VectorXcd>& previous, const std::vector<Mode>& next,
                             std::vector<double>* mac_out = nullptr);

// Sweeps the rates on the generic engine (spin_joint() may change the model's structure). The
// steady state of each rate starts from the previous one (continuation). Throws std::invalid_argument
// for an empty or non-finite rate list.
CampbellDiagram campbell(const Model& m, const JointDof& dof, const CampbellOptions& opt);

}  // namespace kanegen
