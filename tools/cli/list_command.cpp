// `lesplan list`: every registered module and environment with its parameters: type, range or
// choices, unit, default and doc.
#include <iostream>

#include "cli_common.h"

namespace lesplan::cli {
namespace {

template <class R>
void printRegistry(const R& registry) {
  std::cout << registry.kind() << "s:\n";
  for (const auto& [name, entry] : registry.entries()) {
    std::cout << "  " << name << "  " << entry.description << "\n";
    for (const ParamSpec& p : entry.params) {
      std::cout << "      " << p.name << " (" << p.typeSummary() << ", default "
                << displayParamValue(p.defaultValue) << ")  " << p.description << "\n";
    }
  }
}

}  // namespace

void addListCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("list", "list registered modules and environments");
  auto plugins = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--plugin", *plugins, "plugin shared library to load first");
  cmd->callback([plugins] {
    loadPlugins(*plugins);
    const Registries& r = registries();
    printRegistry(r.environments);
    printRegistry(r.samplers);
    printRegistry(r.growth);
    printRegistry(r.processing);
    printRegistry(r.refinement);
    printRegistry(r.collision);
  });
}

}  // namespace lesplan::cli
