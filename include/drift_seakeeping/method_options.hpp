// The model options of a method that brings them in its own folder (a method added to the
// registry, drift_method.hpp): formulation.methods.<method>.<key> in the options schema
// (model_options.hpp; hull files' model block, the node's ~model, docs/reference/MODEL_OPTIONS.md).
// The method declares each option with its default and its parser (DriftMethod::modelOptions);
// the registry records them here when it registers the method, and the schema then parses,
// describes and hashes them like its own. The built-in methods' switches are typed fields of
// SeakeepingOptions instead (formulation.asm_*, drift_correction_solution, drift_terms).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "drift_seakeeping/config_node.hpp"

namespace drift_seakeeping::core {

/// One option of a method: its key below formulation.methods.<method>, its default in canonical
/// text, what it does, and its parser: the canonical text of a given value, or a ConfigError
/// naming `path`.
struct MethodOptionSpec {
  std::string key;
  std::string default_value;
  std::string description;
  std::function<std::string(const ConfigNode& value, const std::string& path)> parse;
};

/// A true/false option ("true" / "false").
MethodOptionSpec methodFlagOption(const std::string& key, bool default_value, const std::string& description);

/// The values of the methods' own options in a SeakeepingOptions: method -> key -> canonical
/// text. Only the values given differ from the defaults; methodOption() reads either.
using MethodOptionValues = std::map<std::string, std::map<std::string, std::string>>;

/// Records the options of `method` (the registry calls it for every added method). Throws
/// std::invalid_argument for a method registered twice or a key given twice.
void registerMethodOptions(const std::string& method, const std::vector<MethodOptionSpec>& options);
/// Every registered method's options, by method name.
const std::map<std::string, std::vector<MethodOptionSpec>>& registeredMethodOptions();

/// The value of `method`'s option `key` in `values`, else its default. Throws
/// std::invalid_argument when no such option is registered.
std::string methodOption(const MethodOptionValues& values, const std::string& method, const std::string& key);

/// Parses formulation.methods (`node`, at `path`) into `values`: a map of registered methods,
/// each a map of its options. Throws ConfigError naming the first unknown method, key or bad value.
void parseMethodOptions(const ConfigNode& node, const std::string& path, MethodOptionValues& values);
/// "formulation.methods.<method>.<key>=<value>, ..." for every registered option (its value in
/// `values` or its default), in the order of the methods' names and their declarations; empty
/// when no method has options.
std::string describeMethodOptions(const MethodOptionValues& values);

}  // namespace drift_seakeeping::core
