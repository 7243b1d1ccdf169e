// Equations of motion (see motion_solver.hpp).
#include "drift_seakeeping/motion_solver.hpp"

namespace drift_seakeeping::core {

Matrix5cd dynamicStiffness(const Matrix6d& mass, const Matrix6d& added_mass, const Matrix6d& damping,
                           const Matrix6d& restoring, double omega_e) {
  const Matrix6cd full = (-omega_e * omega_e * (mass + added_mass) + restoring).cast<std::complex<double>>() +
                         std::complex<double>(0.0, omega_e) * damping.cast<std::complex<double>>();
  return full.bottomRightCorner<5, 5>();
}

Vector5cd withoutSurge(const Vector6cd& six) { return six.tail<5>(); }

Vector5cd solveMotions(const Matrix5cd& stiffness, const Vector5cd& force) {
  return stiffness.partialPivLu().solve(force);
}

Matrix5cd dynamicStiffness(const MotionEquations& e, double roll_viscous_damping) {
  Matrix6d damping = e.damping;
  damping(kRoll, kRoll) += roll_viscous_damping;
  return dynamicStiffness(e.mass, e.added_mass, damping, e.restoring, e.encounter_frequency);
}

Vector5cd solveMotions(const MotionEquations& e, double roll_viscous_damping) {
  return solveMotions(dynamicStiffness(e, roll_viscous_damping), e.force);
}

}  // namespace drift_seakeeping::core
