// Parameters of drift_seakeeping_node (see parameters.hpp). No generated messages here.
#include "drift_seakeeping/ros/parameters.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <regex>
#include <sstream>

#include <ros/param.h>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/hull.hpp"
#include "drift_seakeeping/hull_checks.hpp"
#include "drift_seakeeping/hydrostatics.hpp"
#include "drift_seakeeping/mesh_import.hpp"
#include "drift_seakeeping/model_options.hpp"
#include "drift_seakeeping/operability.hpp"
#include "drift_seakeeping/request_limits.hpp"
#include "drift_seakeeping/wave_spectrum.hpp"

namespace drift_seakeeping {
namespace ros_interface {
using namespace drift_seakeeping::core;
namespace {

constexpr size_t kMaxFrequencies = 1000;
// Upper end of ~max_request_frequencies: 1e5 frequencies already take about a minute.
constexpr int kMaxRequestFrequencies = 100000;

const std::vector<std::string> kParameters = {
    "hull", "mass", "water", "method", "wave_frequencies", "speed", "initial_heading", "sea_state",
    "spectral_frequencies", "spectral_directions", "heading_source", "world_frame", "base_frame", "frame_id",
    "tf_rate", "drift_angle_threshold", "heading_threshold", "speed_threshold", "early_publication_time",
    "model", "strip_count", "threads", "section_cache_dir",
    "diagnostic_period",  // also read by diagnostic_updater
    "max_request_frequencies", "max_prediction_age", "computation_budget", "master_check_period",
    "navigation_input", "use_current", "publish_spread", "low_speed_guard", "velocity_time_constant", "max_input_age",
    "max_current_age",
    // written by dynamic_reconfigure (cfg/Seakeeping.cfg); the node reads ~sea_state
    "sea_state_significant_wave_height", "sea_state_peak_period", "sea_state_mean_direction", "sea_state_spectrum",
    "sea_state_jonswap_gamma", "sea_state_spreading_exponent",
    "points", "criteria", "operability", "polar_period", "accept_implausible_hull",  // hull-file keys of the operability stage (operability.hpp)
    "sea_state_source", "sea_state_estimation"};  // the on-line sea-state estimate (sea_state_estimation_options.hpp)

// Path of the private namespace in the tree: messages name the parameter, parseNodeOptions adds "~".
const std::string kTopLevel = "";

// ~key as a number (`fallback` when it is absent) that must be > 0 (positiveOr) or >= 0
// (nonNegativeOr), `unit` named in the message otherwise (requirePositive, requireNonNegative).
double positiveOr(const ConfigNode& params, const std::string& key, double fallback, const std::string& unit) {
  const double value = numberOr(params, key, kTopLevel, fallback);
  requirePositive(value, key, unit);
  return value;
}

double nonNegativeOr(const ConfigNode& params, const std::string& key, double fallback, const std::string& unit) {
  const double value = numberOr(params, key, kTopLevel, fallback);
  requireNonNegative(value, key, unit);
  return value;
}

// rosparam loads YAML with PyYAML (YAML 1.1), which reads floats with an exponent but no dot or
// no exponent sign (24609.6e3, 1e3) as strings; the YAML front end (src/yaml) reads them as
// numbers. Converting exactly these strings keeps both front ends' trees identical.
bool isExponentNumber(const std::string& text, double& value) {
  static const std::regex pattern("[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)[eE][-+]?[0-9]+");
  if (!std::regex_match(text, pattern)) return false;
  value = std::stod(text);
  return std::isfinite(value);
}

// A whole count for messages ("361", "2000001"; no ".0").
std::string countText(double count) {
  std::ostringstream out;
  out << std::setprecision(10) << count;
  return out.str();
}

// The spectrum of a sea state (parseSpectrum), or ConfigError "<path>.spectrum: must be ...".
SpectrumType spectrumOf(const ::drift_seakeeping::SeaState& sea, const std::string& path) {
  try {
    return parseSpectrum(sea.spectrum);
  } catch (const std::invalid_argument&) {
    throw ConfigError(path + ".spectrum: must be '" + spectrumName(SpectrumType::kJonswap) + "' or '" +
                      spectrumName(SpectrumType::kPiersonMoskowitz) + "', got '" + sea.spectrum + "'");
  }
}

std::string stringOr(const ConfigNode& map, const std::string& key, const std::string& fallback) {
  const ConfigNode* node = map.find(key);
  return node ? node->asString(key) : fallback;
}

int integerOr(const ConfigNode& map, const std::string& key, int fallback, int min, int max) {
  const ConfigNode* node = map.find(key);
  if (!node) return fallback;
  if (node->type() != ConfigNode::Type::kInteger) throw ConfigError(key + ": expected an integer, got " + node->typeName());
  const double value = node->asNumber(key);
  if (value < min || value > max)
    throw ConfigError(key + ": must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
                      countText(value));
  return static_cast<int>(value);
}

std::string frameOr(const ConfigNode& map, const std::string& key, const std::string& fallback) {
  const std::string frame = stringOr(map, key, fallback);
  if (frame.empty() || frame[0] == '/')
    throw ConfigError(key + ": must be a non-empty tf2 frame id without a leading '/', got '" + frame + "'");
  return frame;
}

HullDescription parseHull(const ConfigNode& params) {
  ConfigNode root = ConfigNode::map();
  for (const char* key : {"hull", "mass", "water"})
    if (const ConfigNode* node = params.find(key)) root.set(key, *node);
  return parseHullDescriptionWithMesh(root, "");  // ~hull/mesh: an absolute path (mesh_import.hpp)
}

// The core's frequency limits (request_limits.hpp: at least min_wave_frequency, each once), which
// every prediction meets: a frequency it refuses would fail every prediction.
std::vector<double> withinCoreLimits(const std::vector<double>& omegas, const std::string& path) {
  try {
    checkWaveFrequencies(omegas, RequestLimits(), path);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
  return omegas;
}

std::vector<double> parseFrequencies(const ConfigNode& params) {
  const std::string path = "wave_frequencies";
  const ConfigNode* node = params.find(path);
  if (!node) return frequencyRange(0.2, 1.6, 0.035, path);
  if (node->isMap()) {
    node->requireOnlyKeys({"min", "max", "step"}, path);
    return withinCoreLimits(frequencyRange(numberAt(*node, "min", path), numberAt(*node, "max", path),
                                           numberAt(*node, "step", path), path),
                            path);
  }
  if (!node->isList()) throw ConfigError(path + ": expected a list or {min, max, step}, got " + node->typeName());
  const std::vector<double> omegas = node->asNumberList(path);
  if (omegas.empty()) throw ConfigError(path + ": must not be empty");
  if (omegas.size() > kMaxFrequencies)
    throw ConfigError(path + ": at most " + std::to_string(kMaxFrequencies) + " frequencies");
  for (size_t i = 0; i < omegas.size(); ++i) {
    requirePositive(omegas[i], indexPath(path, i), " rad/s");
    if (i > 0 && !(omegas[i] > omegas[i - 1]))
      throw ConfigError(indexPath(path, i) + ": frequencies must increase, got " + numberText(omegas[i]) + " after " +
                        numberText(omegas[i - 1]));
  }
  return withinCoreLimits(omegas, path);
}

::drift_seakeeping::SeaState parseSeaState(const ConfigNode& params) {
  ::drift_seakeeping::SeaState sea = defaultSeaState();
  const ConfigNode* node = params.find("sea_state");
  if (!node) return sea;
  const std::string path = "sea_state";
  requireMap(*node, path);
  node->requireOnlyKeys(
      {"significant_wave_height", "peak_period", "mean_direction", "spectrum", "jonswap_gamma", "spreading_exponent"},
      path);
  auto number = [&](const std::string& key, double fallback) { return numberOr(*node, key, path, fallback); };
  sea.significant_wave_height = number("significant_wave_height", sea.significant_wave_height);
  sea.peak_period = number("peak_period", sea.peak_period);
  sea.mean_direction = wrapAngle(checkedAngle(number("mean_direction", sea.mean_direction), path + ".mean_direction"));
  if (const ConfigNode* spectrum = node->find("spectrum")) sea.spectrum = spectrum->asString(path + ".spectrum");
  sea.jonswap_gamma = number("jonswap_gamma", sea.jonswap_gamma);
  sea.spreading_exponent = number("spreading_exponent", sea.spreading_exponent);
  validateSeaState(sea, path);
  return sea;
}

HeadingSource parseHeadingSource(const ConfigNode& params) {
  const std::string source = stringOr(params, "heading_source", "topic");
  if (source == "topic") return HeadingSource::kTopic;
  if (source == "tf") return HeadingSource::kTf;
  throw ConfigError("heading_source: must be 'topic' or 'tf', got '" + source + "'");
}

// The run-time settings' checks, shared by start-up, ~reload and dynamic_reconfigure.
void checkThresholds(const NodeOptions& o) {
  requireNonNegative(o.drift_angle_threshold, "drift_angle_threshold", " rad");
  requireNonNegative(o.heading_threshold, "heading_threshold", " rad");
  requireNonNegative(o.speed_threshold, "speed_threshold", " m/s");
}

void checkRuntimeTimes(const NodeOptions& o) {
  requireNonNegative(o.early_publication_time, "early_publication_time", " s");
  requirePositive(o.max_prediction_age, "max_prediction_age", " s");
  requirePositive(o.computation_budget, "computation_budget", " s");
}

void checkRequestFrequencyCap(int max_request_frequencies) {
  if (max_request_frequencies < 1 || max_request_frequencies > kMaxRequestFrequencies)
    throw ConfigError("max_request_frequencies: must be in [1, " + std::to_string(kMaxRequestFrequencies) +
                      "], got " + std::to_string(max_request_frequencies));
}

void parseThresholds(const ConfigNode& params, NodeOptions& o) {
  o.drift_angle_threshold = numberOr(params, "drift_angle_threshold", kTopLevel, o.drift_angle_threshold);
  o.heading_threshold = numberOr(params, "heading_threshold", kTopLevel, o.heading_threshold);
  o.speed_threshold = numberOr(params, "speed_threshold", kTopLevel, o.speed_threshold);
  checkThresholds(o);
}

void parseFrames(const ConfigNode& params, NodeOptions& o) {
  o.heading_source = parseHeadingSource(params);
  o.world_frame = frameOr(params, "world_frame", o.world_frame);
  o.base_frame = frameOr(params, "base_frame", o.base_frame);
  o.frame_id = frameOr(params, "frame_id", o.base_frame);
  o.tf_rate = positiveOr(params, "tf_rate", o.tf_rate, " Hz");
}

void parseTimes(const ConfigNode& params, NodeOptions& o) {
  o.early_publication_time = numberOr(params, "early_publication_time", kTopLevel, o.early_publication_time);
  o.max_prediction_age = numberOr(params, "max_prediction_age", kTopLevel, o.max_prediction_age);
  o.computation_budget = numberOr(params, "computation_budget", kTopLevel, o.computation_budget);
  checkRuntimeTimes(o);
  o.diagnostic_period = positiveOr(params, "diagnostic_period", o.diagnostic_period, " s");
  o.master_check_period = positiveOr(params, "master_check_period", o.master_check_period, " s");
}

NavigationInput parseNavigationInput(const ConfigNode& params) {
  const std::string input = stringOr(params, "navigation_input", "none");
  if (input == "none") return NavigationInput::kTopics;
  if (input == "odometry") return NavigationInput::kOdometry;
  if (input == "twist") return NavigationInput::kTwist;
  throw ConfigError("navigation_input: must be 'none', 'odometry' or 'twist', got '" + input + "'");
}

// ~navigation_input and its settings; after parseFrames (twist needs the heading from tf).
void parseNavigation(const ConfigNode& params, NodeOptions& o) {
  o.navigation_input = parseNavigationInput(params);
  if (o.navigation_input == NavigationInput::kTwist && o.heading_source != HeadingSource::kTf)
    throw ConfigError("navigation_input: 'twist' takes the heading from tf; set ~heading_source: tf");
  if (o.navigation_input == NavigationInput::kOdometry && o.heading_source == HeadingSource::kTf)
    o.warnings.push_back("~heading_source: tf is not used with ~navigation_input odometry (heading from the pose)");
  if (const ConfigNode* node = params.find("use_current")) o.use_current = node->asBool("use_current");
  if (const ConfigNode* node = params.find("publish_spread")) o.publish_spread = node->asBool("publish_spread");
  if (o.use_current && o.navigation_input == NavigationInput::kTopics)
    throw ConfigError("use_current: needs ~navigation_input odometry or twist (the Float64 speed and drift_angle "
                      "are taken as through the water)");
  o.low_speed_guard = nonNegativeOr(params, "low_speed_guard", o.low_speed_guard, " m/s");
  o.velocity_time_constant = nonNegativeOr(params, "velocity_time_constant", o.velocity_time_constant, " s");
  o.max_input_age = positiveOr(params, "max_input_age", o.max_input_age, " s");
  o.max_current_age = positiveOr(params, "max_current_age", o.max_current_age, " s");
}

void collectUnknown(const ConfigNode& params, NodeOptions& o) {
  for (const std::string& key : params.keys())
    if (std::find(kParameters.begin(), kParameters.end(), key) == kParameters.end())
      o.warnings.push_back("~" + key + ": unknown parameter, ignored");
}

// A grossly implausible hull (core::implausibleHullFindings) is refused naming the field, unless
// ~accept_implausible_hull is set: then its findings make the model diagnostic WARN.
void judgeHullPlausibility(const ConfigNode& params, NodeOptions& o) {
  if (const ConfigNode* node = params.find("accept_implausible_hull"))
    o.accept_implausible_hull = node->asBool("accept_implausible_hull");
  const Hull hull(o.hull.hull);
  const Hydrostatics hydrostatics = computeHydrostatics(hull, o.hull.mass, o.hull.water);
  for (const std::string& finding : implausibleHullFindings(o.hull, hydrostatics)) {
    if (!o.accept_implausible_hull)
      throw ConfigError(finding + " (set ~accept_implausible_hull: true to use this hull anyway)");
    o.implausible_hull.push_back(finding + " (accepted: ~accept_implausible_hull)");
  }
}

// ~sea_state_source and ~sea_state_estimation; after the points (~sea_state_estimation/imu_point).
void parseEstimation(const ConfigNode& params, NodeOptions& o) {
  o.sea_state_source = parseSeaStateSource(params);
  const std::vector<ResponsePoint> none;
  o.sea_state_estimation = parseSeaStateEstimation(params, o.operability ? o.operability->points : none);
}

NodeOptions parseUnprefixed(const ConfigNode& params) {
  if (!params.isMap()) throw ConfigError("parameters: expected a map of private parameters, got " + params.typeName());
  NodeOptions o;
  o.hull = parseHull(params);
  judgeHullPlausibility(params, o);
  // ~model: the core's options schema (docs/reference/MODEL_OPTIONS.md), with the roll-damping model of a
  // deprecated ~mass/roll_damping; ~strip_count and ~threads are the short forms of
  // ~model/discretisation/strips and ~model/resources/threads
  const ConfigNode* model = params.find("model");
  o.model = modelOptionsOfHullFile(params, o.model);
  for (const std::string& note : deprecatedHullFileKeys(params)) o.warnings.push_back("~" + note);
  auto inModel = [model](const char* group, const char* key) {
    const ConfigNode* g = model && model->isMap() ? model->find(group) : nullptr;
    return g && g->isMap() && g->has(key);
  };
  if (params.has("strip_count") && inModel("discretisation", "strips"))
    throw ConfigError("strip_count: also given as ~model/discretisation/strips; set one of them");
  if (params.has("threads") && inModel("resources", "threads"))
    throw ConfigError("threads: also given as ~model/resources/threads; set one of them");
  o.model.strip_count = integerOr(params, "strip_count", o.model.strip_count, 4, 400);
  o.model.threads = integerOr(params, "threads", o.model.threads, 1, 64);
  o.model.cache.directory = stringOr(params, "section_cache_dir", o.model.cache.directory);
  try {
    o.method = parseMethod(stringOr(params, "method", methodName(o.method)));
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());  // "method: unknown method ..."
  }
  o.wave_frequencies = parseFrequencies(params);
  o.speed = nonNegativeOr(params, "speed", o.speed, " m/s");
  o.initial_heading = wrapAngle(checkedAngle(numberOr(params, "initial_heading", kTopLevel, o.initial_heading),
                                             "initial_heading"));
  o.sea_state = parseSeaState(params);
  o.spectral_frequencies = integerOr(params, "spectral_frequencies", o.spectral_frequencies, 1, 2000);
  o.spectral_directions = integerOr(params, "spectral_directions", o.spectral_directions, 1, 361);
  parseFrames(params, o);
  parseThresholds(params, o);
  parseTimes(params, o);
  o.max_request_frequencies =
      integerOr(params, "max_request_frequencies", o.max_request_frequencies, 1, kMaxRequestFrequencies);
  parseNavigation(params, o);
  o.polar_period = nonNegativeOr(params, "polar_period", o.polar_period, " s");
  if (params.has("points") || params.has("criteria"))
    o.operability = std::make_shared<const SeakeepingSetup>(parseSeakeepingSetup(params, o.hull));
  else
    o.warnings.push_back("~points: not set, so no point_motions, operability or compute_operability");
  parseEstimation(params, o);
  collectUnknown(params, o);
  return o;
}

}  // namespace

SeakeepingOptions nodeModelOptions() {
  SeakeepingOptions options;
  options.cache.drift_angle_sets = false;  // one file per drift angle: not for a continuously changing estimate
  // the topic model interpolates ASM drift changes on the drift lattice, filled in the background
  // from start-up (shared_model.hpp; within 0.3 % of exact cuts, docs/theory/DRIFT_METHODS.md); the
  // services' model keeps exact cuts (serviceModelOptions)
  options.drift_lattice.enabled = true;
  // the node caps frequencies per request itself (~max_request_frequencies, runtime-changeable up
  // to 100000); the core's own cap must not be the lower one
  options.limits.max_frequencies = 100000;
  return options;
}

SeakeepingOptions serviceModelOptions(SeakeepingOptions options) {
  options.drift_lattice.enabled = false;  // exact cuts; the lattice is the topic model's (shared_model.hpp)
  return options;
}

ConfigNode toConfigNode(const XmlRpc::XmlRpcValue& value, const std::string& path) {
  XmlRpc::XmlRpcValue v = value;  // the scalar conversion operators are non-const
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeInvalid: return ConfigNode();
    case XmlRpc::XmlRpcValue::TypeBoolean: return ConfigNode::boolean(static_cast<bool>(v));
    case XmlRpc::XmlRpcValue::TypeInt: return ConfigNode::integer(static_cast<int>(v));
    case XmlRpc::XmlRpcValue::TypeDouble: return ConfigNode::number(static_cast<double>(v));
    case XmlRpc::XmlRpcValue::TypeString: {
      const std::string text = static_cast<std::string>(v);
      double number = 0.0;
      return isExponentNumber(text, number) ? ConfigNode::number(number) : ConfigNode::string(text);
    }
    case XmlRpc::XmlRpcValue::TypeArray: {
      ConfigNode list = ConfigNode::list();
      for (int i = 0; i < v.size(); ++i) list.push_back(toConfigNode(v[i], indexPath(path, i)));
      return list;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      ConfigNode map = ConfigNode::map();
      for (const auto& entry : v) map.set(entry.first, toConfigNode(entry.second, childPath(path, entry.first)));
      return map;
    }
    default:
      throw ConfigError((path.empty() ? std::string("parameters") : path) +
                        ": date/time and binary values are not supported");
  }
}

NodeOptions parseNodeOptions(const ConfigNode& private_parameters) {
  try {
    return parseUnprefixed(private_parameters);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("~") + e.what());
  }
}

NodeOptions loadNodeOptions(const ros::NodeHandle& private_node) {
  XmlRpc::XmlRpcValue value;
  ConfigNode tree = ConfigNode::map();
  if (ros::param::get(private_node.getNamespace(), value)) {
    try {
      tree = toConfigNode(value, "");
    } catch (const ConfigError& e) {
      throw ConfigError(std::string("~") + e.what());
    }
  }
  return parseNodeOptions(tree);
}

double maxSpeed(const NodeOptions& options) {
  return options.model.limits.max_froude_number *
         std::sqrt(options.hull.water.gravity * options.hull.hull.length_between_perpendiculars);
}

void validateRuntimeSettings(const NodeOptions& options) {
  checkThresholds(options);
  checkRuntimeTimes(options);
  checkRequestFrequencyCap(options.max_request_frequencies);
  validateSeaState(options.sea_state, "sea_state");
}

void validateSeaState(const ::drift_seakeeping::SeaState& sea, const std::string& path) {
  try {  // the limits the core's spectra enforce (request_limits.hpp): Hs, Tp, spreading exponent
    checkSeaState(sea.significant_wave_height, sea.peak_period, sea.spreading_exponent, path);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
  checkedAngle(sea.mean_direction, path + ".mean_direction");
  const SpectrumType spectrum = spectrumOf(sea, path);
  if (spectrum == SpectrumType::kJonswap && !(sea.jonswap_gamma >= 1.0 && sea.jonswap_gamma <= 7.0))
    throw ConfigError(path + ".jonswap_gamma: must be in [1, 7], got " + numberText(sea.jonswap_gamma));
}

double checkedAngle(double angle, const std::string& field) {
  try {
    checkAngle(angle, field);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
  return angle;
}

std::vector<double> frequencyRange(double min, double max, double step, const std::string& path) {
  requirePositive(min, path + ".min", " rad/s");
  requirePositive(step, path + ".step", " rad/s");
  if (!(max >= min))
    throw ConfigError(path + ".max: must be >= min = " + numberText(min) + " rad/s, got " + numberText(max));
  const double intervals = std::floor((max - min) / step + 1e-9);
  if (intervals + 1.0 > kMaxFrequencies)
    throw ConfigError(path + ": {min, max, step} gives " + countText(intervals + 1.0) + " frequencies, at most " +
                      std::to_string(kMaxFrequencies) + " are allowed");
  std::vector<double> out;
  for (int i = 0; i <= static_cast<int>(intervals); ++i) out.push_back(min + i * step);
  return out;
}

const char* navigationInputName(NavigationInput input) {
  switch (input) {
    case NavigationInput::kOdometry: return "odometry";
    case NavigationInput::kTwist: return "twist";
    default: return "none";
  }
}

std::string describe(const NodeOptions& o) {
  std::ostringstream out;
  out << std::setprecision(6);
  const auto& h = o.hull;
  out << "hull: " << h.hull.name << " (Lpp " << h.hull.length_between_perpendiculars << " m, draft " << h.hull.draft
      << " m, " << h.hull.sections.size() << " sections, displacement " << h.mass.displacement_mass / 1000.0
      << " t, KG " << h.mass.kg << " m, roll damping " << rollDampingModelName(o.model.roll_damping.model) << ")\n"
      << "water: density " << h.water.density << " kg/m^3, gravity " << h.water.gravity << " m/s^2\n"
      << "method: " << methodName(o.method) << ", strip_count " << o.model.strip_count << ", threads " << o.model.threads << "\n"
      << "model options (hash " << modelOptionsHash(o.model) << "): " << describeModelOptions(o.model) << "\n"
      << "wave_frequencies: " << o.wave_frequencies.size() << " from " << o.wave_frequencies.front() << " to "
      << o.wave_frequencies.back() << " rad/s\n"
      << "speed: " << o.speed << " m/s, initial_heading: " << o.initial_heading << " rad (ENU)\n"
      << "sea_state: Hs " << o.sea_state.significant_wave_height << " m, Tp " << o.sea_state.peak_period
      << " s, mean_direction " << o.sea_state.mean_direction << " rad (ENU, towards), " << o.sea_state.spectrum
      << " gamma " << o.sea_state.jonswap_gamma << ", spreading_exponent " << o.sea_state.spreading_exponent << "\n"
      << "spectral_frequencies: " << o.spectral_frequencies << ", spectral_directions: " << o.spectral_directions << "\n"
      << "heading_source: " << (o.heading_source == HeadingSource::kTf ? "tf" : "topic") << " (world_frame "
      << o.world_frame << ", base_frame " << o.base_frame << ", tf_rate " << o.tf_rate << " Hz), frame_id " << o.frame_id
      << "\n"
      << "thresholds: drift_angle " << o.drift_angle_threshold << " rad, heading " << o.heading_threshold
      << " rad, speed " << o.speed_threshold << " m/s; early_publication_time " << o.early_publication_time
      << " s; diagnostic_period " << o.diagnostic_period << " s\n"
      << "limits: max_request_frequencies " << o.max_request_frequencies << ", max_prediction_age "
      << o.max_prediction_age << " s, computation_budget " << o.computation_budget << " s, master_check_period "
      << o.master_check_period << " s, polar_period " << o.polar_period << " s\n"
      << "navigation_input: " << navigationInputName(o.navigation_input) << ", use_current "
      << (o.use_current ? "true" : "false") << ", publish_spread " << (o.publish_spread ? "true" : "false")
      << ", low_speed_guard " << o.low_speed_guard
      << " m/s, velocity_time_constant " << o.velocity_time_constant << " s, max_input_age " << o.max_input_age
      << " s, max_current_age " << o.max_current_age << " s\n"
      << describe(o.sea_state_source, o.sea_state_estimation);
  return out.str();
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
