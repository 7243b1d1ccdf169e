// Parameters of the on-line sea-state estimate (see sea_state_estimation_options.hpp).
#include "drift_seakeeping/ros/sea_state_estimation_options.hpp"

#include <cmath>
#include <sstream>

namespace drift_seakeeping {
namespace ros_interface {
using namespace drift_seakeeping::core;
namespace {

const std::string kPath = "sea_state_estimation";

const std::vector<std::string> kKeys = {
    "enabled", "imu_point", "window", "period", "sample_rate", "max_gap", "max_heading_change",
    "max_speed_change", "segment_duration", "frequency_count", "direction_count", "hyperparameters",
    "min_significant_wave_height", "max_steepness_ratio", "tail_exponent", "quiet_channel_floor", "parametric_fit"};

std::string at(const std::string& key) { return childPath(kPath, key); }

double positive(const ConfigNode& node, const std::string& key, double fallback, const std::string& unit) {
  const double value = numberOr(node, key, kPath, fallback);
  requirePositive(value, at(key), unit);
  return value;
}

int count(const ConfigNode& node, const std::string& key, int fallback, int min, int max) {
  const ConfigNode* value = node.find(key);
  if (!value) return fallback;
  if (value->type() != ConfigNode::Type::kInteger)
    throw ConfigError(at(key) + ": expected an integer, got " + value->typeName());
  const double n = value->asNumber(at(key));
  if (n < min || n > max)
    throw ConfigError(at(key) + ": must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
                      numberText(n));
  return static_cast<int>(n);
}

std::vector<double> hyperparameters(const ConfigNode& node, const std::vector<double>& fallback) {
  const ConfigNode* list = node.find("hyperparameters");
  if (!list) return fallback;
  const std::vector<double> values = list->asNumberList(at("hyperparameters"));
  if (values.empty()) throw ConfigError(at("hyperparameters") + ": must not be empty");
  for (size_t i = 0; i < values.size(); ++i) requirePositive(values[i], indexPath(at("hyperparameters"), i), "");
  return values;
}

void checkPoint(const std::string& name, const std::vector<ResponsePoint>& points) {
  if (name.empty()) return;
  for (const ResponsePoint& p : points)
    if (p.name == name) return;
  throw ConfigError(at("imu_point") + ": no point '" + name + "' in ~points");
}

// The window, its stationarity limits and the resampling.
void parseWindow(const ConfigNode& node, SeaStateEstimationOptions& o) {
  o.window = positive(node, "window", o.window, " s");
  o.period = positive(node, "period", o.period, " s");
  o.sample_rate = positive(node, "sample_rate", o.sample_rate, " Hz");
  o.max_gap = positive(node, "max_gap", o.max_gap, " s");
  o.max_heading_change = numberOr(node, "max_heading_change", kPath, o.max_heading_change);
  requireNonNegative(o.max_heading_change, at("max_heading_change"), " rad");
  o.max_speed_change = numberOr(node, "max_speed_change", kPath, o.max_speed_change);
  requireNonNegative(o.max_speed_change, at("max_speed_change"), " m/s");
}

// The estimator's grid and Welch segments; the window must hold two segments at least.
void parseEstimator(const ConfigNode& node, SeaStateEstimationOptions& o) {
  SeaStateEstimatorOptions& e = o.estimator;
  e.welch.segment_duration = positive(node, "segment_duration", e.welch.segment_duration, " s");
  if (!(o.window >= 2.0 * e.welch.segment_duration))
    throw ConfigError(at("window") + ": must hold two Welch segments (2 segment_duration = " +
                      numberText(2.0 * e.welch.segment_duration) + " s), got " + numberText(o.window));
  if (!(o.sample_rate * e.welch.segment_duration >= 16.0))
    throw ConfigError(at("segment_duration") + ": must hold 16 samples at sample_rate at least");
  e.frequency_count = count(node, "frequency_count", e.frequency_count, 4, 200);
  e.direction_count = count(node, "direction_count", e.direction_count, 4, 180);
  e.hyperparameters = hyperparameters(node, e.hyperparameters);
  e.min_significant_wave_height =
      numberOr(node, "min_significant_wave_height", kPath, e.min_significant_wave_height);
  requireNonNegative(e.min_significant_wave_height, at("min_significant_wave_height"), " m");
  e.max_steepness_ratio = numberOr(node, "max_steepness_ratio", kPath, e.max_steepness_ratio);
  requireNonNegative(e.max_steepness_ratio, at("max_steepness_ratio"), "");
  e.tail_exponent = numberOr(node, "tail_exponent", kPath, e.tail_exponent);
  requireNonNegative(e.tail_exponent, at("tail_exponent"), "");
  e.quiet_channel_floor = numberOr(node, "quiet_channel_floor", kPath, e.quiet_channel_floor);
  requireNonNegative(e.quiet_channel_floor, at("quiet_channel_floor"), "");
  if (const ConfigNode* fit = node.find("parametric_fit")) e.parametric_fit = fit->asBool(at("parametric_fit"));
}

}  // namespace

const char* seaStateSourceName(SeaStateSource source) {
  switch (source) {
    case SeaStateSource::kTopic: return "topic";
    case SeaStateSource::kEstimated: return "estimated";
    default: return "parameter";
  }
}

SeaStateSource parseSeaStateSource(const ConfigNode& params) {
  const ConfigNode* node = params.find("sea_state_source");
  const std::string source = node ? node->asString("sea_state_source") : "parameter";
  if (source == "parameter") return SeaStateSource::kParameter;
  if (source == "topic") return SeaStateSource::kTopic;
  if (source == "estimated") return SeaStateSource::kEstimated;
  throw ConfigError("sea_state_source: must be 'parameter', 'topic' or 'estimated', got '" + source + "'");
}

SeaStateEstimationOptions parseSeaStateEstimation(const ConfigNode& params, const std::vector<ResponsePoint>& points) {
  SeaStateEstimationOptions o;
  const ConfigNode* node = params.find(kPath);
  if (!node) return o;
  requireMap(*node, kPath);
  node->requireOnlyKeys(kKeys, kPath);
  if (const ConfigNode* enabled = node->find("enabled")) o.enabled = enabled->asBool(at("enabled"));
  if (const ConfigNode* point = node->find("imu_point")) o.imu_point = point->asString(at("imu_point"));
  checkPoint(o.imu_point, points);
  parseWindow(*node, o);
  parseEstimator(*node, o);
  return o;
}

bool sameEstimationSettings(const SeaStateEstimationOptions& a, const SeaStateEstimationOptions& b) {
  const SeaStateEstimatorOptions &x = a.estimator, &y = b.estimator;
  return a.enabled == b.enabled && a.imu_point == b.imu_point && a.window == b.window && a.period == b.period &&
         a.sample_rate == b.sample_rate && a.max_gap == b.max_gap && a.max_heading_change == b.max_heading_change &&
         a.max_speed_change == b.max_speed_change && x.welch.segment_duration == y.welch.segment_duration &&
         x.frequency_count == y.frequency_count && x.direction_count == y.direction_count &&
         x.hyperparameters == y.hyperparameters && x.min_significant_wave_height == y.min_significant_wave_height &&
         x.max_steepness_ratio == y.max_steepness_ratio && x.tail_exponent == y.tail_exponent &&
         x.quiet_channel_floor == y.quiet_channel_floor && x.parametric_fit == y.parametric_fit;
}

std::string describe(SeaStateSource source, const SeaStateEstimationOptions& o) {
  std::ostringstream out;
  out << "sea_state_source: " << seaStateSourceName(source) << "; sea_state_estimation: ";
  if (!estimationRuns(source, o)) return out.str() + "off";
  out << "imu_point '" << o.imu_point << "' (empty: tf), window " << o.window << " s, period " << o.period
      << " s, sample_rate " << o.sample_rate << " Hz, max_gap " << o.max_gap << " s, max_heading_change "
      << o.max_heading_change << " rad, max_speed_change " << o.max_speed_change << " m/s, segment_duration "
      << o.estimator.welch.segment_duration << " s, grid " << o.estimator.frequency_count << " x "
      << o.estimator.direction_count << ", " << o.estimator.hyperparameters.size() << " hyperparameters";
  return out.str();
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
