// The callbacks shared by the CVODE and ARKODE back ends (sundials_common.hpp).
#include "sundials_common.hpp"

#include "eigen_dense_lu.hpp"
#include "serial_vector_ops.hpp"

#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace kanegen::integrate_detail {

int sundials_rhs(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto& data = *static_cast<SundialsCallbackData*>(user_data);
  const double* x = N_VGetArrayPointer(y);
  double* xdot = N_VGetArrayPointer(ydot);
  try {
    int bad = first_non_finite(x, data.n);
    if (bad >= 0) {
      data.failure = non_finite_text("state", "x", x, bad, t);
      return -1;
    }
    const Eigen::Map<const Eigen::VectorXd> x_map(x, data.n);
    Eigen::Map<Eigen::VectorXd> xdot_map(xdot, data.n);
    if (!data.sys->rhs(t, x_map, xdot_map)) {
      data.failure = rhs_failed_text(*data.sys, t);
      return -1;
    }
    bad = first_non_finite(xdot, data.n);
    if (bad >= 0) {
      data.failure = non_finite_text("right-hand side", "xdot", xdot, bad, t);
      return -1;
    }
    return 0;
  } catch (...) {  // an exception must not unwind through SUNDIALS' C frames
    data.user_exception = std::current_exception();
    return -1;
  }
}

int sundials_jacobian(realtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix jac, void* user_data, N_Vector /*tmp1*/,
                      N_Vector /*tmp2*/, N_Vector /*tmp3*/) {
  auto& data = *static_cast<SundialsCallbackData*>(user_data);
  const Eigen::Map<const Eigen::VectorXd> x_map(N_VGetArrayPointer(y), data.n);
  // SUNDIALS dense matrices are column-major and contiguous, like Eigen's default.
  Eigen::Map<Eigen::MatrixXd> jac_map(SM_DATA_D(jac), data.n, data.n);
  try {
    if (!data.sys->jacobian(t, x_map, jac_map)) {
      data.failure = rhs_failed_text(*data.sys, t, "Jacobian");
      return -1;
    }
    const int bad = first_non_finite(jac_map.data(), data.n * data.n);
    if (bad >= 0) {
      data.failure = non_finite_text("Jacobian", "J", jac_map.data(), bad, t) + " (column-major index)";
      return -1;
    }
    return 0;
  } catch (...) {
    data.user_exception = std::current_exception();
    return -1;
  }
}

void sundials_error_handler(int error_code, const char* /*module*/, const char* function, char* msg,
                            void* user_data) {
  if (error_code >= 0) return;
  auto& data = *static_cast<SundialsCallbackData*>(user_data);
  data.solver_message = std::string(function) + ": " + msg;
}

SundialsSession::~SundialsSession() {
  if (mem) api.free_mem(&mem);
  if (solver) SUNLinSolFree(solver);
  if (matrix) SUNMatDestroy(matrix);
  if (y_out) N_VDestroy(y_out);
  if (y) N_VDestroy(y);
  if (context) SUNContext_Free(&context);
}

void SundialsSession::setup_failed(Run& run, const SundialsCallbackData& data, const char* what) const {
  run.fail(run.t0, std::string(api.name) + " set-up failed in " + what +
                       (data.solver_message.empty() ? "" : ": " + data.solver_message));
}

bool SundialsSession::create(Run& run, const SundialsCallbackData& data, const Eigen::VectorXd& x) {
  const int n = static_cast<int>(x.size());
  if (SUNContext_Create(nullptr, &context) != 0) {
    setup_failed(run, data, "SUNContext_Create");
    return false;
  }
  y = N_VNew_Serial(n, context);
  y_out = N_VNew_Serial(n, context);
  matrix = SUNDenseMatrix(n, n, context);
  if (!y || !y_out || !matrix) {
    setup_failed(run, data, "allocating vectors");
    return false;
  }
  use_eigen_vector_ops(y);
  use_eigen_vector_ops(y_out);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y), n) = x;
  solver = make_eigen_dense_lu(context, n, run.sys.second_order);
  if (!solver) setup_failed(run, data, "allocating the dense LU solver");
  return solver != nullptr;
}

namespace {

std::string flag_text(const SundialsApi& api, int flag) {
  char* name = api.flag_name(flag);
  std::string text = name ? name : "unknown";
  std::free(name);
  return text;
}

// The diagnosis of a failed step: our callback's own if one of them failed, else SUNDIALS' flag, where and with
// what step size.
std::string step_failure_text(const SundialsSession& s, const SundialsCallbackData& data, int flag, double t,
                              const double* y, int n) {
  const SundialsApi& api = s.api;
  if (!data.failure.empty() && api.callback_failed(flag))
    return data.failure + " (" + api.name + " " + flag_text(api, flag) + ")";
  double t_cur = t, h_cur = 0;
  api.current_time(s.mem, &t_cur);
  api.current_step(s.mem, &h_cur);
  std::string text = std::string(api.name) + " error " + std::to_string(flag) + " (" + flag_text(api, flag) +
                     ") at t = " + fmt(t_cur) + " s, step size " + fmt(h_cur) + " s, " + largest_component(y, n);
  const std::string meaning = api.explain(flag);
  if (!meaning.empty()) text += ": " + meaning;
  if (!data.solver_message.empty()) text += ": " + data.solver_message;
  return text;
}

}  // namespace

void run_one_steps(Run& run, SundialsSession& s, SundialsCallbackData& data) {
  const SundialsApi& api = s.api;
  const IntegratorOptions& opt = run.opt;
  const int n = data.n;
  const std::vector<double>& outputs = run.output_times;
  const double span = run.t_end - run.t0;
  const double* y = N_VGetArrayPointer(s.y);
  double t = run.t0;  // time of the last accepted step
  std::size_t k = run.first_output;
  while (k < outputs.size()) {
    if (run.result.stats.steps >= opt.max_steps) {
      api.collect_stats(s.mem, run.result.stats);
      return run.fail(t, "maximum number of steps (" + std::to_string(opt.max_steps) + ") reached at t = " + fmt(t) +
                             " s");
    }
    double t_step = t;
    const int flag = api.evolve(s.mem, run.t_end, s.y, &t_step, api.one_step);
    api.collect_stats(s.mem, run.result.stats);
    if (data.user_exception) std::rethrow_exception(data.user_exception);
    if (flag < 0) return run.fail(t, step_failure_text(s, data, flag, t, y, n));
    const int bad = first_non_finite(y, n);
    if (bad >= 0) return run.fail(t, non_finite_text("state", "x", y, bad, t_step));
    double h_next = 0;
    api.current_step(s.mem, &h_next);
    const double t_previous = t;
    t = t_step;
    for (; k < outputs.size() && outputs[k] <= t; ++k) {
      const double* x_k = y;
      if (outputs[k] < t) {  // interpolate inside the step just taken; at its end y is exact
        const int dky_flag = api.get_dky(s.mem, outputs[k], 0, s.y_out);
        if (dky_flag != 0)
          return run.fail(t_previous, std::string(api.get_dky_name) + " failed at t = " + fmt(outputs[k]) + " s (" +
                                          flag_text(api, dky_flag) + ")");
        x_k = N_VGetArrayPointer(s.y_out);
      }
      if (!run.emit(outputs[k], x_k, n)) return;
    }
    // Near t_end the solver shortens h to meet tstop; that is not a collapse.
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
