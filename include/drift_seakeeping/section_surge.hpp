// The 2D surge problem of a strip (docs/theory/SURGE.md): slender-body surge in strip theory.
//
// A hull moving along its axis with unit velocity has the normal velocity n_x, the longitudinal
// part of the body normal (longitudinal_slope.hpp), which is small (of the order of the slope of
// the waterlines) but not zero. In the inner region of slender-body theory the surge potential
// solves the 2D problem of each section with that normal velocity (Newman 1977, Marine
// Hydrodynamics, section 7.4; Newman and Sclavounos 1980): d phi_1/dn = n_x on the contour, the
// free-surface condition at K = omega^2/g and radiation, solved by the section solver with the
// radiation problems' factorisation (SectionSolver::setLongitudinalNormals). Its net flux
// int n_x ds = -dS/dx makes it radiate like a source, as heave does.
//
// The sectional coefficients, per unit length (z = a - i b/omega as section_solver.hpp):
//   z_l1 = -rho int phi_1 n_l ds   (sway, heave, roll force of a surge motion),
//   z_1l = -rho int phi_l n_x ds   (surge force of a sway, heave or roll motion),
//   z_11 = -rho int phi_1 n_x ds.
// Green's second identity for two radiation potentials of the same section gives z_l1 = z_1l
// (the tests check it as a property of the solution).
#pragma once

#include <complex>

#include <Eigen/Core>

#include "drift_seakeeping/section_solver.hpp"
#include "drift_seakeeping/types.hpp"

namespace drift_seakeeping::core {

/// Surge in the equations of motion (formulation.surge): `none` keeps the 5-DOF strip theory
/// (sway..yaw), `slender_body` adds the surge mode of this file (6 DOF).
enum class SurgeMode { kNone, kSlenderBody };
/// "none", "slender_body".
const char* surgeModeName(SurgeMode mode);

/// The surge coefficients of one strip at one frequency [kg/m; roll rows kg].
struct SectionSurgeCoefficients {
  Vector3cd force_from_surge = Vector3cd::Zero();  ///< z_l1, l = sway, heave, roll
  Vector3cd surge_force = Vector3cd::Zero();       ///< z_1l
  std::complex<double> surge_surge = 0.0;          ///< z_11
};

/// The coefficients of `surge_potential` and the radiation `potentials` (panel values, columns
/// sway, heave, roll) with the hull's longitudinal normal `longitudinal_normals` on the panels of
/// `solver`, for water of `density` [kg/m^3].
SectionSurgeCoefficients sectionSurgeCoefficients(const SectionSolver& solver, const PanelPotentials& potentials,
                                                  const Eigen::VectorXcd& surge_potential,
                                                  const Eigen::VectorXd& longitudinal_normals, double density);

}  // namespace drift_seakeeping::core
