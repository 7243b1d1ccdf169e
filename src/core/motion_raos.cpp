// The model's RAOs for the sea-state stages (motion_raos.hpp).
#include "drift_seakeeping/motion_raos.hpp"

#include <algorithm>
#include <cmath>

#include "drift_seakeeping/irregular_sea.hpp"
#include "drift_seakeeping/point_motions.hpp"

namespace drift_seakeeping::core {

const std::array<std::string, kMotionChannelCount>& motionChannelNames() {
  static const std::array<std::string, kMotionChannelCount> names = {
      "heave", "roll", "pitch", "sway", "yaw", "ax", "ay", "az", "wx", "wy", "wz"};
  return names;
}

const std::vector<MotionChannel>& motionChannelsAtG() {
  static const std::vector<MotionChannel> channels = {kChannelHeave, kChannelRoll, kChannelPitch, kChannelSway,
                                                      kChannelYaw};
  return channels;
}

const std::vector<MotionChannel>& imuChannels() {
  static const std::vector<MotionChannel> channels = {kChannelSpecificForceX, kChannelSpecificForceY,
                                                      kChannelSpecificForceZ, kChannelAngularRateX,
                                                      kChannelAngularRateY,   kChannelAngularRateZ};
  return channels;
}

bool isImuChannel(MotionChannel channel) { return channel >= kChannelSpecificForceX; }

int motionModeOf(MotionChannel channel) {
  switch (channel) {
    case kChannelHeave: case kChannelSpecificForceZ: return kMotionHeave;
    case kChannelRoll: case kChannelAngularRateX: return kMotionRoll;
    case kChannelPitch: case kChannelSpecificForceX: case kChannelAngularRateY: return kMotionPitch;
    case kChannelSway: case kChannelSpecificForceY: return kMotionSway;
    case kChannelYaw: case kChannelAngularRateZ: return kMotionYaw;
  }
  return kMotionHeave;
}

double mirrorSign(MotionChannel channel) {
  const int mode = motionModeOf(channel);
  return (mode == kMotionHeave || mode == kMotionPitch) ? 1.0 : -1.0;
}

std::complex<double> channelRao(MotionChannel channel, const FrequencyMotions& motions, const Eigen::Vector3d& sensor,
                                double wave_heading, double gravity) {
  if (!isImuChannel(channel)) {
    const bool translation = channel == kChannelHeave || channel == kChannelSway;
    if (!translation || sensor.isZero()) return motions.amplitude(motionModeOf(channel));
    const PointRao point = pointRao(motions, sensor, wave_heading, gravity);  // s = xi + eta x r
    return point.displacement(channel == kChannelHeave ? 2 : 1);
  }
  if (channel >= kChannelAngularRateX)  // d/dt with exp(+i |omega_e| t)
    return std::complex<double>(0.0, std::abs(motions.encounter_frequency)) * motions.amplitude(motionModeOf(channel));
  const PointRao point = pointRao(motions, sensor, wave_heading, gravity);
  if (channel == kChannelSpecificForceX) return point.specific_force_x;
  if (channel == kChannelSpecificForceY) return point.specific_force_y;
  return point.acceleration(2);  // f_z = a_z + g: the dynamic part
}

RaoFunction modelRaoFunction(SeakeepingModel& model, StripMethod method, double speed, double drift_angle,
                             const std::vector<MotionChannel>& channels, const Eigen::Vector3d& sensor) {
  SeakeepingModel* m = &model;
  const double cutoff = shortWaveCutoff(model);
  const double gravity = model.description().water.gravity;
  return [m, method, speed, drift_angle, channels, sensor, cutoff, gravity](double heading,
                                                                           const std::vector<double>& omegas) {
    ShipCondition condition;
    condition.speed = speed;
    condition.drift_angle = drift_angle;
    condition.wave_heading = heading;
    const double highest = m->maxEncounterFrequency();
    std::vector<double> wanted;
    for (double w : omegas)
      if (w > 0.0 && w <= cutoff && std::abs(m->encounterFrequency(method, condition, w)) <= highest)
        wanted.push_back(w);
    std::sort(wanted.begin(), wanted.end());
    wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
    std::vector<FrequencyMotions> at_frequency(wanted.size());
    const std::size_t batch = std::max<std::size_t>(1, m->options().limits.max_frequencies);
    for (std::size_t first = 0; first < wanted.size(); first += batch) {
      const std::size_t last = std::min(wanted.size(), first + batch);
      const std::vector<double> part(wanted.begin() + first, wanted.begin() + last);
      const MotionSet motions = m->motions(method, condition, part);
      for (std::size_t k = first; k < last; ++k) at_frequency[k] = motions.frequencies[k - first];
    }
    Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(channels.size(), omegas.size());
    for (std::size_t i = 0; i < omegas.size(); ++i) {
      const auto it = std::lower_bound(wanted.begin(), wanted.end(), omegas[i]);
      if (it == wanted.end() || *it != omegas[i]) continue;
      const FrequencyMotions& motions = at_frequency[it - wanted.begin()];
      for (std::size_t c = 0; c < channels.size(); ++c)
        out(c, i) = channelRao(channels[c], motions, sensor, heading, gravity);
    }
    return out;
  };
}

}  // namespace drift_seakeeping::core
