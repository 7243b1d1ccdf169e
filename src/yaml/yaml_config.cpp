// YAML documents -> ConfigNode trees (see yaml_config.hpp).
#include "drift_seakeeping/yaml_config.hpp"

#include "drift_seakeeping/hull_checks.hpp"
#include "drift_seakeeping/model_options.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace drift_seakeeping::core {
namespace {

bool parseInteger(const std::string& text, long& value) {
  if (text.empty() || text.find_first_not_of("+-0123456789") != std::string::npos) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtol(text.c_str(), &end, 10);
  return errno == 0 && end == text.c_str() + text.size();
}

bool parseDecimal(const std::string& text, double& value) {
  // decimal notation only: strtod alone would also read "0x1p3", "inf" and "nan"
  if (text.empty() || text.find_first_not_of("+-.0123456789eE") != std::string::npos) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size();
}

ConfigNode scalarNode(const YAML::Node& node) {
  const std::string& text = node.Scalar();
  if (node.Tag() == "!") return ConfigNode::string(text);  // quoted: always a string
  long integer = 0;
  if (parseInteger(text, integer)) return ConfigNode::integer(integer);
  double number = 0.0;
  if (parseDecimal(text, number)) return ConfigNode::number(number);
  if (text == "true" || text == "True" || text == "TRUE") return ConfigNode::boolean(true);
  if (text == "false" || text == "False" || text == "FALSE") return ConfigNode::boolean(false);
  return ConfigNode::string(text);
}

ConfigNode convert(const YAML::Node& node, const std::string& path) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return ConfigNode();
    case YAML::NodeType::Scalar:
      return scalarNode(node);
    case YAML::NodeType::Sequence: {
      ConfigNode list = ConfigNode::list();
      size_t index = 0;
      for (const auto& item : node) list.push_back(convert(item, indexPath(path, index++)));
      return list;
    }
    case YAML::NodeType::Map: {
      ConfigNode map = ConfigNode::map();
      for (const auto& entry : node) {
        if (!entry.first.IsScalar())
          throw ConfigError((path.empty() ? std::string("document") : path) + ": map keys must be plain names (line " +
                            std::to_string(entry.first.Mark().line + 1) + ")");
        const std::string key = entry.first.Scalar();
        if (map.has(key))
          throw ConfigError(childPath(path, key) + ": given twice (line " +
                            std::to_string(entry.first.Mark().line + 1) + ")");
        map.set(key, convert(entry.second, childPath(path, key)));
      }
      return map;
    }
  }
  return ConfigNode();
}

ConfigNode parseDocument(const std::string& text, const std::string& source) {
  YAML::Node document;
  try {
    document = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  return convert(document, "");
}

}  // namespace

ConfigNode parseYamlString(const std::string& text) { return parseDocument(text, "YAML text"); }

ConfigNode loadYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  try {
    return parseDocument(buffer.str(), path);
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    if (message.rfind(path + ":", 0) == 0) throw;
    throw ConfigError(path + ": " + message);
  }
}

HullDescription loadHullDescription(const std::string& path) {
  const ConfigNode root = loadYamlFile(path);
  try {
    return parseHullDescription(root);
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": " + e.what());
  }
}

SeakeepingOptions loadModelOptions(const std::string& path, const SeakeepingOptions& defaults) {
  const ConfigNode root = loadYamlFile(path);
  try {
    return modelOptionsOfHullFile(root, defaults);
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": " + e.what());
  }
}

}  // namespace drift_seakeeping::core
