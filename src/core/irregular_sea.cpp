// Irregular-sea response (see irregular_sea.hpp).
#include "drift_seakeeping/irregular_sea.hpp"

#include <algorithm>
#include <cmath>

namespace drift_seakeeping::core {

double shortWaveCutoff(const SeakeepingModel& model) {
  const double wavelength = model.description().hull.length_between_perpendiculars / 8.0;
  return std::sqrt(2.0 * kPi * model.description().water.gravity / wavelength);
}

IrregularSeaResponse irregularSeaResponse(SeakeepingModel& model, StripMethod method, const ShipCondition& condition,
                                          const SeaSpectrum& sea, int frequency_count, int direction_count,
                                          double maximum_frequency) {
  if (maximum_frequency < 0.0) maximum_frequency = shortWaveCutoff(model);
  IrregularSeaResponse out;
  out.quadrature = spectralQuadrature(sea, frequency_count, direction_count);
  const std::vector<double>& all = out.quadrature.frequencies;
  const double highest_encounter = model.maxEncounterFrequency();
  const std::size_t batch = std::max<std::size_t>(1, model.options().limits.max_frequencies);
  std::vector<Eigen::MatrixXcd> raos;
  std::vector<std::vector<double>> encounter;
  for (double direction : out.quadrature.directions) {
    ShipCondition c = condition;
    c.wave_heading = direction;
    Eigen::MatrixXcd rao = Eigen::MatrixXcd::Zero(5, all.size());
    std::vector<double> omega_e;
    for (double omega : all) omega_e.push_back(model.encounterFrequency(method, c, omega));
    // the components whose RAOs are evaluated: below the short-wave cut-off and met at an
    // encounter frequency the sections resolve (request_limits.hpp); the others are short waves
    // (lambda_e below 3.5 panels) that count as producing no motion, like those above the cut-off
    std::vector<size_t> computed;
    for (size_t i = 0; i < all.size(); ++i)
      if ((maximum_frequency == 0.0 || all[i] <= maximum_frequency) && std::abs(omega_e[i]) <= highest_encounter)
        computed.push_back(i);
    for (size_t first = 0; first < computed.size(); first += batch) {  // at most max_frequencies per request
      const size_t last = std::min(computed.size(), first + batch);
      std::vector<double> omegas;
      for (size_t k = first; k < last; ++k) omegas.push_back(all[computed[k]]);
      const MotionSet motions = model.motions(method, c, omegas);
      for (size_t k = first; k < last; ++k) rao.col(computed[k]) = motions.frequencies[k - first].amplitude;
    }
    raos.push_back(rao);
    encounter.push_back(omega_e);
  }
  out.statistics = responseStatistics(out.quadrature, raos, encounter);
  return out;
}

}  // namespace drift_seakeeping::core
