// The callbacks shared by the CVODE and ARKODE back ends (sundials_common.hpp).
#include "sundials_common.hpp"

#include <sunmatrix/sunmatrix_dense.h>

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

}  // namespace kanegen::integrate_detail
