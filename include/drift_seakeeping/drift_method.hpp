// The three ways of treating a drifting ship (strip, asm, drift_correction) as objects behind one
// small interface, and their registry. SeakeepingModel (seakeeping_model.cpp) asks the method
// for everything that differs between them and branches on nothing else. docs/theory/DRIFT_METHODS.md
// describes each method in the same sections: frame, cuts, section solver, transformation to
// ship axes, extra terms, validity limits; and how to add one.
#pragma once

#include <string>
#include <vector>

#include "drift_seakeeping/method_options.hpp"
#include "drift_seakeeping/section_database.hpp"
#include "drift_seakeeping/seakeeping_options.hpp"
#include "drift_seakeeping/ship_condition.hpp"
#include "drift_seakeeping/strip_synthesis.hpp"

namespace drift_seakeeping::core {

/// "strip", "asm", "drift_correction".
std::string methodName(StripMethod method);
/// Parses a method name; throws std::invalid_argument naming the unknown value.
StripMethod parseMethod(const std::string& name);

/// Validity limits of the drift methods (docs/theory/DRIFT_METHODS.md, "Which method to use"), and the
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

/// How a method sees the ship: the strip axis and what moves along and across it.
struct MethodFrame {
  double speed = 0.0;          ///< U along the strip axis [m/s] (the theta / speed terms)
  double heading = kPi;        ///< mu relative to the strip axis [rad]
  double lateral_speed = 0.0;  ///< v [m/s] of the O(tau) terms (drift correction)
};

/// The section solver of a method's cuts: the node solver of its section database and the tag
/// that names that solver in the database's cache key (section_cache.hpp). Two methods whose
/// cuts at one cut angle have the same tag share one database in the model.
struct SectionSolverChoice {
  SectionNodeSolver solver;
  std::string tag;
};

class DriftMethod {
 public:
  virtual ~DriftMethod() = default;
  virtual StripMethod id() const = 0;
  /// The name in files, parameters and messages ("strip", "asm", "drift_correction").
  virtual const char* name() const = 0;
  /// One line for help texts and `drift_seakeeping_cli methods`.
  virtual const char* summary() const = 0;

  /// Frame: speed, heading and lateral speed relative to the strip axis.
  virtual MethodFrame frame(const ShipCondition& condition) const = 0;
  /// Cut angle: the drift angle of the strip cuts (0: perpendicular to the ship's x axis).
  virtual double cutAngle(double drift_angle) const = 0;
  /// The drift angle in the encounter frequency omega_e = omega - k U cos(mu - beta).
  virtual double encounterDriftAngle(double drift_angle) const = 0;
  /// Section solver of the method's strips cut at `cut_angle` (= cutAngle(beta)) [rad]...
  virtual SectionSolverChoice sectionSolver(const SeakeepingOptions& options, double cut_angle) const = 0;
  /// ... and whether the cuts follow the drift angle (cutAngle depends on beta): the model then
  /// keeps one section database per drift angle (options.cached_drift_angles of them), the node
  /// publishes the strips again when beta changes. Otherwise one database serves every beta.
  virtual bool cutsFollowDriftAngle() const = 0;
  /// ... and what the further modes of its cuts add in the strip synthesis (strip_synthesis.hpp;
  /// the ASM's lever modes). Default: nothing.
  virtual const CutModeTerms& cutModeTerms() const { return noCutModeTerms(); }
  /// Transformation from the strip axes to ship axes (6x6, applied as T Z T^T and T F).
  virtual Matrix6d toShipAxes(double drift_angle, const SeakeepingOptions& options) const = 0;
  /// Extra terms on the ship-axis added mass and damping at omega_e; `strip_axes` holds the
  /// coefficients in strip axes. Default: none.
  virtual void addShipAxisTerms(const SeakeepingOptions& options, const ShipCondition& condition, double omega_e,
                                const ShipCoefficients& strip_axes, Matrix6d& added_mass, Matrix6d& damping) const;
  /// Zero-speed residue (options.asm_variant, docs/theory/DRIFT_METHODS.md "The consistent ASM"): whether
  /// the model subtracts, at each frequency, the method's own coefficients and forces at U = 0
  /// (same omega, omega_e and heading) and adds those of the ordinary strips, so that what the
  /// cuts change at U = 0 is removed and only their speed-dependent part remains. Default: no.
  virtual bool removesZeroSpeedResidue(const SeakeepingOptions&) const { return false; }
  /// Free-surface cross flow (options.asm_free_surface_cross_flow, docs/theory/DRIFT_METHODS.md "The
  /// consistent ASM"): whether the model adds, in ship axes, tau times the free-surface share of
  /// the O(tau) terms on the ordinary strips (FirstOrderPart::kFreeSurfaceCrossFlow, in the
  /// lateralStreamFrame of the condition), for a method whose own strips have no lateral stream
  /// in their free surface. Default: no.
  virtual bool addsFreeSurfaceCrossFlow(const SeakeepingOptions&) const { return false; }
  /// Extra terms: the O(tau) first-order coefficients, in the coupled equations of motion or the
  /// second set of the perturbation solution (options.drift_correction_solution, FORMULATION.md
  /// §4.3). Default: none.
  virtual bool hasFirstOrderTerms() const { return false; }
  /// Drift lattice (drift_lattice.hpp, options.drift_lattice): whether interpolating between the
  /// method's exact results at the lattice's drift angles may stand in for new cuts at the
  /// requested one (the model then evaluates frame(), toShipAxes() and the section database of
  /// each stencil node at its drift angle). Needs cuts that follow the drift angle and no first-order
  /// terms. Default: no.
  virtual bool interpolatesOnDriftLattice() const { return false; }
  /// Cost of one exact solve relative to that of one ordinary strip section at 24 panels
  /// (request_limits.hpp, exactSolveCost): a measured ratio of the method's section solver.
  virtual double exactSolveWeight() const = 0;
  /// The method's own model options (formulation.methods.<name>.<key>, method_options.hpp),
  /// recorded when the method is registered; it reads them with methodOption(). Default: none.
  virtual std::vector<MethodOptionSpec> modelOptions() const { return {}; }
  /// Validity limits: whether RequestLimits::max_drift_angle applies (request_limits.hpp)...
  virtual bool limitsDriftAngle() const = 0;
  /// ... and the reason code of a result outside the documented validity (kValidity* above),
  /// or "". `max_waterline_breadth` B [m].
  virtual std::string validityReason(const ShipCondition& condition, double encounter_frequency,
                                     double max_waterline_breadth) const = 0;
};

/// "strip, asm or drift_correction": the registered names, for help texts and messages.
std::string methodNamesText();

/// The rotation from track axes (x along the track, at the drift angle beta [rad] from the ship's
/// x axis) to ship axes of 6-vectors and, as T A T^T, 6x6 matrices: blockdiag(R, R), R the
/// rotation by beta about z (FORMULATION.md §3.5).
Matrix6d trackToShipAxes(double drift_angle);

/// The ship seen from its own x axis: speed u = U cos(beta) along it, lateral speed v = U sin(beta),
/// heading mu (the drift correction's frame, and that of the consistent ASM's cross flow).
MethodFrame lateralStreamFrame(const ShipCondition& condition);

/// The built-in methods, each in its folder (src/core/methods/NAME/, its headers in
/// include/drift_seakeeping/methods/NAME/): methods/strip/strip_method.cpp,
/// methods/asm/asm_method.cpp, methods/drift_correction/drift_correction_method.cpp.
const DriftMethod& stripMethod();
const DriftMethod& alternativeStripMethod();
const DriftMethod& driftCorrectionMethod();

/// The registry (drift_method.cpp): the built-in methods, in the order of StripMethod, then those
/// added with registerDriftMethod.
const std::vector<const DriftMethod*>& driftMethods();
/// Adds a method to the registry (a method outside the built-in ones, linked into a program:
/// its folder holds one static DriftMethodRegistration), with its model options. Its id() is
/// kFirstAddedMethodId or above, its name unique; throws std::invalid_argument otherwise. Not
/// thread-safe: for static initialisation, before any request.
void registerDriftMethod(const DriftMethod& method);
struct DriftMethodRegistration {
  explicit DriftMethodRegistration(const DriftMethod& method) { registerDriftMethod(method); }
};
/// The object of a method.
const DriftMethod& driftMethod(StripMethod method);
/// The method whose cut sets the drift lattice holds (interpolatesOnDriftLattice()), or nullptr.
const DriftMethod* driftLatticeMethod();

}  // namespace drift_seakeeping::core
