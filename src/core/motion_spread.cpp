// The model's uncertainty band (see motion_spread.hpp, docs/theory/DRIFT_METHODS.md).
#include "drift_seakeeping/motion_spread.hpp"

#include <algorithm>
#include <stdexcept>

#include "drift_seakeeping/model_options.hpp"

namespace drift_seakeeping::core {
namespace {

SpreadVariant variant(const char* name, StripMethod method, AsmVariant asm_variant, bool speed_squared) {
  SpreadVariant v;
  v.name = name;
  v.method = method;
  v.formulation.asm_variant = asm_variant;
  v.formulation.asm_lateral_speed_squared = speed_squared;
  v.formulation.drift_correction_solution = DriftCorrectionSolution::kCoupled;
  return v;
}

// The variant's amplitudes at the frequencies of `omegas` it resolves, or nothing when its
// request limits refuse the condition.
std::vector<FrequencyMotions> variantMotions(SeakeepingModel& model, const SpreadVariant& v, const ShipCondition& c,
                                             const std::vector<double>& omegas, const CancellationToken* cancel) {
  const std::vector<double> resolved = model.resolvedFrequencies(v.method, c, omegas);
  if (resolved.empty()) return {};
  try {
    model.checkRequest(v.method, c, resolved);
  } catch (const std::invalid_argument&) {
    return {};  // e.g. beyond the method's drift-angle limit: not part of the band
  }
  return model.motions(v.method, c, resolved, cancel, &v.formulation).frequencies;
}

}  // namespace

const std::vector<SpreadVariant>& spreadVariants() {
  static const std::vector<SpreadVariant> variants = {
      variant("asm_consistent", StripMethod::kAlternativeStrip, AsmVariant::kConsistent, false),
      variant("asm_consistent_speed_squared", StripMethod::kAlternativeStrip, AsmVariant::kConsistent, true),
      variant("drift_correction_coupled", StripMethod::kDriftCorrection, AsmVariant::kConsistent, false)};
  return variants;
}

MotionSpread motionSpread(SeakeepingModel& model, const MotionSet& primary, const CancellationToken* cancel) {
  MotionSpread out;
  for (const FrequencyMotions& f : primary.frequencies) {
    out.omegas.push_back(f.omega);
    const Vector5d amplitude = f.amplitude.cwiseAbs();
    out.minimum.push_back(amplitude);
    out.maximum.push_back(amplitude);
  }
  for (const SpreadVariant& v : spreadVariants()) {
    const bool is_primary = v.method == primary.method &&
                            modelOptionsHash(withFormulation(model.options(), v.formulation)) == primary.model_options;
    if (is_primary) continue;  // already in the band
    const std::vector<FrequencyMotions> motions = variantMotions(model, v, primary.condition, out.omegas, cancel);
    size_t i = 0;  // the variant's frequencies are a subsequence of the primary's
    for (const FrequencyMotions& m : motions) {
      while (i < out.omegas.size() && out.omegas[i] != m.omega) ++i;
      if (i == out.omegas.size()) break;
      out.minimum[i] = out.minimum[i].cwiseMin(m.amplitude.cwiseAbs());
      out.maximum[i] = out.maximum[i].cwiseMax(m.amplitude.cwiseAbs());
    }
  }
  return out;
}

}  // namespace drift_seakeeping::core
