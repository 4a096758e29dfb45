// Eigen versions of the serial N_Vector's hot operations (serial_vector_ops.hpp).
#include "serial_vector_ops.hpp"

#include <nvector/nvector_serial.h>

#include <cmath>

#include <Eigen/Core>

namespace kanegen::integrate_detail {

namespace {

using Vec = Eigen::Map<Eigen::VectorXd>;

Vec map(N_Vector v) { return Vec(NV_DATA_S(v), NV_LENGTH_S(v)); }

void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  map(z) = a * map(x) + b * map(y);  // entry by entry: z may be x or y
}

void scale(realtype c, N_Vector x, N_Vector z) { map(z) = c * map(x); }

void constant(realtype c, N_Vector z) { map(z).setConstant(c); }

realtype wsqr_sum(N_Vector x, N_Vector w) { return map(x).cwiseProduct(map(w)).squaredNorm(); }

realtype wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(wsqr_sum(x, w) / static_cast<double>(NV_LENGTH_S(x)));
}

// z = sum_i c_i X_i. z may be X[0] (as in SUNDIALS' own), not another X_i. Three vectors a pass, so
// that z is read and written a third as often as one at a time.
int linear_combination(int nvec, realtype* c, N_Vector* X, N_Vector z) {
  if (nvec < 1) return -1;
  Vec zm = map(z);
  if (X[0] == z) {
    if (c[0] != 1.0) zm *= c[0];
  } else {
    zm = c[0] * map(X[0]);
  }
  int i = 1;
  for (; i + 2 < nvec; i += 3) zm += c[i] * map(X[i]) + c[i + 1] * map(X[i + 1]) + c[i + 2] * map(X[i + 2]);
  if (i + 1 < nvec) zm += c[i] * map(X[i]) + c[i + 1] * map(X[i + 1]);
  else if (i < nvec) zm += c[i] * map(X[i]);
  return 0;
}

}  // namespace

void use_eigen_vector_ops(N_Vector v) {
  v->ops->nvlinearsum = linear_sum;
  v->ops->nvscale = scale;
  v->ops->nvconst = constant;
  v->ops->nvwrmsnorm = wrms_norm;
  v->ops->nvwsqrsumlocal = wsqr_sum;
  v->ops->nvlinearcombination = linear_combination;
}

}  // namespace kanegen::integrate_detail
