// Axes, signs, units and angle definitions of drift_seakeeping: the one place they are defined.
//
// Every quantity in the core library, the CLI and the ROS interface uses these conventions; the
// ROS node only converts world-frame (ENU) yaw angles into the relative angles below.
//
// Body axes (REP 103, also ITTC/STF "z up" seakeeping axes)
//   x forward, y to port, z up; right-handed. The still waterline is z = 0 in 2D section
//   coordinates; the hull input gives heights above the base line and the hull module converts.
//   Motion/force index j: 0 surge, 1 sway, 2 heave, 3 roll, 4 pitch, 5 yaw (6-DOF arrays);
//   the 5-DOF equations of motion use the same order without surge.
//   Rotations are right-handed about the body axes:
//     roll  > 0: starboard side down (port side up),
//     pitch > 0: bow down,
//     yaw   > 0: bow to port.
//   The displacement of a hull point r is xi + theta x r, so at station x the vertical
//   displacement is xi3 - x xi5 and the transverse one xi2 + x xi6 - z xi4 (x, z from the
//   reference point), exactly the combinations of Salvesen-Tuck-Faltinsen (1970).
//   Reference point of all 3D coefficients, forces and motions: the centre of gravity G.
//   Origins: the hull frame (hull mesh, strips, hydrostatics inputs) has x from the aft
//   perpendicular and z = 0 on the still waterline, so G = (lcg, 0, kg - draft) in it; the 3D
//   coefficients, forces and motions use the same axes with the origin moved to G.
//
// 2D sections (y, z): seen in a vertical plane, y to port, z up, fluid in z < 0. A surface-
//   piercing contour runs from its starboard (smaller y) waterline point under the body to its
//   port waterline point, so the body is on the left of the direction of travel; the normal
//   n = (t_z, -t_y) then points out of the body into the fluid. Radiation modes 2 (sway, +y),
//   3 (heave, +z), 4 (roll about a given axis point, right-handed about +x).
//
// Time dependence: x(t) = Re{x_hat exp(+i omega t)} (omega_e for a moving ship). A positive
//   phase leads. The hydrodynamic radiation force is -(a x'' + b x') for a section (per metre)
//   and -(A x'' + B x') for the ship.
//
// Waves: deep water, wave number k = omega^2 / g. The wave heading mu is the angle from the body
//   +x axis to the direction the waves travel TOWARDS, counter-clockwise seen from above:
//   mu = pi head seas, 0 following seas, +pi/2 waves travelling towards port (coming from
//   starboard). Incident elevation, earth-fixed frame aligned with the ship at t = 0:
//     zeta(x, y, t) = zeta_a Re{ exp(i(omega t - k x cos mu - k y sin mu)) },
//   so phases are relative to the wave crest above the reference point (G).
//
// Drift: the ship moves through the water with body-axis velocity (u, v). Its speed along the
//   track is U = sqrt(u^2 + v^2) and the drift angle beta = atan2(v, u): beta > 0 when the ship
//   moves towards port (crabbing to port). Track unit vector t = (cos beta, sin beta, 0), lateral
//   unit vector l = (-sin beta, cos beta, 0) (to the port side of the track).
//   Encounter frequency: omega_e = omega - k (u cos mu + v sin mu) = omega - k U cos(mu - beta).
//
// ROS world frames (only in the node): ENU, yaw counter-clockwise from east. Relative wave
//   heading mu = wrap(psi_waves_towards - psi_ship).
//
// Units: SI throughout (m, s, kg, N, rad). Frequencies are angular [rad/s].
#pragma once

#include <cmath>

#include "drift_seakeeping/types.hpp"  // Dof, the Eigen aliases

namespace drift_seakeeping::core {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEulerGamma = 0.57721566490153286061;

/// Water properties.
struct Water {
  double density = 1025.0;  ///< rho [kg/m^3]
  double gravity = 9.81;    ///< g [m/s^2]
  double kinematic_viscosity = 1.19e-6;  ///< nu [m^2/s] (sea water at 15 C; roll damping only)
};

/// Deep-water wave number k = omega^2 / g [1/m] for a wave frequency omega [rad/s].
inline double deepWaterWavenumber(double omega, double gravity) { return omega * omega / gravity; }

/// Wraps an angle [rad] into (-pi, pi].
inline double wrapAngle(double angle) {
  double a = std::remainder(angle, 2.0 * kPi);  // in [-pi, pi]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

/// Encounter frequency [rad/s] of a ship moving at speed U [m/s] along its track at drift angle
/// beta [rad], in waves of frequency omega [rad/s] with relative heading mu [rad]:
/// omega_e = omega - k U cos(mu - beta) (deep water). May be zero or negative in following seas.
inline double encounterFrequency(double omega, double speed, double drift_angle, double wave_heading,
                                 double gravity) {
  return omega - deepWaterWavenumber(omega, gravity) * speed * std::cos(wave_heading - drift_angle);
}

/// Relative wave heading mu [rad] from the ENU yaw of the ship's x axis and the ENU direction the
/// waves travel towards.
inline double relativeWaveHeading(double ship_yaw_enu, double wave_direction_towards_enu) {
  return wrapAngle(wave_direction_towards_enu - ship_yaw_enu);
}

}  // namespace drift_seakeeping::core
