// The model's RAOs for the sea-state stages (motion_raos.hpp).
#include "drift_seakeeping/motion_raos.hpp"

#include <algorithm>
#include <cmath>

#include "drift_seakeeping/irregular_sea.hpp"

namespace drift_seakeeping::core {

const std::array<std::string, kMotionChannelCount>& motionChannelNames() {
  static const std::array<std::string, kMotionChannelCount> names = {"heave", "roll", "pitch", "sway", "yaw"};
  return names;
}

int motionModeOf(MotionChannel channel) {
  switch (channel) {
    case kChannelHeave: return kMotionHeave;
    case kChannelRoll: return kMotionRoll;
    case kChannelPitch: return kMotionPitch;
    case kChannelSway: return kMotionSway;
    case kChannelYaw: return kMotionYaw;
  }
  return kMotionHeave;
}

double mirrorSign(MotionChannel channel) {
  return (channel == kChannelHeave || channel == kChannelPitch) ? 1.0 : -1.0;
}

RaoFunction modelRaoFunction(SeakeepingModel& model, StripMethod method, double speed, double drift_angle,
                             const std::vector<MotionChannel>& channels) {
  SeakeepingModel* m = &model;
  const double cutoff = shortWaveCutoff(model);
  return [m, method, speed, drift_angle, channels, cutoff](double heading, const std::vector<double>& omegas) {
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
    std::vector<Vector5cd> amplitudes(wanted.size());
    const std::size_t batch = std::max<std::size_t>(1, m->options().limits.max_frequencies);
    for (std::size_t first = 0; first < wanted.size(); first += batch) {
      const std::size_t last = std::min(wanted.size(), first + batch);
      const std::vector<double> part(wanted.begin() + first, wanted.begin() + last);
      const MotionSet motions = m->motions(method, condition, part);
      for (std::size_t k = first; k < last; ++k) amplitudes[k] = motions.frequencies[k - first].amplitude;
    }
    Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(channels.size(), omegas.size());
    for (std::size_t i = 0; i < omegas.size(); ++i) {
      const auto it = std::lower_bound(wanted.begin(), wanted.end(), omegas[i]);
      if (it == wanted.end() || *it != omegas[i]) continue;
      const Vector5cd& a = amplitudes[it - wanted.begin()];
      for (std::size_t c = 0; c < channels.size(); ++c) out(c, i) = a(motionModeOf(channels[c]));
    }
    return out;
  };
}

}  // namespace drift_seakeeping::core
