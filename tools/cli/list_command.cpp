// `lesplan list`: every registered module and environment with its parameters: type, range or
// choices, unit, default and doc; and the pipeline settings (PipelineOptions) the same way.
#include <iostream>

#include "cli_common.h"

namespace lesplan::cli {
namespace {

void printParams(const std::vector<ParamSpec>& params, const char* indent) {
  for (const ParamSpec& p : params) {
    std::cout << indent << p.name << " (" << p.typeSummary() << ", default "
              << displayParamValue(p.defaultValue) << ")  " << p.description << "\n";
  }
}

template <class R>
void printRegistry(const R& registry) {
  std::cout << registry.kind() << "s:\n";
  for (const auto& [name, entry] : registry.entries()) {
    std::cout << "  " << name << "  " << entry.description << "\n";
    printParams(entry.params, "      ");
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
    // PipelineOptions: `plan --NAME` (with '-' for '_'), experiment pipelines' keys.
    std::cout << "pipeline settings:\n";
    printParams(PipelineOptions::paramSet().specs(), "  ");
  });
}

}  // namespace lesplan::cli
