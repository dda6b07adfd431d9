#pragma once
/// @file cli_common.h
/// Pieces shared by the `lesplan` sub-commands.

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "lesplan/lesplan.h"

namespace lesplan::cli {

/// The registries of the process: builtins plus plugins named with --plugin.
Registries& registries();
/// Loads every plugin in `paths` into registries().
void loadPlugins(const std::vector<std::string>& paths);

/// Parses "k=v" strings into Params (types are checked later against the module's specs).
Params parseAssignments(const std::vector<std::string>& assignments);

/// Creates the environment named `name` (a registered one), or loads it from `file` when given.
std::unique_ptr<Environment> makeEnvironment(const std::string& name, const std::string& file,
                                             const Params& params);

void addPlanCommand(CLI::App& app);
void addListCommand(CLI::App& app);
void addBenchCommand(CLI::App& app);
void addExportCommand(CLI::App& app);
void addPlotCommand(CLI::App& app);
void addReportCommand(CLI::App& app);
void addSpherizeCommand(CLI::App& app);
void addGenerateProblemsCommand(CLI::App& app);
void addViewCommand(CLI::App& app);

}  // namespace lesplan::cli
