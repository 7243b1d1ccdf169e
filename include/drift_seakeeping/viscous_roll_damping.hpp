// Viscous roll damping of the ship in the equations of motion: the model chosen by the model
// option formulation.roll_damping (RollDampingOptions, docs/reference/MODEL_OPTIONS.md), with the bilge
// keels of the hull description (hull.bilge_keels), applied to the ship-axis roll (4,4) entry.
//   fraction_of_critical  B44_total = 2 kappa sqrt(C44 (I44 + A44)) at the natural roll frequency
//                         omega_phi = sqrt(C44 / (I44 + A44(omega_phi))) (encounter frequency,
//                         coefficients of the current method and condition); the viscous part
//                         max(0, B44_total - B44_wave(omega_phi)) is used at every frequency.
//   ikeda                 Ikeda's components (ikeda_roll_damping.hpp) from the ordinary strips, at each
//                         encounter frequency, linearised at the roll amplitude
//                         phi_a = |xi4| * linearization_wave_amplitude (iterated to consistency),
//                         or at the fixed roll_amplitude when one is given. Known limits (keel
//                         length rounded to whole strips; irregular seas linearised per frequency
//                         at linearization_wave_amplitude): docs/theory/ROLL_DAMPING.md section 6.
//   none                  potential damping only.
#pragma once

#include <functional>
#include <string>

#include "drift_seakeeping/config_node.hpp"
#include "drift_seakeeping/hull_description.hpp"
#include "drift_seakeeping/hydrostatics.hpp"
#include "drift_seakeeping/motion_solver.hpp"
#include "drift_seakeeping/ikeda_roll_damping.hpp"
#include "drift_seakeeping/strip_sections.hpp"

namespace drift_seakeeping::core {

enum class RollDampingModel { kFractionOfCritical, kIkeda, kNone };

/// How the viscous roll damping is modelled (FORMULATION.md §5): the model option group
/// formulation.roll_damping (SeakeepingOptions::roll_damping, docs/reference/MODEL_OPTIONS.md).
struct RollDampingOptions {
  RollDampingModel model = RollDampingModel::kFractionOfCritical;
  double fraction_of_critical = 0.05;         ///< kappa [-] for kFractionOfCritical, in [0, 1)
  double linearization_wave_amplitude = 1.0;  ///< [m] regular-wave amplitude for Ikeda's equivalent
                                              ///< linearisation (iterated on the roll response)
  double roll_amplitude = 0.0;                ///< [rad] if > 0: fixed roll amplitude for Ikeda, no iteration
};

/// The YAML/parameter spelling of a roll-damping model ("ikeda", "fraction_of_critical", "none").
std::string rollDampingModelName(RollDampingModel model);

/// Checks the ranges of `options` (fraction_of_critical in [0, 1), linearization_wave_amplitude
/// > 0 m, roll_amplitude in [0, pi/2) rad); messages start with `path` (e.g.
/// "model.formulation.roll_damping.fraction_of_critical: ..."). Throws ConfigError.
void validateRollDampingOptions(const RollDampingOptions& options, const std::string& path);

/// The motions at one frequency with the viscous roll damping that goes with them.
struct RollDampedMotions {
  Vector5cd motions = Vector5cd::Zero();  ///< sway..yaw, solveMotions(equations, damping)
  double damping = 0.0;                   ///< B44 viscous [N m s/rad]
  /// ikeda without a fixed roll_amplitude: the roll-amplitude iteration converged. false: it
  /// ran out of its evaluation budget and its last estimate is used. Always true for the other
  /// models.
  bool converged = true;
};

/// What the fraction-of-critical model needs from the current method: the radiation
/// coefficients in ship axes about G at an encounter frequency.
struct RollDampingRequest {
  std::function<ShipCoefficients(double encounter_frequency)> radiation_at;
};

class ViscousRollDamping {
 public:
  /// `options` chooses the model; the bilge keels are the description's (hull.bilge_keels).
  ViscousRollDamping(const HullDescription& description, const RollDampingOptions& options,
                     const Hydrostatics& hydrostatics, const StripSet& ordinary_strips);

  /// Constant viscous B44 [N m s/rad] of the fraction-of-critical model (0 for the others).
  double linearDamping(const RollDampingRequest& request) const;
  /// The motions of `equations` (one encounter frequency, without viscous roll damping) with the
  /// viscous roll damping of the model, the damping used and whether it is self-consistent: the
  /// one place where the motion solve and the damping evaluation alternate.
  /// fraction_of_critical and none: B44 = linear_damping, one solve. ikeda: Ikeda's total at
  /// |omega_e| and the fixed roll_amplitude (one solve), or at the roll amplitude phi_a =
  /// |xi_4(B44(phi_a))| linearization_wave_amplitude that solveRollAmplitude() brackets, each of
  /// its residuals one Ikeda evaluation and one solve of `equations`, then a final solve at the
  /// damping found. If that iteration does not converge within its evaluation budget, the damping
  /// at its last estimate is used and `converged` is false (the motions carry the flag
  /// roll_damping_not_converged, the CLI and the node warn).
  RollDampedMotions solveWithEquivalentRollDamping(const MotionEquations& equations, double linear_damping,
                                                   double speed) const;

 private:
  /// Ikeda's input for the ship at a speed (ordinary strips, bilge keels of the description).
  IkedaInput ikedaInput(double speed) const;
  /// Natural roll frequency [rad/s] with the added inertia of `request`: the fixed point of
  /// omega^2 = C44 / (I44 + A44(omega)) from the dry estimate. Computed on every call, no state.
  double naturalRollFrequency(const RollDampingRequest& request) const;

  RollDampingOptions options_;
  double c44_ = 0.0, i44_ = 0.0;
  IkedaInput base_;
};

}  // namespace drift_seakeeping::core
