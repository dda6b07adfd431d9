#pragma once
/// @file yaml_reader.h
/// Private to lesplan_environments: checked reading of YAML nodes with one-line errors
/// "<source>:<line>: <key>: <message>" (yaml-cpp stays a private dependency).

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "lesplan/core/types.h"

namespace lesplan {

/// Reads values out of a parsed YAML document, throwing lesplan::Error on any mismatch. Every
/// message names the source (file), the line (1-based) and the key path ("cost.centres[2]").
class YamlReader final {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  [[nodiscard]] const std::string& source() const { return source_; }

  /// "<parent>.<name>" (or "<name>" at top level).
  [[nodiscard]] static std::string child(const std::string& parent, std::string_view name);
  /// "<parent>[<index>]".
  [[nodiscard]] static std::string element(const std::string& parent, std::size_t index);

  /// Throws "<source>:<line of at>: <key>: <message>" (key omitted when empty).
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& message) const;

  /// Requires `node` to be a map whose keys are unique scalars among `valid`; an unknown key is
  /// reported at its own line with the list of valid keys.
  void checkMap(const YAML::Node& node, const std::string& key,
                const std::vector<std::string>& valid) const;
  /// The value of `name` in the map `node`; throws "missing key" at the map's line otherwise.
  [[nodiscard]] YAML::Node require(const YAML::Node& node, const std::string& key,
                                   const std::string& name) const;
  [[nodiscard]] static bool has(const YAML::Node& node, const std::string& name);

  /// A finite number.
  [[nodiscard]] double readDouble(const YAML::Node& node, const std::string& key) const;
  [[nodiscard]] std::int64_t readInt(const YAML::Node& node, const std::string& key) const;
  [[nodiscard]] bool readBool(const YAML::Node& node, const std::string& key) const;
  /// A non-empty scalar string.
  [[nodiscard]] std::string readString(const YAML::Node& node, const std::string& key) const;
  /// A list of exactly `size` finite numbers.
  [[nodiscard]] State readVector(const YAML::Node& node, const std::string& key,
                                 Eigen::Index size) const;

 private:
  [[nodiscard]] static std::string describe(const YAML::Node& node);
  std::string source_;
};

}  // namespace lesplan
