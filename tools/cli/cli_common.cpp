#include "cli_common.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "lesplan/core/nearest_name.h"
#include "lesplan/environments/environment_file.h"

namespace lesplan::cli {
namespace {

std::string shortest(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

/// The whole of `text` as an integer of type T (optional leading '-' for signed T), or nullopt.
template <class T>
std::optional<T> parseInteger(const std::string& text) {
  T value{};
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || end != last || first == last) return std::nullopt;
  return value;
}

/// 'a', 'b', ... of `names`.
std::string quotedNames(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
  return s;
}

/// The environment's ignored joints (Environment::ignoredJoints): an error with --strict, else
/// one warning line on stderr naming them and the file.
void reportIgnoredJoints(const Environment& env, bool strict) {
  if (env.ignoredJoints.empty()) return;
  const std::string names = quotedNames(env.ignoredJoints);
  const std::string file = env.source.empty() ? env.name : env.source;
  if (strict) {
    throw Error(file + ": the start state gives values of joints the URDF declares fixed: " +
                names + " (--strict)");
  }
  std::fprintf(stderr,
               "lesplan: warning: ignored the start state's values of fixed joints %s (%s)\n",
               names.c_str(), file.c_str());
}

/// The environment's warnings (Environment::warnings), one line each on stderr.
void reportWarnings(const Environment& env) {
  for (const std::string& w : env.warnings) {
    std::fprintf(stderr, "lesplan: warning: %s\n", w.c_str());
  }
}

/// The pose target of --goal-pose LINK x y z qx qy qz qw and its tolerances; throws Error for
/// values that are not finite numbers, a zero quaternion or tolerances that are not > 0.
MoveItPoseTarget goalPoseOf(const EnvironmentOptions& o) {
  if (o.goalPose.size() != 8) {
    throw Error("--goal-pose takes LINK x y z qx qy qz qw, got " +
                std::to_string(o.goalPose.size()) + " values");
  }
  std::array<double, 7> v{};
  for (int i = 0; i < 7; ++i) {
    const std::string& w = o.goalPose[static_cast<std::size_t>(i + 1)];
    std::size_t used = 0;
    try {
      v[static_cast<std::size_t>(i)] = std::stod(w, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != w.size() || !std::isfinite(v[static_cast<std::size_t>(i)])) {
      throw Error("--goal-pose: '" + w + "' is not a finite number");
    }
  }
  return makePoseTarget(o.goalPose[0], v, o.positionTolerance, o.orientationTolerance,
                        "--goal-pose", {"--position-tolerance", "--orientation-tolerance"});
}

/// Throws Error naming the flags of a MoveIt problem that were given without --urdf (they would
/// otherwise be dropped silently: the environment would be --env's or --env-file's).
void requireNoMoveItFlags(const EnvironmentOptions& o) {
  const MoveItProblemSpec& m = o.moveit;
  std::string given;
  const auto note = [&given](bool set, const char* flag) {
    if (set) given += (given.empty() ? "" : ", ") + std::string(flag);
  };
  note(!o.goalPose.empty(), "--goal-pose");
  note(o.positionTolerance.has_value(), "--position-tolerance");
  note(o.orientationTolerance.has_value(), "--orientation-tolerance");
  note(!o.poseGoalMode.empty(), "--pose-goal");
  note(o.nearestIkSolutions.has_value(), "--nearest-ik-solutions");
  note(!m.srdf.empty(), "--srdf");
  note(!m.group.empty(), "--group");
  note(!m.scene.empty(), "--scene");
  note(!m.request.empty(), "--request");
  note(!m.packagePaths.empty(), "--package-path");
  if (!given.empty()) {
    throw Error(given + " describe" + (given.find(',') == std::string::npos ? "s" : "") +
                " a MoveIt problem: give --urdf too (and not --env or --env-file)");
  }
}

/// The environment: a MoveIt problem (--urdf), an environment file or a registered one.
std::unique_ptr<Environment> namedEnvironment(const EnvironmentOptions& o) {
  if (o.envGiven && !o.envFile.empty()) {
    throw Error("--env and --env-file both name the environment: give one of them");
  }
  if (o.moveit.urdf.empty()) {
    requireNoMoveItFlags(o);
    return makeEnvironment(o.env, o.envFile, parseAssignments(o.envParams));
  }
  if (o.envGiven || !o.envFile.empty() || !o.envParams.empty()) {
    throw Error("--urdf describes the environment: not with --env, --env-file or --env-param");
  }
  if (o.moveit.srdf.empty()) throw Error("--urdf needs --srdf (the planning groups)");
  MoveItProblemSpec spec = o.moveit;
  spec.strict = o.strict;
  if (!o.goalPose.empty()) {
    spec.goalPose = goalPoseOf(o);
  } else if (o.positionTolerance || o.orientationTolerance) {
    throw Error("--position-tolerance and --orientation-tolerance need --goal-pose");
  }
  if (!o.poseGoalMode.empty()) spec.poseGoalMode = parsePoseGoalMode(o.poseGoalMode);
  if (o.nearestIkSolutions) {
    if (*o.nearestIkSolutions < 1) {
      throw Error("--nearest-ik-solutions must be >= 1, got " +
                  std::to_string(*o.nearestIkSolutions));
    }
    spec.nearestIkSolutions = *o.nearestIkSolutions;
  }
  std::unique_ptr<Environment> env = makeMoveItEnvironment(spec);
  env->source = spec.request.empty() ? spec.urdf : spec.request;
  return env;
}

/// `text` without its parts in braces ("--no-views{false}" -> "--no-views").
std::string withoutBraces(const std::string& text) {
  std::string out;
  int depth = 0;
  for (const char c : text) {
    if (c == '{') ++depth;
    if (depth == 0) out.push_back(c);
    if (c == '}' && depth > 0) --depth;
  }
  return out;
}

/// The option name of the word `arg` ("--name=value" -> "--name"); "" when it is no long option.
std::string longOptionOf(const std::string& arg) {
  if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) return {};
  return arg.substr(0, arg.find('='));
}

}  // namespace

std::string HelpFormatter::make_option_name(const CLI::Option* opt, bool positional) const {
  return withoutBraces(CLI::Formatter::make_option_name(opt, positional));
}

std::vector<std::string> longOptionNames(const CLI::App& cmd) {
  std::vector<std::string> names;
  for (const CLI::Option* opt : cmd.get_options()) {
    for (const std::string& l : opt->get_lnames()) names.push_back("--" + l);
  }
  return names;
}

void requireKnownOptions(const CLI::App& cmd, const std::vector<std::string>& args) {
  std::vector<std::string> names = longOptionNames(cmd);
  if (const CLI::App* parent = cmd.get_parent()) {
    for (std::string& n : longOptionNames(*parent)) names.push_back(std::move(n));
  }
  for (const std::string& arg : args) {
    if (arg == "--") return;
    const std::string name = longOptionOf(arg);
    if (name.empty() || std::find(names.begin(), names.end(), name) != names.end()) continue;
    const std::string command = "lesplan " + cmd.get_name();
    const std::string hint = didYouMean(name, names);
    throw Error("unknown option '" + name + "' for '" + command + "'" +
                (hint.empty() ? " (see '" + command + " --help')" : hint));
  }
}

StdoutToStderr::StdoutToStderr() {
  std::fflush(stdout);
  saved_ = ::dup(1);
  if (saved_ < 0) throw Error("cannot send stdout to stderr");
  ::dup2(2, 1);
}

StdoutToStderr::~StdoutToStderr() {
  std::fflush(stdout);
  ::dup2(saved_, 1);
  ::close(saved_);
}

CLI::Validator unsignedAtLeast(std::uint64_t min) {
  const std::string desc = "integer >= " + std::to_string(min);
  return CLI::Validator(
      [min](std::string& text) -> std::string {
        const std::optional<std::uint64_t> v = parseInteger<std::uint64_t>(text);
        if (!text.empty() && text.front() == '-')
          return "must be >= " + std::to_string(min) + ", got " + text;
        if (!v) {
          return "expected an integer from " + std::to_string(min) + " to " +
                 std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", got '" + text + "'";
        }
        if (*v < min) return "must be >= " + std::to_string(min) + ", got " + text;
        return "";
      },
      desc);
}

CLI::Validator integerIn(long long min, long long max) {
  const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        const std::optional<long long> v = parseInteger<long long>(text);
        if (!v) return "expected an integer in " + range + ", got '" + text + "'";
        if (*v < min || *v > max) return "must be in " + range + ", got " + text;
        return "";
      },
      "integer in " + range);
}

CLI::Validator realIn(double min, double max, bool minOpen, bool allowInfinity) {
  const std::string range = std::string(minOpen ? "(" : "[") + shortest(min) + ", " +
                            shortest(max) + "]" + (allowInfinity ? " or inf" : "");
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        if (allowInfinity && (text == "inf" || text == "infinity")) return "";
        double v = 0.0;
        const char* first = text.data();
        const char* last = text.data() + text.size();
        const auto [end, ec] = std::from_chars(first, last, v);
        if (ec != std::errc() || end != last || first == last || !std::isfinite(v)) {
          return "expected a finite number in " + range + ", got '" + text + "'";
        }
        if (v < min || v > max || (minOpen && v == min)) {
          return "must be in " + range + ", got " + text;
        }
        return "";
      },
      "number in " + range);
}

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

void prepareOutputDirectory(const std::filesystem::path& dir, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw Error(option + " '" + dir.string() + "' exists and is not a directory");
  }
  fs::create_directories(dir, ec);
  if (ec) throw Error(option + ": cannot create directory '" + dir.string() + "': " + ec.message());
  const fs::path probe = dir / ".lesplan-write-test";
  if (!std::ofstream(probe))
    throw Error(option + ": cannot write in directory '" + dir.string() + "'");
  fs::remove(probe, ec);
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

void addEnvironmentOptions(CLI::App& cmd, const std::shared_ptr<EnvironmentOptions>& o) {
  cmd.add_option("--env", o->env, "registered environment (see `lesplan list`)")
      ->capture_default_str()
      ->each([o](const std::string&) { o->envGiven = true; });
  cmd.add_option("--env-file", o->envFile, "environment defined in a YAML file");
  cmd.add_option("--env-param", o->envParams, "environment parameter key=value (repeatable)");
  cmd.add_option("--urdf", o->moveit.urdf,
                 "a MoveIt problem: the robot's URDF (path or package://)");
  cmd.add_option("--srdf", o->moveit.srdf, "a MoveIt problem: the robot's SRDF");
  cmd.add_option("--group", o->moveit.group, "a MoveIt problem: the SRDF planning group");
  cmd.add_option("--scene", o->moveit.scene, "a MoveIt problem: moveit_msgs/PlanningScene YAML");
  cmd.add_option("--request", o->moveit.request,
                 "a MoveIt problem: moveit_msgs/MotionPlanRequest YAML");
  cmd.add_option("--package-path", o->moveit.packagePaths,
                 "a MoveIt problem: directory searched for package:// URIs (repeatable)");
  cmd.add_option("--goal-pose", o->goalPose,
                 "a MoveIt problem's goal: LINK x y z qx qy qz qw (planning frame), replacing the "
                 "request's goal")
      ->expected(8);
  cmd.add_option("--position-tolerance", o->positionTolerance,
                 "--goal-pose: radius of the position's sphere in metres (default 1e-4)");
  cmd.add_option("--orientation-tolerance", o->orientationTolerance,
                 "--goal-pose: tolerance per XYZ Euler angle in radians (default 1e-3)");
  cmd.add_option("--pose-goal", o->poseGoalMode,
                 "a MoveIt problem's pose goal: region (default; the goal region, sampled by "
                 "inverse kinematics) or nearest-ik (the collision-free one of K IK solutions "
                 "nearest the start)");
  cmd.add_option("--nearest-ik-solutions", o->nearestIkSolutions,
                 "--pose-goal nearest-ik: the number K of IK solutions drawn (default 32)");
  cmd.add_flag("--strict", o->strict,
               "a start state or scene robot_state value of a joint the URDF declares fixed is "
               "an error (default: ignored, with a warning)");
}

std::unique_ptr<Environment> commandEnvironment(const EnvironmentOptions& o) {
  std::unique_ptr<Environment> env = namedEnvironment(o);
  reportIgnoredJoints(*env, o.strict);
  reportWarnings(*env);
  return env;
}

}  // namespace lesplan::cli
