#pragma once
/// @file params.h
/// Typed, named module parameters: each declared once, with its type, default, range or choices,
/// unit and doc, and checked by one validation path.

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace lesplan {

/// kEnum values are strings, one of ParamSpec::choices.
enum class ParamType { kBool, kInt, kDouble, kString, kEnum };
using ParamValue = std::variant<bool, std::int64_t, double, std::string>;

[[nodiscard]] std::string_view toString(ParamType type);
/// The value as text, doubles with 17 significant digits (what experiment databases store and
/// hash: keep it stable).
[[nodiscard]] std::string formatParamValue(const ParamValue& value);
/// The value as text for people: doubles as the shortest text that reads back to the same value
/// (0.4, not 0.40000000000000002).
[[nodiscard]] std::string displayParamValue(const ParamValue& value);

/// The values a numeric parameter may take: an interval whose ends are open or closed. NaN is
/// never in a range; infinity only when an end is closed at infinity.
struct ParamRange {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lowerOpen = false;
  bool upperOpen = false;

  /// Any number but NaN, infinities included.
  [[nodiscard]] static ParamRange any() { return {}; }
  /// [a, b].
  [[nodiscard]] static ParamRange closed(double a, double b) { return {a, b, false, false}; }
  /// [a, inf): finite values >= a.
  [[nodiscard]] static ParamRange atLeast(double a) {
    return {a, std::numeric_limits<double>::infinity(), false, true};
  }
  /// (a, inf): finite values > a.
  [[nodiscard]] static ParamRange greaterThan(double a) {
    return {a, std::numeric_limits<double>::infinity(), true, true};
  }
  [[nodiscard]] bool contains(double x) const;
  [[nodiscard]] bool isAny() const;
  /// "[0, 1]", "(0, inf)", ...
  [[nodiscard]] std::string toString() const;
};

/// The declaration of one parameter of a module. Plugins may fill the first four fields only; the
/// rest default to "no constraint".
struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kDouble;
  ParamValue defaultValue;
  std::string description;
  /// kEnum: the valid values.
  std::vector<std::string> choices = {};
  /// kInt, kDouble: the valid values.
  ParamRange range = {};
  /// Unit of a numeric value ("s", "rad", "state units"); empty when it has none.
  std::string unit = {};
  /// A value with a form of its own (e.g. "1", "2", ... or "exact"): returns the error text for a
  /// bad value (naming what is valid), empty when the value is good. Called after the type check.
  std::function<std::string(const ParamValue&)> check = {};
  /// A kString value of a form of its own: how typeSummary() names that form ("integer in [0,
  /// 2^64 - 1]"); empty: "string".
  std::string form = {};

  /// "double in (0, inf) [rad]", "enum {auto, analytic, numeric}", ...
  [[nodiscard]] std::string typeSummary() const;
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
  /// where a double is asked for). getString() also reads kEnum values.
  [[nodiscard]] bool getBool(const std::string& key) const;
  [[nodiscard]] std::int64_t getInt(const std::string& key) const;
  [[nodiscard]] double getDouble(const std::string& key) const;
  [[nodiscard]] const std::string& getString(const std::string& key) const;

  /// Parses "key=value" (the command line's form); the value is kept as a string, which
  /// resolveParams() converts to the declared type of the key.
  static void parseAssignment(std::string_view assignment, Params& into);

 private:
  std::map<std::string, ParamValue> values_;
};

/// The one validation of a single value: converts `value` to the spec's type (strings that parse
/// as one, ints where a double is declared, ...) and checks NaN, the range, the choices and the
/// spec's own check. Throws Error "parameter 'KEY' ..." (without context) otherwise.
[[nodiscard]] ParamValue checkParamValue(const ParamSpec& spec, const ParamValue& value);

/// Checks `given` against `specs` and returns the complete parameter set (defaults filled in).
/// Throws Error naming `context`, the key and the valid keys, the expected type, range or choices
/// for an unknown key or a bad value.
[[nodiscard]] Params resolveParams(const std::vector<ParamSpec>& specs, const Params& given,
                                   std::string_view context);

/// Reads and writes a typed value as a kString parameter of its own form (LES's depth: "1", "2",
/// ... or "exact"). parse throws Error for a bad text, naming what is valid; `form` names the
/// valid texts in typeSummary() (ParamSpec::form).
template <class T>
struct ParamCodec {
  std::function<std::string(const T&)> format;
  std::function<T(const std::string&)> parse;
  std::string form = {};
};

/// A number in `range`, or the text `unset` for std::nullopt (an eta that is "default": the
/// environment's). Numbers are written as the shortest text that reads back exactly.
[[nodiscard]] ParamCodec<std::optional<double>> optionalNumberCodec(ParamRange range,
                                                                    std::string unset);
/// An unsigned 64-bit decimal integer, without a sign (seeds; ParamValue's integers are signed).
[[nodiscard]] ParamCodec<std::uint64_t> unsignedCodec();

/// The parameters of a module, bound to the fields of its options struct (OMPL's declareParam,
/// Drake's params structs): the struct holds each default, the binding holds each name, range or
/// choices, unit and doc, and specs() generates the registry's declarations from both.
/// ```
/// struct MyOptions {
///   double radius = 1.0;
///   static const ParamSet<MyOptions>& paramSet() {
///     static const ParamSet<MyOptions> set = ParamSet<MyOptions>("sampler 'mine'")
///         .add("radius", &MyOptions::radius, ParamRange::greaterThan(0), "ball radius", "m");
///     return set;
///   }
/// };
/// ```
template <class Options>
class ParamSet {
 public:
  /// `module` names the module in the errors of validate() ("sampler 'les'").
  explicit ParamSet(std::string module) : module_(std::move(module)) {}

  ParamSet&& add(std::string name, double Options::*field, ParamRange range, std::string doc,
                 std::string unit = {}) && {
    return bindNumber(std::move(name), field, ParamType::kDouble, range, std::move(doc),
                      std::move(unit));
  }
  template <class I>
  requires(std::is_integral_v<I> && !std::is_same_v<I, bool>) ParamSet &&
      add(std::string name, I Options::*field, ParamRange range, std::string doc,
          std::string unit = {}) && {
    return bindNumber(std::move(name), field, ParamType::kInt, range, std::move(doc),
                      std::move(unit));
  }
  ParamSet&& add(std::string name, bool Options::*field, std::string doc) && {
    ParamSpec spec{std::move(name), ParamType::kBool, false, std::move(doc)};
    return bind(
        std::move(spec), [field](const Options& o) { return ParamValue(o.*field); },
        [field](Options& o, const ParamValue& v) { o.*field = std::get<bool>(v); });
  }
  ParamSet&& add(std::string name, std::string Options::*field, std::string doc) && {
    ParamSpec spec{std::move(name), ParamType::kString, std::string(), std::move(doc)};
    return bind(
        std::move(spec), [field](const Options& o) { return ParamValue(o.*field); },
        [field](Options& o, const ParamValue& v) { o.*field = std::get<std::string>(v); });
  }
  /// An enumeration, by the names in `choices`.
  template <class E>
  requires std::is_enum_v<E> ParamSet &&
      add(std::string name, E Options::*field, std::vector<std::pair<std::string, E>> choices,
          std::string doc) && {
    ParamSpec spec{std::move(name), ParamType::kEnum, std::string(), std::move(doc)};
    for (const auto& c : choices) spec.choices.push_back(c.first);
    auto get = [field, choices](const Options& o) {
      for (const auto& [text, value] : choices) {
        if (value == o.*field) return ParamValue(text);
      }
      return ParamValue(std::string("?"));
    };
    auto set = [field, choices](Options& o, const ParamValue& v) {
      for (const auto& [text, value] : choices) {
        if (text == std::get<std::string>(v)) o.*field = value;
      }
    };
    return bind(std::move(spec), std::move(get), std::move(set));
  }
  /// A value of a form of its own, read and written by `codec`.
  template <class T>
  ParamSet&& add(std::string name, T Options::*field, ParamCodec<T> codec, std::string doc) && {
    ParamSpec spec{std::move(name), ParamType::kString, std::string(), std::move(doc)};
    spec.form = codec.form;
    spec.check = [parse = codec.parse](const ParamValue& v) -> std::string {
      return parseError(parse, std::get<std::string>(v));
    };
    return bind(
        std::move(spec),
        [field, codec](const Options& o) { return ParamValue(codec.format(o.*field)); },
        [field, codec](Options& o, const ParamValue& v) {
          o.*field = codec.parse(std::get<std::string>(v));
        });
  }
  /// The parameters of a nested options struct (shared by several modules), each name prefixed
  /// by `prefix`.
  template <class Inner>
  ParamSet&& include(Inner Options::*member, const ParamSet<Inner>& inner,
                     const std::string& prefix = "") && {
    for (const auto& b : inner.bindings_) {
      ParamSpec spec = b.spec;
      spec.name = prefix + spec.name;
      bindings_.push_back(
          {std::move(spec), [member, get = b.get](const Options& o) { return get(o.*member); },
           [member, set = b.set](Options& o, const ParamValue& v) { set(o.*member, v); }});
    }
    return std::move(*this);
  }

  /// The declarations, with the defaults of `defaults`.
  [[nodiscard]] std::vector<ParamSpec> specs(const Options& defaults = Options{}) const {
    std::vector<ParamSpec> out;
    for (const auto& b : bindings_) {
      out.push_back(b.spec);
      out.back().defaultValue = b.get(defaults);
    }
    return out;
  }
  /// `base` with every parameter of `resolved` (the output of resolveParams()) written in.
  [[nodiscard]] Options read(const Params& resolved, Options base = Options{}) const {
    for (const auto& b : bindings_) {
      if (resolved.has(b.spec.name)) b.set(base, resolved.values().at(b.spec.name));
    }
    return base;
  }
  /// The options as parameter values.
  [[nodiscard]] Params write(const Options& options) const {
    Params out;
    for (const auto& b : bindings_) out.set(b.spec.name, b.get(options));
    return out;
  }
  /// Checks every field with the same rules as the registry; throws Error naming the module.
  void validate(const Options& options) const {
    (void)resolveParams(specs(options), write(options), module_);
  }
  /// validate(options), then options (for constructors' initialiser lists).
  [[nodiscard]] const Options& validated(const Options& options) const {
    validate(options);
    return options;
  }
  [[nodiscard]] const std::string& module() const { return module_; }

 private:
  template <class>
  friend class ParamSet;
  struct Binding {
    ParamSpec spec;
    std::function<ParamValue(const Options&)> get;
    std::function<void(Options&, const ParamValue&)> set;
  };

  template <class F>
  static std::string parseError(const F& parse, const std::string& text);

  ParamSet&& bind(ParamSpec spec, std::function<ParamValue(const Options&)> get,
                  std::function<void(Options&, const ParamValue&)> set) {
    bindings_.push_back({std::move(spec), std::move(get), std::move(set)});
    return std::move(*this);
  }
  template <class N>
  ParamSet&& bindNumber(std::string name, N Options::*field, ParamType type, ParamRange range,
                        std::string doc, std::string unit) {
    ParamSpec spec{std::move(name), type, ParamValue(), std::move(doc)};
    spec.range = range;
    spec.unit = std::move(unit);
    auto get = [field, type](const Options& o) {
      return type == ParamType::kInt ? ParamValue(static_cast<std::int64_t>(o.*field))
                                     : ParamValue(static_cast<double>(o.*field));
    };
    auto set = [field, type](Options& o, const ParamValue& v) {
      if (type == ParamType::kInt) {
        o.*field = static_cast<N>(std::get<std::int64_t>(v));
      } else {
        o.*field = static_cast<N>(std::get<double>(v));
      }
    };
    return bind(std::move(spec), std::move(get), std::move(set));
  }

  std::string module_;
  std::vector<Binding> bindings_;
};

/// The text of the Error that parse(text) throws; empty when it parses.
[[nodiscard]] std::string errorTextOf(const std::function<void()>& f);

template <class Options>
template <class F>
std::string ParamSet<Options>::parseError(const F& parse, const std::string& text) {
  return errorTextOf([&] { (void)parse(text); });
}

}  // namespace lesplan
