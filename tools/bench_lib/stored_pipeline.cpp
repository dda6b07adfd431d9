#include "bench_lib/stored_pipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>

namespace lesplan::bench {
namespace {

/// The keys pipelineSettings() writes that name a module, with their `lesplan plan` option.
const std::map<std::string, std::string>& moduleKeys() {
  static const std::map<std::string, std::string> keys = {{"sampler", "--sampler"},
                                                          {"growth", "--growth"},
                                                          {"processing", "--processing"},
                                                          {"collision", "--collision"},
                                                          {"refinement", "--refinement"}};
  return keys;
}

/// The numeric keys pipelineSettings() writes, with their `lesplan plan` option.
const std::map<std::string, std::string>& numberKeys() {
  static const std::map<std::string, std::string> keys = {
      {"goal_bias", "--goal-bias"}, {"range", "--eta"}, {"refine_share", "--refine-share"}};
  return keys;
}

/// The parameters the module `name` of the kind `key` declares; nullptr when no such module is
/// registered.
const std::vector<ParamSpec>* declaredParams(const Registries& r, const std::string& key,
                                             const std::string& name) {
  auto find = [&name](const auto& registry) -> const std::vector<ParamSpec>* {
    return registry.contains(name) ? &registry.entry(name).params : nullptr;
  };
  if (key == "sampler") return find(r.samplers);
  if (key == "growth") return find(r.growth);
  if (key == "processing") return find(r.processing);
  if (key == "collision") return find(r.collision);
  if (key == "refinement") return find(r.refinement);
  return nullptr;
}

/// Throws Error unless `value` is a valid value of one of `specs` named `name`; free-text
/// strings (kString without a form of its own) are refused, since they may name files.
void checkDeclared(const std::vector<ParamSpec>& specs, const std::string& name,
                   const std::string& value) {
  const auto spec = std::find_if(specs.begin(), specs.end(),
                                 [&name](const ParamSpec& s) { return s.name == name; });
  if (spec == specs.end()) throw Error("is not a parameter the module declares");
  if (spec->type == ParamType::kString && !spec->check) {
    throw Error("is free text, which may name a file, and is not taken from a database");
  }
  (void)checkParamValue(*spec, value);
}

/// A finite, non-negative decimal number (what pipelineSettings() writes for numeric keys).
bool isNumber(const std::string& text) {
  if (text.empty() || text.front() == '-' || text.front() == '+') return false;
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(x);
}

/// The arguments of one undotted setting; throws Error (without context) when it is refused.
std::vector<std::string> topLevelArguments(const Registries& registries, const std::string& key,
                                           const std::string& value) {
  if (const auto m = moduleKeys().find(key); m != moduleKeys().end()) {
    if (key == "collision" && value == "default") return {};
    if (!declaredParams(registries, key, value)) {
      throw Error("names no registered " + key + " module ('" + value + "')");
    }
    return {m->second, value};
  }
  if (const auto n = numberKeys().find(key); n != numberKeys().end()) {
    if (!isNumber(value)) throw Error("is not a non-negative number ('" + value + "')");
    return {n->second, value};
  }
  // The other settings of PipelineOptions, which pipelineSettings() writes when not at their
  // default, as `lesplan plan --NAME` (with '-' for '_').
  const std::vector<ParamSpec> settings = PipelineOptions::paramSet().specs();
  if (numberKeys().count(key) == 0 && key != "seed" && key != "eta" &&
      std::any_of(settings.begin(), settings.end(),
                  [&key](const ParamSpec& spec) { return spec.name == key; })) {
    checkDeclared(settings, key, value);
    std::string flag = "--" + key;
    std::replace(flag.begin(), flag.end(), '_', '-');
    return {flag, value};
  }
  throw Error(
      "is not a pipeline setting (sampler, growth, processing, collision, refinement, "
      "goal_bias, range, refine_share, MODULE.PARAM, or another of `lesplan list`'s pipeline "
      "settings); a database never names code or files to load");
}

/// The arguments of the setting MODULE.PARAM; throws Error (without context) when it is refused.
std::vector<std::string> parameterArguments(const Registries& registries,
                                            const std::map<std::string, std::string>& modules,
                                            const std::string& key, const std::string& value) {
  const std::size_t dot = key.find('.');
  const std::string kind = key.substr(0, dot);
  const std::string param = key.substr(dot + 1);
  const auto module = modules.find(kind);
  if (module == modules.end()) throw Error("belongs to no module of the pipeline");
  const std::vector<ParamSpec>* specs = declaredParams(registries, kind, module->second);
  if (specs == nullptr) throw Error("belongs to no registered module");
  checkDeclared(*specs, param, value);
  return {"--" + kind + "-param", param + "=" + value};
}

}  // namespace

bool isOmplPlanner(const PlannerRecord& planner) {
  return planner.name.rfind("ompl:", 0) == 0 ||
         planner.settings.find("planner = ompl:") != std::string::npos;
}

std::vector<std::string> planArguments(const PlannerRecord& planner, const Registries& registries) {
  const auto settings = parsePlannerSettings(planner.settings);
  std::map<std::string, std::string> modules;  // kind -> module name, for MODULE.PARAM keys
  for (const auto& [key, value] : settings) {
    if (moduleKeys().count(key) != 0) modules[key] = value;
  }
  std::vector<std::string> args;
  for (const auto& [key, value] : settings) {
    try {
      const std::vector<std::string> more =
          key.find('.') == std::string::npos ? topLevelArguments(registries, key, value)
                                             : parameterArguments(registries, modules, key, value);
      args.insert(args.end(), more.begin(), more.end());
    } catch (const Error& e) {
      throw Error("pipeline '" + planner.name + "': setting '" + key + "' " + e.what());
    }
  }
  return args;
}

std::vector<std::string> environmentArguments(const ExperimentRecord& e,
                                              const Registries& registries) {
  const std::string context = "experiment '" + e.name + "': environment '" + e.environment + "'";
  if (!registries.environments.contains(e.environment)) {
    throw Error(context + " is not a registered environment");
  }
  const std::vector<ParamSpec>& specs = registries.environments.entry(e.environment).params;
  std::vector<std::string> argv{"--env", e.environment};
  const nlohmann::json config = nlohmann::json::parse(e.config, nullptr, false);
  if (config.is_discarded() || !config.is_object()) throw Error(context + ": config is not JSON");
  const nlohmann::json params = config.value("environment_params", nlohmann::json::object());
  for (const auto& [k, v] : params.items()) {
    if (!v.is_string()) throw Error(context + ": parameter '" + k + "' is not text");
    try {
      checkDeclared(specs, k, v.get<std::string>());
    } catch (const Error& err) {
      throw Error(context + ": parameter '" + k + "' " + err.what());
    }
    argv.insert(argv.end(), {"--env-param", k + "=" + v.get<std::string>()});
  }
  return argv;
}

std::vector<std::string> configEnvironmentArguments(const EnvironmentConfig& env) {
  std::vector<std::string> argv{"--env", env.registryName()};
  for (const auto& [k, v] : env.params.values()) {
    argv.insert(argv.end(), {"--env-param", k + "=" + formatParamValue(v)});
  }
  return argv;
}

std::string baseSeed(const ExperimentRecord& e) {
  const bool digits = !e.seed.empty() && std::all_of(e.seed.begin(), e.seed.end(),
                                                     [](char c) { return c >= '0' && c <= '9'; });
  if (!digits) throw Error("experiment '" + e.name + "': seed '" + e.seed + "' is not a number");
  return e.seed;
}

}  // namespace lesplan::bench
