// libFuzzer target: the hull file parser (YAML text -> ConfigNode -> parseHullDescription, which
// validates the geometry, the mass properties and the hydrostatics), and the model options of the
// same tree (modelOptionsOfHullFile: the model block and a deprecated mass.roll_damping). Any input may be refused
// with ConfigError / std::invalid_argument; nothing may crash, leak, hang or invoke UB.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "drift_seakeeping/hull_checks.hpp"
#include "drift_seakeeping/hull_description.hpp"
#include "drift_seakeeping/model_options.hpp"
#include "drift_seakeeping/yaml_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return 0;  // hull files are a few kB; larger inputs only slow the search
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const drift_seakeeping::core::ConfigNode root = drift_seakeeping::core::parseYamlString(text);
    const drift_seakeeping::core::HullDescription hull = drift_seakeeping::core::parseHullDescription(root);
    (void)hull;
    const drift_seakeeping::core::SeakeepingOptions options = drift_seakeeping::core::modelOptionsOfHullFile(root);
    (void)options;
    (void)drift_seakeeping::core::deprecatedHullFileKeys(root);
  } catch (const std::invalid_argument&) {  // ConfigError: a refused input
  }
  return 0;
}
