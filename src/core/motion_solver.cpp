// Equations of motion (see motion_solver.hpp).
#include "drift_seakeeping/motion_solver.hpp"

namespace drift_seakeeping::core {

Matrix6cd fullDynamicStiffness(const Matrix6d& mass, const Matrix6d& added_mass, const Matrix6d& damping,
                               const Matrix6d& restoring, double omega_e) {
  return (-omega_e * omega_e * (mass + added_mass) + restoring).cast<std::complex<double>>() +
         std::complex<double>(0.0, omega_e) * damping.cast<std::complex<double>>();
}

Matrix5cd dynamicStiffness(const Matrix6d& mass, const Matrix6d& added_mass, const Matrix6d& damping,
                           const Matrix6d& restoring, double omega_e) {
  return fullDynamicStiffness(mass, added_mass, damping, restoring, omega_e).bottomRightCorner<5, 5>();
}

Vector5cd withoutSurge(const Vector6cd& six) { return six.tail<5>(); }

Vector5cd solveMotions(const Matrix5cd& stiffness, const Vector5cd& force) {
  return stiffness.partialPivLu().solve(force);
}

Matrix6cd fullDynamicStiffness(const MotionEquations& e, double roll_viscous_damping) {
  Matrix6d damping = e.damping;
  damping(kRoll, kRoll) += roll_viscous_damping;
  return fullDynamicStiffness(e.mass, e.added_mass, damping, e.restoring, e.encounter_frequency);
}

Matrix5cd dynamicStiffness(const MotionEquations& e, double roll_viscous_damping) {
  return fullDynamicStiffness(e, roll_viscous_damping).bottomRightCorner<5, 5>();
}

Vector6cd solveAllMotions(const MotionEquations& e, double roll_viscous_damping) {
  if (e.surge) return fullDynamicStiffness(e, roll_viscous_damping).partialPivLu().solve(e.force);
  Vector6cd all = Vector6cd::Zero();
  all.tail<5>() = solveMotions(dynamicStiffness(e, roll_viscous_damping), withoutSurge(e.force));
  return all;
}

Vector5cd solveMotions(const MotionEquations& e, double roll_viscous_damping) {
  return solveAllMotions(e, roll_viscous_damping).tail<5>();
}

}  // namespace drift_seakeeping::core
