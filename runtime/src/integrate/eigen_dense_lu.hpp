// The direct linear solver of CVODE's and ARKODE's Newton iterations: the LU with partial pivoting
// of the dense Newton matrix (I - gamma J, which SUNDIALS forms in its dense SUNMatrix) by Eigen,
// in place of SUNLinSol_Dense. Same factorisation, same pivoting; Eigen's is blocked and vectorised
// where SUNDIALS' dense GETRF/GETRS are scalar column loops over an array of column pointers: GETRS
// alone was 12.5 % of the instructions of an ESDIRK5 run of the space manipulator, and the run took
// 8 % fewer with this one (callgrind, docs/numerics.md). The solve's two substitutions are loops over
// Eigen's factors, not PartialPivLU::solve(), whose blocked triangular solver costs more at the
// sizes of our systems (eigen_dense_lu.cpp says how much). Private to runtime/src/integrate/.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace kanegen::integrate_detail {

// A SUNLinearSolver of type SUNLINEARSOLVER_DIRECT for n x n SUNDIALS dense matrices; all storage
// allocated here, none in setup or solve. Setup returns SUNLS_LUFACT_FAIL (recoverable: the
// integrator retries with a smaller step) when a pivot is exactly zero or not finite, and
// SUNLinSolLastFlag then gives its 1-based column, as SUNLinSol_Dense does. nullptr if allocation
// fails. Free with SUNLinSolFree.
//
// second_order = k (OdeSystem::second_order): the first k states are coordinates whose rates are the
// next k states, so the first k rows of the Newton matrix A = I - gamma J are e_i + D_i e_{k+i}
// (D_i = -gamma, or its difference quotient). Where a setup finds exactly that (checked entry by
// entry; otherwise A is factored whole), it eliminates those rows: dq = r_q - D dy, and the n - k
// others solve S dz = r_z - A_zq r_q with S = A_zz - A_zq D on its first k columns, the Newton
// matrix of a second-order system (M - gamma C - gamma^2 K in structural terms). The identity
// block is its own pivot, so no pivoting is lost. The manipulator's 15 quasi-static states (7
// eliminated, 8 left): 1,290 instructions per solve against the whole LU's 1,887 (callgrind). The
// flag of a zero pivot of S names A's column.
SUNLinearSolver make_eigen_dense_lu(SUNContext context, long n, long second_order = 0);

}  // namespace kanegen::integrate_detail
