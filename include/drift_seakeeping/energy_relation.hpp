// Newman's energy relation: the wave damping of a body at zero speed in deep water from its
// exciting forces over all headings (docs/theory/STRIP_THEORY.md, "Energy-relation wave damping").
//
//   B_ij = k / (8 pi rho g C_g) Re int_0^2pi X_i(mu) conj(X_j(mu)) dmu,  C_g = g / (2 omega),
//        = k omega / (4 pi rho g^2) Re int_0^2pi X_i conj(X_j) dmu,      k = omega^2 / g,
//
// X_j(mu) the exciting force or moment of mode j per metre of wave amplitude in waves of heading
// mu (Newman 1962, "The exciting forces on fixed bodies in waves", J. Ship Res. 6(3); Newman,
// Marine Hydrodynamics, 1977, section 6.19). The radiated power of a motion equals the energy
// flux of its far-field waves, and the Haskind relation ties the far-field amplitude in the
// direction mu + pi to the exciting force in waves of heading mu. The constant is checked against
// the long-wave limit of heave (test_energy_relation): X3 -> rho g Awp in every heading gives
// B33 -> rho omega^3 Awp^2 / (2 g), the radiated power of a pulsating surface source.
#pragma once

#include <vector>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/types.hpp"

namespace drift_seakeeping::core {

/// How the model's wave damping of roll, pitch and yaw is obtained (formulation.wave_damping,
/// docs/reference/MODEL_OPTIONS.md): `strip` integrates the sections' 2D damping; `energy_relation`
/// replaces B44, B55, B66 and their couplings with the other modes by Newman's energy relation on
/// the ordinary strips' own exciting forces, at zero speed only.
enum class WaveDamping { kStrip, kEnergyRelation };

/// "strip", "energy_relation".
const char* waveDampingName(WaveDamping damping);

/// Headings of the periodic trapezoidal rule for a body of length `length` [m] at wave number k:
/// X(mu) = integral over x of f(x) exp(i k x cos mu) holds Fourier orders up to k L / 2 in mu, so
/// X_i conj(X_j) up to k L; the rule with N points integrates orders below N exactly. N is
/// k L + 24, rounded up to a multiple of 4 (so that 0, 90, 180 and 270 deg are nodes), at least 24.
int energyRelationHeadingCount(double wave_number, double length);

/// The 6x6 energy-relation damping from the exciting forces at the headings mu_n = 2 pi n / N,
/// n = 0 .. N-1 (N = forces.size() >= 4), by the periodic trapezoidal rule, at wave frequency
/// omega [rad/s]. Symmetric and positive semi-definite by construction (a Gram matrix).
Matrix6d energyRelationDamping(const std::vector<Vector6cd>& forces, double omega, const Water& water);

/// `damping` with the rows and columns of roll, pitch and yaw (sway .. yaw entries) replaced by
/// those of `energy` (B44, B55, B66, B24, B26, B46, B34, B35, B45, B56, ...); B22, B33, B23 and the
/// surge row and column are kept.
Matrix6d withEnergyRelationRotations(const Matrix6d& damping, const Matrix6d& energy);

}  // namespace drift_seakeeping::core
