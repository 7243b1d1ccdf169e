// A ROS-free configuration tree (maps, lists, scalars). The hull description parser reads this
// tree; YAML files (src/yaml) and ROS parameters (XmlRpc, in the node) are converted into it, so
// both front ends share one validation with the same error messages.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace drift_seakeeping::core {

/// Invalid configuration; the message starts with the path of the offending field, e.g.
/// "hull.sections[3].z: values must not decrease (z[4] = 2.0 < z[3] = 3.0)".
class ConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class ConfigNode {
 public:
  enum class Type { kNull, kBool, kInteger, kDouble, kString, kList, kMap };

  ConfigNode() = default;  // null
  static ConfigNode boolean(bool value);
  static ConfigNode integer(long value);
  static ConfigNode number(double value);
  static ConfigNode string(std::string value);
  static ConfigNode list();
  static ConfigNode map();

  Type type() const { return type_; }
  bool isNull() const { return type_ == Type::kNull; }
  bool isList() const { return type_ == Type::kList; }
  bool isMap() const { return type_ == Type::kMap; }
  /// Human-readable type name for error messages ("a number", "a list", ...).
  std::string typeName() const;

  /// Scalar access; `path` names the field in the error (integers are accepted as numbers).
  double asNumber(const std::string& path) const;
  bool asBool(const std::string& path) const;
  std::string asString(const std::string& path) const;
  /// A list of numbers.
  std::vector<double> asNumberList(const std::string& path) const;

  // lists
  size_t size() const { return list_.size(); }
  const ConfigNode& operator[](size_t index) const { return list_.at(index); }
  void push_back(ConfigNode value);

  // maps (insertion order kept for messages)
  bool has(const std::string& key) const { return map_.count(key) > 0; }
  /// The child `key`, or nullptr.
  const ConfigNode* find(const std::string& key) const;
  /// The child `key`; throws ConfigError("<path>.<key>: missing") when absent.
  const ConfigNode& at(const std::string& key, const std::string& path) const;
  void set(const std::string& key, ConfigNode value);
  const std::vector<std::string>& keys() const { return keys_; }
  /// Throws ConfigError naming the first key of this map that is not in `allowed` (typos).
  void requireOnlyKeys(const std::vector<std::string>& allowed, const std::string& path) const;

 private:
  Type type_ = Type::kNull;
  bool bool_ = false;
  long integer_ = 0;
  double double_ = 0.0;
  std::string string_;
  std::vector<ConfigNode> list_;
  std::map<std::string, ConfigNode> map_;
  std::vector<std::string> keys_;
};

/// "parent.child" / "parent[3]" path helpers for error messages.
std::string childPath(const std::string& parent, const std::string& key);
std::string indexPath(const std::string& parent, size_t index);

// Field readers and checks shared by the hull description (hull_description.cpp) and the ROS
// parameters (ros/parameters.cpp), so both give the same messages. `path` is the path of the map
// (empty at the top level); errors name "<path>.<key>". Every number read or checked must be finite.

/// Short form of a number for messages; integral values keep a ".0" ("2.0", "26.25", "1e-05").
std::string numberText(double value);

/// Throws ConfigError "<path>: expected a map / a list, got ..." unless `node` is one.
void requireMap(const ConfigNode& node, const std::string& path);
void requireList(const ConfigNode& node, const std::string& path);

/// The number `map[key]`; ConfigError "<path>.<key>: missing" when absent.
double numberAt(const ConfigNode& map, const std::string& key, const std::string& path);
/// The number `map[key]`, or `fallback` when the key is absent or null.
double numberOr(const ConfigNode& map, const std::string& key, const std::string& path, double fallback);

/// Throws ConfigError "<path>: must be > 0<unit>, got <value>" unless value is finite and > 0.
void requirePositive(double value, const std::string& path, const std::string& unit);
/// Throws ConfigError "<path>: must be >= 0<unit>, got <value>" unless value is finite and >= 0.
void requireNonNegative(double value, const std::string& path, const std::string& unit);

}  // namespace drift_seakeeping::core
