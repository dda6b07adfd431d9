#include "cli_common.h"

#include "lesplan/environments/environment_file.h"

namespace lesplan::cli {

Registries& registries() {
  static Registries* r = [] {
    auto* created = new Registries();
    registerBuiltins(*created);
    return created;
  }();
  return *r;
}

void loadPlugins(const std::vector<std::string>& paths) {
  for (const std::string& p : paths) loadPlugin(p, registries());
}

Params parseAssignments(const std::vector<std::string>& assignments) {
  Params p;
  for (const std::string& a : assignments) Params::parseAssignment(a, p);
  return p;
}

std::unique_ptr<Environment> makeEnvironment(const std::string& name, const std::string& file,
                                             const Params& params) {
  if (!file.empty()) {
    if (!params.empty())
      throw Error("--env-param applies to registered environments, not --env-file");
    return loadEnvironmentFile(file);
  }
  return registries().environments.create(name, params);
}

}  // namespace lesplan::cli
