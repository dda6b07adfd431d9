#include "lesplan/environments/yaml_reader.h"

#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>

#include "lesplan/core/nearest_name.h"

namespace lesplan {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

/// `text` with bytes outside printable ASCII as '?', cut to YamlReader::kMaxEchoed characters.
std::string printable(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (out.size() == YamlReader::kMaxEchoed) return out + "...";
    out += c >= 0x20 && c < 0x7f ? c : '?';
  }
  return out;
}

}  // namespace

YAML::Node YamlReader::load(const std::string& text) const {
  try {
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    failAt(e.mark.is_null() ? 0 : e.mark.line + 1, "",
           "YAML nesting deeper than " + std::to_string(kMaxNesting) + " levels");
  } catch (const YAML::Exception& e) {
    failAt(e.mark.is_null() ? 0 : e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
}

std::string YamlReader::child(const std::string& parent, std::string_view name) {
  return parent.empty() ? std::string(name) : parent + "." + std::string(name);
}

std::string YamlReader::element(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

int YamlReader::line(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

void YamlReader::fail(const YAML::Node& at, const std::string& key,
                      const std::string& message) const {
  failAt(line(at), key, message);
}

std::string YamlReader::message(const YAML::Node& at, const std::string& key,
                                const std::string& message) const {
  return formatted(line(at), key, message);
}

std::string YamlReader::formatted(int line, const std::string& key,
                                  const std::string& message) const {
  std::string where = source_;
  if (!where.empty() && line > 0) where += ":" + std::to_string(line);
  if (!where.empty()) where += ": ";
  if (!key.empty()) where += style_ == KeyStyle::kQuoted ? "key '" + key + "': " : key + ": ";
  return where + message;
}

void YamlReader::failAt(int line, const std::string& key, const std::string& message) const {
  throw Error(formatted(line, key, message));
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
      return "'" + printable(node.Scalar()) + "'";
    default:
      return "an undefined value";
  }
}

std::string YamlReader::kindOf(const YAML::Node& node) {
  return node.IsScalar() ? "a scalar" : describe(node);
}

void YamlReader::requireDocumentMap(const YAML::Node& root, const std::string& what) const {
  if (!root.IsMap()) {
    failAt(0, "",
           "not a " + what + ": the file is not a YAML mapping (it holds " + kindOf(root) + ")");
  }
}

void YamlReader::checkKeys(const YAML::Node& node, const std::string& key,
                           const std::vector<std::string>& valid, const std::string& what) const {
  if (!node.IsMap()) fail(node, key, "expected a map, got " + describe(node));
  const std::string validList = joined(valid);
  std::map<std::string, int> seen;  // name -> line of its first occurrence
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node k = it->first;  // a copy: operator-> returns a temporary proxy
    if (!k.IsScalar()) fail(k, key, "map keys must be plain names (valid: " + validList + ")");
    const std::string& name = k.Scalar();
    if (std::find(valid.begin(), valid.end(), name) == valid.end()) {
      const std::optional<std::string> near = nearestName(name, valid, typoDistance(name));
      const std::string hint = near ? "; did you mean '" + *near + "'?" : "";
      if (what.empty())
        fail(k, child(key, name), "unknown key (valid keys: " + validList + ")" + hint);
      fail(k, key, "unknown key '" + name + "' in " + what + hint + " (known: " + validList + ")");
    }
    const auto [first, inserted] = seen.emplace(name, line(k));
    if (!inserted) {
      const std::string firstLine = " (first on line " + std::to_string(first->second) + ")";
      if (what.empty()) fail(k, child(key, name), "duplicate key" + firstLine);
      fail(k, key, "duplicate key '" + name + "'" + firstLine);
    }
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

void YamlReader::requireDefined(const YAML::Node& node, const std::string& key) const {
  if (!node.IsDefined()) fail(node, key, "missing key");
}

std::optional<double> YamlReader::toNumber(const YAML::Node& node) {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

namespace {

/// The whole of the scalar `node` as a decimal integer of type T (optional leading '+'), or
/// nullopt.
template <class T>
std::optional<T> parseInteger(const YAML::Node& node) {
  if (!node.IsScalar()) return std::nullopt;
  const std::string& s = node.Scalar();
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;
  T value = 0;
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || end != last || first == last) return std::nullopt;
  return value;
}

}  // namespace

std::optional<std::int64_t> YamlReader::toInteger(const YAML::Node& node) {
  return parseInteger<std::int64_t>(node);
}

std::optional<std::uint64_t> YamlReader::toUnsigned(const YAML::Node& node) {
  return parseInteger<std::uint64_t>(node);
}

double YamlReader::readDouble(const YAML::Node& node, const std::string& key) const {
  requireDefined(node, key);
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
    fail(node, key, "expected a number, got " + describe(node));
  }
  if (!std::isfinite(value)) fail(node, key, "expected a finite number, got " + describe(node));
  return value;
}

std::int64_t YamlReader::readInt(const YAML::Node& node, const std::string& key) const {
  requireDefined(node, key);
  const std::optional<std::int64_t> value = toInteger(node);
  if (!value) fail(node, key, "expected an integer, got " + describe(node));
  return *value;
}

std::uint64_t YamlReader::readUnsigned(const YAML::Node& node, const std::string& key) const {
  requireDefined(node, key);
  const std::optional<std::uint64_t> value = toUnsigned(node);
  if (!value) {
    fail(node, key,
         "expected an integer in [0, " + std::to_string(std::numeric_limits<std::uint64_t>::max()) +
             "], got " + describe(node));
  }
  return *value;
}

bool YamlReader::readBool(const YAML::Node& node, const std::string& key) const {
  requireDefined(node, key);
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    fail(node, key, "expected true or false, got " + describe(node));
  }
  return value;
}

std::string YamlReader::readScalar(const YAML::Node& node, const std::string& key) const {
  requireDefined(node, key);
  if (!node.IsScalar()) fail(node, key, "expected a scalar value, got " + describe(node));
  return node.Scalar();
}

std::string YamlReader::readString(const YAML::Node& node, const std::string& key) const {
  requireDefined(node, key);
  if (!node.IsScalar() || node.Scalar().empty()) {
    fail(node, key, "expected a non-empty string, got " + describe(node));
  }
  return node.Scalar();
}

State YamlReader::readVector(const YAML::Node& node, const std::string& key) const {
  requireDefined(node, key);
  if (!node.IsSequence()) fail(node, key, "expected a list of numbers, got " + describe(node));
  State out(static_cast<Eigen::Index>(node.size()));
  for (std::size_t i = 0; i < node.size(); ++i) {
    out[static_cast<Eigen::Index>(i)] = readDouble(node[i], element(key, i));
  }
  return out;
}

State YamlReader::readVector(const YAML::Node& node, const std::string& key,
                             Eigen::Index size) const {
  requireDefined(node, key);
  if (!node.IsSequence()) {
    fail(node, key,
         "expected a list of " + std::to_string(size) + " numbers, got " + describe(node));
  }
  if (static_cast<Eigen::Index>(node.size()) != size) {
    fail(node, key,
         "expected " + std::to_string(size) + " numbers (the dimension), got " +
             std::to_string(node.size()));
  }
  return readVector(node, key);
}

}  // namespace lesplan
