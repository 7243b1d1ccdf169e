// The model options of added methods (see method_options.hpp).
#include "drift_seakeeping/method_options.hpp"

#include <stdexcept>

namespace drift_seakeeping::core {
namespace {

std::map<std::string, std::vector<MethodOptionSpec>>& registry() {
  static std::map<std::string, std::vector<MethodOptionSpec>> options;
  return options;
}

const MethodOptionSpec* findOption(const std::string& method, const std::string& key) {
  const auto it = registry().find(method);
  if (it == registry().end()) return nullptr;
  for (const MethodOptionSpec& spec : it->second)
    if (spec.key == key) return &spec;
  return nullptr;
}

// "a, b or c" of the names of a list.
template <typename Names>
std::string listed(const Names& names) {
  std::string text;
  for (size_t i = 0; i < names.size(); ++i) text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return text.empty() ? "none" : text;
}

void parseOneMethod(const ConfigNode& node, const std::string& method, const std::string& path,
                    std::map<std::string, std::string>& values) {
  requireMap(node, path);
  const std::vector<MethodOptionSpec>& specs = registry().at(method);
  std::vector<std::string> keys;
  for (const MethodOptionSpec& spec : specs) keys.push_back(spec.key);
  node.requireOnlyKeys(keys, path);
  for (const MethodOptionSpec& spec : specs)
    if (const ConfigNode* value = node.find(spec.key)) values[spec.key] = spec.parse(*value, childPath(path, spec.key));
}

}  // namespace

MethodOptionSpec methodFlagOption(const std::string& key, bool default_value, const std::string& description) {
  return {key, default_value ? "true" : "false", description,
          [](const ConfigNode& value, const std::string& path) { return std::string(value.asBool(path) ? "true" : "false"); }};
}

void registerMethodOptions(const std::string& method, const std::vector<MethodOptionSpec>& options) {
  if (registry().count(method)) throw std::invalid_argument("method options: '" + method + "' registered twice");
  for (size_t i = 0; i < options.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (options[i].key == options[j].key)
        throw std::invalid_argument("method options: " + method + "." + options[i].key + " declared twice");
  if (!options.empty()) registry().emplace(method, options);
}

const std::map<std::string, std::vector<MethodOptionSpec>>& registeredMethodOptions() { return registry(); }

std::string methodOption(const MethodOptionValues& values, const std::string& method, const std::string& key) {
  const MethodOptionSpec* spec = findOption(method, key);
  if (!spec) throw std::invalid_argument("method options: " + method + " has no option " + key);
  const auto of_method = values.find(method);
  if (of_method == values.end()) return spec->default_value;
  const auto value = of_method->second.find(key);
  return value == of_method->second.end() ? spec->default_value : value->second;
}

void parseMethodOptions(const ConfigNode& node, const std::string& path, MethodOptionValues& values) {
  if (node.isNull()) return;
  requireMap(node, path);
  for (const std::string& method : node.keys()) {
    if (!registry().count(method)) {
      std::vector<std::string> known;
      for (const auto& entry : registry()) known.push_back(entry.first);
      throw ConfigError(childPath(path, method) + ": no method of that name has options (methods with options: " +
                        listed(known) + ")");
    }
    parseOneMethod(*node.find(method), method, childPath(path, method), values[method]);
  }
}

std::string describeMethodOptions(const MethodOptionValues& values) {
  std::string out;
  for (const auto& entry : registry())
    for (const MethodOptionSpec& spec : entry.second)
      out += (out.empty() ? "" : ", ") + std::string("formulation.methods.") + entry.first + "." + spec.key + "=" +
             methodOption(values, entry.first, spec.key);
  return out;
}

}  // namespace drift_seakeeping::core
