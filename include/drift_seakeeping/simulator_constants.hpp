// Constant hydrodynamic coefficients for robot simulators from the frequency-domain strip theory
// (docs/reference/INTEROP.md "Simulator constants").
//
// A constant-coefficient model is an approximation: added mass and damping of a ship depend on the
// frequency of the motion (and on speed and drift), and one number per mode is right only near
// the frequency it is taken at. Choice made here, per mode j (body axes about G, conventions.hpp):
//   heave, roll, pitch (restoring C_jj > 0): at the undamped natural frequency of the mode alone,
//     omega_j^2 = C_jj / (M_jj + A_jj(omega_j)) (fixed point), added mass A_jj(omega_j) and
//     damping B_jj(omega_j) = radiation damping at resonance, plus for roll the viscous
//     (Ikeda or fraction-of-critical, as the hull description says) B44 the model uses there;
//   sway, yaw (no restoring, no resonance): at the low-frequency end omega_low =
//     SeakeepingModel::encounterLimit(U) (0.1 sqrt(g/L) at rest, wave length ~ 600 L; 2U/L at
//     speed), the model's lowest reliable encounter frequency, standing in for the omega -> 0
//     manoeuvring limit; the radiation damping there is nearly zero and is NOT the
//     manoeuvring (lift and viscous) damping, which a simulator must take from elsewhere;
//   surge: strip theory has none; written as 0 (supply resistance and surge added mass).
// Coefficients are evaluated in beam seas of the track (mu = beta + 90 deg), where
// omega_e = omega, at the condition's speed and drift angle.
//
// Output conventions of the three consumers (checked in test_simulator_constants):
//   VRX usv_gazebo_plugins (Gazebo classic): force = -Ma nudot - D nu with Ma = diag(xDotU, yDotV,
//     zDotW, kDotP, mDotQ, nDotR) and D = diag(xU, yV, zW, kP, mQ, nR), link frame x fwd, y left,
//     z up: the positive magnitudes A_jj, B_jj;
//   VRX on gz, vrx::SimpleHydrodynamics (libSimpleHydrodynamics.so, <link_name>): the same tags
//     and the same positive convention as the classic plugin (force = -Ma nudot + C_A(nu) nu - D nu),
//     plus the quadratic drag tags xUU..nRR (written as 0); a tag left out takes the plugin's
//     default (xDotU 5, xU 20, ...), so every one is written;
//   gz-sim's own Hydrodynamics system (gz::sim::systems::Hydrodynamics, not what VRX loads): the
//     same tags as SNAME derivatives, X_udot = -A11 etc. (negative values);
//   uuv_simulator HMFossen: 6x6 <added_mass> M_A (force -M_A nudot) and <linear_damping> D_L
//     (force +D_L nu, so D_L = -B) in its NED body axes (x fwd, y starboard, z down): both
//     transformed by T = diag(1, -1, -1, 1, -1, -1); surface-vessel buoyancy by
//     <metacentric_width> GM_T, <metacentric_length> GM_L, <water_level_plane_area> A_w,
//     <submerged_height> V / A_w, <volume> V.
#pragma once

#include <array>
#include <iosfwd>
#include <string>

#include "drift_seakeeping/seakeeping_model.hpp"

namespace drift_seakeeping::core {

struct SimulatorConstants {
  std::string hull_name;
  StripMethod method = StripMethod::kStrip;
  double speed = 0.0, drift_angle = 0.0;
  /// Frequency each mode's constants are taken at [rad/s] (0 for surge).
  std::array<double, 6> frequency{};
  std::array<bool, 6> at_resonance{};  ///< true: natural frequency, false: omega_low (or surge)
  Matrix6d added_mass = Matrix6d::Zero();   ///< diagonal A_jj(omega_j) [kg, kg m^2], REP 103 axes
  Matrix6d damping = Matrix6d::Zero();      ///< diagonal B_jj(omega_j) (+ viscous B44) [kg/s, ...]
  double roll_viscous_damping = 0.0;        ///< the viscous part of damping(3, 3) [N m s/rad]
  Matrix6d mass = Matrix6d::Zero();
  Matrix6d restoring = Matrix6d::Zero();
  double volume = 0.0, waterplane_area = 0.0, gm_transverse = 0.0, gm_longitudinal = 0.0;
  double density = 1025.0;
};

/// The constants of one condition (see the header comment). Throws std::invalid_argument
/// naming the bad field.
SimulatorConstants computeSimulatorConstants(SeakeepingModel& model, StripMethod method, double speed,
                                             double drift_angle);

/// The transformation T = diag(1, -1, -1, 1, -1, -1) of a 6x6 matrix to the NED body axes of
/// uuv_simulator: T M T.
Matrix6d toNedBodyAxes(const Matrix6d& rep103);

/// <plugin> element of VRX's usv_gazebo_dynamics_plugin (positive magnitudes).
void writeVrxPlugin(std::ostream& out, const SimulatorConstants& c);
/// <plugin> element of VRX's gz plugin vrx::SimpleHydrodynamics (positive magnitudes).
void writeVrxGzPlugin(std::ostream& out, const SimulatorConstants& c);
/// <plugin> element of gz-sim's Hydrodynamics system (SNAME derivatives, negative).
void writeGzHydrodynamics(std::ostream& out, const SimulatorConstants& c);
/// uuv_simulator <link> hydrodynamic model block (xacro) with the 6x6 matrices in NED axes.
void writeUuvHydroModel(std::ostream& out, const SimulatorConstants& c);
/// Plain table: mode, frequency, where it was taken, A, B.
void writeConstantsTable(std::ostream& out, const SimulatorConstants& c);

}  // namespace drift_seakeeping::core
