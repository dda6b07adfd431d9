#include "lesplan/core/params.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>

#include "lesplan/core/nearest_name.h"
#include "lesplan/core/types.h"

namespace lesplan {

std::string_view toString(ParamType type) {
  switch (type) {
    case ParamType::kBool:
      return "bool";
    case ParamType::kInt:
      return "int";
    case ParamType::kDouble:
      return "double";
    case ParamType::kString:
      return "string";
    case ParamType::kEnum:
      return "enum";
  }
  return "?";
}

bool ParamRange::contains(double x) const {
  if (std::isnan(x)) return false;
  if (lowerOpen ? !(x > lower) : !(x >= lower)) return false;
  if (upperOpen ? !(x < upper) : !(x <= upper)) return false;
  return true;
}

bool ParamRange::isAny() const {
  return lower == -kInfinity && upper == kInfinity && !lowerOpen && !upperOpen;
}

std::string ParamRange::toString() const {
  auto number = [](double x) {
    if (x == kInfinity) return std::string("inf");
    if (x == -kInfinity) return std::string("-inf");
    return displayParamValue(x);
  };
  return std::string(lowerOpen ? "(" : "[") + number(lower) + ", " + number(upper) +
         (upperOpen ? ")" : "]");
}

std::string ParamSpec::typeSummary() const {
  std::string out(type == ParamType::kString && !form.empty() ? form : lesplan::toString(type));
  if (type == ParamType::kEnum) {
    out += " {";
    for (std::size_t i = 0; i < choices.size(); ++i) out += (i ? ", " : "") + choices[i];
    out += "}";
  }
  if ((type == ParamType::kInt || type == ParamType::kDouble) && !range.isAny()) {
    out += " in " + range.toString();
  }
  if (!unit.empty()) out += " [" + unit + "]";
  return out;
}

std::string formatParamValue(const ParamValue& value) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const {
      std::ostringstream os;
      os.precision(17);
      os << d;
      return os.str();
    }
    std::string operator()(const std::string& s) const { return s; }
  };
  return std::visit(Visitor{}, value);
}

std::string displayParamValue(const ParamValue& value) {
  if (const auto* d = std::get_if<double>(&value)) {
    std::array<char, 64> buffer{};
    const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), *d);
    if (ec == std::errc()) return std::string(buffer.data(), end);
  }
  return formatParamValue(value);
}

namespace {

std::string_view typeName(const ParamValue& value) {
  switch (value.index()) {
    case 0:
      return "bool";
    case 1:
      return "int";
    case 2:
      return "double";
    default:
      return "string";
  }
}

std::optional<bool> parseBool(std::string_view s) {
  if (s == "true" || s == "1" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "0" || s == "no" || s == "off") return false;
  return std::nullopt;
}

std::optional<std::int64_t> parseInt(std::string_view s) {
  std::int64_t v = 0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::optional<double> parseDouble(std::string_view s) {
  if (s.empty()) return std::nullopt;
  std::string copy(s);
  char* end = nullptr;
  const double v = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size()) return std::nullopt;
  return v;
}

/// Converts `value` to `type` if it is one or converts losslessly; nullopt otherwise.
std::optional<ParamValue> convert(const ParamValue& value, ParamType type) {
  if (const auto* s = std::get_if<std::string>(&value)) {
    switch (type) {
      case ParamType::kString:
      case ParamType::kEnum:
        return value;
      case ParamType::kBool:
        if (auto b = parseBool(*s)) return ParamValue(*b);
        return std::nullopt;
      case ParamType::kInt:
        if (auto i = parseInt(*s)) return ParamValue(*i);
        return std::nullopt;
      case ParamType::kDouble:
        if (auto d = parseDouble(*s)) return ParamValue(*d);
        return std::nullopt;
    }
  }
  switch (type) {
    case ParamType::kBool:
      if (std::holds_alternative<bool>(value)) return value;
      return std::nullopt;
    case ParamType::kInt:
      if (std::holds_alternative<std::int64_t>(value)) return value;
      if (const auto* d = std::get_if<double>(&value)) {
        if (std::floor(*d) == *d && std::abs(*d) < 9e15)
          return ParamValue(static_cast<std::int64_t>(*d));
      }
      return std::nullopt;
    case ParamType::kDouble:
      if (std::holds_alternative<double>(value)) return value;
      if (const auto* i = std::get_if<std::int64_t>(&value)) {
        return ParamValue(static_cast<double>(*i));
      }
      return std::nullopt;
    case ParamType::kString:
    case ParamType::kEnum:
      // A number or a bool where a string is declared (e.g. depth: 3 beside depth: exact).
      return ParamValue(formatParamValue(value));
  }
  return std::nullopt;
}

}  // namespace

bool Params::getBool(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) throw Error("missing parameter '" + key + "'");
  if (const auto* b = std::get_if<bool>(&it->second)) return *b;
  throw Error("parameter '" + key + "' is a " + std::string(typeName(it->second)) +
              ", expected bool");
}

std::int64_t Params::getInt(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) throw Error("missing parameter '" + key + "'");
  if (const auto* i = std::get_if<std::int64_t>(&it->second)) return *i;
  throw Error("parameter '" + key + "' is a " + std::string(typeName(it->second)) +
              ", expected int");
}

double Params::getDouble(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) throw Error("missing parameter '" + key + "'");
  if (const auto* d = std::get_if<double>(&it->second)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&it->second)) return static_cast<double>(*i);
  throw Error("parameter '" + key + "' is a " + std::string(typeName(it->second)) +
              ", expected double");
}

const std::string& Params::getString(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) throw Error("missing parameter '" + key + "'");
  if (const auto* s = std::get_if<std::string>(&it->second)) return *s;
  throw Error("parameter '" + key + "' is a " + std::string(typeName(it->second)) +
              ", expected string");
}

void Params::parseAssignment(std::string_view assignment, Params& into) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw Error("parameter '" + std::string(assignment) + "' is not of the form key=value");
  }
  // Kept as a string: resolveParams() converts it to the declared type of the key.
  into.set(std::string(assignment.substr(0, eq)), std::string(assignment.substr(eq + 1)));
}

ParamValue checkParamValue(const ParamSpec& spec, const ParamValue& value) {
  const std::string key = "parameter '" + spec.name + "'";
  auto converted = convert(value, spec.type);
  if (!converted) {
    throw Error(key + " expects a " + std::string(toString(spec.type)) + ", got '" +
                displayParamValue(value) + "'");
  }
  if (const auto* d = std::get_if<double>(&*converted); d && std::isnan(*d)) {
    throw Error(key + " is NaN");
  }
  if (spec.type == ParamType::kInt || spec.type == ParamType::kDouble) {
    const double x = spec.type == ParamType::kInt
                         ? static_cast<double>(std::get<std::int64_t>(*converted))
                         : std::get<double>(*converted);
    if (!spec.range.contains(x)) {
      throw Error(key + " must be in " + spec.range.toString() + ", got " +
                  displayParamValue(*converted));
    }
  }
  if (spec.type == ParamType::kEnum) {
    const std::string& text = std::get<std::string>(*converted);
    if (std::find(spec.choices.begin(), spec.choices.end(), text) == spec.choices.end()) {
      std::string valid;
      for (const std::string& c : spec.choices) valid += (valid.empty() ? "" : ", ") + c;
      throw Error(key + " must be one of " + valid + "; got '" + text + "'" +
                  didYouMean(text, spec.choices));
    }
  }
  if (spec.check) {
    if (const std::string problem = spec.check(*converted); !problem.empty()) {
      throw Error(key + " " + problem);
    }
  }
  return *converted;
}

Params resolveParams(const std::vector<ParamSpec>& specs, const Params& given,
                     std::string_view context) {
  Params out;
  for (const ParamSpec& spec : specs) out.set(spec.name, spec.defaultValue);
  for (const auto& [key, value] : given.values()) {
    const auto spec = std::find_if(specs.begin(), specs.end(),
                                   [&k = key](const ParamSpec& s) { return s.name == k; });
    if (spec == specs.end()) {
      std::vector<std::string> names;
      for (const ParamSpec& s : specs) names.push_back(s.name);
      std::string valid;
      for (const std::string& n : names) valid += (valid.empty() ? "" : ", ") + n;
      throw Error(std::string(context) + ": unknown parameter '" + key + "'" +
                  didYouMean(key, names) + " (valid: " + (valid.empty() ? "none" : valid) + ")");
    }
    try {
      out.set(key, checkParamValue(*spec, value));
    } catch (const Error& e) {
      throw Error(std::string(context) + ": " + e.what());
    }
  }
  return out;
}

std::string errorTextOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

ParamCodec<std::optional<double>> optionalNumberCodec(ParamRange range, std::string unset) {
  const std::string valid = "a number in " + range.toString() + " or " + unset;
  ParamCodec<std::optional<double>> codec;
  codec.format = [unset](const std::optional<double>& x) {
    return x ? displayParamValue(*x) : unset;
  };
  codec.parse = [range, unset, valid](const std::string& text) -> std::optional<double> {
    if (text == unset) return std::nullopt;
    const std::optional<double> x = parseDouble(text);
    if (!x || !range.contains(*x)) throw Error("must be " + valid + ", got '" + text + "'");
    return x;
  };
  codec.form = "double in " + range.toString() + " or " + unset;
  return codec;
}

ParamCodec<std::uint64_t> unsignedCodec() {
  ParamCodec<std::uint64_t> codec;
  codec.format = [](const std::uint64_t& x) { return std::to_string(x); };
  codec.parse = [](const std::string& text) {
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
      throw Error("must be an integer in [0, " +
                  std::to_string(std::numeric_limits<std::uint64_t>::max()) + "], got '" + text +
                  "'");
    }
    return v;
  };
  codec.form = "integer in [0, 2^64 - 1]";
  return codec;
}

}  // namespace lesplan
