// Frequency-domain equations of motion (FORMULATION.md §3.4):
//   sum_k [ -omega_e^2 (M_jk + A_jk) + i omega_e (B_jk + Bv_jk) + C_jk ] xi_k = F_j,  j, k = sway..yaw,
// or j, k = surge..yaw with the surge mode (formulation.surge: slender_body, section_surge.hpp),
// in ship axes about G (REP 103: heave up, roll starboard down, pitch bow down, yaw bow to port),
// complex amplitudes per metre of wave amplitude with time factor exp(+i omega_e t).
#pragma once

#include <complex>

#include <Eigen/Core>
#include <Eigen/LU>

#include "drift_seakeeping/strip_synthesis.hpp"
#include "drift_seakeeping/types.hpp"

namespace drift_seakeeping::core {

/// The 6x6 dynamic stiffness -omega_e^2 (M + A) + i omega_e B + C.
Matrix6cd fullDynamicStiffness(const Matrix6d& mass, const Matrix6d& added_mass, const Matrix6d& damping,
                               const Matrix6d& restoring, double encounter_frequency);
/// Its sway..yaw block (surge dropped).
Matrix5cd dynamicStiffness(const Matrix6d& mass, const Matrix6d& added_mass, const Matrix6d& damping,
                           const Matrix6d& restoring, double encounter_frequency);

/// The 5 DOF (sway..yaw) of a 6-vector.
Vector5cd withoutSurge(const Vector6cd& six);

/// Solves the equations of motion with partial-pivoting LU.
Vector5cd solveMotions(const Matrix5cd& stiffness, const Vector5cd& force);

/// The equations of motion at one encounter frequency without the viscous roll damping, in ship
/// axes about G: the data the roll-damping stage (viscous_roll_damping.hpp) solves at each trial
/// B44_viscous, so that no callback passes between the two stages.
struct MotionEquations {
  Matrix6d mass = Matrix6d::Zero(), added_mass = Matrix6d::Zero(), damping = Matrix6d::Zero(),
           restoring = Matrix6d::Zero();
  double encounter_frequency = 0.0;  ///< omega_e [rad/s], signed as the coefficients were taken
  /// Exciting force per metre of wave amplitude, surge..yaw; its surge entry only counts with `surge`.
  Vector6cd force = Vector6cd::Zero();
  /// The surge mode takes part (6 DOF); otherwise surge rows, columns and force are ignored.
  bool surge = false;
};

/// The sway..yaw dynamic stiffness of `equations` with `roll_viscous_damping` [N m s/rad] added to B44.
Matrix5cd dynamicStiffness(const MotionEquations& equations, double roll_viscous_damping);
/// The 6x6 dynamic stiffness of `equations` with `roll_viscous_damping` added to B44.
Matrix6cd fullDynamicStiffness(const MotionEquations& equations, double roll_viscous_damping);

/// The motions (sway..yaw) of `equations` with `roll_viscous_damping` [N m s/rad] added to B44:
/// of the 6x6 system with the surge mode, of the 5x5 one otherwise.
Vector5cd solveMotions(const MotionEquations& equations, double roll_viscous_damping);
/// All six motions (surge..yaw; surge 0 without the surge mode).
Vector6cd solveAllMotions(const MotionEquations& equations, double roll_viscous_damping);

}  // namespace drift_seakeeping::core
