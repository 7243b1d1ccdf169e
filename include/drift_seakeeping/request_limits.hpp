// The limits of every request the core accepts, in one place (docs/validation/RELIABILITY.md).
//
// The CLI, the ROS services, topics and parameters all reach the core through
// SeakeepingModel::validateRequest / checkRequest and checkModelOptions / checkSeaState below (the
// limits that depend on the method are method_limits.hpp's, the condition's own ship_condition.hpp's), so
// they refuse the same inputs with the same messages. Each limit is either physical (strip theory
// is a slender-body theory for displacement ships) or a resolution limit of the discretisation
// (the sections cannot represent waves shorter than about two panels); inside the limits every
// request has a bounded cost (docs/validation/RELIABILITY.md gives the measured worst cases).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/ship_condition.hpp"  // StripMethod, checkAngle, kMaxAngleMagnitude

namespace drift_seakeeping::core {

struct RequestLimits {
  /// Largest Froude number U / sqrt(g L) [-]. Strip theory assumes a displacement ship with a
  /// steady wave system that does not change the wetted hull; above Fn ~ 0.5 hulls plane, at
  /// Fn = 1 the ship outruns waves of its own length. Requests above it are refused.
  double max_froude_number = 1.0;
  /// Largest |beta| [rad] of the drift methods (asm, drift_correction). ASM cuts the hull
  /// perpendicular to the track: at 45 deg the hull is as long across the track as along it, and
  /// slenderness is gone; the drift correction is first order in v = U sin(beta). 30 deg keeps the
  /// along-track extent about 1.5 times the across-track one for L/B = 7. strip ignores the drift
  /// and only needs |beta| < pi/2.
  double max_drift_angle = 30.0 * kPi / 180.0;
  /// The shortest encounter wave length 2 pi g / omega_e^2 must span at least this many panels
  /// of the widest section (mean panel length h = (B + 2T) / panels, the girth of a box
  /// section): 3.5 panels per wave length is K h <= 1.8. Two (K h = pi) is the bare Nyquist
  /// limit of the exp(-iKy) oscillation of the free-surface Green function and of the exp(Kz)
  /// decay that constant panels can represent at all, three a first usable resolution; 3.5 also
  /// keeps the drift-correction cross-flow quadrature (points ~ B / lambda per node, cost ~
  /// omega_e^3 over the lattice) inside the 2 s budget of a request on two cores
  /// (test_bounded_cost, docs/validation/RELIABILITY.md). S-175 at 24 panels: |omega_e| <= 3.08 rad/s.
  /// More panels raise the highest frequency the model accepts.
  double min_panels_per_wave_length = 3.5;
  /// Most wave frequencies in one request (cost is linear in it).
  std::size_t max_frequencies = 1000;
  /// Lowest wave frequency [rad/s]: a wave of 0.01 rad/s has a period of 628 s and is 616 km
  /// long, far beyond any ocean wave (swell of Tp = 40 s is 0.157 rad/s). Far below it the wave
  /// number omega^2 / g underflows (1e-200 rad/s) and the motion solution is not defined.
  double min_wave_frequency = 0.01;
  /// Most cells (headings x speeds) of one operability polar: the default grid, 36 headings x 6
  /// speeds. Every cell is an irregular-sea response at the points (cost linear in the count;
  /// 360 x 6 cells take 15-38 s).
  std::size_t max_operability_cells = 216;
  /// Largest estimated cost of the exact section solves of one request at the doors (the CLI's
  /// motions and coefficients, the node's ~compute_motions and ~compute_coefficients), in solves
  /// of one ordinary strip section at 24 panels (exactSolveCost). A frequency met at |omega_e|
  /// below two steps of the section lattice (following seas near omega_e = 0; every frequency
  /// with frequency_step 0) is solved exactly on every strip, once per frequency, while all
  /// others interpolate on the few lattice nodes the encounter limit allows. 4500 are 15 such
  /// frequencies of drift_correction on 30 strips (about 0.27 s of CPU, measured), 60 of asm,
  /// 150 of strip: with 1000 frequencies a fresh S-175 model then needs at most about 1.1 s of
  /// CPU (docs/validation/RELIABILITY.md, section 2).
  double max_exact_solve_cost = 4500.0;
};

// Limits of the sea state (wave_spectrum.hpp) [m, s, -].
/// Hs above the largest waves ever measured in the open ocean (~20-30 m).
constexpr double kMaxSignificantWaveHeight = 30.0;
/// Tp range: a JONSWAP sea of Tp = 1 s has waves 1.6 m long (wind ripples), swell rarely
/// exceeds 25 s.
constexpr double kMinPeakPeriod = 1.0;
constexpr double kMaxPeakPeriod = 40.0;
/// cos^(2s) spreading: Mitsuyasu's s_max reaches 75 for long swell; beyond 1000 the sea is
/// long-crested to within 0.1 deg and cos^(2s) underflows.
constexpr double kMaxSpreadingExponent = 1000.0;

// The angle magnitude before wrapping (kMaxAngleMagnitude, checkAngle) and the drift-angle rule
// |beta| < pi/2 of every condition (driftAngleInRange): ship_condition.hpp.

// Limits of the model options (SeakeepingOptions): they bound the memory of the section
// solvers (dense panels x panels matrices per strip) and of the strip loops.
constexpr int kMinStripCount = 4;
constexpr int kMaxStripCount = 400;  // the node's documented ~strip_count range
constexpr int kMinPanels = 8;
constexpr int kMaxPanels = 200;
constexpr int kMaxThreads = 64;
constexpr int kMaxCachedDriftAngles = 64;

/// speed U [m/s]: finite, >= 0 and at most max_froude_number sqrt(g L). Throws
/// std::invalid_argument naming `field`.
void checkSpeed(double speed, double length, double gravity, const RequestLimits& limits,
                const std::string& field = "speed");
/// Wave frequencies [rad/s]: 1..max_frequencies values, finite, >= min_wave_frequency, each at most once (a
/// repeated frequency only repeats work). Any order is accepted: results come in request order.
void checkWaveFrequencies(const std::vector<double>& omegas, const RequestLimits& limits,
                          const std::string& field = "wave_frequencies");
/// Highest |omega_e| [rad/s] the sections of a hull resolve (min_panels_per_wave_length).
double maxEncounterFrequency(double waterline_breadth, double draft, int panels, double gravity,
                             const RequestLimits& limits);
/// Estimated cost [ordinary strip solves at 24 panels] of `exact_frequencies` frequencies solved
/// exactly on `strips` strips of `panels` panels, in `databases` strip sets (the stencil of the
/// drift lattice, else 1), by a method of DriftMethod::exactSolveWeight `method_weight`. The panel
/// factor (panels / 24)^2 is that of the influence matrices.
double exactSolveCost(double method_weight, std::size_t exact_frequencies, int strips, int panels, int databases);
/// Sea state: Hs [m], Tp [s], spreading exponent s [-], each within the limits above; `path`
/// prefixes the field names ("sea_state" -> "sea_state.significant_wave_height: ...").
void checkSeaState(double significant_wave_height, double peak_period, double spreading_exponent,
                   const std::string& path);
/// The integer options of a model: strip_count, panels, threads, cached_drift_angles.
void checkModelOptions(int strip_count, int panels, int threads, int cached_drift_angles);

}  // namespace drift_seakeeping::core
