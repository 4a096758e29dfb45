// The diagnoses of a failed solve of b y' = f (kane_solve.hpp).
#include "kanegen/engine/kane_solve.hpp"

#include <sstream>

namespace kanegen::detail {

std::string out_of_range_text() {
  return "non-finite generalized mass matrix b or forces f: the state has grown out of range "
         "(an unstable step or a divergent motion)";
}

std::string not_positive_definite_text() {
  return "generalized mass matrix b is not positive definite (singular configuration or non-physical inertia)";
}

std::string singular_text(double condition_bound) {
  std::ostringstream s;
  s << "generalized mass matrix b is singular to working precision (condition number at least " << condition_bound
    << ")";
  return s.str();
}

}  // namespace kanegen::detail
