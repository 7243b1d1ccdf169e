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
// ASM's oblique cuts (docs/DRIFT_METHODS.md, "Oblique cuts"): the along-track normal
// q = tan(beta) n_s adds the surge lever tan(beta) e2 to L and R (f_xi = tan(beta) f_s), the
// along-track Froude-Krylov force (Gauss) to F_surge, tan(beta) n_s cos mu to the lateral
// diffraction slope, and the two lever modes of oblique_cuts.hpp to pitch and yaw.
// Exciting force per metre of wave amplitude, phase relative to the wave crest at the origin:
//     F = sum_strips w exp(-i k x cos mu) [L0 f_FK(x) + L f_D(x)],  L0 = L with theta = 0,
//     f_FK_l = -rho g int_C n_l exp(k z - i k s sin mu) ds,
//     f_D_l  =  rho omega omega_e int_C phi_l (n_z - i n_y (sin mu + tan(beta) cos mu)) exp(k z - i k s sin mu) ds,
// the exact sectional integral with the radiation potentials phi_l at |omega_e| (STF's
// approximation; FORMULATION.md §2.6). For omega_e < 0 the sectional quantities are the complex
// conjugates of those at |omega_e| (PDStrip section 11); the drift correction's first-order data
// follow their own rule (drift_correction.hpp).
#pragma once

#include <Eigen/Core>

#include "drift_seakeeping/section_database.hpp"
#include "drift_seakeeping/types.hpp"  // Matrix6d, Vector6cd, Matrix6cd

namespace drift_seakeeping::core {

/// How the diffraction part of the sectional exciting force is computed.
enum class DiffractionModel {
  kExactSectional,   ///< the integral above (default; needed for unsymmetrical sections)
  kEquivalentDepth,  ///< Yasukawa's NSM shortcut (symmetric sections), FORMULATION.md §3.2
};

/// Sectional exciting force per metre of wave amplitude, without the factor exp(-i k x cos mu).
struct SectionExcitation {
  Vector3cd froude_krylov = Vector3cd::Zero();  ///< [N/m per m] (roll [N m/m per m])
  Vector3cd diffraction = Vector3cd::Zero();
  /// Froude-Krylov pitch and yaw moments of the longitudinal pressure components (the z n_x and
  /// -y n_x parts of n5 and n6 that strip theory drops), per metre [N m/m per m]. By Gauss'
  /// theorem over the section they are
  ///   m5 = i k cos(mu) rho g int_A (z - z_G) e^{kz - i k s sin mu} dA,
  ///   m6 = -i k cos(mu) rho g int_A s e^{kz - i k s sin mu} dA,
  /// and they make the Froude-Krylov moments consistent with the restoring C55 = rho g (I_L +
  /// V (z_B - z_G)): pitch then tends to k zeta in long head waves (docs/STRIP_THEORY.md).
  std::complex<double> longitudinal_pitch_moment = 0.0;
  std::complex<double> longitudinal_yaw_moment = 0.0;
  /// Along-strip-axis Froude-Krylov force per metre [N/m per m] of the same longitudinal pressure
  /// components, by Gauss' theorem over the section (docs/DRIFT_METHODS.md, oblique cuts):
  ///   f_xi = i k cos(mu) rho g int_A e^{kz - i k s sin mu} dA.
  /// Strip theory drops it on ordinary strips (surge); an ASM cut needs it for the rotation.
  std::complex<double> along_track_force = 0.0;
  /// ASM cuts with lever potentials (oblique_cuts.hpp), exact sectional model only: per lever mode
  /// c, rho omega omega_e int phi_c (n_z - i n_s (sin mu + tan(b) cos mu)) e^{kz - iks sin mu} ds
  /// [N/m per m]; leverDiffraction() turns them into pitch and yaw moments. Empty otherwise.
  Eigen::VectorXcd lever_diffraction;
};

/// The incident wave's depth decay and lateral phase at a section's panel vertices,
/// exp(alpha) with alpha = k z - i k s sin(mu) (and its lateral part beta = -i k s sin(mu)),
/// shared by the panels that meet at a vertex.
struct IncidentWaveAtVertices {
  std::vector<std::complex<double>> alpha, exp_alpha, beta, exp_beta;
};
IncidentWaveAtVertices incidentWaveAtVertices(const SectionPanels& panels, double wavenumber, double wave_heading);

/// int exp(k z - i k s sin mu) ds over each panel [m], exact for straight panels.
Eigen::VectorXcd incidentWavePanelIntegrals(const SectionPanels& panels, const IncidentWaveAtVertices& wave);

/// The sectional exciting force of one strip: `potentials` at |omega_e| (conjugated inside for
/// omega_e < 0), wave number k = omega^2/g, heading mu relative to the strip axis.
SectionExcitation sectionExcitation(const SectionSolver& solver, const SectionFrequencyData& data, double wavenumber,
                                    double wave_heading, double omega, double encounter_frequency,
                                    DiffractionModel model, const Water& water, double along_track_slope = 0.0);

/// Conditions of one strip integration.
struct StripSynthesisInput {
  double omega = 0.0;                ///< wave frequency [rad/s]
  double encounter_frequency = 0.0;  ///< signed omega_e [rad/s], |omega_e| > 0
  double speed = 0.0;                ///< U along the strip axis [m/s] (theta terms)
  double wave_heading = kPi;         ///< mu relative to the strip axis [rad]
  DiffractionModel diffraction = DiffractionModel::kExactSectional;
  /// Include the longitudinal Froude-Krylov moments (SectionExcitation); false gives classical STF.
  bool longitudinal_froude_krylov = true;
};

/// 3D coefficients about the strip origin, in the axes of the strip set (DOF order surge..yaw).
struct ShipCoefficients {
  Matrix6d added_mass = Matrix6d::Zero();   ///< [kg, kg m, kg m^2]
  Matrix6d damping = Matrix6d::Zero();      ///< [kg/s, kg m/s, kg m^2/s]
  Vector6cd exciting_force = Vector6cd::Zero();  ///< per metre of wave amplitude [N/m, N m/m]
};

/// Force (6x3) and motion (3x6) lever matrices of a strip at position x with theta = U/(i omega_e).
/// `along_track_slope` = tan(beta) of an ASM cut (0 for ordinary strips) adds the along-track
/// (surge-row/column) part of the body normal, q = tan(beta) n_s (docs/DRIFT_METHODS.md).
Eigen::Matrix<std::complex<double>, 6, 3> forceLevers(double x, std::complex<double> theta, double along_track_slope = 0.0);
Eigen::Matrix<std::complex<double>, 3, 6> motionLevers(double x, std::complex<double> theta, double along_track_slope = 0.0);
/// tan(beta) of the database's strip set [-]: q / n_s of its cuts.
double alongTrackSlope(const SectionDatabase& database);

/// Integrates the strips of `database` with the sectional data `sections` (from database.at()).
ShipCoefficients integrateStrips(const SectionDatabase& database, const std::vector<SectionFrequencyData>& sections,
                                 const StripSynthesisInput& input, const Water& water);

/// The radiation part alone for a complex 3x3 sectional matrix per strip, already at the signed
/// encounter frequency (atSignedFrequency; e.g. first-order drift terms): Z (6x6 complex) =
/// sum spacing * forceLevers * z * motionLevers.
Matrix6cd integrateRadiation(const SectionDatabase& database, const std::vector<Matrix3cd>& sectional,
                             double encounter_frequency, double speed);

/// A = Re Z and B = -omega_e Im Z of a complex coefficient matrix Z = A - i B / omega_e.
ShipCoefficients radiationCoefficients(const Matrix6cd& z, double encounter_frequency);

}  // namespace drift_seakeeping::core
