#pragma once
/// @file params.h
/// Typed, named module parameters with declared specs and defaults.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace lesplan {

enum class ParamType { kBool, kInt, kDouble, kString };
using ParamValue = std::variant<bool, std::int64_t, double, std::string>;

[[nodiscard]] std::string_view toString(ParamType type);
[[nodiscard]] std::string formatParamValue(const ParamValue& value);

/// The declaration of one parameter of a module.
struct ParamSpec {
  std::string name;
  ParamType type;
  ParamValue defaultValue;
  std::string description;
};

/// A set of named parameter values. Values given by the user are checked against a module's specs
/// by resolveParams(); modules then read them with the typed getters.
class Params {
 public:
  Params() = default;
  Params(std::initializer_list<std::pair<const std::string, ParamValue>> values)
      : values_(values) {}

  Params& set(const std::string& key, ParamValue value) {
    values_[key] = std::move(value);
    return *this;
  }
  [[nodiscard]] bool has(const std::string& key) const { return values_.count(key) != 0; }
  [[nodiscard]] bool empty() const { return values_.empty(); }
  [[nodiscard]] const std::map<std::string, ParamValue>& values() const { return values_; }

  /// Typed getters; throw Error when the key is missing or has another type (an int is accepted
  /// where a double is asked for).
  [[nodiscard]] bool getBool(const std::string& key) const;
  [[nodiscard]] std::int64_t getInt(const std::string& key) const;
  [[nodiscard]] double getDouble(const std::string& key) const;
  [[nodiscard]] const std::string& getString(const std::string& key) const;

  /// Parses "key=value" (the command line's form); the value is typed by the spec of that key,
  /// or guessed (bool, int, double, string) when specs is empty.
  static void parseAssignment(std::string_view assignment, Params& into);

 private:
  std::map<std::string, ParamValue> values_;
};

/// Checks `given` against `specs` and returns the complete parameter set (defaults filled in).
/// Throws Error naming `context`, the key and the valid keys (or expected type) for an unknown key
/// or an ill-typed value. Strings are converted to the declared type when they parse as one.
[[nodiscard]] Params resolveParams(const std::vector<ParamSpec>& specs, const Params& given,
                                   std::string_view context);

}  // namespace lesplan
