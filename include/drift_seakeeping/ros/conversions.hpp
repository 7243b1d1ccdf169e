// Conversions between the core's types (namespace drift_seakeeping::core) and the ROS messages
// (namespace drift_seakeeping), in the style of grid_map's GridMapRosConverter: pure functions,
// testable without a master. This is the one place where core results become messages.
//
// Conventions: REP 103 body axes about G (x forward, y port, z up), world ENU, yaw CCW from
// east; 6x6 matrices row-major (index 6 j + k), DOF order surge, sway, heave, roll, pitch, yaw.
#pragma once

#include <string>

#include <boost/array.hpp>
#include <geometry_msgs/Quaternion.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <drift_seakeeping/ComputeCoefficients.h>
#include <drift_seakeeping/ComputeMotions.h>
#include <drift_seakeeping/MotionAmplitudes.h>
#include <drift_seakeeping/SeaState.h>

#include "drift_seakeeping/motion_spread.hpp"
#include "drift_seakeeping/ros/input_tracker.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/wave_spectrum.hpp"

namespace drift_seakeeping {
namespace ros_interface {

/// Row-major copy of a 6x6 matrix: out[6 j + k] = m(j, k).
void toRowMajor(const core::Matrix6d& m, boost::array<double, 36>& out);

/// ENU yaw [rad] (ZYX convention, CCW about +z) of an orientation quaternion.
double yawOf(const geometry_msgs::Quaternion& orientation);

/// The method of a ComputeCoefficients / ComputeMotions / ComputeOperability request: an empty
/// name means `default_method`; throws std::invalid_argument "method: unknown method ...".
core::StripMethod methodOf(const std::string& name, core::StripMethod default_method);

/// The ship condition of a ComputeCoefficients / ComputeMotions request (speed, drift_angle,
/// wave_heading). Not validated here (the model validates every request).
template <class ServiceRequest>
core::ShipCondition conditionOf(const ServiceRequest& request) {
  core::ShipCondition condition;
  condition.speed = request.speed;
  condition.drift_angle = request.drift_angle;
  condition.wave_heading = request.wave_heading;
  return condition;
}

/// The wave frequencies of a service request [rad/s].
template <class ServiceRequest>
std::vector<double> frequenciesOf(const ServiceRequest& request) {
  return std::vector<double>(request.wave_frequencies.begin(), request.wave_frequencies.end());
}

/// Fill everything but success and message.
void toMessage(const core::CoefficientSet& set, ::drift_seakeeping::ComputeCoefficients::Response& response);
void toMessage(const core::MotionSet& set, ::drift_seakeeping::ComputeMotions::Response& response);

/// The topic message of a motion set computed for `inputs`: RAOs, the condition the set was
/// computed for (speed, drift_angle, wave_heading mu [rad]), the inputs' heading, sea state and
/// navigation and, when `significant` is given, the significant amplitudes 2 sqrt(m0) of sway..yaw
/// (core::irregularSeaResponse; has_significant true), and when `spread` is given (~publish_spread)
/// the band's *_amplitude_min and *_amplitude_max (core::motionSpread of `set`).
/// header.stamp is inputs.stamp, sea_state.header.stamp inputs.sea_state_stamp.
::drift_seakeeping::MotionAmplitudes toMotionAmplitudes(const core::MotionSet& set, const InputState& inputs,
                                                        const Eigen::VectorXd* significant,
                                                        const std::string& frame_id,
                                                        const core::MotionSpread* spread = nullptr);

/// A sea-state message checked and completed in node terms (ConfigError naming
/// "sea_state.<field>"): jonswap_gamma 0 means 3.3, an empty spectrum "jonswap", mean_direction
/// wrapped to (-pi, pi]. The header is kept.
::drift_seakeeping::SeaState validatedSeaState(const ::drift_seakeeping::SeaState& msg);
/// `sea` with header.stamp = stamp.
::drift_seakeeping::SeaState stamped(const ::drift_seakeeping::SeaState& sea, const ros::Time& stamp);
/// The core sea spectrum of a validated sea state seen from the ship: mean wave direction
/// `mean_wave_heading` mu [rad] relative to body +x (the ENU mean_direction is not used).
core::SeaSpectrum toSeaSpectrum(const ::drift_seakeeping::SeaState& sea, double mean_wave_heading);

/// Name of the first non-finite number ("heave_amplitude[3]"), or "" when every number is finite.
std::string firstNonFinite(const ::drift_seakeeping::MotionAmplitudes& msg);
std::string firstNonFinite(const ::drift_seakeeping::ComputeMotions::Response& response);
std::string firstNonFinite(const ::drift_seakeeping::ComputeCoefficients::Response& response);

/// A point (s, z) of a strip cut at track position xi' [m] and drift angle beta [rad] in body
/// coordinates relative to G [m]: x = xi' cos b - s sin b, y = xi' sin b + s cos b,
/// z = z_waterline - cog_height (cog_height = KG - draft, G above the waterline).
Eigen::Vector3d stripPointInBody(double position, double drift_angle, const Eigen::Vector2d& section_point,
                                 double cog_height);

/// The strips as LINE_STRIP markers (one per contour piece, open pieces closed along the
/// waterline) in `frame_id` with origin at G, preceded by a DELETEALL marker.
visualization_msgs::MarkerArray stripMarkers(const core::StripSet& strips, double cog_height, const std::string& frame_id,
                                             const ros::Time& stamp);

}  // namespace ros_interface
}  // namespace drift_seakeeping
