#include "lesplan/environments/environment_file.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "lesplan/core/goal.h"
#include "lesplan/core/nearest_name.h"
#include "lesplan/core/state_space.h"
#include "lesplan/core/text_file.h"
#include "lesplan/environments/potential_costmap.h"
#include "lesplan/environments/yaml_reader.h"
#include "lesplan/robot/register_robot_environments.h"

namespace lesplan {

namespace {

/// Builds the environment of one `type:` from the document's root map. `defaultName` is used when
/// the file has no `name`.
using TypeLoader = std::unique_ptr<Environment> (*)(const YAML::Node& root,
                                                    const YamlReader& reader,
                                                    const std::string& defaultName);

/// The space from `bounds: {lower: [...], upper: [...]}`.
RealVectorSpace readBounds(const YAML::Node& node, const YamlReader& reader, int dimension) {
  const std::string key = "bounds";
  reader.checkKeys(node, key, {"lower", "upper"});
  const YAML::Node lowerNode = reader.require(node, key, "lower");
  const YAML::Node upperNode = reader.require(node, key, "upper");
  const State lower = reader.readVector(lowerNode, "bounds.lower", dimension);
  const State upper = reader.readVector(upperNode, "bounds.upper", dimension);
  for (int j = 0; j < dimension; ++j) {
    if (!(lower[j] < upper[j])) {
      reader.fail(upperNode, key,
                  "lower[" + std::to_string(j) + "] = " + std::to_string(lower[j]) +
                      " must be < upper[" + std::to_string(j) + "] = " + std::to_string(upper[j]));
    }
  }
  return RealVectorSpace(lower, upper);
}

/// A state of the space (start, goal state): `dimension` finite numbers inside the bounds.
State readStateInside(const YAML::Node& node, const YamlReader& reader, const std::string& key,
                      const RealVectorSpace& space) {
  State x = reader.readVector(node, key, space.dimension());
  if (!space.contains(x)) {
    for (int j = 0; j < space.dimension(); ++j) {
      if (x[j] < space.lower()[j] || x[j] > space.upper()[j]) {
        reader.fail(node, key,
                    "coordinate " + std::to_string(j) + " = " + std::to_string(x[j]) +
                        " is outside the bounds [" + std::to_string(space.lower()[j]) + ", " +
                        std::to_string(space.upper()[j]) + "]");
      }
    }
  }
  return x;
}

/// `goal: {state: [...], tolerance: t}` (GoalState) or `goal: {lower: [...], upper: [...]}`.
std::unique_ptr<Goal> readGoal(const YAML::Node& node, const YamlReader& reader,
                               const RealVectorSpace& space) {
  const std::string key = "goal";
  reader.checkKeys(node, key, {"state", "tolerance", "lower", "upper"});
  const bool isState = YamlReader::has(node, "state");
  const bool isBox = YamlReader::has(node, "lower") || YamlReader::has(node, "upper");
  if (isState == isBox) {
    reader.fail(node, key,
                "expected either 'state' (with optional 'tolerance') or 'lower' and 'upper'");
  }
  if (isState) {
    State state = readStateInside(node["state"], reader, "goal.state", space);
    double tolerance = 0.0;
    if (YamlReader::has(node, "tolerance")) {
      tolerance = reader.readDouble(node["tolerance"], "goal.tolerance");
      if (tolerance < 0.0) reader.fail(node["tolerance"], "goal.tolerance", "must be >= 0");
    }
    return std::make_unique<GoalState>(std::move(state), tolerance);
  }
  if (YamlReader::has(node, "tolerance")) {
    reader.fail(node["tolerance"], "goal.tolerance", "only allowed with 'state'");
  }
  const YAML::Node upperNode = reader.require(node, key, "upper");
  State lower = readStateInside(reader.require(node, key, "lower"), reader, "goal.lower", space);
  State upper = readStateInside(upperNode, reader, "goal.upper", space);
  for (int j = 0; j < space.dimension(); ++j) {
    if (lower[j] > upper[j]) {
      reader.fail(upperNode, key,
                  "lower[" + std::to_string(j) + "] = " + std::to_string(lower[j]) +
                      " must be <= upper[" + std::to_string(j) + "] = " + std::to_string(upper[j]));
    }
  }
  return std::make_unique<GoalBox>(std::move(lower), std::move(upper));
}

std::unique_ptr<Objective> readPotentialCost(const YAML::Node& node, const YamlReader& reader,
                                             int dimension) {
  const std::string key = "cost";
  reader.checkKeys(node, key, {"amplitude", "width", "centres", "closed_form"});
  PotentialCostmapOptions options;
  if (YamlReader::has(node, "amplitude")) {
    options.amplitude = reader.readDouble(node["amplitude"], "cost.amplitude");
    if (options.amplitude < 0.0) reader.fail(node["amplitude"], "cost.amplitude", "must be >= 0");
  }
  const YAML::Node width = reader.require(node, key, "width");
  options.width = reader.readDouble(width, "cost.width");
  if (options.width <= 0.0) reader.fail(width, "cost.width", "must be > 0");
  const YAML::Node centres = reader.require(node, key, "centres");
  if (!centres.IsSequence()) {
    reader.fail(centres, "cost.centres", "expected a list of centres (each a list of numbers)");
  }
  for (std::size_t i = 0; i < centres.size(); ++i) {
    options.centres.push_back(
        reader.readVector(centres[i], YamlReader::element("cost.centres", i), dimension));
  }
  if (YamlReader::has(node, "closed_form")) {
    options.closedForm = reader.readBool(node["closed_form"], "cost.closed_form");
  }
  return std::make_unique<PotentialCostmapObjective>(dimension, std::move(options));
}

std::unique_ptr<Environment> loadPotential(const YAML::Node& root, const YamlReader& reader,
                                           const std::string& defaultName) {
  reader.checkKeys(root, "",
                   {"name", "type", "dimension", "bounds", "start", "goal", "eta", "cost"});
  const std::string name =
      YamlReader::has(root, "name") ? reader.readString(root["name"], "name") : defaultName;
  const YAML::Node dimensionNode = reader.require(root, "", "dimension");
  const std::int64_t dimension = reader.readInt(dimensionNode, "dimension");
  if (dimension < 1 || dimension > 100000) {
    reader.fail(dimensionNode, "dimension", "must be a positive integer");
  }
  const int d = static_cast<int>(dimension);
  RealVectorSpace space = readBounds(reader.require(root, "", "bounds"), reader, d);
  State start = readStateInside(reader.require(root, "", "start"), reader, "start", space);
  std::unique_ptr<Goal> goal = readGoal(reader.require(root, "", "goal"), reader, space);
  const YAML::Node etaNode = reader.require(root, "", "eta");
  const double eta = reader.readDouble(etaNode, "eta");
  if (eta <= 0.0) reader.fail(etaNode, "eta", "must be > 0");
  std::unique_ptr<Objective> objective =
      readPotentialCost(reader.require(root, "", "cost"), reader, d);
  auto env = std::make_unique<Environment>(Environment{
      name, Problem{std::move(space), std::move(start), std::move(goal), std::move(objective)}, eta,
      "none", nullptr});
  return env;
}

/// type -> loader. A robot scene type is added here (with its own keys and geometry).
const std::map<std::string, TypeLoader>& typeLoaders() {
  static const std::map<std::string, TypeLoader> loaders = {{"potential", &loadPotential}};
  return loaders;
}

std::string knownTypes() {
  std::string s;
  for (const auto& [name, loader] : typeLoaders()) s += (s.empty() ? "" : ", ") + name;
  return s;
}

/// Every value of `type`: the loaders' and those of robot environments.
std::vector<std::string> allTypes() {
  std::vector<std::string> out{"moveit", "point", "robot"};
  for (const auto& [name, loader] : typeLoaders()) out.push_back(name);
  return out;
}

}  // namespace

std::vector<std::string> environmentFileTypes() {
  std::vector<std::string> out;
  for (const auto& [name, loader] : typeLoaders()) out.push_back(name);
  return out;
}

std::unique_ptr<Environment> parseEnvironmentYaml(const std::string& text,
                                                  const std::string& source) {
  const YamlReader reader(source);
  std::unique_ptr<Environment> env;
  try {
    const YAML::Node root = reader.load(text);
    if (!root.IsMap()) {
      reader.fail(root, "", "expected a map of environment keys at the top level");
    }
    const YAML::Node typeNode = reader.require(root, "", "type");
    const std::string type = reader.readString(typeNode, "type");
    if (type == "moveit" || type == "robot" || type == "point") {
      // Robot scenes and point worlds have their own keys and geometry (lesplan::robot).
      return parseRobotEnvironmentYaml(text, source);
    }
    const auto it = typeLoaders().find(type);
    if (it == typeLoaders().end()) {
      reader.fail(typeNode, "type",
                  "unknown environment type '" + type + "'" + didYouMean(type, allTypes()) +
                      " (known: " + knownTypes() + ", moveit, point, robot)");
    }
    env = it->second(root, reader, std::filesystem::path(source).stem().string());
  } catch (const YAML::Exception& e) {
    // Anything yaml-cpp reports beyond syntax errors (should not happen: values are checked).
    const std::string line = e.mark.is_null() ? "" : ":" + std::to_string(e.mark.line + 1);
    throw Error(source + line + ": " + e.msg);
  }
  try {
    env->problem.validate();
  } catch (const Error& e) {
    throw Error(source + ": " + e.what());
  }
  env->source = source;
  return env;
}

std::unique_ptr<Environment> loadEnvironmentFile(const std::string& path) {
  return parseEnvironmentYaml(readTextFile(path, "environment file"), path);
}

}  // namespace lesplan
