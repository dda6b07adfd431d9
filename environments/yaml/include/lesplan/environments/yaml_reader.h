#pragma once
/// @file yaml_reader.h
/// Checked reading of parsed YAML documents (environment, robot, scene, allowed-collision and
/// experiment files) with one-line errors that name the key and, where known, file and line.
/// Part of lesplan::yaml, which the readers link privately: yaml-cpp stays out of the public
/// interfaces of lesplan::robot and lesplan::environments.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lesplan/core/types.h"

namespace lesplan {

/// Reads values out of a parsed YAML document, throwing lesplan::Error on any mismatch. Keys are
/// paths ("cost.centres[2]": see child() and element()). Every message is one line:
/// - KeyStyle::kPlain:  "<source>:<line>: <key>: <message>"
/// - KeyStyle::kQuoted: "<source>:<line>: key '<key>': <message>"
/// where ":<line>" (1-based) is left out when the node has no position (a missing node),
/// "<source>:" when the source is empty (the caller then prefixes the file) and the key part when
/// the key is empty.
class YamlReader final {
 public:
  enum class KeyStyle { kPlain, kQuoted };

  explicit YamlReader(std::string source = "", KeyStyle style = KeyStyle::kPlain)
      : source_(std::move(source)), style_(style) {}

  [[nodiscard]] const std::string& source() const { return source_; }

  /// yaml-cpp's limit on the nesting of lists and maps (its DepthGuard); deeper documents are an
  /// error.
  static constexpr int kMaxNesting = 2000;

  /// Parses YAML text. Throws "<source>:<line>: YAML syntax error: ..." for malformed text and
  /// "<source>:<line>: YAML nesting deeper than 2000 levels" (kMaxNesting) for a document nested
  /// deeper than yaml-cpp parses.
  [[nodiscard]] YAML::Node load(const std::string& text) const;

  /// "<parent>.<name>" (or "<name>" at top level).
  [[nodiscard]] static std::string child(const std::string& parent, std::string_view name);
  /// "<parent>[<index>]".
  [[nodiscard]] static std::string element(const std::string& parent, std::size_t index);
  /// The 1-based line of `node`, or 0 when it has none (undefined node).
  [[nodiscard]] static int line(const YAML::Node& node);

  /// The one-line message `message` about `key` at the line of `at`, formatted as the errors are
  /// (for warnings).
  [[nodiscard]] std::string message(const YAML::Node& at, const std::string& key,
                                    const std::string& message) const;
  /// Throws the message `message` about `key` at the line of `at`.
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& message) const;
  /// Throws the message `message` about `key` at `line` (1-based; 0: no line).
  [[noreturn]] void failAt(int line, const std::string& key, const std::string& message) const;

  /// The unknown-key check: requires `node` (at key path `key`, "" for the top level) to be a map
  /// whose keys are unique plain names among `valid`. An unknown key is reported at its own line
  /// as "<key>.<name>: unknown key (valid keys: a, b, c); did you mean 'b'?" (the suggestion
  /// when a valid key is within typoDistance() edits); a repeated one as "<key>.<name>:
  /// duplicate key (first on line N)". With `what` (a message type such as "planning scene") the
  /// unknown key is "<key>: unknown key '<name>' in <what>; did you mean 'b'? (known: a, b, c)"
  /// and the repeated one "<key>: duplicate key '<name>' (first on line N)".
  void checkKeys(const YAML::Node& node, const std::string& key,
                 const std::vector<std::string>& valid, const std::string& what = "") const;
  /// The value of the required key `name` of the map `node` (at key path `key`); otherwise throws
  /// "<key>.<name>: missing key[ in <key>]" at the map's line.
  [[nodiscard]] YAML::Node require(const YAML::Node& node, const std::string& key,
                                   const std::string& name) const;
  /// Whether the optional key `name` is present in the map `node`.
  [[nodiscard]] static bool has(const YAML::Node& node, const std::string& name);

  /// The typed getters: `node` is the value at key path `key`; a missing (undefined) node throws
  /// "missing key", a value of the wrong type "expected <type>, got <the value>".
  /// A finite number.
  [[nodiscard]] double readDouble(const YAML::Node& node, const std::string& key) const;
  /// A decimal integer.
  [[nodiscard]] std::int64_t readInt(const YAML::Node& node, const std::string& key) const;
  /// A decimal integer in [0, 2^64 - 1] (optional leading '+'); otherwise "expected an integer
  /// in [0, 18446744073709551615], got <the value>".
  [[nodiscard]] std::uint64_t readUnsigned(const YAML::Node& node, const std::string& key) const;
  [[nodiscard]] bool readBool(const YAML::Node& node, const std::string& key) const;
  /// Any scalar, as written (possibly empty).
  [[nodiscard]] std::string readScalar(const YAML::Node& node, const std::string& key) const;
  /// A non-empty scalar string.
  [[nodiscard]] std::string readString(const YAML::Node& node, const std::string& key) const;
  /// A list of finite numbers (elements named "<key>[i]").
  [[nodiscard]] State readVector(const YAML::Node& node, const std::string& key) const;
  /// A list of exactly `size` finite numbers (a state of that dimension).
  [[nodiscard]] State readVector(const YAML::Node& node, const std::string& key,
                                 Eigen::Index size) const;

  /// The finite number a scalar node holds, or nullopt (for range checks with own messages).
  [[nodiscard]] static std::optional<double> toNumber(const YAML::Node& node);
  /// The decimal integer (optional leading sign) a scalar node holds, or nullopt.
  [[nodiscard]] static std::optional<std::int64_t> toInteger(const YAML::Node& node);
  /// The decimal integer in [0, 2^64 - 1] (optional leading '+') a scalar node holds, or nullopt.
  [[nodiscard]] static std::optional<std::uint64_t> toUnsigned(const YAML::Node& node);
  /// The value for messages: "'text'" for a scalar, "a list", "a map", "nothing (null)". The text
  /// is made safe for a terminal: bytes outside printable ASCII become '?', and text longer than
  /// kMaxEchoed characters is cut ("...").
  [[nodiscard]] static std::string describe(const YAML::Node& node);
  static constexpr std::size_t kMaxEchoed = 60;
  /// What `node` holds, without its text: "a scalar", "a list", "a map", "nothing (null)".
  [[nodiscard]] static std::string kindOf(const YAML::Node& node);
  /// Throws "<source>: not a <what>: the file is not a YAML mapping (it holds <kindOf(root)>)"
  /// unless the document `root` is a map. The document's text is not echoed: it may be any
  /// file's (binary content would garble the terminal).
  void requireDocumentMap(const YAML::Node& root, const std::string& what) const;

 private:
  [[nodiscard]] std::string formatted(int line, const std::string& key,
                                      const std::string& message) const;
  void requireDefined(const YAML::Node& node, const std::string& key) const;

  std::string source_;
  KeyStyle style_;
};

}  // namespace lesplan
