// The seakeeping model of one ship: hull + mass -> hydrostatics, strips, section database ->
// coefficients and motions by the three methods (problem -> solver -> result).
//
// Methods (selectable by name: "strip", "asm", "drift_correction"):
//   strip             ordinary strips, speed U along x, omega_e = omega - k U cos mu; the drift
//                     angle is ignored.
//   asm               Alternative Strip Method: cuts perpendicular to the track at the drift angle,
//                     speed U along the track, heading mu - beta relative to the track, exact
//                     sectional exciting forces, coefficients rotated back to ship axes (default)
//                     or, optionally, equations solved in track axes ("no rotation"); by default
//                     without the cuts' zero-speed residue and with the free-surface cross flow
//                     of the lateral stream (AsmVariant::kConsistent).
//   drift_correction  Adnan & Yasukawa's first-order lateral-drift method: ordinary strips at the
//                     exact omega_e (with drift), speed u = U cos beta along x, plus tau = v omega_e/g
//                     times the O(tau) cross-flow terms, solved as coupled equations (or as
//                     Adnan and Yasukawa's perturbation xi0 + tau xi1).
// At zero drift all three are identical (same strips, same lattice, T = I, tau = 0).
//
// Conventions: conventions.hpp. All 6x6 matrices and 6-vectors are about the centre of gravity G
// in ship body axes (x forward, y port, z up), surge rows and columns zero. The model is
// thread-safe: calls are serialised internally, and sections are solved on worker threads.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "drift_seakeeping/cancellation.hpp"
#include "drift_seakeeping/drift_correction.hpp"
#include "drift_seakeeping/drift_lattice.hpp"
#include "drift_seakeeping/energy_relation.hpp"
#include "drift_seakeeping/hull.hpp"
#include "drift_seakeeping/hull_description.hpp"
#include "drift_seakeeping/hydrostatics.hpp"
#include "drift_seakeeping/motion_solver.hpp"
#include "drift_seakeeping/section_cache.hpp"
#include "drift_seakeeping/request_limits.hpp"
#include "drift_seakeeping/section_database.hpp"
#include "drift_seakeeping/ship_condition.hpp"
#include "drift_seakeeping/strip_sections.hpp"
#include "drift_seakeeping/strip_synthesis.hpp"
#include "drift_seakeeping/viscous_roll_damping.hpp"

namespace drift_seakeeping::core {

/// Corner angle [deg] of the strips' panels (PanelOptions::corner_angle_deg for hull cuts).
constexpr double kHullCutCornerAngleDeg = 60.0;

/// "strip", "asm", "drift_correction".
std::string methodName(StripMethod method);
/// Parses a method name; throws std::invalid_argument naming the unknown value.
StripMethod parseMethod(const std::string& name);

/// ASM variants (docs/DRIFT_METHODS.md, "The consistent ASM"): `seed` is the method as the
/// dissertation defines it; `consistent` removes the oblique cuts' zero-speed residue from the
/// coefficients and forces together, so that at U = 0 it equals the ordinary strip method, and
/// adds the free-surface cross flow (SeakeepingOptions::asm_free_surface_cross_flow).
enum class AsmVariant { kSeed, kConsistent };
/// How the drift correction's equations are solved (docs/DRIFT_METHODS.md): `coupled` solves
/// [-w^2 (M + A0 + tau A1) + i w (B0 + tau B1 + B_v) + C] xi = F0 + tau F1 in one set; `perturbation`
/// is Adnan and Yasukawa's expansion of the solution, xi = xi0 + tau xi1.
enum class DriftCorrectionSolution { kCoupled, kPerturbation };

/// "seed"/"consistent", "coupled"/"perturbation".
const char* asmVariantName(AsmVariant variant);
const char* driftCorrectionSolutionName(DriftCorrectionSolution solution);

/// The model's options. As a file, parameter or flag tree they are read and validated by
/// parseModelOptions (model_options.hpp, docs/MODEL_OPTIONS.md).
struct SeakeepingOptions {
  int strip_count = kDefaultStripCount;
  /// Section discretisation for the strips: 24 panels per section (S-175 RAOs within 1 % of
  /// the peak of a 60-strip, 40-panel solution, see test_strip_convergence and docs/PERFORMANCE.md).
  /// section.roll_axis is derived by the model (the axis through G, (0, KG - draft) in section
  /// axes) and must be left at (0, 0): the constructor refuses any other value.
  SectionSolverOptions section = defaultStripSectionOptions();
  /// Lattice spacing of the section database [rad/s]: < 0 automatic (0.15 sqrt(g/B)), 0 exact.
  double frequency_step = -1.0;
  /// ASM: rotate the track-axis coefficients and forces to ship axes (T Z T^T, T F) and solve
  /// with ship-axis mass and restoring (FORMULATION.md §3.5, default). false is the "no rotation"
  /// variant for comparison: the track-axis coefficients are used as if the track axes were the
  /// ship axes (docs/DRIFT_METHODS.md explains why rotating is the default).
  bool asm_rotate_to_ship_axes = true;
  /// ASM, rotated: keep the lateral-speed parts of the rotated track-axis pitch speed terms,
  /// sin^2(beta) (U/omega_e)^2 A33' = (v/omega_e)^2 A33' in A44 and (v/omega_e)^2 B33' in B44
  /// (docs/DRIFT_METHODS.md, "The speed-squared terms"). Default false: the same STF
  /// U^2/omega_e^2 term overpredicts the Wigley's B55 1.5-2.5 times (VALIDATION.md), the
  /// drift correction has no such term (O(tau^2)), and at 10 deg, 15 kn they triple A44 and put
  /// B44 at 16 % of critical. The uv/omega_e^2 roll-pitch parts and the pitch's (u/omega_e)^2
  /// parts stay.
  bool asm_lateral_speed_squared_added_mass = false;
  bool asm_lateral_speed_squared_damping = false;
  /// ASM: the oblique cuts as defined (seed) or without their zero-speed residue (consistent).
  AsmVariant asm_variant = AsmVariant::kConsistent;
  /// Consistent ASM: add the free-surface cross flow of the lateral stream v = U sin(beta) on the
  /// ordinary strips, tau times the drift correction's cross-flow coefficients and reciprocal
  /// first-order diffraction (DriftMethod::addsFreeSurfaceCrossFlow, docs/DRIFT_METHODS.md, "The
  /// consistent ASM"): the O(beta) term the oblique cuts' 2D problem does not contain. No effect
  /// on the seed variant (the dissertation's method). It is the drift correction's cross-flow
  /// solution: drift_terms.free_surface_cross_flow false removes it from both methods.
  bool asm_free_surface_cross_flow = true;
  /// drift_correction: coupled equations (default) or the first-order perturbation solution.
  DriftCorrectionSolution drift_correction_solution = DriftCorrectionSolution::kCoupled;
  DiffractionModel diffraction = DiffractionModel::kExactSectional;
  /// Froude-Krylov pitch/yaw moments of the longitudinal pressure components (exact long-wave
  /// limits); false reproduces classical STF (and VERES).
  bool longitudinal_froude_krylov = true;
  /// Wave damping of roll, pitch and yaw (energy_relation.hpp, docs/STRIP_THEORY.md): the strips'
  /// 2D damping (default) or, at U = 0, Newman's energy relation on the ordinary strips' exciting
  /// forces over 0-360 deg (B44, B55, B66 and their couplings); at U > 0 both are the strips'.
  WaveDamping wave_damping = WaveDamping::kStrip;
  DriftCorrectionTerms drift_terms;
  /// Viscous roll damping: the model and its parameters (viscous_roll_damping.hpp,
  /// docs/ROLL_DAMPING.md); the bilge keels are part of the hull (HullGeometry::bilge_keels).
  RollDampingOptions roll_damping;
  /// Worker threads for section solves and frequencies, 1..kMaxThreads (request_limits.hpp); a
  /// loop with fewer work items than threads starts one thread per item.
  int threads = 2;
  /// ASM strip sets kept in memory (one per recent drift angle), 1..kMaxCachedDriftAngles.
  int cached_drift_angles = 4;
  /// ASM drift-angle lattice (drift_lattice.hpp, docs/DRIFT_METHODS.md): off by default (exact
  /// cuts at every drift angle); when enabled, drift angles within its range interpolate between
  /// its cut sets, and those beyond use exact cuts. Only a method that opts in
  /// (DriftMethod::interpolatesOnDriftLattice: asm) uses it.
  DriftLatticeOptions drift_lattice;
  /// Persistent section lattice files (section_cache.hpp, docs/CACHE_FORMAT.md); off unless
  /// cache.directory is set.
  SectionCacheOptions cache;
  /// Bytes of solved lattice nodes one section database keeps (the model has one for strip, one
  /// for drift_correction and one per cached ASM drift angle); least recently used nodes beyond
  /// it are evicted and re-solved when needed again. 32 MiB hold about 740 nodes of the S-175 at
  /// 24 panels (45 kB each: 69 rad/s of encounter frequency) or 240 with the drift-correction
  /// data (137 kB each: 22 rad/s).
  std::size_t section_cache_bytes = 32u << 20;
  /// Request limits (Froude number, drift angle, resolved encounter frequency, frequencies per
  /// request): request_limits.hpp, docs/RELIABILITY.md.
  RequestLimits limits;

  static SectionSolverOptions defaultStripSectionOptions();
};

/// The formulation choices a single request may make without other section solves than the
/// model's (the members of SeakeepingOptions of the same names): the variants of the motion
/// spread (motion_spread.hpp) are requests with such a choice.
struct FormulationChoice {
  AsmVariant asm_variant = AsmVariant::kConsistent;
  bool asm_lateral_speed_squared = false;  ///< both speed-squared terms of the ASM
  DriftCorrectionSolution drift_correction_solution = DriftCorrectionSolution::kCoupled;
};
/// `options` with the choice's members replaced.
SeakeepingOptions withFormulation(const SeakeepingOptions& options, const FormulationChoice& choice);

/// Validity limits of the drift methods (docs/DRIFT_METHODS.md, "Which method to use"), and the
/// reason codes of the per-frequency flag `outside_validity`.
/// drift_correction: the body-condition and stream-pressure terms are O(v/(omega_e B)); beyond
/// this ratio the O(tau) correction is no longer small (yaw grows without bound in long waves).
constexpr double kDriftCorrectionLateralRatioLimit = 0.15;  ///< v / (|omega_e| B) [-]
constexpr const char* kValidityLowEncounter = "drift_correction_low_encounter";
/// drift_correction, perturbation solution: xi0 + tau xi1 are the first two terms of the Neumann
/// series of (K0 + tau Z1)^-1 F, which is not uniform where the next term, tau^2 xi2 with
/// K0 xi2 = -Z1 xi1, is not small against tau xi1 (near the roll resonance, where K0^-1 is large:
/// the O(v) couplings detune the resonance instead). Flagged where |tau xi2| > this fraction of
/// |xi1|, both in units of the wave (translations m/m, rotations over k).
constexpr double kPerturbationSolutionLimit = 0.3;  ///< |tau xi2| / |xi1| [-]
constexpr const char* kValidityPerturbation = "drift_correction_perturbation";
/// asm: the documented range of the drift angle (slenderness along the track degrades).
constexpr double kAsmDriftAngleLimit = 10.0 * kPi / 180.0;  ///< |beta| [rad]
constexpr const char* kValidityDriftAngle = "asm_drift_angle";

/// Coefficients at one wave frequency.
struct HydrodynamicsAtFrequency {
  double omega = 0.0;                ///< wave frequency [rad/s]
  double encounter_frequency = 0.0;  ///< omega_e [rad/s] of the method (signed)
  bool near_zero_encounter = false;  ///< |omega_e| below the reliable limit (see encounterLimit)
  /// The method is outside its documented validity here (SeakeepingModel::validityReason).
  bool outside_validity = false;
  std::string validity_reason;  ///< empty, or the reason code (kValidity* below)
  Matrix6d added_mass = Matrix6d::Zero();
  Matrix6d damping = Matrix6d::Zero();          ///< potential (wave) damping only
  /// Per metre of wave amplitude, phase relative to the crest above G. For omega_e < 0 it is
  /// expressed with the time factor exp(+i |omega_e| t) (conjugated), like the motions; A and B are
  /// the same in both conventions.
  Vector6cd exciting_force = Vector6cd::Zero();
};

struct CoefficientSet {
  StripMethod method = StripMethod::kAlternativeStrip;
  ShipCondition condition;
  /// modelOptionsHash of the model's options (model_options.hpp): which options the numbers were
  /// computed with (16 hexadecimal digits).
  std::string model_options;
  Matrix6d mass = Matrix6d::Zero();       ///< rigid-body mass matrix about G
  Matrix6d restoring = Matrix6d::Zero();  ///< hydrostatic restoring about G
  std::vector<HydrodynamicsAtFrequency> frequencies;
};

/// Motions at one wave frequency.
struct FrequencyMotions {
  double omega = 0.0;
  double encounter_frequency = 0.0;
  bool near_zero_encounter = false;
  /// ikeda roll damping: the roll-amplitude iteration did not converge, the damping of its last
  /// estimate was used (viscous_roll_damping.hpp; less reliable roll, like near_zero_encounter).
  bool roll_damping_not_converged = false;
  bool outside_validity = false;  ///< as in HydrodynamicsAtFrequency
  std::string validity_reason;
  /// Complex amplitudes per metre of wave amplitude (sway, heave [m/m], roll, pitch, yaw [rad/m]),
  /// phase relative to the incident wave elevation above G. For omega_e < 0 they are expressed
  /// with the time factor exp(+i |omega_e| t), so a positive phase always means the motion leads.
  Vector5cd amplitude = Vector5cd::Zero();
  double roll_viscous_damping = 0.0;  ///< B44 viscous part used [N m s/rad]
  /// drift_correction with the perturbation solution only: zeroth-order motion and first-order
  /// part (total = zeroth + tau first); zero for the coupled solution
  Vector5cd zeroth_order = Vector5cd::Zero();
  Vector5cd first_order = Vector5cd::Zero();
  double tau = 0.0;  ///< lateral speed parameter v omega_e / g
};

struct MotionSet {
  StripMethod method = StripMethod::kAlternativeStrip;
  ShipCondition condition;
  std::string model_options;  ///< as CoefficientSet::model_options
  std::vector<FrequencyMotions> frequencies;
};

class SeakeepingModel {
 public:
  explicit SeakeepingModel(const HullDescription& description, const SeakeepingOptions& options = {});
  ~SeakeepingModel();

  /// `cancel` (optional) is polled between section solves and frequencies; a cancelled token
  /// ends the call with ComputationCancelled (cancellation.hpp).
  CoefficientSet coefficients(StripMethod method, const ShipCondition& condition, const std::vector<double>& omegas,
                              const CancellationToken* cancel = nullptr);
  /// `formulation` (optional) replaces the model options' formulation choices for this call only
  /// (the result's model_options is then the hash of the options with that choice).
  MotionSet motions(StripMethod method, const ShipCondition& condition, const std::vector<double>& omegas,
                    const CancellationToken* cancel = nullptr, const FormulationChoice* formulation = nullptr);

  /// Checks a request without the hull (finite values, |beta| < pi/2, strictly increasing
  /// frequencies, at most limits.max_frequencies of them); throws std::invalid_argument whose
  /// message names the bad field.
  static void validateRequest(const ShipCondition& condition, const std::vector<double>& omegas,
                              const RequestLimits& limits = {});
  /// Every limit of a request to this model (request_limits.hpp): validateRequest with the
  /// model's limits, the Froude number, the drift angle of the method and the highest encounter
  /// frequency the sections resolve. coefficients() and motions() call it first.
  void checkRequest(StripMethod method, const ShipCondition& condition, const std::vector<double>& omegas) const;
  /// The cost bound of the doors (CLI motions and coefficients, the node's services), after
  /// checkRequest: refuses, naming wave_frequencies, a request whose exact section solves
  /// (exactSolveFrequencies) cost more than limits.max_exact_solve_cost (request_limits.hpp).
  /// The core's own callers (irregular sea, operability) are bounded by their own limits.
  void checkRequestCost(StripMethod method, const ShipCondition& condition, const std::vector<double>& omegas) const;
  /// How many frequencies of a request are solved exactly, not interpolated: those met at
  /// |omega_e| below two steps of the section lattice (all with frequency_step 0), each one solve
  /// of every strip (also those whose |omega_e| is floored to the same section frequency).
  std::size_t exactSolveFrequencies(StripMethod method, const ShipCondition& condition,
                                    const std::vector<double>& omegas) const;
  /// Highest |omega_e| [rad/s] this model's sections resolve (maxEncounterFrequency()).
  double maxEncounterFrequency() const;
  /// The frequencies of `omegas` [rad/s] whose encounter frequency under the method and condition
  /// the sections resolve (|omega_e| <= maxEncounterFrequency()), in their order. The node's topic
  /// predictions use it: a fixed frequency list must not fail as a whole when the speed grows.
  std::vector<double> resolvedFrequencies(StripMethod method, const ShipCondition& condition,
                                          const std::vector<double>& omegas) const;
  /// The parts of validateRequest: a speed U [m/s], a drift angle beta [rad], a whole condition
  /// (checkSpeedThroughWater, checkDriftAngleRange, checkShipCondition of ship_condition.hpp).
  static void validateSpeed(double speed);
  static void validateDriftAngle(double drift_angle);
  static void validateCondition(const ShipCondition& condition);
  /// Encounter frequency of a method (strip ignores the drift).
  double encounterFrequency(StripMethod method, const ShipCondition& condition, double omega) const;
  /// Why the method is outside its documented validity at this signed omega_e, or "" (codes
  /// kValidity*: drift_correction with v/(|omega_e| B) > kDriftCorrectionLateralRatioLimit, B the
  /// largest waterline breadth; asm with |beta| > kAsmDriftAngleLimit; strip has no drift limit,
  /// it ignores the drift by design).
  std::string validityReason(StripMethod method, const ShipCondition& condition, double encounter_frequency) const;
  /// |omega_e| below which results are flagged near_zero_encounter [rad/s].
  double encounterLimit(double speed) const;

  const HullDescription& description() const { return description_; }
  const Hull& hull() const { return *hull_; }
  const Hydrostatics& hydrostatics() const { return hydrostatics_; }
  const SeakeepingOptions& options() const { return options_; }
  /// modelOptionsHash(options()): recorded in every result (model_options.hpp).
  const std::string& optionsHash() const { return options_hash_; }
  /// The hull description's consistency warnings (hullConsistencyWarnings, hull_description.hpp),
  /// computed once on construction from the model's hull and hydrostatics. The CLI prints them on
  /// stderr, the node logs them.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Height of G above the waterline [m] (the roll axis of every section).
  double centreOfGravityHeight() const;
  /// The strips a method uses at a drift angle (ordinary strips for strip / drift_correction).
  StripSet strips(StripMethod method, double drift_angle);
  /// Rotation from the method's strip axes to the axes of its results (ASM: track -> ship).
  Matrix6d rotationFor(StripMethod method, double drift_angle) const;

  /// The ASM drift lattice (options.drift_lattice.enabled), or nullptr.
  const DriftLattice* driftLattice() const;
  /// Builds every missing lattice node with its section nodes over the resolved encounter
  /// frequencies (up to maxEncounterFrequency()), without holding the model's lock: the node's
  /// background fill (shared_model.hpp). Until a stencil's nodes are built, requests at its drift
  /// angles use exact cuts. First, where the lattice's method adds the free-surface cross flow
  /// (the consistent ASM), the cross-flow strips over the same frequencies, which every drift
  /// angle but 0 needs. No-op without a lattice; a cancelled token ends it with
  /// ComputationCancelled.
  void fillDriftLattice(const CancellationToken* cancel = nullptr);

 private:
  FrequencyMotions motionsAt(StripMethod method, const ShipCondition& condition, double omega, SectionDatabase& db,
                             double linear_roll, const SeakeepingOptions& options) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
  HullDescription description_;
  SeakeepingOptions options_;
  std::string options_hash_;
  std::unique_ptr<Hull> hull_;
  Hydrostatics hydrostatics_;
  std::vector<std::string> warnings_;
};

}  // namespace drift_seakeeping::core
