// The limits of every request the core accepts (see request_limits.hpp).
#include "drift_seakeeping/request_limits.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace drift_seakeeping::core {
namespace {

std::string indexed(const std::string& field, std::size_t i) { return field + "[" + std::to_string(i) + "]"; }

void requireRange(double value, double low, double high, const std::string& field, const std::string& unit) {
  if (!std::isfinite(value) || !(value >= low) || !(value <= high))
    throw std::invalid_argument(field + ": must be a finite number in [" + limitText(low) + ", " + limitText(high) +
                                "] " + unit + ", got " + limitText(value));
}

void requireInteger(int value, int low, int high, const std::string& field) {
  if (value < low || value > high)
    throw std::invalid_argument(field + ": must be an integer in [" + std::to_string(low) + ", " + std::to_string(high) +
                                "], got " + std::to_string(value));
}

}  // namespace


void checkSpeed(double speed, double length, double gravity, const RequestLimits& limits, const std::string& field) {
  if (!std::isfinite(speed) || speed < 0.0)
    throw std::invalid_argument(field + " must be a finite number >= 0 m/s, got " + limitText(speed));
  const double max_speed = limits.max_froude_number * std::sqrt(gravity * length);
  if (speed > max_speed)
    throw std::invalid_argument(field + " must be at most " + limitText(max_speed) + " m/s (Froude number " +
                                limitText(limits.max_froude_number) + " for L = " + limitText(length) + " m), got " +
                                limitText(speed) + " m/s");
}

void checkWaveFrequencies(const std::vector<double>& omegas, const RequestLimits& limits, const std::string& field) {
  if (omegas.empty()) throw std::invalid_argument(field + " must not be empty");
  if (omegas.size() > limits.max_frequencies)
    throw std::invalid_argument(field + " has " + std::to_string(omegas.size()) + " values, at most " +
                                std::to_string(limits.max_frequencies) + " are allowed per request");
  for (std::size_t i = 0; i < omegas.size(); ++i)
    if (!std::isfinite(omegas[i]) || !(omegas[i] >= limits.min_wave_frequency))
      throw std::invalid_argument(indexed(field, i) + " must be a finite number >= " +
                                  limitText(limits.min_wave_frequency) + " rad/s, got " + limitText(omegas[i]));
  std::vector<std::size_t> order(omegas.size());  // duplicates: neighbours in sorted order
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return omegas[a] < omegas[b] || (omegas[a] == omegas[b] && a < b);
  });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (omegas[order[k]] == omegas[order[k - 1]])
      throw std::invalid_argument(indexed(field, order[k]) + " = " + limitText(omegas[order[k]]) + " rad/s repeats " +
                                  indexed(field, order[k - 1]) + " (each frequency at most once)");
}

double maxEncounterFrequency(double waterline_breadth, double draft, int panels, double gravity,
                             const RequestLimits& limits) {
  const double panel_length = (waterline_breadth + 2.0 * draft) / panels;
  const double wavenumber = 2.0 * kPi / (limits.min_panels_per_wave_length * panel_length);  // K = 2 pi / lambda
  return std::sqrt(gravity * wavenumber);  // deep water: omega_e^2 = g K
}

double exactSolveCost(double method_weight, std::size_t exact_frequencies, int strips, int panels, int databases) {
  const double panel_factor = (panels / 24.0) * (panels / 24.0);
  return static_cast<double>(exact_frequencies) * strips * panel_factor * std::max(1, databases) *
         method_weight;
}

void checkSeaState(double significant_wave_height, double peak_period, double spreading_exponent,
                   const std::string& path) {
  const std::string prefix = path.empty() ? "" : path + ".";
  if (!(significant_wave_height > 0.0) || !(significant_wave_height <= kMaxSignificantWaveHeight))
    throw std::invalid_argument(prefix + "significant_wave_height: must be a finite number in (0, " +
                                limitText(kMaxSignificantWaveHeight) + "] m, got " + limitText(significant_wave_height));
  requireRange(peak_period, kMinPeakPeriod, kMaxPeakPeriod, prefix + "peak_period", "s");
  requireRange(spreading_exponent, 0.0, kMaxSpreadingExponent, prefix + "spreading_exponent", "(0 = long-crested)");
}

void checkModelOptions(int strip_count, int panels, int threads, int cached_drift_angles) {
  requireInteger(strip_count, kMinStripCount, kMaxStripCount, "strip_count");
  requireInteger(panels, kMinPanels, kMaxPanels, "panels");
  requireInteger(threads, 1, kMaxThreads, "threads");
  requireInteger(cached_drift_angles, 1, kMaxCachedDriftAngles, "cached_drift_angles");
}

}  // namespace drift_seakeeping::core
