// What the CVODE and ARKODE back ends share: the user data handed to SUNDIALS, and the right-hand-side, Jacobian
// and error-handler callbacks (CVODE's and ARKStep's callback types have the same signatures). Private to
// runtime/src/integrate/.
#pragma once

#include "integrator_detail.hpp"

#include <nvector/nvector_serial.h>
#include <sundials/sundials_matrix.h>

#include <exception>
#include <string>

namespace kanegen::integrate_detail {

// SUNDIALS' user data: the system, and what went wrong inside a callback (SUNDIALS itself only sees -1).
struct SundialsCallbackData {
  const OdeSystem* sys = nullptr;
  int n = 0;
  std::string failure;                // our own diagnosis of a failed callback
  std::string solver_message;         // the last error message SUNDIALS reported
  std::exception_ptr user_exception;  // rethrown once SUNDIALS has returned
};

// x' = F(t, x) through sys.rhs; a non-finite state or derivative, or rhs returning false, is an unrecoverable -1
// with data.failure set.
int sundials_rhs(realtype t, N_Vector y, N_Vector ydot, void* user_data);
// The dense Jacobian through sys.jacobian (column-major, like SUNDIALS' dense matrices).
int sundials_jacobian(realtype t, N_Vector y, N_Vector fy, SUNMatrix jac, void* user_data, N_Vector tmp1,
                      N_Vector tmp2, N_Vector tmp3);
// Keeps the last error message (warnings such as "t + h = t" are ignored: our own step checks catch collapse).
void sundials_error_handler(int error_code, const char* module, const char* function, char* msg, void* user_data);

}  // namespace kanegen::integrate_detail
