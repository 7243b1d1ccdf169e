// YAML front end (library drift_seakeeping_yaml; the core does not depend on yaml-cpp): converts
// YAML documents into the ROS-free ConfigNode tree that parseHullDescription reads.
//
// Scalars: a plain scalar becomes an integer if it parses completely as a decimal long, else a
// number if it parses completely as a decimal floating-point number, else a boolean for
// true/false (also True, TRUE, False, FALSE), else a string. Quoted scalars stay strings. `~`,
// `null` and empty values become null.
#pragma once

#include <string>

#include "drift_seakeeping/config_node.hpp"
#include "drift_seakeeping/hull_description.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"

namespace drift_seakeeping::core {

/// Reads a YAML file; throws ConfigError naming the file (and line for syntax errors).
ConfigNode loadYamlFile(const std::string& path);

/// Parses a YAML document held in a string; throws ConfigError (with the line for syntax errors).
ConfigNode parseYamlString(const std::string& text);

/// loadYamlFile + parseHullDescription; errors are prefixed with the file name.
HullDescription loadHullDescription(const std::string& path);

/// loadYamlFile + modelOptionsOfHullFile (model_options.hpp): the file's `model:` block (and a
/// deprecated mass.roll_damping) on top of `defaults`; errors are prefixed with the file name.
SeakeepingOptions loadModelOptions(const std::string& path, const SeakeepingOptions& defaults = SeakeepingOptions());

}  // namespace drift_seakeeping::core
