// The SUNDIALS CVODE back end (BDF or Adams, Newton iteration with the dense direct linear solver). CVODE runs in
// CV_ONE_STEP mode with tstop = t_end, so every step is checked (finite state, step-size collapse) and output times
// are interpolated with CVodeGetDky from CVODE's own Nordsieck history (run_one_steps). The statistics are CVODE's
// counters.
#include "sundials_common.hpp"

#include <cvode/cvode.h>

namespace kanegen::integrate_detail {
namespace {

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

bool callback_failed(int flag) {
  return flag == CV_RHSFUNC_FAIL || flag == CV_FIRST_RHSFUNC_ERR || flag == CV_REPTD_RHSFUNC_ERR ||
         flag == CV_UNREC_RHSFUNC_ERR || flag == CV_LSETUP_FAIL;
}

const char* explain(int /*flag*/) { return ""; }

const SundialsApi kCvode{"CVODE", CV_ONE_STEP, CVodeFree, CVode, CVodeGetDky, "CVodeGetDky", CVodeGetCurrentTime,
                         CVodeGetCurrentStep, collect_stats, CVodeGetReturnFlagName, callback_failed, explain};

// The integrator's options from ours; false if CVODE refused one.
bool configure(void* mem, SundialsSession& s, SundialsCallbackData& data, const Run& run) {
  const IntegratorOptions& opt = run.opt;
  bool ok = CVodeSetErrHandlerFn(mem, sundials_error_handler, &data) == CV_SUCCESS;
  ok = ok && CVodeInit(mem, sundials_rhs, run.t0, s.y) == CV_SUCCESS;
  ok = ok && CVodeSetUserData(mem, &data) == CV_SUCCESS;
  ok = ok && CVodeSStolerances(mem, opt.rtol, opt.atol) == CV_SUCCESS;
  ok = ok && CVodeSetLinearSolver(mem, s.solver, s.matrix) == CV_SUCCESS;
  if (opt.use_system_jacobian(run.sys)) ok = ok && CVodeSetJacFn(mem, sundials_jacobian) == CV_SUCCESS;
  ok = ok && CVodeSetStopTime(mem, run.t_end) == CV_SUCCESS;
  ok = ok && CVodeSetMaxNumSteps(mem, opt.max_steps) == CV_SUCCESS;
  if (opt.max_order > 0) ok = ok && CVodeSetMaxOrd(mem, opt.max_order) == CV_SUCCESS;
  if (opt.max_step > 0) ok = ok && CVodeSetMaxStep(mem, opt.max_step) == CV_SUCCESS;
  if (opt.min_step > 0) ok = ok && CVodeSetMinStep(mem, opt.min_step) == CV_SUCCESS;
  if (opt.initial_step > 0) ok = ok && CVodeSetInitStep(mem, opt.initial_step) == CV_SUCCESS;
  return ok;
}

}  // namespace

void integrate_cvode(Run& run, const Eigen::VectorXd& x, bool bdf) {
  SundialsCallbackData data;
  data.sys = &run.sys;
  data.n = run.sys.size;
  SundialsSession s(kCvode);
  if (!s.create(run, data, x)) return;
  s.mem = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, s.context);
  if (!s.mem) return s.setup_failed(run, data, "CVodeCreate");
  if (!configure(s.mem, s, data, run)) return s.setup_failed(run, data, "setting CVODE options");
  run_one_steps(run, s, data);
}

}  // namespace kanegen::integrate_detail
