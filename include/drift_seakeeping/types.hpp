// The core's Eigen aliases and degree-of-freedom indices, in one place. What the axes and signs
// mean is in conventions.hpp (REP 103 body axes about G, docs/reference/CONVENTIONS.md).
#pragma once

#include <complex>

#include <Eigen/Core>

namespace drift_seakeeping::core {

/// Index of a degree of freedom in 6-DOF arrays (body axes, conventions.hpp).
enum Dof : int { kSurge = 0, kSway = 1, kHeave = 2, kRoll = 3, kPitch = 4, kYaw = 5 };

/// Index of a mode in the 5-DOF vectors of the equations of motion (6-DOF index minus one: strip
/// theory has no surge).
enum MotionMode : int { kMotionSway = 0, kMotionHeave = 1, kMotionRoll = 2, kMotionPitch = 3, kMotionYaw = 4 };

/// Index of a 2D radiation mode of a section in 3-vectors and 3x3 matrices.
enum SectionMode : int { kSectionSway = 0, kSectionHeave = 1, kSectionRoll = 2 };

/// 6-DOF coefficients and forces (ship or strip axes about G).
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6cd = Eigen::Matrix<std::complex<double>, 6, 1>;
using Matrix6cd = Eigen::Matrix<std::complex<double>, 6, 6>;
/// 5-DOF motions and dynamic stiffness (sway..yaw).
using Vector5cd = Eigen::Matrix<std::complex<double>, 5, 1>;
using Matrix5cd = Eigen::Matrix<std::complex<double>, 5, 5>;
using Vector5d = Eigen::Matrix<double, 5, 1>;  ///< 5-DOF real quantities (amplitudes)
/// 3-mode section quantities (sway, heave, roll) and 3-component point motions.
using Matrix3cd = Eigen::Matrix<std::complex<double>, 3, 3>;
using Vector3cd = Eigen::Matrix<std::complex<double>, 3, 1>;

}  // namespace drift_seakeeping::core
