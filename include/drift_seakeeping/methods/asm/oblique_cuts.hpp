// The along-track part of the body normal on ASM's oblique cuts (docs/theory/DRIFT_METHODS.md, "Oblique
// cuts: the complete pressure integration").
//
// On a cut perpendicular to the track at drift angle beta the hull's 3D normal N = (N_xi, N_s,
// N_z) enters per unit ds dxi as the 2D section normal (n_s, n_z) plus the along-track part
// q = N_xi / |(N_s, N_z)| = tan(beta) n_s + n_x / (cos(beta) |(N_s, N_z)|). The second term is the
// ship's own longitudinal normal n_x, which strip theory drops on ordinary strips (surge, the z n_x
// and -y n_x parts of n5 and n6); dropping it here too leaves q = tan(beta) n_s, zero at beta = 0,
// exactly computable from each panel's 2D normal. q enters
//   * the surge row/column (f_xi = tan(beta) f_s, lever matrices in strip_synthesis.hpp),
//   * the diffraction slope (n_z - i n_s sin mu - i q cos mu),
//   * the track-axis pitch normal (z - z_G) q = tan(beta) (z - z_G) n_s and yaw normal
//     -s q = -tan(beta) s n_s: two more 2D modes (the "lever modes") solved with the other three.
#pragma once

#include <vector>

#include "drift_seakeeping/section_database.hpp"
#include "drift_seakeeping/strip_synthesis.hpp"

namespace drift_seakeeping::core {

/// The lever modes of the along-track normal: 0 = (z - z_G) n_s (pitch normal, + q), 1 = s n_s
/// (yaw normal, - q) at the panel mid-points [m], z_G = the solver's roll-axis height.
constexpr int kLeverModes = 2;
Eigen::Matrix<double, Eigen::Dynamic, kLeverModes> leverNormals(const SectionSolver& solver);

/// The radiation node of an ASM cut: the three modes and the two lever potentials
/// (SectionFrequencyData::lever_potentials), from one factorisation.
SectionFrequencyData solveObliqueCutNode(const SectionSolver& solver, double omega, const Water& water);

/// The lever terms of the track-axis radiation matrix (complex Z = A - i B/omega_e, track axes):
/// with g_c = +tan(b) (pitch), -tan(b) (yaw) and the lever modes m_c,
///   Z_{d_c k} += g_c z_{c k} R_k,  Z_{j d_c} += L_j z_{k c} g_c,  Z_{d_c d_e} += g_c g_e z_{c e},
/// z_lm = -rho int phi_m n_l ds (the section solver's normalisation); zero without lever potentials.
Matrix6cd leverRadiation(const SectionDatabase& database, const std::vector<SectionFrequencyData>& sections,
                         double encounter_frequency, double speed, double density);

/// The lever modes' diffraction moments (pitch, yaw entries) per metre of wave amplitude, without
/// exp(-i k x cos mu): g_c times SectionExcitation::lever_diffraction(c), g = +tan(b) (pitch),
/// -tan(b) (yaw); zero for an empty vector.
Vector6cd leverDiffraction(const Eigen::VectorXcd& per_mode, double along_track_slope);

/// The lever modes in the strip synthesis (CutModeTerms of ASM's cuts): leverRadiation and
/// leverDiffraction of SectionExcitation::lever_diffraction; zero on cuts without lever potentials
/// (at beta = 0).
const CutModeTerms& obliqueCutModeTerms();

}  // namespace drift_seakeeping::core
