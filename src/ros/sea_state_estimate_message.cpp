// The message of the on-line sea-state estimate (see sea_state_estimate_message.hpp).
#include "drift_seakeeping/ros/sea_state_estimate_message.hpp"

#include <algorithm>
#include <cmath>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/request_limits.hpp"
#include "drift_seakeeping/ros/parameters.hpp"

namespace drift_seakeeping {
namespace ros_interface {
using namespace drift_seakeeping::core;
using Msg = ::drift_seakeeping::DirectionalSpectrum;
namespace {

bool hasFlag(const std::vector<std::string>& flags, const std::string& flag) {
  return std::find(flags.begin(), flags.end(), flag) != flags.end();
}

bool allFinite(const Msg& m) {
  const double scalars[] = {m.window_duration, m.heading, m.speed, m.drift_angle, m.hs, m.tp, m.mean_direction,
                            m.spread, m.abic, m.cpu_time};
  auto finite = [](double v) { return std::isfinite(v); };
  const std::vector<double>* arrays[] = {&m.frequencies, &m.directions, &m.density, &m.partition_hs,
                                         &m.partition_tp, &m.partition_mean_direction, &m.partition_spread,
                                         &m.partition_energy_fraction, &m.parametric_hs, &m.parametric_tp,
                                         &m.parametric_mean_direction, &m.parametric_spreading_exponent};
  for (const std::vector<double>* a : arrays)
    if (!std::all_of(a->begin(), a->end(), finite)) return false;
  return std::all_of(std::begin(scalars), std::end(scalars), finite);
}

}  // namespace

Msg noEstimateMessage(const Msg& m, const std::string& flag) {
  Msg out;
  out.header = m.header;
  out.window_duration = m.window_duration;
  out.heading = m.heading, out.speed = m.speed, out.drift_angle = m.drift_angle;
  out.flags = m.flags;
  if (!hasFlag(out.flags, flag)) out.flags.push_back(flag);
  out.no_estimate = true;
  out.non_stationary = hasFlag(out.flags, "non_stationary");
  out.low_response = hasFlag(out.flags, "low_response");
  out.cpu_time = m.cpu_time;
  return out;
}

::drift_seakeeping::SeaState seaStateOfEstimate(const Msg& estimate, const ::drift_seakeeping::SeaState& shape) {
  ::drift_seakeeping::SeaState sea = shape;
  sea.header = estimate.header;
  sea.significant_wave_height = estimate.hs;
  sea.peak_period = estimate.tp;
  sea.mean_direction = wrapAngle(estimate.mean_direction);
  sea.spreading_exponent = spreadingExponentOfSpread(estimate.spread);
  validateSeaState(sea, "sea_state_estimate");
  return sea;
}

Msg spectrumMessage(const SeaStateEstimate& e, const WindowCondition& condition) {
  Msg m;
  m.heading = condition.heading, m.speed = condition.speed, m.drift_angle = condition.drift_angle;
  m.flags = e.flags;
  m.no_estimate = !e.valid;
  m.non_stationary = hasFlag(e.flags, "non_stationary");
  m.low_response = hasFlag(e.flags, "low_response");
  m.following_sea_ambiguity = hasFlag(e.flags, "following_sea_ambiguity");
  m.used_bins = e.used_bins;
  m.excluded_bins = e.excluded_bins;
  if (!e.valid) return m;
  const auto towards = [&condition](double mu) { return wrapAngle(condition.heading + mu); };
  m.frequencies = e.grid.frequencies;
  for (int d = 0; d < e.grid.direction_count; ++d) m.directions.push_back(towards(e.grid.direction(d)));
  m.density.assign(e.spectrum.data(), e.spectrum.data() + e.spectrum.size());  // DirectionalGrid::index order
  m.hs = e.significant_wave_height, m.tp = e.peak_period, m.abic = e.abic;
  m.mean_direction = towards(e.mean_direction);
  m.spread = e.directional_spread;
  for (const SpectrumPartition& p : e.partitions) {
    m.partition_hs.push_back(p.summary.significant_wave_height);
    m.partition_tp.push_back(p.summary.peak_period);
    m.partition_mean_direction.push_back(towards(p.summary.mean_direction));
    m.partition_spread.push_back(p.summary.directional_spread);
    m.partition_energy_fraction.push_back(p.energy_fraction);
  }
  if (e.parametric.valid)
    for (const SeaSpectrum& p : e.parametric.partitions) {
      m.parametric_hs.push_back(p.significant_wave_height);
      m.parametric_tp.push_back(p.peak_period);
      m.parametric_mean_direction.push_back(towards(p.mean_direction));
      m.parametric_spreading_exponent.push_back(p.spreading_exponent);
    }
  return allFinite(m) ? m : noEstimateMessage(m, "non_finite_estimate");
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
