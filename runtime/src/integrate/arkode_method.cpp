// The SUNDIALS ARKODE back end: ARKStep with an implicit, L-stable, stiffly accurate ESDIRK table of order 3, 4 or 5
// (Kennedy & Carpenter's ARK324L2SA and ARK436L2SA implicit parts, ESDIRK547L2SA), modified Newton with the dense direct
// linear solver and the user Jacobian when OdeSystem::jacobian is set (else ARKODE's difference quotients).
//
// Why L-stable one-step methods: undamped stiff modes (axial beam modes) have eigenvalues on the imaginary axis,
// where BDF of order 3-5 is unstable and BDF 2 is only second order. An L-stable ESDIRK damps a mode it does not
// resolve (R(infinity) = 0) at any order.
//
// The run loop is that of the CVODE back end: ARK_ONE_STEP with tstop = t_end, every step checked, outputs
// interpolated with ARKStepGetDky inside the step just taken.
#include "sundials_common.hpp"

#include <arkode/arkode_arkstep.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstdlib>
#include <string>

namespace kanegen::integrate_detail {
namespace {

struct ArkodeSession {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  N_Vector y_out = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* mem = nullptr;
  ~ArkodeSession() {
    if (mem) ARKStepFree(&mem);
    if (solver) SUNLinSolFree(solver);
    if (matrix) SUNMatDestroy(matrix);
    if (y_out) N_VDestroy(y_out);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

std::string flag_name(int flag) {
  char* name = ARKStepGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
  std::string text = name ? name : "unknown";
  std::free(name);
  return text;
}

void collect_stats(void* mem, IntegrationStats& stats) {
  long steps = 0, error_test_fails = 0, convergence_fails = 0, nfe = 0, nfi = 0, fd_rhs_evals = 0, jac_evals = 0;
  ARKStepGetNumSteps(mem, &steps);
  ARKStepGetNumErrTestFails(mem, &error_test_fails);
  ARKStepGetNumNonlinSolvConvFails(mem, &convergence_fails);
  ARKStepGetNumRhsEvals(mem, &nfe, &nfi);
  ARKStepGetNumLinRhsEvals(mem, &fd_rhs_evals);
  ARKStepGetNumJacEvals(mem, &jac_evals);
  stats.steps = steps;
  stats.rejected = error_test_fails + convergence_fails;
  stats.rhs_evals = nfe + nfi + fd_rhs_evals;
  stats.jac_evals = jac_evals;
}

ARKODE_DIRKTableID esdirk_table(int order) {
  switch (order) {
    case 3: return ARKODE_ARK324L2SA_DIRK_4_2_3;
    case 4: return ARKODE_ARK436L2SA_DIRK_6_3_4;
    // Not ARK548L2SA_DIRK_8_4_5: on x' = i w x its embedded solution is as accurate as the main one (|R - R_hat|
    // is 1/9.7 of |R - exp(z)| at every w h from 0.025 to 0.8), so the error test passes steps 10 times too long;
    // measured on the oscillator: error 1.2e-7 at rtol 1e-10. ESDIRK547L2SA (Kennedy & Carpenter 2016) estimates
    // 4 to 120 times the true local error there.
    default: return ARKODE_ESDIRK547L2SA_7_4_5;
  }
}

}  // namespace

void integrate_arkode(Run& run, const Eigen::VectorXd& x, int order) {
  const IntegratorOptions& opt = run.opt;
  const int n = run.sys.size;
  SundialsCallbackData data;
  data.sys = &run.sys;
  data.n = n;
  ArkodeSession s;
  const auto setup_failed = [&](const char* what) {
    run.fail(run.t0, std::string("ARKODE set-up failed in ") + what +
                         (data.solver_message.empty() ? "" : ": " + data.solver_message));
  };
  if (SUNContext_Create(nullptr, &s.context) != 0) return setup_failed("SUNContext_Create");
  s.y = N_VNew_Serial(n, s.context);
  s.y_out = N_VNew_Serial(n, s.context);
  s.matrix = SUNDenseMatrix(n, n, s.context);
  if (!s.y || !s.y_out || !s.matrix) return setup_failed("allocating vectors");
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(s.y), n) = x;
  s.solver = SUNLinSol_Dense(s.y, s.matrix, s.context);
  s.mem = ARKStepCreate(nullptr, sundials_rhs, run.t0, s.y, s.context);  // fe = null: fully implicit
  if (!s.solver || !s.mem) return setup_failed("ARKStepCreate");
  bool ok = ARKStepSetErrHandlerFn(s.mem, sundials_error_handler, &data) == ARK_SUCCESS;
  ok = ok && ARKStepSetUserData(s.mem, &data) == ARK_SUCCESS;
  ok = ok && ARKStepSetTableNum(s.mem, esdirk_table(order), ARKODE_ERK_NONE) == ARK_SUCCESS;
  ok = ok && ARKStepSStolerances(s.mem, opt.rtol, opt.atol) == ARK_SUCCESS;
  ok = ok && ARKStepSetLinearSolver(s.mem, s.solver, s.matrix) == ARK_SUCCESS;
  if (opt.use_system_jacobian(run.sys)) ok = ok && ARKStepSetJacFn(s.mem, sundials_jacobian) == ARK_SUCCESS;
  // Nonlinear solver: ARKODE's defaults, measured adequate once the iteration matrix follows h (below): Newton
  // stops when its estimated stage error is below 0.1 in the weighted norm of the error test, at most 3
  // iterations, the trivial predictor (the dense-output predictors extrapolate the interpolant, which for stiff
  // components is not meaningful; on the oscillator predictor 1 saved 4 % of the evaluations, and a Newton
  // tolerance of 0.001 instead of 0.1 changed no error).
  // A new Newton iteration matrix I - gamma J (J itself is reused) whenever gamma = h a_ii changes at all. ARKODE's
  // default (0.2) keeps the old matrix for a change of h below 20 % and with it the convergence-rate estimate of
  // the previous step; on a linear problem that rate is ~1e-8, so the first Newton correction, off by the relative
  // change of gamma, passes the convergence test. Each such step then leaves an error of ~ |dgamma / gamma| times
  // the stage correction: on the oscillator, 4e-6 at the first change of h at rtol 1e-8, and 3.8e-4 in all. This
  // was the uncontrolled error of the earlier ARKODE back end. The cost is one LU per change of h; ARKODE keeps h
  // unchanged while the suggested growth is within [1, 1.5], so changes are rare.
  ok = ok && ARKStepSetDeltaGammaMax(s.mem, 1e-12) == ARK_SUCCESS;
  // 20 error-test failures in one step before giving up, not ARKODE's 7: on kane_beam_axial (spin_up_6, rtol 1e-5)
  // esdirk5 stopped at t = 0.36 s with h = 1.6e-4 s after 7 failures in one step; with 20 it completes (539 steps,
  // 1.1e-7 m).
  ok = ok && ARKStepSetMaxErrTestFails(s.mem, 20) == ARK_SUCCESS;
  ok = ok && ARKStepSetStopTime(s.mem, run.t_end) == ARK_SUCCESS;
  ok = ok && ARKStepSetMaxNumSteps(s.mem, opt.max_steps) == ARK_SUCCESS;
  if (opt.max_step > 0) ok = ok && ARKStepSetMaxStep(s.mem, opt.max_step) == ARK_SUCCESS;
  if (opt.min_step > 0) ok = ok && ARKStepSetMinStep(s.mem, opt.min_step) == ARK_SUCCESS;
  if (opt.initial_step > 0) ok = ok && ARKStepSetInitStep(s.mem, opt.initial_step) == ARK_SUCCESS;
  if (!ok) return setup_failed("setting ARKODE options");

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
    const int flag = ARKStepEvolve(s.mem, run.t_end, s.y, &t_step, ARK_ONE_STEP);
    collect_stats(s.mem, run.result.stats);
    if (data.user_exception) std::rethrow_exception(data.user_exception);
    if (flag < 0) {
      double t_cur = t, h_cur = 0;
      ARKStepGetCurrentTime(s.mem, &t_cur);
      ARKStepGetCurrentStep(s.mem, &h_cur);
      std::string text;
      if (!data.failure.empty() && (flag == ARK_RHSFUNC_FAIL || flag == ARK_FIRST_RHSFUNC_ERR ||
                                    flag == ARK_REPTD_RHSFUNC_ERR || flag == ARK_UNREC_RHSFUNC_ERR ||
                                    flag == ARK_LSETUP_FAIL)) {
        text = data.failure + " (ARKODE " + flag_name(flag) + ")";
      } else {
        text = "ARKODE error " + std::to_string(flag) + " (" + flag_name(flag) + ") at t = " + fmt(t_cur) +
               " s, step size " + fmt(h_cur) + " s, " + largest_component(y, n);
        if (flag == ARK_CONV_FAILURE) text += ": Newton iteration did not converge, repeatedly";
        if (!data.solver_message.empty()) text += ": " + data.solver_message;
      }
      return run.fail(t, text);
    }
    const int bad = first_non_finite(y, n);
    if (bad >= 0) return run.fail(t, non_finite_text("state", "x", y, bad, t_step));
    double h_next = 0;
    ARKStepGetCurrentStep(s.mem, &h_next);
    const double t_previous = t;
    t = t_step;
    for (; k < outputs.size() && outputs[k] <= t; ++k) {
      const double* x_k = y;
      if (outputs[k] < t) {  // interpolate inside the step just taken; at its end y is exact
        const int dky_flag = ARKStepGetDky(s.mem, outputs[k], 0, s.y_out);
        if (dky_flag != ARK_SUCCESS)
          return run.fail(t_previous, "ARKStepGetDky failed at t = " + fmt(outputs[k]) + " s (" +
                                          flag_name(dky_flag) + ")");
        x_k = N_VGetArrayPointer(s.y_out);
      }
      if (!run.emit(outputs[k], x_k, n)) return;
    }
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
