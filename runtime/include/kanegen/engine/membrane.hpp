#pragma once
// Geometric stiffening as the gradient of a membrane strain energy (formulation note 3.2;
// docs/formulation.md), shared by the generic engine and the generated code.
#include <Eigen/Core>

#include "kanegen/engine/dual.hpp"
#include "kanegen/engine/multibody.hpp"

namespace kanegen {

// Adds dU/d eta of the membrane energy's non-quadratic part to g (size M, the body's modes) and
// that part of the energy to `strain`. `scratch` has size M. Allocates nothing.
void add_membrane_forces(const BodyModel& body, MembraneEnergy kind, const Eigen::Ref<const Eigen::VectorXd>& eta,
                         Eigen::Ref<Eigen::VectorXd> g, double& strain, Eigen::Ref<Eigen::VectorXd> scratch);

// The same along a direction (dual numbers, for the exact Jacobian of the generated code).
using DualVector = Eigen::Matrix<Dual, Eigen::Dynamic, 1>;
void add_membrane_forces(const BodyModel& body, MembraneEnergy kind, const Eigen::Ref<const DualVector>& eta,
                         Eigen::Ref<DualVector> g, Dual& strain, Eigen::Ref<DualVector> scratch);

}  // namespace kanegen
