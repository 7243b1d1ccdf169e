// The sliding window of IMU samples behind the node's on-line sea-state estimate
// (sea_state_estimation_input.hpp): samples in body axes with the ship's heading, speed and drift
// angle at their arrival, the window's stationarity and its resampling onto a uniform time grid.
// ROS-free; not thread-safe (the input guards it with its mutex).
#pragma once

#include <Eigen/Core>
#include <deque>
#include <string>
#include <vector>

namespace drift_seakeeping {
namespace ros_interface {

/// One IMU sample in the estimator's channels (core::imuChannels order: ax, ay, az, wx, wy, wz).
struct ImuSample {
  double time = 0.0;  ///< [s] the message stamp
  /// Dynamic specific force [m/s^2] (static +g of z removed) and angular rate [rad/s], body axes.
  Eigen::Matrix<double, 6, 1> values = Eigen::Matrix<double, 6, 1>::Zero();
  double heading = 0.0;      ///< ship ENU yaw [rad] when the sample arrived
  double speed = 0.0;        ///< U [m/s]
  double drift_angle = 0.0;  ///< beta [rad]
};

/// The ship's mean condition over a window and how much it varied.
struct WindowCondition {
  double heading = 0.0;        ///< circular mean ENU yaw [rad] in (-pi, pi]
  double speed = 0.0;          ///< mean U [m/s]
  double drift_angle = 0.0;    ///< mean beta [rad]
  double heading_range = 0.0;  ///< [rad] largest minus smallest heading about the mean
  double speed_range = 0.0;    ///< [m/s] largest minus smallest speed
};

class ImuWindow {
 public:
  /// `duration` [s] of the window; a gap longer than `max_gap` [s] restarts it.
  ImuWindow(double duration, double max_gap) : duration_(duration), max_gap_(max_gap) {}

  /// Appends a sample and drops those older than the window. Returns "" or why the sample is
  /// refused (not later than the last one); a gap restarts the window (gaps() counts them).
  std::string add(const ImuSample& sample);
  /// Drops every sample (the IMU's frame changed).
  void clear() { samples_.clear(); }

  /// [s] from the first to the last sample.
  double span() const { return samples_.empty() ? 0.0 : samples_.back().time - samples_.front().time; }
  /// span / duration in [0, 1].
  double fill() const;
  /// The window has rolled over its whole duration (within one max_gap).
  bool full() const { return span() + max_gap_ >= duration_; }
  bool empty() const { return samples_.empty(); }
  double lastTime() const { return samples_.empty() ? 0.0 : samples_.back().time; }
  std::size_t gaps() const { return gaps_; }
  std::vector<ImuSample> samples() const { return {samples_.begin(), samples_.end()}; }

 private:
  double duration_, max_gap_;
  std::deque<ImuSample> samples_;
  std::size_t gaps_ = 0;
};

/// Mean heading, speed and drift angle of `samples` (non-empty) and their ranges.
WindowCondition windowCondition(const std::vector<ImuSample>& samples);

/// The samples' values at t_n = t_0 + n / rate, n = 0 .. while t_n <= the last time (samples x 6):
/// when [t_n - 1/(2 rate), t_n + 1/(2 rate)) holds two samples or more (a sensor faster than
/// `rate`), the mean over it of the samples held over their intervals (a box filter, whose nulls at
/// the multiples of `rate` keep those frequencies from aliasing onto the low ones), else linear
/// interpolation. `samples` must hold two samples
/// at least, times increasing.
Eigen::MatrixXd resampleUniform(const std::vector<ImuSample>& samples, double rate);

}  // namespace ros_interface
}  // namespace drift_seakeeping
