// The SUNDIALS CVODE back end (BDF or Adams, Newton iteration with the dense direct linear solver). CVODE runs in
// CV_ONE_STEP mode with tstop = t_end, so every step is checked (finite state, step-size collapse) and output times
// are interpolated with CVodeGetDky from CVODE's own Nordsieck history. The statistics are CVODE's counters.
#include "sundials_common.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstdlib>
#include <string>

namespace kanegen::integrate_detail {
namespace {

// Owns the CVODE objects; destroys them in reverse order of creation whatever way the run ends.
struct CvodeSession {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  N_Vector y_out = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* mem = nullptr;
  ~CvodeSession() {
    if (mem) CVodeFree(&mem);
    if (solver) SUNLinSolFree(solver);
    if (matrix) SUNMatDestroy(matrix);
    if (y_out) N_VDestroy(y_out);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
  std::string text = name ? name : "unknown";
  std::free(name);
  return text;
}

void collect_stats(void* mem, IntegrationStats& stats) {
  long steps = 0, error_test_fails = 0, convergence_fails = 0, rhs_evals = 0, fd_rhs_evals = 0, jac_evals = 0;
  CVodeGetNumSteps(mem, &steps);
  CVodeGetNumErrTestFails(mem, &error_test_fails);
  CVodeGetNumNonlinSolvConvFails(mem, &convergence_fails);
  CVodeGetNumRhsEvals(mem, &rhs_evals);
  CVodeGetNumLinRhsEvals(mem, &fd_rhs_evals);
  CVodeGetNumJacEvals(mem, &jac_evals);
  stats.steps = steps;
  stats.rejected = error_test_fails + convergence_fails;
  stats.rhs_evals = rhs_evals + fd_rhs_evals;
  stats.jac_evals = jac_evals;
}

}  // namespace

void integrate_cvode(Run& run, const Eigen::VectorXd& x, bool bdf) {
  const IntegratorOptions& opt = run.opt;
  const int n = run.sys.size;
  SundialsCallbackData data;
  data.sys = &run.sys;
  data.n = n;
  CvodeSession s;
  const auto setup_failed = [&](const char* what) {
    run.fail(run.t0, std::string("CVODE set-up failed in ") + what +
                         (data.solver_message.empty() ? "" : ": " + data.solver_message));
  };
  if (SUNContext_Create(nullptr, &s.context) != 0) return setup_failed("SUNContext_Create");
  s.y = N_VNew_Serial(n, s.context);
  s.y_out = N_VNew_Serial(n, s.context);
  s.matrix = SUNDenseMatrix(n, n, s.context);
  if (!s.y || !s.y_out || !s.matrix) return setup_failed("allocating vectors");
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(s.y), n) = x;
  s.solver = SUNLinSol_Dense(s.y, s.matrix, s.context);
  s.mem = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, s.context);
  if (!s.solver || !s.mem) return setup_failed("CVodeCreate");
  bool ok = CVodeSetErrHandlerFn(s.mem, sundials_error_handler, &data) == CV_SUCCESS;
  ok = ok && CVodeInit(s.mem, sundials_rhs, run.t0, s.y) == CV_SUCCESS;
  ok = ok && CVodeSetUserData(s.mem, &data) == CV_SUCCESS;
  ok = ok && CVodeSStolerances(s.mem, opt.rtol, opt.atol) == CV_SUCCESS;
  ok = ok && CVodeSetLinearSolver(s.mem, s.solver, s.matrix) == CV_SUCCESS;
  if (opt.use_system_jacobian(run.sys)) ok = ok && CVodeSetJacFn(s.mem, sundials_jacobian) == CV_SUCCESS;
  ok = ok && CVodeSetStopTime(s.mem, run.t_end) == CV_SUCCESS;
  ok = ok && CVodeSetMaxNumSteps(s.mem, opt.max_steps) == CV_SUCCESS;
  if (opt.max_order > 0) ok = ok && CVodeSetMaxOrd(s.mem, opt.max_order) == CV_SUCCESS;
  if (opt.max_step > 0) ok = ok && CVodeSetMaxStep(s.mem, opt.max_step) == CV_SUCCESS;
  if (opt.min_step > 0) ok = ok && CVodeSetMinStep(s.mem, opt.min_step) == CV_SUCCESS;
  if (opt.initial_step > 0) ok = ok && CVodeSetInitStep(s.mem, opt.initial_step) == CV_SUCCESS;
  if (!ok) return setup_failed("setting CVODE options");

  const std::vector<double>& outputs = run.output_times;
  const double span = run.t_end - run.t0;
  const double* y = N_VGetArrayPointer(s.y);
  double t = run.t0;  // time of the last accepted step
  std::size_t k = run.first_output;
  while (k < outputs.size()) {
    if (run.result.stats.steps >= opt.max_steps) {
      collect_stats(s.mem, run.result.stats);
      return run.fail(t, "maximum number of steps (" + std::to_string(opt.max_steps) + ") reached at t = " + fmt(t) +
                             " s");
    }
    double t_step = t;
    const int flag = CVode(s.mem, run.t_end, s.y, &t_step, CV_ONE_STEP);
    collect_stats(s.mem, run.result.stats);
    if (data.user_exception) std::rethrow_exception(data.user_exception);
    if (flag < 0) {
      double t_cur = t, h_cur = 0;
      CVodeGetCurrentTime(s.mem, &t_cur);
      CVodeGetCurrentStep(s.mem, &h_cur);
      std::string text;
      if (!data.failure.empty() && (flag == CV_RHSFUNC_FAIL || flag == CV_FIRST_RHSFUNC_ERR ||
                                    flag == CV_REPTD_RHSFUNC_ERR || flag == CV_UNREC_RHSFUNC_ERR ||
                                    flag == CV_LSETUP_FAIL)) {
        text = data.failure + " (CVODE " + flag_name(flag) + ")";
      } else {
        text = "CVODE error " + std::to_string(flag) + " (" + flag_name(flag) + ") at t = " + fmt(t_cur) +
               " s, step size " + fmt(h_cur) + " s, " + largest_component(y, n);
        if (!data.solver_message.empty()) text += ": " + data.solver_message;
      }
      return run.fail(t, text);
    }
    const int bad = first_non_finite(y, n);
    if (bad >= 0) return run.fail(t, non_finite_text("state", "x", y, bad, t_step));
    double h_next = 0;
    CVodeGetCurrentStep(s.mem, &h_next);
    const double t_previous = t;
    t = t_step;
    for (; k < outputs.size() && outputs[k] <= t; ++k) {
      const double* x_k = y;
      if (outputs[k] < t) {  // interpolate inside the step just taken; at its end y is exact
        const int dky_flag = CVodeGetDky(s.mem, outputs[k], 0, s.y_out);
        if (dky_flag != CV_SUCCESS)
          return run.fail(t_previous, "CVodeGetDky failed at t = " + fmt(outputs[k]) + " s (" + flag_name(dky_flag) +
                                          ")");
        x_k = N_VGetArrayPointer(s.y_out);
      }
      if (!run.emit(outputs[k], x_k, n)) return;
    }
    // Near t_end CVODE shortens h to meet tstop; that is not a collapse.
    const double limit = collapse_limit(opt, t, span);
    if (k < outputs.size() && std::abs(h_next) < limit && run.t_end - t > 2 * limit)
      return run.fail(t, "step size collapsed to " + fmt(h_next) + " s at t = " + fmt(t) + " s (" +
                             largest_component(y, n) +
                             "): the solution may blow up here, or the system is stiff or discontinuous");
  }
  run.result.status = IntegrationStatus::Completed;
  run.result.t_reached = t;
}

}  // namespace kanegen::integrate_detail
