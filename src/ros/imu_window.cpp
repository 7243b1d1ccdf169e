// The IMU window of the on-line sea-state estimate (see imu_window.hpp).
#include "drift_seakeeping/ros/imu_window.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "drift_seakeeping/conventions.hpp"

namespace drift_seakeeping {
namespace ros_interface {

std::string ImuWindow::add(const ImuSample& sample) {
  if (!samples_.empty() && !(sample.time > samples_.back().time))
    return "imu header.stamp " + std::to_string(sample.time) + " s is not after the previous sample's " +
           std::to_string(samples_.back().time) + " s";
  if (!samples_.empty() && sample.time - samples_.back().time > max_gap_) {
    samples_.clear();
    ++gaps_;
  }
  samples_.push_back(sample);
  while (samples_.size() > 1 && sample.time - samples_.front().time > duration_) samples_.pop_front();
  return "";
}

double ImuWindow::fill() const { return std::min(1.0, span() / duration_); }

WindowCondition windowCondition(const std::vector<ImuSample>& samples) {
  if (samples.empty()) throw std::invalid_argument("windowCondition: no samples");
  WindowCondition c;
  double east = 0.0, north = 0.0;
  double speed_low = samples.front().speed, speed_high = speed_low;
  for (const ImuSample& s : samples) {
    east += std::cos(s.heading);
    north += std::sin(s.heading);
    c.speed += s.speed;
    c.drift_angle += s.drift_angle;
    speed_low = std::min(speed_low, s.speed);
    speed_high = std::max(speed_high, s.speed);
  }
  const double n = static_cast<double>(samples.size());
  c.heading = std::atan2(north, east);
  c.speed /= n;
  c.drift_angle /= n;
  c.speed_range = speed_high - speed_low;
  double low = 0.0, high = 0.0;  // signed deviations from the circular mean
  for (const ImuSample& s : samples) {
    const double deviation = core::wrapAngle(s.heading - c.heading);
    low = std::min(low, deviation);
    high = std::max(high, deviation);
  }
  c.heading_range = high - low;
  return c;
}

namespace {

// The interval a sample stands for: from the midpoint with its predecessor to the one with its
// successor (half a spacing beyond the ends).
double intervalStart(const std::vector<ImuSample>& s, std::size_t j) {
  return j == 0 ? s[0].time - 0.5 * (s[1].time - s[0].time) : 0.5 * (s[j - 1].time + s[j].time);
}
double intervalEnd(const std::vector<ImuSample>& s, std::size_t j) {
  const std::size_t last = s.size() - 1;
  return j == last ? s[last].time + 0.5 * (s[last].time - s[last - 1].time) : 0.5 * (s[j].time + s[j + 1].time);
}

// The mean over [low, high) of the samples held over their intervals, from sample `first` on.
Eigen::Matrix<double, 6, 1> boxMean(const std::vector<ImuSample>& s, std::size_t first, double low, double high) {
  Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero();
  double weight = 0.0;
  for (std::size_t j = first; j < s.size() && intervalStart(s, j) < high; ++j) {
    const double w = std::min(high, intervalEnd(s, j)) - std::max(low, intervalStart(s, j));
    if (w > 0.0) sum += w * s[j].values, weight += w;
  }
  return sum / weight;
}

}  // namespace

Eigen::MatrixXd resampleUniform(const std::vector<ImuSample>& samples, double rate) {
  if (samples.size() < 2 || !(rate > 0.0)) throw std::invalid_argument("resampleUniform: two samples and a rate");
  const double t0 = samples.front().time, half = 0.5 / rate;
  const int count = static_cast<int>(std::floor((samples.back().time - t0) * rate + 1e-9)) + 1;
  Eigen::MatrixXd out(count, 6);
  std::size_t k = 0;      // samples[k].time <= t < samples[k + 1].time
  std::size_t first = 0;  // first sample whose interval reaches into the bin [t - half, t + half)
  for (int n = 0; n < count; ++n) {
    const double t = t0 + n / rate;
    while (k + 2 < samples.size() && samples[k + 1].time <= t) ++k;
    while (first + 1 < samples.size() && intervalEnd(samples, first) <= t - half) ++first;
    int in_bin = 0;
    for (std::size_t j = first; j < samples.size() && samples[j].time < t + half; ++j)
      in_bin += samples[j].time >= t - half;
    if (in_bin >= 2) {  // a faster sensor: the bin's mean (multiples of the rate do not alias)
      out.row(n) = boxMean(samples, first, t - half, t + half).transpose();
      continue;
    }
    const ImuSample &a = samples[k], &b = samples[k + 1];
    const double w = std::clamp((t - a.time) / (b.time - a.time), 0.0, 1.0);
    out.row(n) = ((1.0 - w) * a.values + w * b.values).transpose();
  }
  return out;
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
