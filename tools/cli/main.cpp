// lesplan: the command-line tool of the lesplan framework.
#include <cstdio>
#include <exception>

#include "cli_common.h"

int main(int argc, char** argv) {
  CLI::App app{"lesplan: sampling-based motion planning with Locally Exploitative Sampling"};
  app.require_subcommand(1);
  lesplan::cli::addPlanCommand(app);
  lesplan::cli::addListCommand(app);
  lesplan::cli::addBenchCommand(app);
  lesplan::cli::addExportCommand(app);
  lesplan::cli::addPlotCommand(app);
  lesplan::cli::addReportCommand(app);
  lesplan::cli::addSpherizeCommand(app);
  lesplan::cli::addGenerateProblemsCommand(app);
  lesplan::cli::addViewCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const lesplan::Error& e) {
    std::fprintf(stderr, "lesplan: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lesplan: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
