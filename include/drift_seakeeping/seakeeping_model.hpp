// The seakeeping model of one ship: hull + mass -> hydrostatics, strips, section database ->
// coefficients and motions by the registered methods (drift_method.hpp; problem -> solver ->
// result, the results in seakeeping_results.hpp).
//
// The built-in methods (selectable by name):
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
#include "drift_seakeeping/methods/drift_correction/drift_correction.hpp"
#include "drift_seakeeping/drift_lattice.hpp"
#include "drift_seakeeping/drift_method.hpp"
#include "drift_seakeeping/energy_relation.hpp"
#include "drift_seakeeping/hull.hpp"
#include "drift_seakeeping/hull_checks.hpp"
#include "drift_seakeeping/hull_description.hpp"
#include "drift_seakeeping/hydrostatics.hpp"
#include "drift_seakeeping/motion_solver.hpp"
#include "drift_seakeeping/section_cache.hpp"
#include "drift_seakeeping/request_limits.hpp"
#include "drift_seakeeping/section_database.hpp"
#include "drift_seakeeping/seakeeping_results.hpp"
#include "drift_seakeeping/seakeeping_options.hpp"
#include "drift_seakeeping/ship_condition.hpp"
#include "drift_seakeeping/strip_sections.hpp"
#include "drift_seakeeping/strip_synthesis.hpp"
#include "drift_seakeeping/viscous_roll_damping.hpp"

namespace drift_seakeeping::core {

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
  /// `lattice_memo`: whether the drift lattice's node results of this call are memoised (NodeMemo,
  /// drift_lattice.hpp); the results are the same either way.
  MotionSet motions(StripMethod method, const ShipCondition& condition, const std::vector<double>& omegas,
                    const CancellationToken* cancel = nullptr, const FormulationChoice* formulation = nullptr,
                    NodeMemo lattice_memo = NodeMemo::kRecallAndRemember);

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
  /// The hull description's consistency warnings (hullConsistencyWarnings, hull_checks.hpp),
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
  struct PreparedRequest;  // one request's databases or lattice stencil (seakeeping_model.cpp)
  FrequencyMotions motionsAt(StripMethod method, const PreparedRequest& request, double omega, double linear_roll,
                             const SeakeepingOptions& options) const;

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
