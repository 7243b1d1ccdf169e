// ROS-free configuration tree (see config_node.hpp).
#include "drift_seakeeping/config_node.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace drift_seakeeping::core {

ConfigNode ConfigNode::boolean(bool value) {
  ConfigNode n;
  n.type_ = Type::kBool;
  n.bool_ = value;
  return n;
}
ConfigNode ConfigNode::integer(long value) {
  ConfigNode n;
  n.type_ = Type::kInteger;
  n.integer_ = value;
  return n;
}
ConfigNode ConfigNode::number(double value) {
  ConfigNode n;
  n.type_ = Type::kDouble;
  n.double_ = value;
  return n;
}
ConfigNode ConfigNode::string(std::string value) {
  ConfigNode n;
  n.type_ = Type::kString;
  n.string_ = std::move(value);
  return n;
}
ConfigNode ConfigNode::list() {
  ConfigNode n;
  n.type_ = Type::kList;
  return n;
}
ConfigNode ConfigNode::map() {
  ConfigNode n;
  n.type_ = Type::kMap;
  return n;
}

std::string ConfigNode::typeName() const {
  switch (type_) {
    case Type::kNull: return "empty (null)";
    case Type::kBool: return "a boolean";
    case Type::kInteger: return "an integer";
    case Type::kDouble: return "a number";
    case Type::kString: return "a string '" + string_ + "'";
    case Type::kList: return "a list";
    case Type::kMap: return "a map";
  }
  return "unknown";
}

double ConfigNode::asNumber(const std::string& path) const {
  double value = 0.0;
  if (type_ == Type::kInteger) {
    value = static_cast<double>(integer_);
  } else if (type_ == Type::kDouble) {
    value = double_;
  } else {
    throw ConfigError(path + ": expected a number, got " + typeName());
  }
  if (!std::isfinite(value)) throw ConfigError(path + ": must be a finite number");
  return value;
}

bool ConfigNode::asBool(const std::string& path) const {
  if (type_ != Type::kBool) throw ConfigError(path + ": expected true or false, got " + typeName());
  return bool_;
}

std::string ConfigNode::asString(const std::string& path) const {
  if (type_ != Type::kString) throw ConfigError(path + ": expected a string, got " + typeName());
  return string_;
}

std::vector<double> ConfigNode::asNumberList(const std::string& path) const {
  if (type_ != Type::kList) throw ConfigError(path + ": expected a list of numbers, got " + typeName());
  std::vector<double> out;
  out.reserve(list_.size());
  for (size_t i = 0; i < list_.size(); ++i) out.push_back(list_[i].asNumber(indexPath(path, i)));
  return out;
}

void ConfigNode::push_back(ConfigNode value) {
  if (type_ == Type::kNull) type_ = Type::kList;
  list_.push_back(std::move(value));
}

const ConfigNode* ConfigNode::find(const std::string& key) const {
  const auto it = map_.find(key);
  return it == map_.end() ? nullptr : &it->second;
}

const ConfigNode& ConfigNode::at(const std::string& key, const std::string& path) const {
  if (type_ != Type::kMap) throw ConfigError((path.empty() ? std::string("configuration") : path) +
                                             ": expected a map with '" + key + "', got " + typeName());
  const ConfigNode* child = find(key);
  if (!child) throw ConfigError(childPath(path, key) + ": missing");
  return *child;
}

void ConfigNode::set(const std::string& key, ConfigNode value) {
  if (type_ == Type::kNull) type_ = Type::kMap;
  if (!map_.count(key)) keys_.push_back(key);
  map_[key] = std::move(value);
}

void ConfigNode::requireOnlyKeys(const std::vector<std::string>& allowed, const std::string& path) const {
  for (const std::string& key : keys_)
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw ConfigError(childPath(path, key) + ": unknown field (allowed: " + list + ")");
    }
}

std::string childPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string indexPath(const std::string& parent, size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

std::string numberText(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  std::string text = buffer;
  if (text.find_first_of(".eni") == std::string::npos) text += ".0";
  return text;
}

void requireMap(const ConfigNode& node, const std::string& path) {
  if (!node.isMap()) throw ConfigError(path + ": expected a map, got " + node.typeName());
}

void requireList(const ConfigNode& node, const std::string& path) {
  if (!node.isList()) throw ConfigError(path + ": expected a list, got " + node.typeName());
}

double numberAt(const ConfigNode& map, const std::string& key, const std::string& path) {
  return map.at(key, path).asNumber(childPath(path, key));
}

double numberOr(const ConfigNode& map, const std::string& key, const std::string& path, double fallback) {
  const ConfigNode* child = map.find(key);
  return child && !child->isNull() ? child->asNumber(childPath(path, key)) : fallback;
}

void requirePositive(double value, const std::string& path, const std::string& unit) {
  if (!std::isfinite(value) || value <= 0.0)
    throw ConfigError(path + ": must be > 0" + unit + ", got " + numberText(value));
}

void requireNonNegative(double value, const std::string& path, const std::string& unit) {
  if (!std::isfinite(value) || value < 0.0)
    throw ConfigError(path + ": must be >= 0" + unit + ", got " + numberText(value));
}

}  // namespace drift_seakeeping::core
