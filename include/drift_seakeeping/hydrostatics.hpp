// Hydrostatics, restoring and mass matrices of a hull in its even-keel design condition.
//
// Everything is integrated over the closed hull mesh (hull.hpp): volume and centre of buoyancy
// by the divergence theorem, waterplane moments exactly over the lid polygon. The hull's offsets
// are thus used through the same surface as the strip sections (docs/theory/SECTIONS.md).
//
// The 6x6 matrices refer to the centre of gravity G = (lcg, 0, kg - draft) in the REP 103 body
// axes of conventions.hpp (x forward, y to port, z up), DOF order surge, sway, heave, roll, pitch,
// yaw; heave up, roll starboard down, pitch bow down, yaw bow to port positive. With x, y, z
// measured from G, V the displaced volume, waterplane integrals over the waterplane area A_w,
// the linear hydrostatic and gravity restoring for small motions about G is (derived in
// docs/reference/HULL_FORMAT.md, "Restoring matrix"; the same as WAMIT's with the origin at G):
//   C33 = rho g A_w
//   C34 = C43 = rho g Int y dA
//   C35 = C53 = -rho g Int x dA
//   C44 = rho g [Int y^2 dA + V (z_B - z_G)]       (= rho g V GM_T when m = rho V)
//   C45 = C54 = -rho g Int x y dA
//   C55 = rho g [Int x^2 dA + V (z_B - z_G)]
//   C46 = -rho g V (x_B - x_G),  C56 = -rho g V (y_B - y_G)
//   C64 = C65 = 0 (vertical forces give no yaw moment)
// The weight terms m g (z_G - z_G), m g (x_G - x_G) vanish about G, so the restoring depends on the
// displaced volume only; the mass matrix uses the given mass m:
//   M = diag(m, m, m, m k_xx^2, m k_yy^2, m k_zz^2).
#pragma once

#include <Eigen/Core>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/hull.hpp"
#include "drift_seakeeping/hull_description.hpp"

namespace drift_seakeeping::core {

struct Hydrostatics {
  double volume = 0.0;                           ///< displaced volume V [m^3]
  double displacement_mass = 0.0;                ///< rho V [kg]
  double lcb = 0.0;                              ///< longitudinal centre of buoyancy [m from the AP]
  double kb = 0.0;                               ///< centre of buoyancy [m above the base line]
  double waterplane_area = 0.0;                  ///< A_w [m^2]
  double lcf = 0.0;                              ///< centre of flotation [m from the AP]
  double waterplane_inertia_transverse = 0.0;    ///< I_T = Int y^2 dA [m^4]
  double waterplane_inertia_longitudinal = 0.0;  ///< I_L = Int (x - LCF)^2 dA [m^4]
  double bm_transverse = 0.0;                    ///< BM_T = I_T / V [m]
  double bm_longitudinal = 0.0;                  ///< BM_L = I_L / V [m] (about the LCF)
  double km_transverse = 0.0;                    ///< KM_T = KB + BM_T [m]
  double gm_transverse = 0.0;                    ///< GM_T = KB + BM_T - KG [m]
  double gm_longitudinal = 0.0;                  ///< GM_L = KB + BM_L - KG [m]
  double block_coefficient = 0.0;                ///< C_B = V / (Lpp B T) [-]
  double midship_coefficient = 0.0;              ///< C_M = A_M / (B T) [-], A_M at Lpp/2
  double waterplane_coefficient = 0.0;           ///< C_W = A_w / (Lpp B) [-]
  double prismatic_coefficient = 0.0;            ///< C_P = V / (A_M Lpp) [-]
  double midship_area = 0.0;                     ///< A_M [m^2], the section at x = Lpp/2
  double max_waterline_breadth = 0.0;            ///< B [m], largest breadth of the waterplane
  double wetted_surface = 0.0;                   ///< hull surface under the waterline [m^2] (sides and end faces)
  /// Hydrostatic restoring about G [N/m, N/rad, N m/rad], see the header comment.
  Eigen::Matrix<double, 6, 6> restoring = Eigen::Matrix<double, 6, 6>::Zero();
  /// Rigid-body mass matrix about G [kg, kg m^2].
  Eigen::Matrix<double, 6, 6> mass_matrix = Eigen::Matrix<double, 6, 6>::Zero();
};

/// Hydrostatics of the hull at its design draft with the mass properties `mass` (m, LCG, KG,
/// radii of gyration) in water `water`.
Hydrostatics computeHydrostatics(const Hull& hull, const MassProperties& mass, const Water& water);

}  // namespace drift_seakeeping::core
