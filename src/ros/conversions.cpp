// Core types <-> ROS messages (see conversions.hpp).
#include "drift_seakeeping/ros/conversions.hpp"

#include <array>
#include <cmath>
#include <complex>

#include <tf2/utils.h>

#include "drift_seakeeping/ros/parameters.hpp"

namespace drift_seakeeping {
namespace ros_interface {
using namespace drift_seakeeping::core;
namespace {

constexpr const char* kModeNames[5] = {"sway", "heave", "roll", "pitch", "yaw"};

// The per-mode amplitude and phase arrays of a message (const or not), by mode index (sway..yaw).
template <class Msg>
auto amplitudeFields(Msg& msg) {
  return std::array<decltype(&msg.sway_amplitude), 5>{&msg.sway_amplitude, &msg.heave_amplitude, &msg.roll_amplitude,
                                                       &msg.pitch_amplitude, &msg.yaw_amplitude};
}

// The band's arrays of a MotionAmplitudes message (const or not), by mode index (sway..yaw).
template <class Msg>
auto minimumFields(Msg& msg) {
  return std::array<decltype(&msg.sway_amplitude_min), 5>{&msg.sway_amplitude_min, &msg.heave_amplitude_min,
                                                           &msg.roll_amplitude_min, &msg.pitch_amplitude_min,
                                                           &msg.yaw_amplitude_min};
}

template <class Msg>
auto maximumFields(Msg& msg) {
  return std::array<decltype(&msg.sway_amplitude_max), 5>{&msg.sway_amplitude_max, &msg.heave_amplitude_max,
                                                           &msg.roll_amplitude_max, &msg.pitch_amplitude_max,
                                                           &msg.yaw_amplitude_max};
}

template <class Msg>
auto phaseFields(Msg& msg) {
  return std::array<decltype(&msg.sway_phase), 5>{&msg.sway_phase, &msg.heave_phase, &msg.roll_phase,
                                                   &msg.pitch_phase, &msg.yaw_phase};
}

template <class Msg>
void fillRaos(const MotionSet& set, Msg& msg) {
  msg.method = methodName(set.method);
  msg.model_options = set.model_options;
  msg.wave_frequencies.clear();
  msg.encounter_frequencies.clear();
  msg.near_zero_encounter.clear();
  msg.roll_damping_not_converged.clear();
  msg.outside_validity.clear();
  for (const FrequencyMotions& f : set.frequencies) {
    msg.wave_frequencies.push_back(f.omega);
    msg.encounter_frequencies.push_back(f.encounter_frequency);
    msg.near_zero_encounter.push_back(f.near_zero_encounter);
    msg.roll_damping_not_converged.push_back(f.roll_damping_not_converged);
    msg.outside_validity.push_back(f.outside_validity);
  }
  msg.surge_amplitude.clear();
  msg.surge_phase.clear();
  for (const FrequencyMotions& f : set.frequencies) {
    if (!set.surge_mode) break;  // 5-DOF: the surge arrays stay empty
    msg.surge_amplitude.push_back(std::abs(f.surge));
    msg.surge_phase.push_back(std::arg(f.surge));
  }
  for (int mode = 0; mode < 5; ++mode) {
    std::vector<double>& amplitude = *amplitudeFields(msg)[mode];
    std::vector<double>& phase = *phaseFields(msg)[mode];
    amplitude.clear();
    phase.clear();
    for (const FrequencyMotions& f : set.frequencies) {
      amplitude.push_back(std::abs(f.amplitude(mode)));
      phase.push_back(std::arg(f.amplitude(mode)));
    }
  }
}

template <class Container>
std::string nonFiniteIn(const std::string& name, const Container& values) {
  size_t i = 0;
  for (double v : values) {
    if (!std::isfinite(v)) return name + "[" + std::to_string(i) + "]";
    ++i;
  }
  return "";
}

template <class Msg>
std::string firstNonFiniteRao(const Msg& msg) {
  std::string bad = nonFiniteIn("wave_frequencies", msg.wave_frequencies);
  if (bad.empty()) bad = nonFiniteIn("encounter_frequencies", msg.encounter_frequencies);
  for (int mode = 0; mode < 5 && bad.empty(); ++mode) {
    bad = nonFiniteIn(std::string(kModeNames[mode]) + "_amplitude", *amplitudeFields(msg)[mode]);
    if (bad.empty()) bad = nonFiniteIn(std::string(kModeNames[mode]) + "_phase", *phaseFields(msg)[mode]);
  }
  if (bad.empty()) bad = nonFiniteIn("surge_amplitude", msg.surge_amplitude);
  if (bad.empty()) bad = nonFiniteIn("surge_phase", msg.surge_phase);
  return bad;
}

std::string nonFiniteScalar(const std::string& name, double value) { return std::isfinite(value) ? "" : name; }

void fillNavigation(const NavigationInfo& info, ::drift_seakeeping::MotionAmplitudes& msg) {
  msg.velocity_source = info.velocity_source;
  msg.velocity_stamp = info.velocity_stamp;
  msg.heading_stamp = info.heading_stamp;
  msg.current_applied = info.current_applied;
  msg.current_stamp = info.current_stamp;
  msg.current_east = info.current_east;
  msg.current_north = info.current_north;
  msg.speed_over_ground = info.speed_over_ground;
  msg.low_speed = info.low_speed;
}

}  // namespace

void toRowMajor(const Matrix6d& m, boost::array<double, 36>& out) {
  for (int j = 0; j < 6; ++j)
    for (int k = 0; k < 6; ++k) out[6 * j + k] = m(j, k);
}

double yawOf(const geometry_msgs::Quaternion& orientation) { return tf2::getYaw(orientation); }

StripMethod methodOf(const std::string& name, StripMethod default_method) {
  return name.empty() ? default_method : parseMethod(name);
}

void toMessage(const CoefficientSet& set, ::drift_seakeeping::ComputeCoefficients::Response& response) {
  response.method = methodName(set.method);
  response.model_options = set.model_options;
  toRowMajor(set.restoring, response.restoring);
  toRowMajor(set.mass, response.mass);
  response.coefficients.clear();
  for (const HydrodynamicsAtFrequency& f : set.frequencies) {
    ::drift_seakeeping::FrequencyCoefficients msg;
    msg.wave_frequency = f.omega;
    msg.encounter_frequency = f.encounter_frequency;
    msg.near_zero_encounter = f.near_zero_encounter;
    msg.outside_validity = f.outside_validity;
    msg.validity_reason = f.validity_reason;
    toRowMajor(f.added_mass, msg.added_mass);
    toRowMajor(f.damping, msg.damping);
    for (int j = 0; j < 6; ++j) {
      msg.exciting_force_real[j] = f.exciting_force(j).real();
      msg.exciting_force_imag[j] = f.exciting_force(j).imag();
    }
    response.coefficients.push_back(msg);
  }
}

void toMessage(const MotionSet& set, ::drift_seakeeping::ComputeMotions::Response& response) {
  fillRaos(set, response);
}

::drift_seakeeping::MotionAmplitudes toMotionAmplitudes(const MotionSet& set, const InputState& inputs,
                                                        const Eigen::VectorXd* significant,
                                                        const std::string& frame_id, const MotionSpread* spread) {
  ::drift_seakeeping::MotionAmplitudes msg;
  msg.header.stamp = inputs.stamp;
  msg.header.frame_id = frame_id;
  fillRaos(set, msg);
  if (spread)
    for (int mode = 0; mode < 5; ++mode)
      for (size_t i = 0; i < spread->omegas.size(); ++i) {
        minimumFields(msg)[mode]->push_back(spread->minimum[i](mode));
        maximumFields(msg)[mode]->push_back(spread->maximum[i](mode));
      }
  // what the set was computed for
  msg.speed = set.condition.speed;
  msg.drift_angle = set.condition.drift_angle;
  msg.wave_heading = set.condition.wave_heading;
  msg.heading = inputs.heading;
  msg.sea_state = stamped(inputs.sea_state, inputs.sea_state_stamp);  // the estimate's own time
  fillNavigation(inputs.navigation, msg);
  msg.has_significant = significant != nullptr;
  if (significant) {
    msg.significant_sway = (*significant)(0);
    msg.significant_heave = (*significant)(1);
    msg.significant_roll = (*significant)(2);
    msg.significant_pitch = (*significant)(3);
    msg.significant_yaw = (*significant)(4);
  }
  return msg;
}

::drift_seakeeping::SeaState validatedSeaState(const ::drift_seakeeping::SeaState& msg) {
  ::drift_seakeeping::SeaState sea = msg;
  if (sea.spectrum.empty()) sea.spectrum = "jonswap";
  if (sea.jonswap_gamma == 0.0) sea.jonswap_gamma = 3.3;
  validateSeaState(sea, "sea_state");  // mean_direction before wrapping: a huge angle is refused
  sea.mean_direction = wrapAngle(msg.mean_direction);
  return sea;
}

::drift_seakeeping::SeaState stamped(const ::drift_seakeeping::SeaState& sea, const ros::Time& stamp) {
  ::drift_seakeeping::SeaState out = sea;
  out.header.stamp = stamp;
  return out;
}

SeaSpectrum toSeaSpectrum(const ::drift_seakeeping::SeaState& sea, double mean_wave_heading) {
  SeaSpectrum out{sea.significant_wave_height, sea.peak_period, mean_wave_heading};
  out.spectrum = parseSpectrum(sea.spectrum);
  out.gamma = sea.jonswap_gamma;
  out.spreading_exponent = sea.spreading_exponent;
  return out;
}

std::string firstNonFinite(const ::drift_seakeeping::MotionAmplitudes& msg) {
  const std::pair<const char*, double> scalars[] = {
      {"speed", msg.speed}, {"drift_angle", msg.drift_angle}, {"heading", msg.heading},
      {"wave_heading", msg.wave_heading}, {"significant_sway", msg.significant_sway},
      {"significant_heave", msg.significant_heave}, {"significant_roll", msg.significant_roll},
      {"significant_pitch", msg.significant_pitch}, {"significant_yaw", msg.significant_yaw},
      {"current_east", msg.current_east}, {"current_north", msg.current_north},
      {"speed_over_ground", msg.speed_over_ground}};
  for (const auto& s : scalars)
    if (!std::isfinite(s.second)) return s.first;
  std::string bad = firstNonFiniteRao(msg);
  for (int mode = 0; mode < 5 && bad.empty(); ++mode) {
    bad = nonFiniteIn(std::string(kModeNames[mode]) + "_amplitude_min", *minimumFields(msg)[mode]);
    if (bad.empty()) bad = nonFiniteIn(std::string(kModeNames[mode]) + "_amplitude_max", *maximumFields(msg)[mode]);
  }
  return bad;
}

std::string firstNonFinite(const ::drift_seakeeping::ComputeMotions::Response& response) {
  return firstNonFiniteRao(response);
}

std::string firstNonFinite(const ::drift_seakeeping::ComputeCoefficients::Response& response) {
  std::string bad = nonFiniteIn("restoring", response.restoring);
  if (bad.empty()) bad = nonFiniteIn("mass", response.mass);
  for (size_t i = 0; i < response.coefficients.size() && bad.empty(); ++i) {
    const auto& c = response.coefficients[i];
    const std::string at = "coefficients[" + std::to_string(i) + "].";
    bad = nonFiniteScalar(at + "encounter_frequency", c.encounter_frequency);
    if (bad.empty()) bad = nonFiniteIn(at + "added_mass", c.added_mass);
    if (bad.empty()) bad = nonFiniteIn(at + "damping", c.damping);
    if (bad.empty()) bad = nonFiniteIn(at + "exciting_force_real", c.exciting_force_real);
    if (bad.empty()) bad = nonFiniteIn(at + "exciting_force_imag", c.exciting_force_imag);
  }
  return bad;
}

Eigen::Vector3d stripPointInBody(double position, double drift_angle, const Eigen::Vector2d& section_point,
                                 double cog_height) {
  const double c = std::cos(drift_angle), s = std::sin(drift_angle);
  const double lateral = section_point.x();
  return {position * c - lateral * s, position * s + lateral * c, section_point.y() - cog_height};
}

visualization_msgs::MarkerArray stripMarkers(const StripSet& strips, double cog_height, const std::string& frame_id,
                                             const ros::Time& stamp) {
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear;
  clear.header.frame_id = frame_id;
  clear.header.stamp = stamp;
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);
  int id = 0;
  for (const StripSection& strip : strips.strips)
    for (const ContourPiece& piece : strip.contour.pieces) {
      visualization_msgs::Marker m;
      m.header = clear.header;
      m.ns = "strips";
      m.id = id++;
      m.type = visualization_msgs::Marker::LINE_STRIP;
      m.action = visualization_msgs::Marker::ADD;
      m.pose.orientation.w = 1.0;
      m.scale.x = 0.15;  // line width [m]
      m.color.r = 0.1f;
      m.color.g = 0.5f;
      m.color.b = 0.9f;
      m.color.a = 1.0f;
      for (const Eigen::Vector2d& p : piece.points) {
        const Eigen::Vector3d q = stripPointInBody(strip.position, strips.drift_angle, p, cog_height);
        geometry_msgs::Point point;
        point.x = q.x();
        point.y = q.y();
        point.z = q.z();
        m.points.push_back(point);
      }
      if (!m.points.empty()) m.points.push_back(m.points.front());  // close along the waterline
      out.markers.push_back(m);
    }
  return out;
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
