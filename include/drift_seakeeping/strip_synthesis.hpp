// Strip synthesis (FORMULATION.md §3.1-3.2): sectional coefficients and exciting forces integrated
// along the strips into 6x6 ship coefficients (surge row and column zero).
//
// Axes: those of the strip set (ship axes for ordinary strips, track axes for ASM cuts), origin
// at the reference point (G): x along the strip axis, sectional sway along s, roll about the
// strip axis at the height of G. With theta = U/(i omega_e) and the sectional complex matrix
// z(x) = a - i b/omega_e,
//     Z_jk = sum_strips w L_j(x) z(x) R_k(x),   A = Re Z, B = -omega_e Im Z,
// where the force levers L (rows surge..yaw) and motion levers R (columns) are
//     L: sway e2, heave e3, roll e4, pitch -(x + theta) e3, yaw (x + theta) e2,
//     R: sway e2, heave e3, roll e4, pitch -(x - theta) e3, yaw (x - theta) e2
// (Salvesen-Tuck-Faltinsen 1970 without end terms = Yasukawa's New Strip Method; the pitch
// potential is (-x + theta) times the heave potential, and Tuck's theorem turns the -U d/dx
// pressure into the (x + theta) force lever). Unsymmetrical sections give every coupling; the
// levers are built as matrices and multiplied, never listed by hand.
// ASM's oblique cuts (docs/theory/DRIFT_METHODS.md, "Oblique cuts"): the along-track normal
// q = tan(beta) n_s adds the surge lever tan(beta) e2 to L and R (f_xi = tan(beta) f_s), the
// along-track Froude-Krylov force (Gauss) to F_surge, tan(beta) n_s cos mu to the lateral
// diffraction slope, and, through the method's CutModeTerms (oblique_cuts.hpp), the two lever
// modes to pitch and yaw.
// Exciting force per metre of wave amplitude, phase relative to the wave crest at the origin:
//     F = sum_strips w exp(-i k x cos mu) [L0 f_FK(x) + L f_D(x)],  L0 = L with theta = 0,
// with the sectional forces f_FK, f_D of section_excitation.hpp.
// formulation.section_flow: unified adds the unified theory's 3D interaction of the heave flow to
// Z and to the heave and pitch Haskind forces (unified_section_flow.hpp), and its Haskind
// integrals take the hull's longitudinal normal n_x (SectionDatabase::longitudinalNormals).
// With the surge flow (section_surge.hpp; sections solved with SectionSolverOptions::surge) the
// surge row and column come from the strips' surge coefficients, like heave's with the same speed
// levers (surge force lever 1, surge body condition without a U term):
//     Z_1k += sum w z_1l R_lk,   Z_j1 += sum w L_jl z_l1,   Z_11 += sum w z_11,
// the surge exciting force gains the surge diffraction f_D_1, and an ASM cut's n_x replaces the
// tan(beta) n_s levers of its surge row and column; with the unified flow the surge potential
// gets its 3D interaction too (UnifiedSectionFlow::surgeAmplitude).
#pragma once

#include <Eigen/Core>

#include "drift_seakeeping/section_database.hpp"
#include "drift_seakeeping/section_excitation.hpp"
#include "drift_seakeeping/section_surge.hpp"
#include "drift_seakeeping/types.hpp"  // Matrix6d, Vector6cd, Matrix6cd
#include "drift_seakeeping/unified_section_flow.hpp"

namespace drift_seakeeping::core {

/// Conditions of one strip integration.
struct StripSynthesisInput {
  double omega = 0.0;                ///< wave frequency [rad/s]
  double encounter_frequency = 0.0;  ///< signed omega_e [rad/s], |omega_e| > 0
  double speed = 0.0;                ///< U along the strip axis [m/s] (theta terms)
  double wave_heading = kPi;         ///< mu relative to the strip axis [rad]
  DiffractionModel diffraction = DiffractionModel::kExactSectional;
  /// Include the longitudinal Froude-Krylov moments (SectionExcitation); false gives classical STF.
  bool longitudinal_froude_krylov = true;
  /// The sections' flow: the 2D strip potentials or the unified theory's 3D-corrected flow of the
  /// heave potential (unified_section_flow.hpp), in the radiation matrix and the Haskind forces.
  SectionFlow section_flow = SectionFlow::kStrip2d;
  /// Surge as a mode (section_surge.hpp): needs sections with the surge potential.
  bool surge = false;
};

/// 3D coefficients about the strip origin, in the axes of the strip set (DOF order surge..yaw).
struct ShipCoefficients {
  Matrix6d added_mass = Matrix6d::Zero();   ///< [kg, kg m, kg m^2]
  Matrix6d damping = Matrix6d::Zero();      ///< [kg/s, kg m/s, kg m^2/s]
  Vector6cd exciting_force = Vector6cd::Zero();  ///< per metre of wave amplitude [N/m, N m/m]
};

/// Force (6x3) and motion (3x6) lever matrices of a strip at position x with theta = U/(i omega_e).
/// `along_track_slope` = tan(beta) of an ASM cut (0 for ordinary strips) adds the along-track
/// (surge-row/column) part of the body normal, q = tan(beta) n_s (docs/theory/DRIFT_METHODS.md).
Eigen::Matrix<std::complex<double>, 6, 3> forceLevers(double x, std::complex<double> theta, double along_track_slope = 0.0);
Eigen::Matrix<std::complex<double>, 3, 6> motionLevers(double x, std::complex<double> theta, double along_track_slope = 0.0);
/// tan(beta) of the database's strip set [-]: q / n_s of its cuts.
double alongTrackSlope(const SectionDatabase& database);

/// What the cuts of a strip set add to the integration beyond the three section modes: the
/// terms of further modes their section nodes carry (the lever modes of ASM's oblique cuts,
/// oblique_cuts.hpp). The method of the strip set provides them (DriftMethod::cutModeTerms);
/// the defaults add nothing.
class CutModeTerms {
 public:
  virtual ~CutModeTerms() = default;
  /// Added to the complex radiation matrix Z (strip axes) before A and B are taken from it.
  virtual Matrix6cd radiation(const SectionDatabase& database, const std::vector<SectionFrequencyData>& sections,
                              double encounter_frequency, double speed, double density) const;
  /// Added to a strip's exciting force per metre of wave amplitude, without its phase
  /// exp(-i k x cos mu), from its sectional excitation.
  virtual Vector6cd diffraction(const SectionExcitation& excitation, double along_track_slope) const;
};
/// The CutModeTerms of strips without further modes (ordinary strips): nothing added.
const CutModeTerms& noCutModeTerms();

/// Integrates the strips of `database` with the sectional data `sections` (from database.at()),
/// with the terms of the strip set's further modes.
ShipCoefficients integrateStrips(const SectionDatabase& database, const std::vector<SectionFrequencyData>& sections,
                                 const StripSynthesisInput& input, const Water& water,
                                 const CutModeTerms& cut_mode_terms);

/// The radiation part alone for a complex 3x3 sectional matrix per strip, already at the signed
/// encounter frequency (atSignedFrequency; e.g. first-order drift terms): Z (6x6 complex) =
/// sum spacing * forceLevers * z * motionLevers.
/// `surge_flow`: the surge row and column are the surge flow's (surgeRadiation), so an ASM cut's
/// tan(beta) n_s surge levers are left out.
Matrix6cd integrateRadiation(const SectionDatabase& database, const std::vector<Matrix3cd>& sectional,
                             double encounter_frequency, double speed, bool surge_flow = false);

/// The surge coefficients of every strip (section_surge.hpp) at the signed encounter frequency
/// (conjugated for omega_e < 0), from sections with the surge potential; zero for empty strips.
std::vector<SectionSurgeCoefficients> stripSurgeCoefficients(const SectionDatabase& database,
                                                             const std::vector<SectionFrequencyData>& sections,
                                                             double encounter_frequency, double density);
/// The surge row and column of Z from the strips' surge coefficients (formula above).
Matrix6cd surgeRadiation(const SectionDatabase& database, const std::vector<SectionSurgeCoefficients>& surge,
                         double encounter_frequency, double speed);

/// What `flow` adds to the radiation matrix Z of integrateRadiation (zero for strip_2d; the
/// unified correction's radiation otherwise), sections from database.at(|omega_e|).
Matrix6cd sectionFlowRadiation(const SectionDatabase& database, const std::vector<SectionFrequencyData>& sections,
                               double encounter_frequency, double speed, const Water& water, SectionFlow flow,
                               bool surge = false);

/// A = Re Z and B = -omega_e Im Z of a complex coefficient matrix Z = A - i B / omega_e.
ShipCoefficients radiationCoefficients(const Matrix6cd& z, double encounter_frequency);

}  // namespace drift_seakeeping::core
