// The 3D part of the drift correction (FORMULATION.md §4.3): the sectional O(tau) terms of
// drift_correction.hpp integrated along the strips into ship coefficients and exciting force per
// unit tau, with the lever matrices of strip_synthesis.hpp.
#pragma once

#include <vector>

#include "drift_seakeeping/methods/drift_correction/drift_correction.hpp"
#include "drift_seakeeping/section_database.hpp"
#include "drift_seakeeping/strip_synthesis.hpp"

namespace drift_seakeeping::core {

/// Which O(tau) terms firstOrderCoefficients integrates.
enum class FirstOrderPart {
  kAll,                  ///< every term `terms` switches on (the drift correction)
  kFreeSurfaceCrossFlow  ///< the free surface's share only: the cross-flow coefficients and the
                         ///< reciprocal first-order diffraction, no body-condition or stream-pressure
                         ///< term (the consistent ASM, docs/theory/DRIFT_METHODS.md)
};

/// 3D first-order coefficients and exciting force per unit tau (about the strip origin, ship
/// axes): the sectional first-order matrices through the same lever matrices, and the first-order
/// diffraction force above. For omega_e < 0 the first-order data are minus the conjugates of
/// those at |omega_e| (per unit of the signed tau).
ShipCoefficients firstOrderCoefficients(const SectionDatabase& database, const std::vector<SectionFrequencyData>& sections,
                                        const StripSynthesisInput& input, const DriftCorrectionTerms& terms,
                                        const Water& water, FirstOrderPart part = FirstOrderPart::kAll);

}  // namespace drift_seakeeping::core
