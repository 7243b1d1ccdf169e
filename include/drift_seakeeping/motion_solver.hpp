// Frequency-domain equations of motion (FORMULATION.md §3.4), surge ignored:
//   sum_k [ -omega_e^2 (M_jk + A_jk) + i omega_e (B_jk + Bv_jk) + C_jk ] xi_k = F_j,  j, k = sway..yaw,
// in ship axes about G (REP 103: heave up, roll starboard down, pitch bow down, yaw bow to port),
// complex amplitudes per metre of wave amplitude with time factor exp(+i omega_e t).
#pragma once

#include <complex>

#include <Eigen/Core>
#include <Eigen/LU>

#include "drift_seakeeping/strip_synthesis.hpp"
#include "drift_seakeeping/types.hpp"

namespace drift_seakeeping::core {

/// The 5x5 dynamic stiffness -omega_e^2 (M + A) + i omega_e B + C from 6x6 matrices (surge dropped).
Matrix5cd dynamicStiffness(const Matrix6d& mass, const Matrix6d& added_mass, const Matrix6d& damping,
                           const Matrix6d& restoring, double encounter_frequency);

/// The 5 DOF (sway..yaw) of a 6-vector.
Vector5cd withoutSurge(const Vector6cd& six);

/// Solves the equations of motion with partial-pivoting LU.
Vector5cd solveMotions(const Matrix5cd& stiffness, const Vector5cd& force);

}  // namespace drift_seakeeping::core
