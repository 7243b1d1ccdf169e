// Response of the ship in an irregular sea: RAOs of a method evaluated on the spectral quadrature
// of the sea state (wave_spectrum.hpp) and integrated over the absolute wave frequency and the
// wave directions, so overtaking following seas need no singular Jacobian (docs/theory/SPECTRA.md
// sections 3 and 5).
#pragma once

#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/wave_spectrum.hpp"

namespace drift_seakeeping::core {

struct IrregularSeaResponse {
  /// m0, significant single amplitude 2 sqrt(m0) and mean zero-crossing period (encounter) of
  /// sway, heave [m] and roll, pitch, yaw [rad], in that order.
  ResponseStatistics statistics;
  SpectralQuadrature quadrature;
};

/// The default short-wave cut-off [rad/s]: the frequency of waves Lpp/8 long. Shorter waves move
/// a ship by less than 0.1 % of its long-wave response; leaving them out saves solving sections
/// at very high encounter frequencies (effect on the statistics checked in test_irregular_sea).
double shortWaveCutoff(const SeakeepingModel& model);

/// Significant motions in `sea` (its mean direction relative to the ship x axis, mu convention);
/// the condition's wave_heading is ignored. `frequency_count` uniform frequencies over 99.9 % of
/// the spectrum's energy and `direction_count` directions when the sea is short-crested. Wave
/// components above `maximum_frequency` [rad/s] count as producing no motion: < 0 uses
/// shortWaveCutoff(), 0 computes every component. So do components met at an encounter frequency
/// above the highest the sections resolve (SeakeepingModel::maxEncounterFrequency(), waves
/// shorter than 3.5 panels in the encounter frame): at speed in head seas these are the short waves
/// of the spectral tail. The frequencies go to motions() in batches of at most
/// limits.max_frequencies. Each frequency is an ordinary RAO: with the
/// ikeda roll-damping model its damping is linearised at |xi4(omega)| times the hull's
/// linearization_wave_amplitude, not at the roll of this sea state (docs/theory/SPECTRA.md section 5).
IrregularSeaResponse irregularSeaResponse(SeakeepingModel& model, StripMethod method, const ShipCondition& condition,
                                          const SeaSpectrum& sea, int frequency_count = 120, int direction_count = 15,
                                          double maximum_frequency = -1.0);

}  // namespace drift_seakeeping::core
