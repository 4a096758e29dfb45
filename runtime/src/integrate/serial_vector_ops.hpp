// The serial N_Vector's operations that CVODE and ARKODE call most, by Eigen, in place of SUNDIALS'
// own: theirs are scalar loops (the distribution's build), and the linear combinations, sums, scalings
// and weighted norms came to 17 % of the instructions of an ESDIRK5 run of the space manipulator,
// which takes 15 % fewer with these (callgrind, docs/numerics.md). Same arithmetic per entry; the
// norms and the longer combinations add in another order (rounding only).
// Private to runtime/src/integrate/.
#pragma once

#include <sundials/sundials_nvector.h>

namespace kanegen::integrate_detail {

// Replaces linearsum, scale, const, wrmsnorm, wsqrsumlocal and linearcombination in v's operation
// table (a serial vector's). The integrators' work vectors are clones of v and copy its table.
void use_eigen_vector_ops(N_Vector v);

}  // namespace kanegen::integrate_detail
