#pragma once
/// @file registry.h
/// One registry (factory) per module kind, filled by explicit register...() calls.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "lesplan/core/nearest_name.h"
#include "lesplan/core/params.h"
#include "lesplan/core/types.h"

namespace lesplan {

/// A registry of named factories for modules of type T. A factory receives the resolved parameters
/// (defaults filled in, keys and types checked) and the extra arguments Args.
/// Unknown names and unknown or ill-typed keys are errors that list what exists.
template <class T, class... Args>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<T>(const Params&, Args...)>;
  struct Entry {
    std::string name;
    std::string description;
    std::vector<ParamSpec> params;
    Factory factory;
  };

  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  /// Registers a module; throws Error when the name is empty or taken.
  void add(Entry entry) {
    if (entry.name.empty()) throw Error(kind_ + " registry: empty module name");
    if (!entry.factory) throw Error(kind_ + " '" + entry.name + "': no factory");
    auto [it, inserted] = entries_.emplace(entry.name, std::move(entry));
    if (!inserted) throw Error(kind_ + " '" + it->first + "' is already registered");
  }
  /// Registers Module under `name`, its parameters declared once by Module::Options::paramSet()
  /// (defaults from the options struct); the factory constructs Module from the options read from
  /// the resolved parameters. A Module without an Options type has no parameters.
  template <class Module>
  requires(sizeof...(Args) == 0) void addModule(std::string name, std::string description) {
    if constexpr (requires { typename Module::Options; }) {
      const auto& set = Module::Options::paramSet();
      add({std::move(name), std::move(description), set.specs(),
           [&set](const Params& p) -> std::unique_ptr<T> {
             return std::make_unique<Module>(set.read(p));
           }});
    } else {
      add({std::move(name), std::move(description), {}, [](const Params&) -> std::unique_ptr<T> {
             return std::make_unique<Module>();
           }});
    }
  }
  [[nodiscard]] bool contains(std::string_view name) const {
    return entries_.find(std::string(name)) != entries_.end();
  }
  /// The entry named `name`; throws Error listing the registered names otherwise ("unknown
  /// sampler 'x'; did you mean 'y'? (known: ...)", the suggestion when one is near: didYouMean()).
  [[nodiscard]] const Entry& entry(std::string_view name) const {
    auto it = entries_.find(std::string(name));
    if (it == entries_.end()) {
      const std::string word(name);
      throw Error("unknown " + kind_ + " '" + word + "'" + didYouMean(word, names()) +
                  " (known: " + namesJoined() + ")");
    }
    return it->second;
  }
  /// Creates the module `name` with the user's parameters `given`.
  [[nodiscard]] std::unique_ptr<T> create(std::string_view name, const Params& given,
                                          Args... args) const {
    const Entry& e = entry(name);
    const Params resolved = resolveParams(e.params, given, kind_ + " '" + e.name + "'");
    return e.factory(resolved, std::forward<Args>(args)...);
  }
  [[nodiscard]] std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [name, e] : entries_) out.push_back(name);
    return out;
  }
  [[nodiscard]] const std::map<std::string, Entry, std::less<>>& entries() const {
    return entries_;
  }
  [[nodiscard]] const std::string& kind() const { return kind_; }

 private:
  [[nodiscard]] std::string namesJoined() const {
    std::string s;
    for (const auto& [name, e] : entries_) s += (s.empty() ? "" : ", ") + name;
    return s.empty() ? "none registered" : s;
  }
  std::string kind_;
  std::map<std::string, Entry, std::less<>> entries_;
};

class Sampler;
class Growth;
class Processing;
class CollisionChecker;
class Refinement;
struct Environment;

/// Every registry of the framework. Fill it with registerBuiltins() (lesplan::lesplan) and with
/// the registration functions of plugins.
struct Registries {
  Registry<Sampler> samplers{"sampler"};
  Registry<Growth> growth{"growth"};
  Registry<Processing> processing{"processing"};
  Registry<CollisionChecker, const Environment&> collision{"collision"};
  Registry<Environment> environments{"environment"};
  Registry<Refinement> refinement{"refinement"};
};

/// The symbol a plugin shared library exports: `extern "C" void lesplan_register_plugin(
/// lesplan::Registries&)`. loadPlugin() dlopens the library and calls it.
using PluginRegisterFunction = void (*)(Registries&);
inline constexpr const char* kPluginRegisterSymbol = "lesplan_register_plugin";
/// Loads a plugin shared library and calls its registration function; throws Error on failure.
/// The library stays loaded for the life of the process.
void loadPlugin(const std::string& path, Registries& registries);

}  // namespace lesplan
