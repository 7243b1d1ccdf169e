// libFuzzer target: the validation of requests and node parameters, which needs no ROS master.
// Inputs starting with 'R' are binary requests (method, speed, drift angle, heading, frequencies,
// sea state as little-endian doubles) checked by SeakeepingModel::checkRequest (the check of
// the CLI, the services and the topic predictions) and checkSeaState; any other input is YAML
// text of the node's private parameters, converted by parseNodeOptions (src/ros/parameters.cpp,
// the ConfigNode part of loadNodeOptions, including the hull, frequencies and sea state).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "drift_seakeeping/request_limits.hpp"
#include "drift_seakeeping/ros/parameters.hpp"
#include "drift_seakeeping/drift_method.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace ds = drift_seakeeping::core;

namespace {

ds::SeakeepingModel& model() {
  static ds::SeakeepingModel instance(ds::loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml"),
                                      ds::loadModelOptions(std::string(DS_CONFIG_DIR) + "/s175.yaml"));
  return instance;
}

double numberAt(const uint8_t* data, size_t size, size_t& pos) {
  double value = 0.0;
  if (pos + sizeof(double) <= size) std::memcpy(&value, data + pos, sizeof(double));
  pos += sizeof(double);
  return value;
}

void binaryRequest(const uint8_t* data, size_t size) {
  if (size < 3) return;
  const std::vector<const ds::DriftMethod*>& methods = ds::driftMethods();  // every registered method
  const ds::StripMethod method = methods[data[1] % methods.size()]->id();
  const size_t count = data[2] % 64;
  size_t pos = 3;
  ds::ShipCondition condition;
  condition.speed = numberAt(data, size, pos);
  condition.drift_angle = numberAt(data, size, pos);
  condition.wave_heading = numberAt(data, size, pos);
  std::vector<double> omegas;
  for (size_t i = 0; i < count && pos + sizeof(double) <= size; ++i) omegas.push_back(numberAt(data, size, pos));
  try {
    model().checkRequest(method, condition, omegas);
    // accepted: the encounter frequencies the computation would use are finite and resolved
    for (double omega : omegas)
      if (!(std::abs(model().encounterFrequency(method, condition, omega)) <= model().maxEncounterFrequency()))
        __builtin_trap();
  } catch (const std::invalid_argument&) {
  }
  const double hs = numberAt(data, size, pos), tp = numberAt(data, size, pos), s = numberAt(data, size, pos);
  try {
    ds::checkSeaState(hs, tp, s, "sea_state");
  } catch (const std::invalid_argument&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return 0;
  if (size > 0 && data[0] == 'R') {
    binaryRequest(data, size);
    return 0;
  }
  try {
    const ds::ConfigNode parameters = ds::parseYamlString(std::string(reinterpret_cast<const char*>(data), size));
    const drift_seakeeping::ros_interface::NodeOptions options =
        drift_seakeeping::ros_interface::parseNodeOptions(parameters);
    (void)options;
  } catch (const std::invalid_argument&) {  // ConfigError
  }
  return 0;
}
