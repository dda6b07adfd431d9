#include "yaml_reader.h"

#include <cmath>
#include <set>

namespace lesplan {

std::string YamlReader::child(const std::string& parent, std::string_view name) {
  return parent.empty() ? std::string(name) : parent + "." + std::string(name);
}

std::string YamlReader::element(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

void YamlReader::fail(const YAML::Node& at, const std::string& key,
                      const std::string& message) const {
  std::string where = source_;
  if (at.IsDefined()) {
    const YAML::Mark mark = at.Mark();
    if (!mark.is_null()) where += ":" + std::to_string(mark.line + 1);
  }
  throw Error(where + ": " + (key.empty() ? "" : key + ": ") + message);
}

std::string YamlReader::describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    default:
      return "an undefined value";
  }
}

void YamlReader::checkMap(const YAML::Node& node, const std::string& key,
                          const std::vector<std::string>& valid) const {
  if (!node.IsMap()) fail(node, key, "expected a map, got " + describe(node));
  std::string validList;
  for (const std::string& v : valid) validList += (validList.empty() ? "" : ", ") + v;
  std::set<std::string> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node k = it->first;  // a copy: operator-> returns a temporary proxy
    if (!k.IsScalar()) fail(k, key, "map keys must be plain names (valid: " + validList + ")");
    const std::string& name = k.Scalar();
    bool known = false;
    for (const std::string& v : valid) known = known || v == name;
    if (!known) {
      fail(k, child(key, name),
           "unknown key (valid keys" + (key.empty() ? "" : " of " + key) + ": " + validList + ")");
    }
    if (!seen.insert(name).second) fail(k, child(key, name), "duplicate key");
  }
}

bool YamlReader::has(const YAML::Node& node, const std::string& name) {
  return node.IsMap() && node[name].IsDefined();
}

YAML::Node YamlReader::require(const YAML::Node& node, const std::string& key,
                               const std::string& name) const {
  if (!has(node, name)) {
    fail(node, child(key, name), "missing key" + (key.empty() ? "" : " in " + key));
  }
  return node[name];
}

double YamlReader::readDouble(const YAML::Node& node, const std::string& key) const {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
    fail(node, key, "expected a number, got " + describe(node));
  }
  if (!std::isfinite(value)) fail(node, key, "expected a finite number, got " + describe(node));
  return value;
}

std::int64_t YamlReader::readInt(const YAML::Node& node, const std::string& key) const {
  long long value = 0;
  if (!node.IsScalar() || !YAML::convert<long long>::decode(node, value)) {
    fail(node, key, "expected an integer, got " + describe(node));
  }
  return static_cast<std::int64_t>(value);
}

bool YamlReader::readBool(const YAML::Node& node, const std::string& key) const {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    fail(node, key, "expected true or false, got " + describe(node));
  }
  return value;
}

std::string YamlReader::readString(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar() || node.Scalar().empty()) {
    fail(node, key, "expected a non-empty string, got " + describe(node));
  }
  return node.Scalar();
}

State YamlReader::readVector(const YAML::Node& node, const std::string& key,
                             Eigen::Index size) const {
  if (!node.IsSequence()) {
    fail(node, key,
         "expected a list of " + std::to_string(size) + " numbers, got " + describe(node));
  }
  if (static_cast<Eigen::Index>(node.size()) != size) {
    fail(node, key,
         "expected " + std::to_string(size) + " numbers (the dimension), got " +
             std::to_string(node.size()));
  }
  State out(size);
  for (std::size_t i = 0; i < node.size(); ++i) {
    out[static_cast<Eigen::Index>(i)] = readDouble(node[i], element(key, i));
  }
  return out;
}

}  // namespace lesplan
