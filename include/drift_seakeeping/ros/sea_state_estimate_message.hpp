// The message of the node's on-line sea-state estimate (DirectionalSpectrum) from the core's
// SeaStateEstimate, and the node's SeaState of an estimate (docs/reference/ROS_INTERFACE.md, "Sea
// state estimated from the ship's motions"). Pure functions, testable without a master.
#pragma once

#include <string>

#include <drift_seakeeping/DirectionalSpectrum.h>
#include <drift_seakeeping/SeaState.h>

#include "drift_seakeeping/ros/imu_window.hpp"
#include "drift_seakeeping/sea_state_estimator.hpp"

namespace drift_seakeeping {
namespace ros_interface {

/// The node's sea state of a valid estimate: Hs, Tp, the ENU mean direction, the spreading exponent
/// of the spread; spectrum and gamma from `shape` (the estimate has no spectral shape parameter).
/// Throws ConfigError ("sea_state_estimate.<field>: ...") when it breaks the core's sea-state limits.
::drift_seakeeping::SeaState seaStateOfEstimate(const ::drift_seakeeping::DirectionalSpectrum& estimate,
                                                 const ::drift_seakeeping::SeaState& shape);

/// The message of one window (no_estimate when `estimate` is not valid); `condition` gives the ENU
/// directions (direction = wrap(heading + mu)). Never NaN.
::drift_seakeeping::DirectionalSpectrum spectrumMessage(const core::SeaStateEstimate& estimate,
                                                        const WindowCondition& condition);

/// `m` without its estimate (numbers 0, arrays empty, no_estimate), `flag` added to its flags.
::drift_seakeeping::DirectionalSpectrum noEstimateMessage(const ::drift_seakeeping::DirectionalSpectrum& m,
                                                          const std::string& flag);

}  // namespace ros_interface
}  // namespace drift_seakeeping
