// The model's uncertainty band of the drift effect (docs/theory/DRIFT_METHODS.md, "The uncertainty
// band"): per wave frequency, the smallest and the largest motion amplitude over a documented set
// of model variants that are equally defensible for a drifting ship, and the result they were
// asked for. The variants share the model's section databases; each adds a strip synthesis and a
// motion solve, and the drift correction its cross-flow database.
#pragma once

#include <string>
#include <vector>

#include "drift_seakeeping/seakeeping_model.hpp"

namespace drift_seakeeping::core {

/// One model variant of the band: a method and its formulation choice.
struct SpreadVariant {
  std::string name;  ///< e.g. "asm_consistent"
  StripMethod method = StripMethod::kAlternativeStrip;
  FormulationChoice formulation;
};

/// The variants of the band, in this order: asm consistent, asm consistent with both
/// speed-squared terms, drift_correction coupled.
const std::vector<SpreadVariant>& spreadVariants();

/// The envelope of |amplitude| per frequency and mode (sway, heave [m/m]; roll, pitch, yaw
/// [rad/m]) over `primary` and every variant that resolves the frequency.
struct MotionSpread {
  std::vector<double> omegas;       ///< the frequencies of `primary` [rad/s]
  std::vector<Vector5d> minimum;    ///< per frequency
  std::vector<Vector5d> maximum;    ///< per frequency
};

/// The band around `primary` (a result of `model` for `condition`). Variants whose request limits
/// refuse the condition are left out; a cancelled token ends it with ComputationCancelled.
MotionSpread motionSpread(SeakeepingModel& model, const MotionSet& primary, const CancellationToken* cancel = nullptr);

}  // namespace drift_seakeeping::core
