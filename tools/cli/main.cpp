// lesplan: the command-line tool of the lesplan framework (liblesplan_cli.so's entry, which the
// `lesplan` executable calls: launcher.cpp). Exit statuses (docs/cli.md, "Exit statuses"): 0 done
// (plan: solved; validate: the path is valid), 1 plan found no solution within its budget or
// validate found the path invalid, 2 a usage or input error (one line
// on stderr), 130 interrupted.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.h"
#include "cli_entry.h"
#include "lesplan/core/nearest_name.h"
#include "lesplan/core/process_memory.h"

#ifndef LESPLAN_VERSION
#define LESPLAN_VERSION "unknown"
#endif

namespace {

/// Throws Error when the first argument is neither an option nor a sub-command: it names the
/// word, the nearest sub-command by edit distance and the list of sub-commands.
void requireKnownCommand(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return;
  const std::string word = argv[1];
  std::vector<std::string> names;
  std::string all;
  for (const CLI::App* sub : app.get_subcommands({})) {
    const std::string& name = sub->get_name();
    if (name == word) return;
    all += (all.empty() ? "" : ", ") + name;
    names.push_back(name);
  }
  const std::string nearest = lesplan::nearestName(word, names, std::string::npos).value_or("");
  throw lesplan::Error("unknown command '" + word + "'; did you mean '" + nearest +
                       "'? (commands: " + all + ")");
}

/// Throws Error for a long option the sub-command argv[1] does not have (requireKnownOptions).
void requireKnownOptions(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return;
  lesplan::cli::requireKnownOptions(*app.get_subcommand(argv[1]),
                                    std::vector<std::string>(argv + 2, argv + argc));
}

/// CLI11's message on one line (it may hold newlines, e.g. a list of the options it expected).
std::string oneLine(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace

extern "C" [[gnu::visibility("default")]] int lesplan_cli_main(
    int argc, char** argv, const lesplan::cli::ProcessStart* start) {
  lesplan::retainFreedMemory();
  if (start != nullptr) lesplan::cli::setProcessStart(*start);
  CLI::App app{"lesplan: sampling-based motion planning with Locally Exploitative Sampling"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("lesplan ") + LESPLAN_VERSION);
  app.formatter(std::make_shared<lesplan::cli::HelpFormatter>());  // the sub-commands inherit it
  lesplan::cli::addPlanCommand(app);
  lesplan::cli::addListCommand(app);
  lesplan::cli::addBenchCommand(app);
  lesplan::cli::addExportCommand(app);
  lesplan::cli::addMergeCommand(app);
  lesplan::cli::addPlotCommand(app);
  lesplan::cli::addReportCommand(app);
  lesplan::cli::addSpherizeCommand(app);
  lesplan::cli::addGenerateProblemsCommand(app);
  lesplan::cli::addViewCommand(app);
  lesplan::cli::addReferenceCostCommand(app);
  lesplan::cli::addValidateCommand(app);
  lesplan::cli::addCompletionCommand(app);
  try {
    requireKnownCommand(app, argc, argv);
    requireKnownOptions(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version: printed on stdout, status 0
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "lesplan: error: %s (see --help)\n", oneLine(e.what()).c_str());
    return 2;
  } catch (const lesplan::cli::ExitStatus& e) {
    return e.status;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lesplan: error: %s\n", oneLine(e.what()).c_str());
    return 2;
  }
  return 0;
}
