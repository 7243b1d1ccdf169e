// Parameter parsing of drift_seakeeping_node without a master: XmlRpc -> ConfigNode, NodeOptions
// defaults, the shipped config/node.yaml, and errors that name the parameter; the node's
// SharedModel with the drift lattice's background fill.
#include <gtest/gtest.h>

#include <functional>

#include <chrono>
#include <cmath>
#include <string>
#include <thread>

#include <fstream>

#include "drift_seakeeping/mesh_export.hpp"
#include "drift_seakeeping/model_options.hpp"
#include "drift_seakeeping/operability.hpp"
#include "drift_seakeeping/ros/parameters.hpp"
#include "drift_seakeeping/ros/shared_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "test_helpers.hpp"

namespace drift_seakeeping {
namespace ros_interface {
namespace {

using namespace drift_seakeeping::core;

using drift_seakeeping_test::errorOf;

const std::string kConfigDir = DS_CONFIG_DIR;

// The reverse conversion, as rosparam would store a YAML tree (ints stay ints).
XmlRpc::XmlRpcValue toXmlRpc(const ConfigNode& node) {
  switch (node.type()) {
    case ConfigNode::Type::kBool: return XmlRpc::XmlRpcValue(node.asBool(""));
    case ConfigNode::Type::kInteger: return XmlRpc::XmlRpcValue(static_cast<int>(node.asNumber("")));
    case ConfigNode::Type::kDouble: return XmlRpc::XmlRpcValue(node.asNumber(""));
    case ConfigNode::Type::kString: return XmlRpc::XmlRpcValue(node.asString(""));
    case ConfigNode::Type::kList: {
      XmlRpc::XmlRpcValue list;
      list.setSize(static_cast<int>(node.size()));
      for (size_t i = 0; i < node.size(); ++i) list[static_cast<int>(i)] = toXmlRpc(node[i]);
      return list;
    }
    case ConfigNode::Type::kMap: {
      XmlRpc::XmlRpcValue map;
      map.begin();  // makes it a struct even when empty
      for (const std::string& key : node.keys()) map[key] = toXmlRpc(*node.find(key));
      return map;
    }
    case ConfigNode::Type::kNull: break;
  }
  return XmlRpc::XmlRpcValue();
}

// The private namespace as the launch file fills it: node.yaml, then the hull file.
ConfigNode launchParameters() {
  ConfigNode params = loadYamlFile(kConfigDir + "/node.yaml");
  const ConfigNode hull = loadYamlFile(kConfigDir + "/s175.yaml");
  for (const std::string& key : hull.keys()) params.set(key, *hull.find(key));
  return toConfigNode(toXmlRpc(params), "");
}

ConfigNode hullOnly() {
  return toConfigNode(toXmlRpc(loadYamlFile(kConfigDir + "/s175.yaml")), "");
}

ConfigNode yamlNode(const std::string& text) { return toConfigNode(toXmlRpc(parseYamlString(text)), ""); }

// The message of the ConfigError thrown for params with `key` replaced by `yaml_value`.
std::string errorWith(const std::string& key, const std::string& yaml_value) {
  ConfigNode params = launchParameters();
  params.set(key, yamlNode(yaml_value));
  const std::string message = errorOf<ConfigError>([&] { parseNodeOptions(params); });
  return message.empty() ? "no error" : message;
}

TEST(ToConfigNode, ConvertsEveryXmlRpcType) {
  XmlRpc::XmlRpcValue root;
  root["count"] = 5;
  root["ratio"] = 0.25;
  root["flag"] = true;
  root["name"] = std::string("S-175");
  root["list"].setSize(2);
  root["list"][0] = 1;
  root["list"][1] = 2.5;
  root["nested"]["x"] = -3;
  const ConfigNode node = toConfigNode(root, "");
  ASSERT_TRUE(node.isMap());
  EXPECT_EQ(node.find("count")->type(), ConfigNode::Type::kInteger);
  EXPECT_EQ(node.find("count")->asNumber("count"), 5.0);
  EXPECT_EQ(node.find("ratio")->asNumber("ratio"), 0.25);
  EXPECT_TRUE(node.find("flag")->asBool("flag"));
  EXPECT_EQ(node.find("name")->asString("name"), "S-175");
  EXPECT_EQ(node.find("list")->asNumberList("list"), (std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(node.find("nested")->find("x")->asNumber("x"), -3.0);
}

TEST(ToConfigNode, ExponentStringsFromRosparamAreNumbers) {
  XmlRpc::XmlRpcValue root;
  root["displacement"] = std::string("24609.6e3");  // how rosparam (PyYAML) stores YAML 24609.6e3
  root["small"] = std::string("-1E-3");
  root["name"] = std::string("S-175");
  root["word"] = std::string("e3");
  const ConfigNode node = toConfigNode(root, "");
  EXPECT_EQ(node.find("displacement")->asNumber("d"), 24609.6e3);
  EXPECT_EQ(node.find("small")->asNumber("s"), -1e-3);
  EXPECT_EQ(node.find("name")->asString("n"), "S-175");
  EXPECT_EQ(node.find("word")->asString("w"), "e3");
}

TEST(ToConfigNode, RejectsBinaryValuesWithPath) {
  XmlRpc::XmlRpcValue root;
  root["hull"]["blob"] = XmlRpc::XmlRpcValue(const_cast<char*>("ab"), 2);  // binary (base64)
  const std::string message = errorOf<ConfigError>([&] { toConfigNode(root, ""); });
  EXPECT_EQ(message.rfind("hull.blob:", 0), 0u) << message;
}

TEST(NodeOptions, HullFromParametersEqualsHullFromYaml) {
  drift_seakeeping_test::expectSameHull(parseNodeOptions(hullOnly()).hull,
                                        loadHullDescription(kConfigDir + "/s175.yaml"));
}

// The roll-damping model comes from ~model (the hull file's model block, loaded with it); the
// layout before 22 Dec 2026 (~mass/roll_damping with the bilge keels) is still read, with a WARN.
TEST(NodeOptions, RollDampingFromTheModelBlockAndTheDeprecatedMassBlock) {
  const NodeOptions current = parseNodeOptions(hullOnly());
  EXPECT_EQ(current.model.roll_damping.model, RollDampingModel::kIkeda);
  EXPECT_EQ(current.hull.hull.bilge_keels.stations.size(), 7u);
  ConfigNode legacy = drift_seakeeping_test::inDeprecatedRollDampingLayout(hullOnly());
  const NodeOptions read = parseNodeOptions(legacy);
  EXPECT_EQ(modelOptionsHash(read.model), modelOptionsHash(current.model));
  drift_seakeeping_test::expectSameHull(read.hull, current.hull);
  bool warned = false;
  for (const std::string& w : read.warnings) warned = warned || w.rfind("~mass.roll_damping: deprecated", 0) == 0;
  EXPECT_TRUE(warned);
  legacy.set("model", parseYamlString("formulation: {roll_damping: {model: none}}"));
  const std::string both = errorOf<ConfigError>([&] { parseNodeOptions(legacy); });
  EXPECT_NE(both.find("model.formulation.roll_damping: also given as mass.roll_damping"), std::string::npos) << both;
}

TEST(NodeOptions, DefaultsWithOnlyTheHull) {
  const NodeOptions o = parseNodeOptions(hullOnly());
  EXPECT_EQ(o.method, core::StripMethod::kAlternativeStrip);
  ASSERT_EQ(o.wave_frequencies.size(), 41u);
  EXPECT_DOUBLE_EQ(o.wave_frequencies.front(), 0.2);
  EXPECT_NEAR(o.wave_frequencies.back(), 1.6, 1e-12);
  EXPECT_EQ(o.speed, 5.0);
  EXPECT_EQ(o.initial_heading, 0.0);
  EXPECT_EQ(o.heading_source, HeadingSource::kTopic);
  EXPECT_EQ(o.world_frame, "map");
  EXPECT_EQ(o.base_frame, "base_link");
  EXPECT_EQ(o.frame_id, "base_link");
  EXPECT_NEAR(o.drift_angle_threshold, 0.2 * kPi / 180.0, 1e-15);
  EXPECT_NEAR(o.heading_threshold, kPi / 180.0, 1e-15);
  EXPECT_EQ(o.speed_threshold, 0.1);
  EXPECT_EQ(o.spectral_frequencies, 60);
  EXPECT_EQ(o.spectral_directions, 9);
  EXPECT_EQ(o.sea_state.significant_wave_height, 3.0);
  EXPECT_EQ(o.sea_state.spectrum, "jonswap");
  EXPECT_TRUE(o.warnings.empty());
}

TEST(NodeOptions, ShippedNodeYamlRepeatsTheCodeDefaults) {
  const NodeOptions shipped = parseNodeOptions(launchParameters());
  const NodeOptions code = parseNodeOptions(hullOnly());
  EXPECT_EQ(shipped.wave_frequencies, code.wave_frequencies);
  EXPECT_EQ(shipped.speed, code.speed);
  EXPECT_EQ(shipped.initial_heading, code.initial_heading);
  EXPECT_EQ(shipped.sea_state.significant_wave_height, code.sea_state.significant_wave_height);
  EXPECT_EQ(shipped.sea_state.peak_period, code.sea_state.peak_period);
  EXPECT_NEAR(shipped.sea_state.mean_direction, code.sea_state.mean_direction, 1e-15);
  EXPECT_EQ(shipped.sea_state.jonswap_gamma, code.sea_state.jonswap_gamma);
  EXPECT_EQ(shipped.drift_angle_threshold, code.drift_angle_threshold);
  EXPECT_EQ(shipped.heading_threshold, code.heading_threshold);
  EXPECT_EQ(shipped.speed_threshold, code.speed_threshold);
  EXPECT_EQ(shipped.early_publication_time, code.early_publication_time);
  EXPECT_EQ(shipped.model.strip_count, code.model.strip_count);
  EXPECT_EQ(shipped.tf_rate, code.tf_rate);
  EXPECT_EQ(shipped.polar_period, code.polar_period);
  EXPECT_EQ(shipped.sea_state_source, code.sea_state_source);
  EXPECT_TRUE(shipped.warnings.empty());
}

TEST(NodeOptions, ModelParameterIsTheCoreSchema) {
  ConfigNode params = hullOnly();
  const NodeOptions defaults = parseNodeOptions(params);
  EXPECT_FALSE(defaults.model.cache.drift_angle_sets);  // nodeModelOptions, as before
  EXPECT_EQ(defaults.model.limits.max_frequencies, 100000u);
  params.set("model", yamlNode("{discretisation: {strips: 20, panels: 32}, formulation: {diffraction: equivalent_depth}}"));
  const NodeOptions o = parseNodeOptions(params);
  EXPECT_EQ(o.model.strip_count, 20);
  EXPECT_EQ(o.model.section.panels.panels, 32);
  EXPECT_EQ(o.model.diffraction, DiffractionModel::kEquivalentDepth);
  EXPECT_FALSE(o.model.cache.drift_angle_sets);
  // the ASM drift lattice: on for the topic model unless switched off (nodeModelOptions,
  // DRIFT_METHODS.md), 1 deg step; never for the services' model; the core's default is off
  EXPECT_TRUE(defaults.model.drift_lattice.enabled);
  EXPECT_NEAR(defaults.model.drift_lattice.step, kPi / 180.0, 1e-15);
  EXPECT_FALSE(serviceModelOptions(defaults.model).drift_lattice.enabled);
  EXPECT_FALSE(SeakeepingOptions{}.drift_lattice.enabled);
  params.set("model", yamlNode("{discretisation: {asm_drift_lattice: {enabled: false}}}"));
  EXPECT_FALSE(parseNodeOptions(params).model.drift_lattice.enabled);
  params.set("model", yamlNode("{discretisation: {asm_drift_lattice: {enabled: true, step: 0.035}}}"));
  EXPECT_TRUE(parseNodeOptions(params).model.drift_lattice.enabled);
  EXPECT_EQ(parseNodeOptions(params).model.drift_lattice.step, 0.035);
  params.set("model", yamlNode("{discretisation: {asm_drift_lattice: {step: 0.035}}}"));
  EXPECT_TRUE(parseNodeOptions(params).model.drift_lattice.enabled);  // the node's default kept
  params.set("model", yamlNode("{discretisation: {asm_drift_lattice: {step: 0.5}}}"));
  std::string message = errorOf<ConfigError>([&] { parseNodeOptions(params); });
  EXPECT_EQ(message.rfind("~model.discretisation.asm_drift_lattice.step: must be a number in [0.0009, 0.058] rad", 0), 0u)
      << message;
  params.set("model", yamlNode("{discretisation: {asm_drift_lattice: {enabled: 3}}}"));
  message = errorOf<ConfigError>([&] { parseNodeOptions(params); });
  EXPECT_EQ(message.rfind("~model.discretisation.asm_drift_lattice.enabled:", 0), 0u) << message;
  params.set("model", yamlNode("{resources: {threads: 0}}"));
  message = errorOf<ConfigError>([&] { parseNodeOptions(params); });
  EXPECT_EQ(message.rfind("~model.resources.threads:", 0), 0u) << message;
  params.set("model", yamlNode("{discretisation: {strips: 20}}"));
  params.set("strip_count", yamlNode("30"));  // the short form as well: ambiguous
  message = errorOf<ConfigError>([&] { parseNodeOptions(params); });
  EXPECT_EQ(message.rfind("~strip_count:", 0), 0u) << message;
}

TEST(NodeOptions, FrequencyListAndIntegerRange) {
  ConfigNode params = hullOnly();
  params.set("wave_frequencies", yamlNode("[0.3, 1, 1.25]"));
  EXPECT_EQ(parseNodeOptions(params).wave_frequencies, (std::vector<double>{0.3, 1.0, 1.25}));
  params.set("wave_frequencies", yamlNode("{min: 1, max: 2, step: 0.5}"));
  EXPECT_EQ(parseNodeOptions(params).wave_frequencies, (std::vector<double>{1.0, 1.5, 2.0}));
  params.set("speed", yamlNode("3"));  // YAML int for a double parameter
  EXPECT_EQ(parseNodeOptions(params).speed, 3.0);
}

TEST(NodeOptions, OtherValuesAreTakenOver) {
  ConfigNode params = launchParameters();
  params.set("method", yamlNode("drift_correction"));
  params.set("heading_source", yamlNode("tf"));
  params.set("base_frame", yamlNode("ship"));
  params.set("initial_heading", yamlNode("7.0"));  // wrapped into (-pi, pi]
  params.set("sea_state", yamlNode("{significant_wave_height: 2, peak_period: 8, mean_direction: 1.0, "
                                   "spectrum: pierson_moskowitz, spreading_exponent: 2}"));
  const NodeOptions o = parseNodeOptions(params);
  EXPECT_EQ(o.method, core::StripMethod::kDriftCorrection);
  EXPECT_EQ(o.heading_source, HeadingSource::kTf);
  EXPECT_EQ(o.base_frame, "ship");
  EXPECT_EQ(o.frame_id, "ship");  // follows base_frame unless given
  EXPECT_NEAR(o.initial_heading, 7.0 - 2.0 * kPi, 1e-12);
  EXPECT_EQ(o.sea_state.peak_period, 8.0);
  EXPECT_EQ(o.sea_state.spectrum, "pierson_moskowitz");
  EXPECT_EQ(o.sea_state.spreading_exponent, 2.0);
  EXPECT_EQ(o.sea_state.jonswap_gamma, 3.3);  // default kept
}

struct BadParameter {
  const char* key;
  const char* yaml_value;
  const char* expected_prefix;
};

TEST(NodeOptions, ErrorsNameTheParameter) {
  const BadParameter cases[] = {
      {"wave_frequencies", "{min: 0.2, max: 1.6, step: -0.1}", "~wave_frequencies.step: must be > 0"},
      {"wave_frequencies", "{min: 0.2, max: 1.6, stp: 0.1}", "~wave_frequencies.stp: unknown field"},
      {"wave_frequencies", "{min: 0.2, max: 0.1, step: 0.1}", "~wave_frequencies.max:"},
      {"wave_frequencies", "{min: 0.1, max: 2.0, step: 0.000001}", "~wave_frequencies: {min, max, step} gives"},
      {"wave_frequencies", "[0.5, 0.4]", "~wave_frequencies[1]: frequencies must increase"},
      {"wave_frequencies", "[0.5, -0.4]", "~wave_frequencies[1]: must be > 0"},
      {"wave_frequencies", "[]", "~wave_frequencies: must not be empty"},
      // below the core's lowest frequency: it used to be taken and fail every prediction
      {"wave_frequencies", "[1.0e-200, 0.5]", "~wave_frequencies[0] must be a finite number >= 0.01 rad/s"},
      {"wave_frequencies", "{min: 0.001, max: 1.6, step: 0.1}", "~wave_frequencies[0] must be a finite number >= 0.01"},
      {"wave_frequencies", "many", "~wave_frequencies: expected a list or {min, max, step}"},
      {"method", "asn", "~method: unknown method 'asn'"},
      {"speed", "-1", "~speed: must be >= 0"},
      {"speed", "fast", "~speed: expected a number"},
      {"initial_heading", "[1]", "~initial_heading: expected a number"},
      {"sea_state", "{significant_wave_height: 0}", "~sea_state.significant_wave_height: must be a finite number in (0, 30] m"},
      {"sea_state", "{peak_period: -2}", "~sea_state.peak_period: must be a finite number in [1, 40] s"},
      // the core's limits (request_limits.hpp): these used to be accepted and fail every prediction
      {"sea_state", "{significant_wave_height: 31.0}", "~sea_state.significant_wave_height: must be a finite number in (0, 30] m, got 31"},
      {"sea_state", "{peak_period: 50.0}", "~sea_state.peak_period: must be a finite number in [1, 40] s, got 50"},
      {"sea_state", "{spreading_exponent: 1.0e300}", "~sea_state.spreading_exponent: must be a finite number in [0, 1000]"},
      {"sea_state", "{mean_direction: 1.0e300}", "~sea_state.mean_direction: must be a finite angle of at most 10000 rad"},
      {"initial_heading", "1.0e17", "~initial_heading: must be a finite angle of at most 10000 rad in magnitude, got 1e+17"},
      {"sea_state", "{spectrum: bretschneider}", "~sea_state.spectrum: must be 'jonswap' or 'pierson_moskowitz'"},
      {"sea_state", "{jonswap_gamma: 9}", "~sea_state.jonswap_gamma: must be in [1, 7]"},
      {"sea_state", "{spreading_exponent: -1}", "~sea_state.spreading_exponent:"},
      {"sea_state", "{height: 3}", "~sea_state.height: unknown field"},
      {"sea_state", "3", "~sea_state: expected a map"},
      {"spectral_frequencies", "2.5", "~spectral_frequencies: expected an integer"},
      {"spectral_directions", "0", "~spectral_directions: must be in [1, 361]"},
      {"strip_count", "2", "~strip_count: must be in [4, 400]"},
      {"threads", "0", "~threads: must be in [1, 64]"},
      {"heading_source", "gps", "~heading_source: must be 'topic' or 'tf'"},
      {"world_frame", "/map", "~world_frame: must be a non-empty tf2 frame id"},
      {"base_frame", "''", "~base_frame: must be a non-empty tf2 frame id"},
      {"frame_id", "5", "~frame_id: expected a string"},
      {"tf_rate", "0", "~tf_rate: must be > 0"},
      {"drift_angle_threshold", "-0.1", "~drift_angle_threshold: must be >= 0"},
      {"heading_threshold", ".nan", "~heading_threshold:"},
      {"speed_threshold", "-1", "~speed_threshold: must be >= 0"},
      {"early_publication_time", "-1", "~early_publication_time: must be >= 0"},
      {"diagnostic_period", "0", "~diagnostic_period: must be > 0"},
      {"polar_period", "-1", "~polar_period: must be >= 0"},
      {"mass", "{lcg: 85.0, kg: 9.55}", "~mass.radii_of_gyration: missing"},
  };
  for (const BadParameter& c : cases) {
    const std::string message = errorWith(c.key, c.yaml_value);
    EXPECT_EQ(message.rfind(c.expected_prefix, 0), 0u)
        << c.key << " = " << c.yaml_value << "\n  got:      " << message << "\n  expected: " << c.expected_prefix;
  }
}

TEST(NodeOptions, HullErrorsKeepTheCorePathWithTilde) {
  ConfigNode params = launchParameters();
  ConfigNode hull = *params.find("hull");
  hull.set("draft", ConfigNode::number(-1.0));
  params.set("hull", hull);
  const std::string message = errorOf<ConfigError>([&] { parseNodeOptions(params); });
  EXPECT_EQ(message.rfind("~hull.draft:", 0), 0u) << message;
}

// The S-175 of the launch parameters with one mass field replaced.
ConfigNode withMass(const std::string& key, double value) {
  ConfigNode params = launchParameters();
  ConfigNode mass = *params.find("mass");
  mass.set(key, ConfigNode::number(value));
  params.set("mass", mass);
  return params;
}

TEST(NodeOptions, ImplausibleHullsAreRefusedUnlessAccepted) {
  const std::pair<ConfigNode, std::string> cases[] = {
      {withMass("displacement", 1.5 * 24609600.0), "~mass.displacement: "},  // 50 % above rho V
      {withMass("lcg", 60.0), "~mass.lcg: 60.0 m is "},                          // 25 m aft of the LCB
      {withMass("kg", 11.0), "~mass.kg: 11.0 m gives GM_T = -0.45"},            // capsizes
  };
  for (const auto& [params, prefix] : cases) {
    const std::string message = errorOf<ConfigError>([&] { parseNodeOptions(params); });
    EXPECT_EQ(message.rfind(prefix, 0), 0u) << message;
    EXPECT_NE(message.find("set ~accept_implausible_hull: true"), std::string::npos) << message;
    ConfigNode accepted = params;
    accepted.set("accept_implausible_hull", ConfigNode::boolean(true));
    const NodeOptions o = parseNodeOptions(accepted);
    EXPECT_TRUE(o.accept_implausible_hull);
    ASSERT_EQ(o.implausible_hull.size(), 1u) << prefix;
    EXPECT_EQ(o.implausible_hull.front().rfind(prefix.substr(1), 0), 0u) << o.implausible_hull.front();
    for (const std::string& w : o.warnings) EXPECT_EQ(w.find("unknown parameter"), std::string::npos) << w;
  }
  // the shipped hulls are plausible
  for (const char* file : {"s175.yaml", "box_barge.yaml", "wigley_i.yaml", "wigley_iii.yaml"}) {
    ConfigNode params = loadYamlFile(kConfigDir + "/node.yaml");
    const ConfigNode hull = loadYamlFile(kConfigDir + "/" + file);
    for (const std::string& key : hull.keys()) params.set(key, *hull.find(key));
    EXPECT_TRUE(parseNodeOptions(toConfigNode(toXmlRpc(params), "")).implausible_hull.empty()) << file;
  }
}

TEST(NodeOptions, MissingHullIsNamed) {
  EXPECT_EQ(errorOf<ConfigError>([] { parseNodeOptions(loadYamlFile(kConfigDir + "/node.yaml")); }), "~hull: missing");
}

TEST(NodeOptions, UnknownTopLevelParametersAreWarnings) {
  ConfigNode params = launchParameters();
  params.set("wave_frequncies", ConfigNode::number(1.0));
  params.set("diagnostic_period", ConfigNode::number(1.0));  // diagnostic_updater's own
  const NodeOptions o = parseNodeOptions(params);
  ASSERT_EQ(o.warnings.size(), 1u);
  EXPECT_EQ(o.warnings[0], "~wave_frequncies: unknown parameter, ignored");
}

TEST(FrequencyRange, IncludesTheEndWithinRoundOff) {
  const std::vector<double> w = frequencyRange(0.2, 1.6, 0.035, "f");
  ASSERT_EQ(w.size(), 41u);
  EXPECT_NEAR(w[40], 1.6, 1e-12);
  EXPECT_EQ(frequencyRange(0.5, 0.5, 0.1, "f"), std::vector<double>{0.5});
}

TEST(RuntimeSettings, NonFiniteAndOutOfRangeValuesAreRefusedNamingTheField) {
  // what dynamic_reconfigure and ~reload change, checked as at start-up
  const NodeOptions good = parseNodeOptions(launchParameters());
  EXPECT_NO_THROW(validateRuntimeSettings(good));
  const double nan = std::nan("");
  struct Case {
    std::function<void(NodeOptions&)> change;
    std::string expected_prefix;
  };
  const Case cases[] = {
      {[&](NodeOptions& o) { o.heading_threshold = nan; }, "heading_threshold: must be >= 0 rad, got nan"},
      {[&](NodeOptions& o) { o.drift_angle_threshold = nan; }, "drift_angle_threshold: must be >= 0"},
      {[&](NodeOptions& o) { o.speed_threshold = -1.0; }, "speed_threshold: must be >= 0"},
      {[&](NodeOptions& o) { o.early_publication_time = nan; }, "early_publication_time: must be >= 0"},
      {[&](NodeOptions& o) { o.max_prediction_age = nan; }, "max_prediction_age: must be > 0"},
      {[&](NodeOptions& o) { o.computation_budget = 0.0; }, "computation_budget: must be > 0"},
      {[&](NodeOptions& o) { o.max_request_frequencies = 0; }, "max_request_frequencies: must be in [1, 100000]"},
      {[&](NodeOptions& o) { o.sea_state.significant_wave_height = 31.0; }, "sea_state.significant_wave_height:"},
  };
  for (const Case& c : cases) {
    NodeOptions o = good;
    c.change(o);
    const std::string message = errorOf<ConfigError>([&] { validateRuntimeSettings(o); });
    EXPECT_EQ(message.rfind(c.expected_prefix, 0), 0u) << message << "\n  expected: " << c.expected_prefix;
  }
}

TEST(ValidateSeaState, PrefixesThePath) {
  ::drift_seakeeping::SeaState sea = defaultSeaState();
  sea.mean_direction = std::nan("");
  const std::string message = errorOf<ConfigError>([&] { validateSeaState(sea, "sea_state"); });
  EXPECT_EQ(message.rfind("sea_state.mean_direction: must be a finite angle", 0), 0u) << message;
}

TEST(Describe, ListsTheEffectiveValues) {
  const std::string text = describe(parseNodeOptions(launchParameters()));
  for (const char* expected : {"hull: S-175", "method: asm", "wave_frequencies: 41 from 0.2 to 1.6 rad/s",
                               "speed: 5 m/s", "sea_state: Hs 3 m, Tp 10 s", "heading_source: topic",
                               "drift_angle 0.00349066 rad"})
    EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
}

// ~hull/mesh: a hull given as a closed triangle mesh (absolute path) instead of offsets. The S-175
// written as STL from its offsets gives the same displaced volume (0.1 %, test_mesh_import).
TEST(NodeOptions, HullFromAMeshFile) {
  const HullDescription offsets = loadHullDescription(kConfigDir + "/s175.yaml");
  const std::string stl = testing::TempDir() + "/node_s175.stl";
  {
    std::ofstream out(stl, std::ios::binary);
    writeStlBinary(out, Hull(offsets.hull).mesh(), "S-175");
  }
  ConfigNode params = launchParameters();
  params.set("hull", yamlNode("{name: S-175 mesh, mesh: '" + stl + "', origin: [0, 0, 0], "
                              "length_between_perpendiculars: 175.0}"));
  const NodeOptions options = parseNodeOptions(params);
  ASSERT_TRUE(options.hull.hull.mesh);
  EXPECT_NEAR(options.hull.hull.mesh->volumeMoments().volume, Hull(offsets.hull).mesh().volumeMoments().volume,
              1e-3 * Hull(offsets.hull).mesh().volumeMoments().volume);
  EXPECT_NE(errorWith("hull", "{mesh: /no/such/file.stl, draft: 9.5}").find("hull.mesh: no such mesh file"),
            std::string::npos);
}

// ~navigation_input and its settings (docs/reference/ROS_INTERFACE.md, "Wiring into a navigation stack").
TEST(NavigationParameters, DefaultsAndValues) {
  const NodeOptions defaults = parseNodeOptions(hullOnly());
  EXPECT_EQ(defaults.navigation_input, NavigationInput::kTopics);
  EXPECT_FALSE(defaults.use_current);
  EXPECT_EQ(defaults.low_speed_guard, 0.5);
  EXPECT_EQ(defaults.velocity_time_constant, 0.0);
  EXPECT_EQ(defaults.max_input_age, 1.0);
  EXPECT_EQ(defaults.max_current_age, 60.0);
  ConfigNode params = launchParameters();
  params.set("navigation_input", yamlNode("twist"));
  params.set("heading_source", yamlNode("tf"));
  params.set("use_current", yamlNode("true"));
  params.set("low_speed_guard", yamlNode("0.8"));
  params.set("velocity_time_constant", yamlNode("2"));
  params.set("max_input_age", yamlNode("0.5"));
  params.set("max_current_age", yamlNode("300"));
  const NodeOptions o = parseNodeOptions(params);
  EXPECT_EQ(o.navigation_input, NavigationInput::kTwist);
  EXPECT_TRUE(o.use_current);
  EXPECT_EQ(o.low_speed_guard, 0.8);
  EXPECT_EQ(o.velocity_time_constant, 2.0);
  EXPECT_EQ(o.max_input_age, 0.5);
  EXPECT_EQ(o.max_current_age, 300.0);
  EXPECT_TRUE(o.warnings.empty());
  EXPECT_NE(describe(o).find("navigation_input: twist, use_current true"), std::string::npos) << describe(o);
}

TEST(NavigationParameters, ErrorsNameTheParameter) {
  const BadParameter cases[] = {
      {"navigation_input", "gps", "~navigation_input: must be 'none', 'odometry' or 'twist'"},
      {"navigation_input", "twist", "~navigation_input: 'twist' takes the heading from tf"},  // heading_source topic
      {"use_current", "true", "~use_current: needs ~navigation_input odometry or twist"},
      {"use_current", "3", "~use_current:"},
      {"low_speed_guard", "-0.1", "~low_speed_guard: must be >= 0"},
      {"velocity_time_constant", ".nan", "~velocity_time_constant:"},
      {"max_input_age", "0", "~max_input_age: must be > 0"},
      {"max_current_age", "-5", "~max_current_age: must be > 0"},
  };
  for (const BadParameter& c : cases) {
    ConfigNode params = launchParameters();
    const std::string key = c.key;
    if (key != "navigation_input" && key != "use_current") params.set("navigation_input", yamlNode("odometry"));
    params.set(c.key, yamlNode(c.yaml_value));
    const std::string message = errorOf<ConfigError>([&] { parseNodeOptions(params); });
    EXPECT_EQ(message.rfind(c.expected_prefix, 0), 0u)
        << c.key << " = " << c.yaml_value << "\n  got:      " << message << "\n  expected: " << c.expected_prefix;
  }
  ConfigNode odometry_with_tf = launchParameters();
  odometry_with_tf.set("navigation_input", yamlNode("odometry"));
  odometry_with_tf.set("heading_source", yamlNode("tf"));
  const NodeOptions o = parseNodeOptions(odometry_with_tf);
  ASSERT_EQ(o.warnings.size(), 1u);
  EXPECT_NE(o.warnings[0].find("~heading_source"), std::string::npos);
}

// ~points / ~criteria (operability, docs/reference/ROS_INTERFACE.md): the hull file's keys through the
// parameter server, errors naming the parameter, and no operability without them.
TEST(NodeOptions, OperabilityPointsAndCriteria) {
  const NodeOptions o = parseNodeOptions(launchParameters());
  ASSERT_TRUE(o.operability);
  EXPECT_EQ(o.operability->points.size(), 4u);
  EXPECT_EQ(o.operability->criteria.size(), 6u);
  EXPECT_EQ(errorWith("points", "[{name: bow, x: 175, y: 0}]").rfind("~points[0].z: missing", 0), 0u);
  EXPECT_EQ(errorWith("criteria", "[{quantity: rms_vertical_acceleration, point: mast, limit: 0.1}]")
                .rfind("~criteria[0].point: unknown point 'mast'", 0),
            0u);
  EXPECT_EQ(errorWith("criteria", "[{quantity: rms_roll, limit: -1}]").rfind("~criteria[0].limit: must be > 0", 0), 0u);
  ConfigNode params = launchParameters();
  ConfigNode without = ConfigNode::map();
  for (const std::string& key : params.keys())
    if (key != "points" && key != "criteria" && key != "operability") without.set(key, *params.find(key));
  EXPECT_FALSE(parseNodeOptions(without).operability);
}

// The topic model's drift lattice (docs/theory/DRIFT_METHODS.md, "The drift-angle lattice") is filled on
// SharedModel's own thread; replace() hands out the new model at once (its fill starts anew) while
// a holder of the old one keeps using it; the old fill is cancelled and joined with the old model.
TEST(SharedModel, DriftLatticeFillRunsBesideTheModelAndEndsWithIt) {
  NodeOptions o = parseNodeOptions(hullOnly());
  o.model.drift_lattice.enabled = true;
  o.model.drift_lattice.range = 3.0 * kPi / 180.0;  // 7 cut sets: a short fill
  SharedModel shared(o.hull, o.model);
  std::shared_ptr<SeakeepingModel> first = shared.get();
  ASSERT_NE(first->driftLattice(), nullptr);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (first->driftLattice()->builtNodes() < 7u && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(first->driftLattice()->builtNodes(), 7u);  // nobody asked: the background thread built them
  shared.replace(o.hull, o.model);
  std::shared_ptr<SeakeepingModel> second = shared.get();
  EXPECT_NE(second.get(), first.get());
  ShipCondition c;
  c.speed = 5.0;
  c.drift_angle = 1.5 * kPi / 180.0;
  c.wave_heading = 150.0 * kPi / 180.0;
  EXPECT_EQ(first->motions(StripMethod::kAlternativeStrip, c, {0.5}).frequencies.size(), 1u);  // still usable
  first.reset();  // the last holder: the old model and its (finished) fill thread end here
  shared.replace(o.hull, o.model);  // while the second model's fill may still run: cancelled
  const auto start = std::chrono::steady_clock::now();
  second.reset();  // joins the cancelled fill
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
  SharedModel services(o.hull, serviceModelOptions(o.model));  // as the node's services' model
  EXPECT_EQ(services.get()->driftLattice(), nullptr);
  // the services' options are the topic model's without the lattice (on by default for the topics)
  SeakeepingOptions exact_cuts = nodeModelOptions();
  EXPECT_TRUE(exact_cuts.drift_lattice.enabled);
  exact_cuts.drift_lattice.enabled = false;
  EXPECT_EQ(describeModelOptions(serviceModelOptions(nodeModelOptions())), describeModelOptions(exact_cuts));
}

}  // namespace
}  // namespace ros_interface
}  // namespace drift_seakeeping
