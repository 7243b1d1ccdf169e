// Viscous roll damping: Ikeda's component method and the fraction-of-critical model (the model
// chosen for the equations of motion and its use there: viscous_roll_damping.hpp).
//
// Everything here is an EQUIVALENT LINEAR damping coefficient B44 [N m s/rad] about the roll axis
// (through G), valid at one roll frequency omega [rad/s] and one roll amplitude phi_a [rad]:
// the damping moment is -B44 * roll_rate. The motion solver iterates phi_a = |xi_4| zeta_a
// (solveRollAmplitude() below does the fixed point robustly).
//
// Sign convention (Ikeda's, kept internally): OG is the distance from the still waterline O DOWN
// to the roll axis G, OG > 0 when G is below the waterline, OG < 0 when G is above it. In the
// package's z-up axes (conventions.hpp) OG = -z_G. IkedaInput::roll_axis_below_waterline is OG.
// Sources and choices for the doubtful items: docs/theory/ROLL_DAMPING.md; validation:
// docs/validation/ROLL_DAMPING_VALIDATION.md.
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "drift_seakeeping/conventions.hpp"

namespace drift_seakeeping::core {

/// One transverse strip of the hull at zero drift.
struct RollDampingSection {
  double x;                       ///< [m] longitudinal position (any origin)
  double spacing;                 ///< [m] strip length (integration weight)
  double waterline_breadth;       ///< B_x [m]
  double draft;                   ///< d_x [m] local draft, waterline to keel
  double area;                    ///< S_x [m^2] submerged section area
  double bilge_keel_width = 0.0;  ///< b_BK [m] of the keel on each side; 0 = no bilge keel here
  /// r_b [m]: distance from the roll axis to the ROOT of the bilge keel (its attachment point on
  /// the hull), as in Ikeda's normal-force and hull-pressure formulas. 0 with a keel present:
  /// estimated by bilgeKeelRadiusEstimate() (the 45-degree point of the bilge circle).
  double bilge_keel_radius = 0.0;
};

/// Inputs of Ikeda's method (all SI).
struct IkedaInput {
  std::vector<RollDampingSection> sections;
  double length;                     ///< Lpp [m]
  double breadth;                    ///< B [m]
  double draft;                      ///< d [m]
  double block_coefficient;          ///< C_b [-]
  double midship_coefficient;        ///< C_M [-]
  double roll_axis_below_waterline;  ///< OG [m], > 0 when the roll axis (G) is BELOW the waterline
  double speed;                      ///< U [m/s] >= 0 through the water (along the track)
  Water water;
  /// Add Kato's turbulent boundary-layer term 0.00814 (r_f^2 phi_a^2 omega / nu)^0.386 to the
  /// friction component. Off by default (laminar Kato, as ITTC 2011, Kawahara et al. 2011 and
  /// VERES); see docs/theory/ROLL_DAMPING.md.
  bool turbulent_friction = false;
  /// Cache of Ikeda's eddy-making coefficient C_R of each section (parallel to `sections`; nullopt
  /// where the method does not apply), filled by withEddyCoefficients() for callers that evaluate
  /// many frequencies and amplitudes. C_R depends on the section and the roll axis only. The cache
  /// is used only while its size matches `sections` and eddy_coefficients_roll_axis equals
  /// roll_axis_below_waterline; otherwise C_R is computed on every call.
  std::vector<std::optional<double>> eddy_coefficients;
  /// OG [m] the cached eddy_coefficients were computed for (NaN: no cache).
  double eddy_coefficients_roll_axis = std::numeric_limits<double>::quiet_NaN();
};

/// `input` with eddy_coefficients computed for its sections and roll axis. A later change of
/// roll_axis_below_waterline or of the number of sections disables the cache (C_R is then
/// recomputed per call); a change of a section's geometry in place is NOT detected: call again.
IkedaInput withEddyCoefficients(IkedaInput input);

/// Equivalent linear roll damping components about the roll axis [N m s/rad].
struct RollDampingComponents {
  double friction = 0;                  ///< B_F, Kato + Ikeda speed factor
  double eddy = 0;                      ///< B_E, Ikeda 1978 naked hull + speed factor
  double lift = 0;                      ///< B_L, hull lift at forward speed
  double bilge_keel_normal = 0;         ///< B_BKN, normal force on the keels
  double bilge_keel_hull_pressure = 0;  ///< B_BKH, hull pressure created by the keels
  double bilge_keel_wave = 0;           ///< B_BKW, not modelled (always 0): see docs
  /// Strips left out: of every component when their geometry is zero, negative or NaN; of the
  /// eddy component only when outside Ikeda's method (sigma > 1, axis below the keel). Each strip
  /// is counted at most once.
  int skipped_sections = 0;
  double total() const;                 ///< sum of the components [N m s/rad]
};

/// Equivalent-linear viscous roll damping at roll frequency omega [rad/s] (> 0) and roll
/// amplitude [rad] (values <= 0 are taken as 0: the amplitude-proportional parts vanish).
/// Throws std::invalid_argument for omega <= 0 or NaN and for invalid ship data.
RollDampingComponents ikedaRollDamping(const IkedaInput& input, double omega, double roll_amplitude);

/// Fraction-of-critical model (THEORY 5.1): B44_total = 2 kappa sqrt(C44 (I44 + A44)) at the
/// natural frequency; returns the viscous part max(0, B44_total - wave_damping) [N m s/rad].
/// kappa [-] in [0, 1), c44 [N m/rad] > 0, inertia_plus_added_inertia [kg m^2] > 0.
double fractionOfCriticalRollDamping(double kappa, double c44, double inertia_plus_added_inertia, double wave_damping);

/// Equal-energy linearisation of B1 phi' + B2 phi'|phi'| for phi = phi_a sin(omega t):
/// B1 + 8/(3 pi) omega phi_a B2 [N m s/rad]. linear B1 [N m s/rad], quadratic B2 [N m s^2/rad^2].
double equivalentLinearDamping(double linear, double quadratic, double omega, double roll_amplitude);

/// Result of solveRollAmplitude().
struct RollAmplitudeSolution {
  double roll_amplitude = 0;  ///< phi_a [rad], consistent with its own damping
  double damping = 0;         ///< B44 [N m s/rad] at that amplitude
  int iterations = 0;         ///< evaluations of the residual A(D(phi_a)) - phi_a
  bool converged = false;     ///< bracket closed to relative_tolerance within max_iterations
};

/// Solves phi_a = amplitude_for_damping(damping_at_amplitude(phi_a)) by bracketing: the root is
/// unique when the damping does not decrease with the amplitude and the response does not grow
/// with the damping (true for Ikeda's components and any linear motion solver). max_iterations
/// bounds the residual evaluations; when it is reached first, converged is false and
/// roll_amplitude is the midpoint of the last interval searched (damping at that point).
/// Typical use:
/// damping_at_amplitude = [&](double a) { return ikedaRollDamping(in, w, a).total() + B44_wave; },
/// amplitude_for_damping = [&](double b) { return |roll RAO(b)| * wave_amplitude; }.
RollAmplitudeSolution solveRollAmplitude(const std::function<double(double)>& damping_at_amplitude,
                                         const std::function<double(double)>& amplitude_for_damping,
                                         double relative_tolerance = 1e-6, int max_iterations = 200);

// ---- Building blocks (used by ikedaRollDamping; public for validation and reuse) ----------------

/// Lewis form of a section: y = M[(1+a1) sin psi - a3 sin 3psi], depth = M[(1-a1) cos psi +
/// a3 cos 3psi], psi = 0 at the keel. The area coefficient is clamped into the range where the
/// Lewis mapping is a simple contour (Journee's bounds, see docs).
struct LewisForm {
  double a1 = 0, a3 = 0;
  double scale = 0;               ///< M [m] = (B/2) / (1 + a1 + a3)
  double half_breadth_ratio = 0;  ///< H0 = B / (2 d)
  double area_coefficient = 0;    ///< sigma actually fitted (after clamping)
};
LewisForm lewisForm(double breadth, double draft, double area);

/// Bilge radius [m] of a section from its area deficit, R = 2d sqrt(H0 (1 - sigma) / (4 - pi)),
/// capped at min(d, B/2); 0 for sigma >= 1 (Ikeda 1978; ITTC 2011).
double bilgeRadius(double breadth, double draft, double area);

/// Distance [m] from the roll axis to the 45-degree point of the bilge circle, the default root
/// position of a bilge keel (ITTC 2011 / Ikeda's model section).
double bilgeKeelRadiusEstimate(double breadth, double draft, double area, double roll_axis_below_waterline);

/// Ikeda's (1978) eddy-damping pressure coefficient C_R [-] of a naked-hull section, such that
/// B'_E0 = (4/(3 pi)) rho d^4 omega phi_a C_R per unit length. Negative values of the empirical
/// fit are returned as 0.
double ikedaEddyCoefficient(double breadth, double draft, double area, double roll_axis_below_waterline);

/// Ikeda's (1978) velocity ratio gamma = V_max / V_mean [-] of the potential flow round the
/// rolling Lewis section (it sets C_P); 1 for a semicircle rolling about its centre.
double ikedaVelocityRatio(double breadth, double draft, double area, double roll_axis_below_waterline);

/// Dimensionless hull-pressure integrals of Ikeda's bilge-keel model (per keel pair, lengths in
/// units of d): negative = A (constant Cp- over S0 on both sides of each keel), positive = B
/// (Cp+ rising linearly from 0 at the waterline and at the centreline to the keel).
struct BilgeKeelPressureIntegrals {
  double negative = 0;  ///< A [-]
  double positive = 0;  ///< B [-]
};
/// half_breadth_ratio H0 = B/(2d), bilge_radius_ratio R/d, roll_axis_ratio OG/d,
/// negative_length_ratio S0/d.
BilgeKeelPressureIntegrals bilgeKeelPressureIntegrals(double half_breadth_ratio, double bilge_radius_ratio,
                                                      double roll_axis_ratio, double negative_length_ratio);

/// Bilge-keel normal-force damping per unit ship length [N m s/rad per m] for the keel pair of one
/// section (Ikeda, Komatsu, Himeno & Tanaka 1976): (8/(3 pi)) rho r_b^3 omega phi_a b f^2 C_D.
double bilgeKeelNormalDampingPerLength(double bilge_keel_width, double bilge_keel_radius, double area_coefficient,
                                       double omega, double roll_amplitude, double density);

/// Bilge-keel hull-pressure damping per unit ship length [N m s/rad per m] for the keel pair of
/// one section (Ikeda, Komatsu, Himeno & Tanaka 1977): (4/(3 pi)) rho r_b^2 d^2 omega phi_a f^2
/// (-A Cp- + B Cp+). Section breadth B_x, draft d_x [m] and area S_x [m^2] set sigma, f, H0 and R;
/// bilge_keel_width b_BK and bilge_keel_radius r_b [m] as in RollDampingSection; OG [m] as in
/// IkedaInput.
double bilgeKeelHullPressureDampingPerLength(double breadth, double draft, double area, double bilge_keel_width,
                                             double bilge_keel_radius, double roll_axis_below_waterline,
                                             double omega, double roll_amplitude, double density);

/// Ikeda's eddy speed factor (0.04 K)^2 / (1 + (0.04 K)^2), K = omega L / U; 1 at U = 0.
double eddySpeedFactor(double omega, double length, double speed);

}  // namespace drift_seakeeping::core
