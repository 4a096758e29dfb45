// The SUNDIALS ARKODE back end: ARKStep with an implicit, L-stable, stiffly accurate ESDIRK table of order 3, 4 or 5
// (Kennedy & Carpenter's ESDIRK325L2SA, ARK436L2SA's implicit part, ESDIRK547L2SA), modified Newton with the dense direct
// linear solver and the user Jacobian when OdeSystem::jacobian is set (else ARKODE's difference quotients).
//
// Why L-stable one-step methods: undamped stiff modes (axial beam modes) have eigenvalues on the imaginary axis,
// where BDF of order 3-5 is unstable and BDF 2 is only second order. An L-stable ESDIRK damps a mode it does not
// resolve (R(infinity) = 0) at any order.
//
// The run loop is the CVODE back end's (run_one_steps): ARK_ONE_STEP with tstop = t_end, every step checked, outputs
// interpolated with ARKStepGetDky inside the step just taken.
#include "sundials_common.hpp"

#include <arkode/arkode_arkstep.h>

namespace kanegen::integrate_detail {
namespace {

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

bool callback_failed(int flag) {
  return flag == ARK_RHSFUNC_FAIL || flag == ARK_FIRST_RHSFUNC_ERR || flag == ARK_REPTD_RHSFUNC_ERR ||
         flag == ARK_UNREC_RHSFUNC_ERR || flag == ARK_LSETUP_FAIL;
}

const char* explain(int flag) {
  return flag == ARK_CONV_FAILURE ? "Newton iteration did not converge, repeatedly" : "";
}

const SundialsApi kArkode{"ARKODE", ARK_ONE_STEP, ARKStepFree, ARKStepEvolve, ARKStepGetDky, "ARKStepGetDky",
                          ARKStepGetCurrentTime, ARKStepGetCurrentStep, collect_stats, ARKStepGetReturnFlagName,
                          callback_failed, explain};

ARKODE_DIRKTableID esdirk_table(int order) {
  switch (order) {
    // ESDIRK325L2SA (Kennedy & Carpenter 2016, stage order 2, 5 stages), not ARK324L2SA's implicit part (4
    // stages): tip error and evaluations of esdirk3 at rtol 1e-5, ARK324 -> ESDIRK325 (quasi-static axial, one run):
    // manipulator spin_up_deploy 7.7e-5 m, 14,948 -> 1.3e-5 m, 13,395; Kane beam spin_up_6 9.5e-5 m, 2,989 ->
    // 2.1e-5 m, 2,757. The same trial of ESDIRK436L2SA for order 4 and ESDIRK547L2SA2 for order 5 moved error
    // and cost together (esdirk4, Kane beam, rtol 1e-6: 8.6e-7 -> 1.5e-6 m at 3,620 -> 3,612 evaluations; esdirk5,
    // manipulator, rtol 1e-5: 9.5e-7 -> 1.3e-6 m at 9,726 -> 9,324): not kept.
    case 3: return ARKODE_ESDIRK325L2SA_5_2_3;
    case 4: return ARKODE_ARK436L2SA_DIRK_6_3_4;
    // Not ARK548L2SA_DIRK_8_4_5: on x' = i w x its embedded solution is as accurate as the main one (|R - R_hat|
    // is 1/9.7 of |R - exp(z)| at every w h from 0.025 to 0.8), so the error test passes steps 10 times too long;
    // measured on the oscillator: error 1.2e-7 at rtol 1e-10. ESDIRK547L2SA (Kennedy & Carpenter 2016) estimates
    // 4 to 120 times the true local error there.
    default: return ARKODE_ESDIRK547L2SA_7_4_5;
  }
}

// The integrator's options from ours; false if ARKODE refused one.
bool configure(void* mem, SundialsSession& s, SundialsCallbackData& data, const Run& run, int order) {
  const IntegratorOptions& opt = run.opt;
  bool ok = ARKStepSetErrHandlerFn(mem, sundials_error_handler, &data) == ARK_SUCCESS;
  ok = ok && ARKStepSetUserData(mem, &data) == ARK_SUCCESS;
  ok = ok && ARKStepSetTableNum(mem, esdirk_table(order), ARKODE_ERK_NONE) == ARK_SUCCESS;
  ok = ok && ARKStepSStolerances(mem, opt.rtol, opt.atol) == ARK_SUCCESS;
  ok = ok && ARKStepSetLinearSolver(mem, s.solver, s.matrix) == ARK_SUCCESS;
  if (opt.use_system_jacobian(run.sys)) ok = ok && ARKStepSetJacFn(mem, sundials_jacobian) == ARK_SUCCESS;
  // Nonlinear solver: Newton stops when its estimated stage error is below 0.1 in the weighted norm of the error
  // test (ARKODE's default; 0.3 or 0.001 changed neither the errors nor the cost measurably), at most 3
  // iterations. The stages start from the maximum-order predictor, the interpolant of the last step extrapolated,
  // and that interpolant is the cubic Hermite one (degree 3: y and f at both ends of the step, nothing to evaluate
  // for it; ESDIRK547's default, degree 4, evaluates f 2 to 3 more times per step whenever it is used, for the
  // predictor and for every step with an output time). Measured with `kanegen study --axial quasi-static
  // --integrators arkode-esdirk5` (rhs evaluations, trivial predictor and default degree -> these):
  //   kane_beam spin_up_6, rtol 1e-5:                 7,968 -> 3,975, tip error 3.2e-7 -> 5.7e-7 m
  //   kane_beam_stiff1000, rtol 1e-4:                 3,021 ->   859, 7.9e-7 -> 2.3e-7 m
  //   space_manipulator spin_up_deploy, rtol 1e-5:   27,265 -> 16,427, 4.6e-7 -> 5.4e-7 m
  // The interpolant's own error shows only at the tightest tolerances (manipulator, rtol 1e-7: 6.0e-9 -> 6.6e-9 m);
  // degree 2 lost a factor of 10 to 20 at every tolerance. Predictor 1 with degree 4 cost more than the trivial
  // predictor (8,520 evaluations on the Kane beam at 1e-4), the variable- and cutoff-order predictors (2, 3) fell
  // in between.
  ok = ok && ARKStepSetInterpolantDegree(mem, 3) == ARK_SUCCESS;
  ok = ok && ARKStepSetPredictorMethod(mem, 1) == ARK_SUCCESS;
  // The stage derivative f(z_i) from the converged Newton solution, f_i = (z_i - a_i) / (h A_ii), instead of one
  // more evaluation of f at z_i: one evaluation per implicit stage fewer (6 of ESDIRK547's 7 stages). f_i is then
  // off by the Newton residual, which the convergence test keeps below 0.1 of the error test's weighted norm.
  // Measured (`kanegen study --axial quasi-static --integrators arkode-esdirk4,arkode-esdirk5`, evaluations and tip
  // error, evaluating -> deducing):
  //   space_manipulator spin_up_deploy, esdirk5 rtol 1e-5:  16,156 -> 9,726, 5.4e-7 -> 9.5e-7 m, 39.3 -> 26.3 ms
  //                                     esdirk5 rtol 1e-6:  30,769 -> 17,196, 8.2e-8 -> 1.2e-7 m
  //                                     esdirk4 rtol 1e-5:  13,100 -> 8,086, 1.56e-5 -> 1.48e-5 m
  //   kane_beam spin_up_6, esdirk5 rtol 1e-5:                3,852 -> 2,978, 9.4e-7 -> 5.4e-7 m, 17.5 -> 8.3 ms
  //   kane_beam_stiff1000, esdirk5 rtol 1e-4:                  857 -> 509, 2.2e-7 -> 2.6e-7 m, 4.8 -> 3.8 ms
  // The error per evaluation is better at every tolerance; the oscillator tests' bounds hold.
  ok = ok && ARKStepSetDeduceImplicitRhs(mem, SUNTRUE) == ARK_SUCCESS;
  // A new Newton iteration matrix I - gamma J (J itself is reused) whenever gamma = h a_ii changes at all. ARKODE's
  // default (0.2) keeps the old matrix for a change of h below 20 % and with it the convergence-rate estimate of
  // the previous step; on a linear problem that rate is ~1e-8, so the first Newton correction, off by the relative
  // change of gamma, passes the convergence test. Each such step then leaves an error of ~ |dgamma / gamma| times
  // the stage correction: on the oscillator, 4e-6 at the first change of h at rtol 1e-8, and 3.8e-4 in all. This
  // was the uncontrolled error of the earlier ARKODE back end. The cost is one LU per change of h; ARKODE keeps h
  // unchanged while the suggested growth is within [1, 1.5], so changes are rare.
  ok = ok && ARKStepSetDeltaGammaMax(mem, 1e-12) == ARK_SUCCESS;
  // 20 error-test failures in one step before giving up, not ARKODE's 7: on kane_beam_axial (spin_up_6, rtol 1e-5)
  // esdirk5 stopped at t = 0.36 s with h = 1.6e-4 s after 7 failures in one step; with 20 it completes (539 steps,
  // 1.1e-7 m).
  ok = ok && ARKStepSetMaxErrTestFails(mem, 20) == ARK_SUCCESS;
  ok = ok && ARKStepSetStopTime(mem, run.t_end) == ARK_SUCCESS;
  ok = ok && ARKStepSetMaxNumSteps(mem, opt.max_steps) == ARK_SUCCESS;
  if (opt.max_step > 0) ok = ok && ARKStepSetMaxStep(mem, opt.max_step) == ARK_SUCCESS;
  if (opt.min_step > 0) ok = ok && ARKStepSetMinStep(mem, opt.min_step) == ARK_SUCCESS;
  if (opt.initial_step > 0) ok = ok && ARKStepSetInitStep(mem, opt.initial_step) == ARK_SUCCESS;
  return ok;
}

}  // namespace

void integrate_arkode(Run& run, const Eigen::VectorXd& x, int order) {
  SundialsCallbackData data;
  data.sys = &run.sys;
  data.n = run.sys.size;
  SundialsSession s(kArkode);
  if (!s.create(run, data, x)) return;
  s.mem = ARKStepCreate(nullptr, sundials_rhs, run.t0, s.y, s.context);  // fe = null: fully implicit
  if (!s.mem) return s.setup_failed(run, data, "ARKStepCreate");
  if (!configure(s.mem, s, data, run, order)) return s.setup_failed(run, data, "setting ARKODE options");
  run_one_steps(run, s, data);
}

}  // namespace kanegen::integrate_detail
