// Export of one (speed, drift angle) condition in WAMIT's numeric file formats (docs/reference/INTEROP.md).
//
// Files of one set, all named <base>.<ext>:
//   .1    added mass and radiation damping:   PER  I  J  Abar(I,J)  Bbar(I,J)
//   .3    exciting forces (diffraction):      PER  BETA  I  Mod  Pha  Re  Im
//   .4    motion RAOs:                        PER  BETA  I  Mod  Pha  Re  Im
//   .hst  hydrostatic restoring:              I  J  Cbar(I,J)
//   .gdf  low-order panel geometry of the wetted hull (ULEN GRAV / ISX ISY / NPAN / 4 vertices each)
//   .pot  WAMIT potential control file for the .gdf (periods, headings, XBODY, IMODE)
//   .info companion header: speed, drift angle, method, reference point, period meaning, units
// Layout and non-dimensional forms: WAMIT User Manual v7.4, chapter 3 (definitions) and sections
// 5.2 (numeric output), 5.6 (.hst) and 6 (low-order GDF). With L = ULEN, A the wave amplitude:
//   Abar = A_ij / (rho L^k),  Bbar = B_ij / (rho omega L^k),  k = 3, 4, 5 for 0, 1, 2 rotational
//   indices; Xbar = X_i / (rho g A L^m), m = 2 (forces), 3 (moments); xibar = xi_i / (A / L^n),
//   n = 0 (translations), 1 (rotations); Cbar = C_ij / (rho g L^k), k = 2, 3, 4 for 0, 1, 2
//   rotational indices. Periods [s] and BETA [deg] are dimensional; Pha in degrees.
//
// Conventions mapped (conventions.hpp): WAMIT's body axes are x forward, y to port, z up, its
// time factor exp(+i omega t) and its phases lead the incident-wave elevation at X = Y = 0; BETA
// is measured from +x to the direction the waves travel, counter-clockwise. These are ours, so no
// sign changes or conjugations are needed: the body origin is put at G (XBODY = (0, 0, KG - T))
// so that phases relative to the crest above G are WAMIT's phases. Surge (I = 1) is written only
// when the model has the surge mode (formulation.surge: slender_body); 5-DOF strip theory has none,
// like a WAMIT run with IMODE(1) = 0. Rows of .hst are all 36 entries.
//
// Forward speed (WAMIT has none): the radiation coefficients depend on the encounter frequency
// only, so the .1 rows are evaluated at encounter frequencies omega_e and PER = 2 pi / omega_e
// (Bbar uses omega_e). The .3 and .4 rows are keyed by the incident wave period 2 pi / omega
// (periods = kWave, the default) or by the encounter period 2 pi / |omega_e| (kEncounter, one
// heading only, so that all files share one period grid). Values always use the time factor
// exp(+i |omega_e| t) of the ship (conventions.hpp).
#pragma once

#include <Eigen/Core>
#include <iosfwd>
#include <string>
#include <vector>

#include "drift_seakeeping/hull.hpp"
#include "drift_seakeeping/radiation_limits.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"

namespace drift_seakeeping::core {

/// What the first column of .3 and .4 means.
enum class WamitPeriods { kWave, kEncounter };

/// Exponent k of ULEN in the non-dimensional added mass and damping (0-based DOF indices).
int wamitRadiationExponent(int i, int j);
/// Exponent k of ULEN in the non-dimensional restoring coefficient.
int wamitRestoringExponent(int i, int j);
/// Exponent m of ULEN in the non-dimensional exciting force.
int wamitForceExponent(int i);
/// Exponent n of ULEN in the non-dimensional motion (xibar = xi L^n / A).
int wamitMotionExponent(int i);

/// One heading of a condition: exciting forces and motions at the same wave frequencies.
struct WamitHeading {
  double heading = kPi;  ///< mu [rad]
  std::vector<HydrodynamicsAtFrequency> forces;
  std::vector<FrequencyMotions> motions;
};

/// Everything one WAMIT file set holds, dimensional (SI, about G, conventions.hpp).
struct WamitExport {
  std::string hull_name;
  StripMethod method = StripMethod::kAlternativeStrip;
  double speed = 0.0;        ///< U [m/s]
  double drift_angle = 0.0;  ///< beta [rad]
  double ulen = 1.0;         ///< WAMIT length scale L [m]
  Water water;
  WamitPeriods periods = WamitPeriods::kWave;
  /// G in the hull frame: x from the AP, y, z above the still waterline [m].
  Eigen::Vector3d reference_point = Eigen::Vector3d::Zero();
  /// Radiation coefficients at encounter frequencies: omega == encounter_frequency > 0 [rad/s].
  std::vector<HydrodynamicsAtFrequency> radiation;
  /// The .1 limit rows (added mass only, as WAMIT writes them): PER = 0 the infinite-frequency
  /// added mass (radiation_limits.hpp); PER = -1 the stand-in for the zero-frequency limit, the
  /// added mass at the lowest .1 frequency (strip theory's 2D heave added mass grows like
  /// ln(1/omega) as omega -> 0: heave, pitch and their coupling have no finite limit).
  Matrix6d infinite_frequency_added_mass = Matrix6d::Zero();
  Matrix6d zero_frequency_added_mass = Matrix6d::Zero();
  double zero_frequency_stand_in = 0.0;  ///< [rad/s] the frequency of the PER = -1 row
  /// A(omega) - A(inf) against the Kramers-Kronig transform of the .1 damping (stated in .info).
  KramersKronigResidual kramers_kronig;
  std::vector<WamitHeading> headings;
  Matrix6d restoring = Matrix6d::Zero();  ///< about G
  Matrix6d mass = Matrix6d::Zero();       ///< about G (stated in .info only)
  HullMesh mesh;                          ///< the closed hull mesh (hull frame)
  std::vector<double> skipped_omegas;     ///< wave frequencies left out (|omega_e| too small) [rad/s]
  /// Wave frequencies left out because an encounter frequency of theirs (or, with kWave, the
  /// frequency itself as the .1 encounter frequency) is above what the sections resolve
  /// (SeakeepingModel::maxEncounterFrequency) [rad/s].
  std::vector<double> unresolved_omegas;
  /// The model has the surge mode: surge rows are written (IMODE(1) = 1).
  bool surge = false;
};

/// What to compute for a WAMIT export.
struct WamitRequest {
  StripMethod method = StripMethod::kAlternativeStrip;
  double speed = 0.0;                 ///< U [m/s]
  double drift_angle = 0.0;           ///< beta [rad]
  std::vector<double> headings{kPi};  ///< mu [rad]
  std::vector<double> omegas;         ///< wave frequencies [rad/s] (.3/.4), and encounter ones (.1)
  double ulen = 1.0;                  ///< [m]
  WamitPeriods periods = WamitPeriods::kWave;
};

/// The default frequency grid of an export [rad/s]: n w_max / 60 for n = 2..60, w_max the highest
/// encounter frequency the model's sections resolve (maxEncounterFrequency; the S-175 at 24
/// panels: 3.085 rad/s). Over it the damping has fallen far enough that A(omega) - A(inf) and the
/// Kramers-Kronig transform of B agree within 5 % of A's range at rest (test_radiation_limits).
std::vector<double> defaultWamitFrequencies(const SeakeepingModel& model);

/// Computes a file set's content with the model. The .1 coefficients are taken at omega_e equal
/// to each requested frequency (kWave) or to each |omega_e| of the single heading (kEncounter),
/// evaluated at the wave heading perpendicular to the track, where omega_e = omega exactly.
/// Frequencies flagged near zero encounter are skipped (listed in skipped_omegas), and so are
/// those the sections cannot resolve (unresolved_omegas). The limit rows
/// and the Kramers-Kronig residual are computed with the same method, speed and drift angle.
/// Throws std::invalid_argument naming the bad field.
WamitExport computeWamitExport(SeakeepingModel& model, const WamitRequest& request);

void writeWamitRadiation(std::ostream& out, const WamitExport& data);   ///< .1
void writeWamitExcitation(std::ostream& out, const WamitExport& data);  ///< .3
void writeWamitMotions(std::ostream& out, const WamitExport& data);     ///< .4
void writeWamitRestoring(std::ostream& out, const WamitExport& data);   ///< .hst
void writeWamitGeometry(std::ostream& out, const WamitExport& data);    ///< .gdf
void writeWamitPotentialControl(std::ostream& out, const WamitExport& data, const std::string& gdf_name);  ///< .pot
void writeWamitInfo(std::ostream& out, const WamitExport& data);        ///< .info

/// Writes the seven files <directory>/<base>.{1,3,4,hst,gdf,pot,info}; returns their paths.
/// Throws std::runtime_error naming a file that cannot be written.
std::vector<std::string> writeWamitFileSet(const std::string& directory, const std::string& base,
                                           const WamitExport& data);

/// The period [s] of the first column of .3/.4 for one frequency of `data`.
double wamitExcitationPeriod(const WamitExport& data, double omega, double encounter_frequency);

}  // namespace drift_seakeeping::core
