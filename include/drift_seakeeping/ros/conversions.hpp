// Conversions between the node's plain result types (model_bridge.hpp) and ROS messages, in the
// style of cartographer_ros msg_conversion: pure functions, testable without a master.
//
// Conventions: REP 103 body axes about G (x forward, y port, z up), world ENU, yaw CCW from
// east; 6x6 matrices row-major (index 6 j + k), DOF order surge, sway, heave, roll, pitch, yaw.
// Includes generated messages: never include the core facade (seakeeping_model.hpp) next to this.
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

#include "drift_seakeeping/ros/input_tracker.hpp"
#include "drift_seakeeping/ros/model_bridge.hpp"

namespace drift_seakeeping {
namespace ros_interface {
using namespace drift_seakeeping::core;

/// Row-major copy of a 6x6 matrix: out[6 j + k] = m(j, k).
void toRowMajor(const Matrix6& m, boost::array<double, 36>& out);

/// ENU yaw [rad] (ZYX convention, CCW about +z) of an orientation quaternion.
double yawOf(const geometry_msgs::Quaternion& orientation);

/// The model request of a ComputeCoefficients / ComputeMotions request; an empty method means
/// `default_method`. Not validated here (the bridge validates).
template <class ServiceRequest>
ModelRequest toModelRequest(const ServiceRequest& request, const std::string& default_method) {
  ModelRequest out;
  out.method = request.method.empty() ? default_method : request.method;
  out.speed = request.speed;
  out.drift_angle = request.drift_angle;
  out.wave_heading = request.wave_heading;
  out.wave_frequencies.assign(request.wave_frequencies.begin(), request.wave_frequencies.end());
  return out;
}

/// Fills everything but success and message.
void fillCoefficientsResponse(const CoefficientResult& result, ::drift_seakeeping::ComputeCoefficients::Response& response);
void fillMotionsResponse(const MotionResult& result, ::drift_seakeeping::ComputeMotions::Response& response);

/// The topic message for `inputs`: RAOs, the inputs, the relative wave heading mu [rad] and, when
/// `significant` is given, the significant amplitudes (has_significant true). header.stamp is
/// inputs.stamp, sea_state.header.stamp inputs.sea_state_stamp.
::drift_seakeeping::MotionAmplitudes toMotionAmplitudes(const MotionResult& result, const InputState& inputs,
                                                        double wave_heading, const Vector5* significant,
                                                        const std::string& frame_id);

/// A sea-state message in node terms, validated (ConfigError naming "sea_state.<field>");
/// jonswap_gamma 0 means 3.3, an empty spectrum "jonswap".
SeaStateSpec fromMsg(const ::drift_seakeeping::SeaState& msg);
::drift_seakeeping::SeaState toMsg(const SeaStateSpec& sea, const ros::Time& stamp);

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
visualization_msgs::MarkerArray stripMarkers(const StripSet& strips, double cog_height, const std::string& frame_id,
                                             const ros::Time& stamp);

}  // namespace ros_interface
}  // namespace drift_seakeeping
