#pragma once
/// @file cli_common.h
/// Pieces shared by the `lesplan` sub-commands.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lesplan/lesplan.h"
#include "lesplan/robot/moveit_environment.h"

namespace lesplan::cli {

/// Thrown by a command that has reported what it did and ends the process with `status` (see
/// the exit-status table in docs/cli.md: 1 for a plan without a solution, 130 for an interrupted
/// bench).
struct ExitStatus {
  int status;
};

/// The help formatter of every command: CLI11's, without the default value CLI11 prints in
/// braces after a flag's name ("--no-views{false}" reads "--no-views").
class HelpFormatter final : public CLI::Formatter {
 public:
  std::string make_option_name(const CLI::Option* opt, bool positional) const override;
};

/// Every long name ("--name") of the options of `cmd`, in their order.
std::vector<std::string> longOptionNames(const CLI::App& cmd);

/// Throws Error for the first long option of `args` (the words after the sub-command's name, up
/// to a "--"; "--name" or "--name=value") that neither `cmd` nor its parent has: "unknown option
/// '--itrations' for 'lesplan plan'; did you mean '--iterations'?" (the suggestion when a name
/// is near: didYouMean()), else "... (see 'lesplan plan --help')".
void requireKnownOptions(const CLI::App& cmd, const std::vector<std::string>& args);

/// While it lives, what the process and its children write to stdout goes to stderr (so that a
/// command's stdout holds one JSON document); the destructor restores stdout.
class StdoutToStderr {
 public:
  StdoutToStderr();
  ~StdoutToStderr();
  StdoutToStderr(const StdoutToStderr&) = delete;
  StdoutToStderr& operator=(const StdoutToStderr&) = delete;

 private:
  int saved_ = -1;  ///< the descriptor of the real stdout
};

/// Validators of numeric options, run on the text before CLI11 converts it, so that no value
/// wraps ("-5" for an unsigned count), overflows or is NaN. A failure is a CLI11 parse error:
/// exit status 2 and one line naming the option.
/// The largest magnitude a real-valued flag takes (times, lengths, costs): larger values are
/// typing errors, and their squares would overflow.
inline constexpr double kMaxFlagMagnitude = 1e100;
/// An unsigned decimal integer (no sign) >= `min` that fits in 64 bits.
CLI::Validator unsignedAtLeast(std::uint64_t min);
/// A decimal integer in [min, max].
CLI::Validator integerIn(long long min, long long max);
/// A finite real number in [min, max] (min exclusive when `minOpen`); `allowInfinity` also
/// accepts "inf" (an option whose infinity means "no limit").
CLI::Validator realIn(double min, double max, bool minOpen, bool allowInfinity = false);

/// The registries of the process: builtins plus plugins named with --plugin.
Registries& registries();
/// Loads every plugin in `paths` into registries().
void loadPlugins(const std::vector<std::string>& paths);

/// Parses "k=v" strings into Params (types are checked later against the module's specs).
Params parseAssignments(const std::vector<std::string>& assignments);

/// Before a long run: `dir` (the value of `option`) exists, created if needed, as a directory
/// this process can write in; otherwise throws Error naming the option and the directory.
void prepareOutputDirectory(const std::filesystem::path& dir, const std::string& option);

/// Creates the environment named `name` (a registered one), or loads it from `file` when given.
std::unique_ptr<Environment> makeEnvironment(const std::string& name, const std::string& file,
                                             const Params& params);

/// The options that name a command's environment: a registered one (--env, --env-param), an
/// environment file (--env-file) or a MoveIt problem (--urdf, --srdf, --group, --scene,
/// --request, --package-path; --strict).
struct EnvironmentOptions {
  std::string env = "potential-2d";
  std::string envFile;
  std::vector<std::string> envParams;
  bool envGiven = false;
  /// Values of URDF-fixed joints in a MoveIt problem's start state are an error (--strict).
  bool strict = false;
  /// A MoveIt problem from the command line (--urdf ... --request ...).
  MoveItProblemSpec moveit;
  /// --goal-pose LINK x y z qx qy qz qw, and its tolerances (metres, radians) when given.
  std::vector<std::string> goalPose;
  std::optional<double> positionTolerance;
  /// --pose-goal region|nearest-ik and --nearest-ik-solutions K (MoveItProblemSpec's).
  std::string poseGoalMode;
  std::optional<int> nearestIkSolutions;
  std::optional<double> orientationTolerance;
};

/// Adds the options of EnvironmentOptions to `cmd`, stored in `*o`.
void addEnvironmentOptions(CLI::App& cmd, const std::shared_ptr<EnvironmentOptions>& o);

/// The environment the options name; throws Error for options that contradict each other or
/// are dropped (MoveIt flags without --urdf). Values of URDF-fixed joints the problem gave are an
/// error with --strict, else one warning line on stderr.
std::unique_ptr<Environment> commandEnvironment(const EnvironmentOptions& o);

void addPlanCommand(CLI::App& app);
void addListCommand(CLI::App& app);
void addBenchCommand(CLI::App& app);
void addExportCommand(CLI::App& app);
void addMergeCommand(CLI::App& app);
void addPlotCommand(CLI::App& app);
void addReportCommand(CLI::App& app);
void addSpherizeCommand(CLI::App& app);
void addGenerateProblemsCommand(CLI::App& app);
void addViewCommand(CLI::App& app);
void addReferenceCostCommand(CLI::App& app);
void addValidateCommand(CLI::App& app);
/// `lesplan completion bash`: the completion script of `app`'s commands (completion_command.cpp).
void addCompletionCommand(CLI::App& app);

}  // namespace lesplan::cli
