// The frequency limits of a method's radiation coefficients and their causality check
// (docs/reference/INTEROP.md, "Frequency limits").
//
// Infinite frequency: each strip's section with phi = 0 on the free surface
// (SectionSolver::solveInfiniteFrequency, Green function ln r - ln r1), ASM's lever modes with the
// same Green function, integrated along the strips with the levers of strip_synthesis.hpp at
// theta = U/(i omega_e) = 0 (the speed terms are U/omega_e times a damping that vanishes, or
// (U/omega_e)^2 times an added mass, and vanish in the limit) and taken to ship axes by the
// method's rotation. The drift correction's O(tau) part is left out: its sectional data carry
// 1/K (section_database.hpp), so tau times them falls like g/omega_e (checked in
// test_radiation_limits).
//
// Kramers-Kronig: for a causal radiation force, A(omega) - A(inf) = (2/pi) PV int_0^inf
// B(mu) / (mu^2 - omega^2) dmu (Kotik & Mangulis 1962; Ogilvie 1964). kramersKronigAddedMass
// evaluates it for damping known on a grid, linear between the grid points and zero outside, in
// closed form (the principal value at a grid point cancels between its two intervals).
#pragma once

#include <vector>

#include "drift_seakeeping/seakeeping_model.hpp"

namespace drift_seakeeping::core {

/// Infinite-frequency added mass of `method` at drift angle beta [rad], about G in ship axes
/// (6x6, [kg, kg m, kg m^2]; surge row and column zero, except ASM's along-track terms, unless the
/// model has the surge mode: then its 2D surge problem with phi = 0 on the free surface).
Matrix6d infiniteFrequencyAddedMass(SeakeepingModel& model, StripMethod method, double drift_angle);

/// (2/pi) PV int B(mu)/(mu^2 - omega^2) dmu of damping `damping[n]` at `omegas[n]` (increasing,
/// > 0), piecewise linear between them and zero outside, at frequency `omega` > 0.
Matrix6d kramersKronigAddedMass(const std::vector<double>& omegas, const std::vector<Matrix6d>& damping,
                                double omega);

/// The worst disagreement, over the diagonal entries sway..yaw and the grid frequencies, between
/// A(omega) - A(inf) and the Kramers-Kronig transform of B on the same grid, as a fraction of
/// the range of A_jj (over the grid and A(inf)).
struct KramersKronigResidual {
  double relative = 0.0;  ///< max |A - A_inf - KK(B)| / range(A_jj)
  int mode = -1;          ///< DOF index of the worst entry (1 sway .. 5 yaw)
  double omega = 0.0;     ///< [rad/s] where it occurs
};
KramersKronigResidual kramersKronigResidual(const std::vector<double>& omegas, const std::vector<Matrix6d>& added_mass,
                                            const std::vector<Matrix6d>& damping, const Matrix6d& infinite_frequency);

}  // namespace drift_seakeeping::core
