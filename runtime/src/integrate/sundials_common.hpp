// What the CVODE and ARKODE back ends share: the user data handed to SUNDIALS, the right-hand-side, Jacobian and
// error-handler callbacks, the objects of one run, and the one-step run loop (CVODE's and ARKStep's callback and
// stepping functions have the same signatures). Private to runtime/src/integrate/.
#pragma once

#include "integrator_detail.hpp"

#include <nvector/nvector_serial.h>
#include <sundials/sundials_linearsolver.h>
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

// A SUNDIALS integrator's entry points and names, for what the back ends share.
struct SundialsApi {
  const char* name;  // "CVODE", "ARKODE"
  int one_step;      // CV_ONE_STEP, ARK_ONE_STEP
  void (*free_mem)(void** mem);
  int (*evolve)(void* mem, realtype t_out, N_Vector y, realtype* t_reached, int task);
  int (*get_dky)(void* mem, realtype t, int k, N_Vector dky);
  const char* get_dky_name;
  int (*current_time)(void* mem, realtype* t);
  int (*current_step)(void* mem, realtype* h);
  void (*collect_stats)(void* mem, IntegrationStats& stats);
  char* (*flag_name)(long flag);  // malloc'ed by SUNDIALS
  // True if `flag` reports that one of our callbacks failed (their diagnosis is in SundialsCallbackData::failure).
  bool (*callback_failed)(int flag);
  // What a failure flag means beyond its name ("" if nothing).
  const char* (*explain)(int flag);
};

// The SUNDIALS objects of one run (the integrator memory is made by the back end); destroyed in reverse order of
// creation whatever way the run ends.
struct SundialsSession {
  explicit SundialsSession(const SundialsApi& api) : api(api) {}
  ~SundialsSession();
  SundialsSession(const SundialsSession&) = delete;
  SundialsSession& operator=(const SundialsSession&) = delete;
  // The context, the state vector holding x, the output vector, the dense matrix and its direct solver; false (with
  // the run failed) if SUNDIALS could not make them.
  bool create(Run& run, const SundialsCallbackData& data, const Eigen::VectorXd& x);
  // Fails the run at t0: "<solver> set-up failed in <what>[: <SUNDIALS' message>]".
  void setup_failed(Run& run, const SundialsCallbackData& data, const char* what) const;

  const SundialsApi& api;
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  N_Vector y_out = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* mem = nullptr;
};

// Steps to run.t_end one step at a time (tstop = t_end set by the back end), checks each step (a finite state, no
// collapse of the step size), interpolates the output times inside the step just taken with get_dky and hands them
// to run.emit; fills run.result.
void run_one_steps(Run& run, SundialsSession& s, SundialsCallbackData& data);

}  // namespace kanegen::integrate_detail
