#include "lesplan/robot/register_robot_environments.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lesplan/core/goal.h"
#include "lesplan/core/objective.h"
#include "lesplan/core/text_file.h"
#include "lesplan/environments/yaml_reader.h"
#include "lesplan/robot/moveit_environment.h"
#include "lesplan/robot/package_resolver.h"
#include "lesplan/robot/point_world.h"
#include "lesplan/robot/robot_world.h"

#ifndef LESPLAN_ROBOT_SOURCE_DATA_DIR
#define LESPLAN_ROBOT_SOURCE_DATA_DIR ""
#endif
#ifndef LESPLAN_ROBOT_INSTALL_DATA_DIR
#define LESPLAN_ROBOT_INSTALL_DATA_DIR ""
#endif

namespace lesplan {
namespace {

namespace fs = std::filesystem;

/// Messages "<key>: <problem>"; parseRobotEnvironmentYaml() prefixes the file.
const YamlReader kYaml;

std::string resolve(const std::string& file, const fs::path& dir) {
  fs::path p(file);
  if (p.is_relative()) p = dir / p;
  return p.lexically_normal().string();
}

/// The required key `name` of `root`: a finite number > 0.
double positive(const YAML::Node& root, const std::string& name) {
  const YAML::Node n = kYaml.require(root, "", name);
  const double v = kYaml.readDouble(n, name);
  if (!(v > 0.0)) kYaml.fail(n, name, "must be > 0");
  return v;
}

std::vector<std::string> strings(const YAML::Node& n, const std::string& what) {
  if (!n || !n.IsSequence()) throw Error(what + ": expected a list of names");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(kYaml.readScalar(n[i], what));
  return out;
}

/// The optional top-level `package_paths` (directories relative to `dir`), in order.
std::vector<std::string> packagePaths(const YAML::Node& root, const fs::path& dir) {
  std::vector<std::string> out;
  if (const YAML::Node n = root["package_paths"]) {
    if (!n.IsSequence()) throw Error("package_paths: expected a list of directories");
    for (std::size_t i = 0; i < n.size(); ++i) {
      out.push_back(resolve(kYaml.readString(n[i], YamlReader::element("package_paths", i)), dir));
    }
  }
  return out;
}

std::unique_ptr<WorldGeometry> loadRobotWorld(const YAML::Node& root, const fs::path& dir,
                                              State& lower, State& upper) {
  kYaml.checkKeys(root, "",
                  {"type", "name", "robot", "scene", "package_paths", "padding", "resolution",
                   "start", "goal", "eta", "collision"});
  const YAML::Node r = kYaml.require(root, "", "robot");
  kYaml.checkKeys(r, "robot", {"urdf", "joints", "allowed_collisions"});
  const UrdfLoadOptions options{packagePaths(root, dir)};
  const std::string urdf = PackageResolver(options.packagePaths)
                               .resolve(kYaml.readScalar(r["urdf"], "robot.urdf"), dir.string());
  RobotModel robot = RobotModel::fromUrdfFile(urdf, strings(r["joints"], "robot.joints"), options);
  Scene scene;
  if (const YAML::Node s = root["scene"]) {
    if (s.IsScalar()) {
      scene = Scene::fromYamlFile(resolve(s.Scalar(), dir));
    } else {
      scene = Scene::fromYamlString(YAML::Dump(s), dir.string());
    }
  }
  std::optional<AllowedCollisionMatrix> acm;
  if (r["allowed_collisions"]) {
    const std::string acmPath =
        resolve(kYaml.readScalar(r["allowed_collisions"], "allowed_collisions"), dir);
    // An absent matrix is computed at load (documented); anything else there must be a file.
    if (fs::exists(acmPath)) acm = AllowedCollisionMatrix::fromYamlFile(acmPath, robot);
  }
  const double padding = root["padding"] ? kYaml.readDouble(root["padding"], "padding") : 0.0;
  if (padding < 0.0 || padding > kMaxGeometryMagnitude) {
    kYaml.fail(root["padding"], "padding", "must be in [0, 1e4] m");
  }
  const double resolution = positive(root, "resolution");
  lower = robot.lower();
  upper = robot.upper();
  return std::make_unique<RobotWorld>(std::move(robot), std::move(scene), padding, resolution,
                                      std::move(acm));
}

std::unique_ptr<WorldGeometry> loadPointWorld(const YAML::Node& root, State& lower, State& upper) {
  kYaml.checkKeys(
      root, "",
      {"type", "name", "bounds", "obstacles", "resolution", "start", "goal", "eta", "collision"});
  const YAML::Node b = kYaml.require(root, "", "bounds");
  kYaml.checkKeys(b, "bounds", {"lower", "upper"});
  lower = kYaml.readVector(kYaml.require(b, "bounds", "lower"), "bounds.lower");
  upper = kYaml.readVector(kYaml.require(b, "bounds", "upper"), "bounds.upper");
  std::vector<AxisBox> boxes;
  std::vector<std::vector<Eigen::Vector2d>> polygons;
  const YAML::Node list = root["obstacles"];
  if (list && !list.IsSequence()) throw Error("'obstacles' must be a list");
  for (std::size_t i = 0; list && i < list.size(); ++i) {
    const YAML::Node o = list[i];
    const std::string what = "obstacles[" + std::to_string(i) + "]";
    if (!o.IsMap()) throw Error(what + ": expected a map");
    const std::string type = kYaml.readScalar(o["type"], what + ".type");
    if (type == "box") {
      kYaml.checkKeys(o, what, {"type", "lower", "upper"});
      boxes.push_back({kYaml.readVector(o["lower"], what + ".lower"),
                       kYaml.readVector(o["upper"], what + ".upper")});
    } else if (type == "polygon") {
      kYaml.checkKeys(o, what, {"type", "vertices"});
      const YAML::Node vs = o["vertices"];
      if (!vs || !vs.IsSequence()) throw Error(what + ".vertices: expected a list of [x, y]");
      std::vector<Eigen::Vector2d> poly;
      for (std::size_t k = 0; k < vs.size(); ++k) {
        const auto v = kYaml.readVector(vs[k], what + ".vertices");
        if (v.size() != 2) throw Error(what + ".vertices: each vertex needs 2 numbers");
        poly.emplace_back(v[0], v[1]);
      }
      polygons.push_back(std::move(poly));
    } else {
      throw Error(what + ": unknown point-world obstacle type '" + type + "' (box, polygon)");
    }
  }
  return std::make_unique<PointWorld>(static_cast<int>(lower.size()), std::move(boxes),
                                      std::move(polygons), positive(root, "resolution"));
}

void readGoal(const YAML::Node& n, State& goal, double& tolerance) {
  tolerance = 0.0;
  if (n && n.IsMap()) {
    kYaml.checkKeys(n, "goal", {"state", "tolerance"});
    goal = kYaml.readVector(n["state"], "goal.state");
    if (n["tolerance"]) tolerance = kYaml.readDouble(n["tolerance"], "goal.tolerance");
    if (tolerance < 0.0) kYaml.fail(n["tolerance"], "goal.tolerance", "must be >= 0");
  } else {
    goal = kYaml.readVector(n, "goal");
  }
}

/// A path of a moveit environment file: package:// URIs stay as they are (resolved with the
/// package path), other paths are relative to the file's directory.
std::string moveItPath(const YAML::Node& n, const std::string& key, const fs::path& dir) {
  const std::string value = kYaml.readString(n, key);
  return value.rfind("package://", 0) == 0 ? value : resolve(value, dir);
}

MoveItStateChoice readStateChoice(const YAML::Node& n, const std::string& key) {
  MoveItStateChoice choice;
  if (n.IsMap()) {
    kYaml.checkKeys(n, key, {"named"});
    choice.named = kYaml.readString(n["named"], YamlReader::child(key, "named"));
  } else {
    const State x = kYaml.readVector(n, key);
    choice.values.assign(x.data(), x.data() + x.size());
  }
  return choice;
}

/// `goal_pose: {link: L, pose: [x, y, z, qx, qy, qz, qw], position_tolerance: m,
/// orientation_tolerance: rad}` (the tolerances optional: MoveIt's defaults), as `lesplan plan
/// --goal-pose` takes it.
MoveItPoseTarget readGoalPose(const YAML::Node& n) {
  kYaml.checkKeys(n, "goal_pose", {"link", "pose", "position_tolerance", "orientation_tolerance"});
  const std::string link =
      kYaml.readString(kYaml.require(n, "goal_pose", "link"), "goal_pose.link");
  const State v = kYaml.readVector(kYaml.require(n, "goal_pose", "pose"), "goal_pose.pose", 7);
  std::array<double, 7> pose{};
  std::copy(v.data(), v.data() + 7, pose.begin());
  const auto tolerance = [&](const char* key) -> std::optional<double> {
    if (!n[key]) return std::nullopt;
    return kYaml.readDouble(n[key], YamlReader::child("goal_pose", key));
  };
  try {
    return makePoseTarget(link, pose, tolerance("position_tolerance"),
                          tolerance("orientation_tolerance"), "goal_pose.pose",
                          {"goal_pose.position_tolerance", "goal_pose.orientation_tolerance"});
  } catch (const Error& e) {
    kYaml.fail(n, "goal_pose", e.what());
  }
}

/// The keys of a `type: moveit` file (see register_robot_environments.h).
MoveItProblemSpec readMoveItSpec(const YAML::Node& root, const fs::path& dir,
                                 const std::string& source) {
  kYaml.checkKeys(root, "",
                  {"type", "name", "urdf", "srdf", "group", "scene", "request", "package_paths",
                   "resolution", "eta", "collision", "padding", "start", "goal", "strict",
                   "pose_goal_mode", "nearest_ik_solutions", "goal_pose"});
  MoveItProblemSpec spec;
  spec.name =
      root["name"] ? kYaml.readString(root["name"], "name") : fs::path(source).stem().string();
  spec.urdf = moveItPath(kYaml.require(root, "", "urdf"), "urdf", dir);
  spec.srdf = moveItPath(kYaml.require(root, "", "srdf"), "srdf", dir);
  if (root["group"]) spec.group = kYaml.readString(root["group"], "group");
  if (root["scene"]) spec.scene = resolve(kYaml.readString(root["scene"], "scene"), dir);
  if (root["request"]) spec.request = resolve(kYaml.readString(root["request"], "request"), dir);
  if (const YAML::Node paths = root["package_paths"]) {
    for (const std::string& p : strings(paths, "package_paths")) {
      spec.packagePaths.push_back(resolve(p, dir));
    }
  }
  if (root["resolution"]) spec.resolution = kYaml.readDouble(root["resolution"], "resolution");
  if (root["eta"]) spec.eta = kYaml.readDouble(root["eta"], "eta");
  if (root["collision"]) spec.collision = kYaml.readString(root["collision"], "collision");
  if (root["padding"]) spec.padding = kYaml.readDouble(root["padding"], "padding");
  if (root["start"]) spec.start = readStateChoice(root["start"], "start");
  if (root["goal"]) spec.goal = readStateChoice(root["goal"], "goal");
  if (root["goal_pose"]) spec.goalPose = readGoalPose(root["goal_pose"]);
  if (root["strict"]) spec.strict = kYaml.readBool(root["strict"], "strict");
  if (const YAML::Node m = root["pose_goal_mode"]) {
    try {
      spec.poseGoalMode = parsePoseGoalMode(kYaml.readString(m, "pose_goal_mode"));
    } catch (const Error& e) {
      kYaml.fail(m, "pose_goal_mode", e.what());
    }
  }
  if (const YAML::Node k = root["nearest_ik_solutions"]) {
    const std::int64_t v = kYaml.readInt(k, "nearest_ik_solutions");
    if (v < 1 || v > 1000000) kYaml.fail(k, "nearest_ik_solutions", "must be in [1, 1000000]");
    spec.nearestIkSolutions = static_cast<int>(v);
  }
  return spec;
}

YAML::Node loadYamlFile(const std::string& path) {
  return YamlReader(path).load(readTextFile(path, "environment file"));
}

/// The moveit environment file at `path`, with its scene and request replaced when given.
std::unique_ptr<Environment> loadMoveItProblem(const std::string& path, const std::string& scene,
                                               const std::string& request,
                                               const std::string& name) {
  const YAML::Node root = loadYamlFile(path);
  try {
    if (!root.IsMap() || kYaml.readScalar(root["type"], "type") != "moveit") {
      throw Error("expected an environment file of type moveit");
    }
    MoveItProblemSpec spec = readMoveItSpec(root, fs::path(path).parent_path(), path);
    if (!scene.empty()) spec.scene = scene;
    if (!request.empty()) spec.request = request;
    if (!name.empty()) spec.name = name;
    std::unique_ptr<Environment> env = makeMoveItEnvironment(spec);
    env->source = spec.request.empty() ? path : spec.request;
    return env;
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
}

void addFileEnvironment(Registries& registries, const std::string& name, const std::string& file,
                        const std::string& description) {
  registries.environments.add({name, description, {}, [file](const Params&) {
                                 return loadRobotEnvironmentFile(
                                     (fs::path(robotDataDirectory()) / file).string());
                               }});
}

}  // namespace

std::string robotDataDirectory() {
  if (const char* env = std::getenv("LESPLAN_ROBOT_DATA"); env && *env) return env;
  const std::string source = LESPLAN_ROBOT_SOURCE_DATA_DIR;
  if (!source.empty() && fs::is_directory(source)) return source;
  return LESPLAN_ROBOT_INSTALL_DATA_DIR;
}

std::unique_ptr<Environment> parseRobotEnvironmentYaml(const std::string& text,
                                                       const std::string& source) {
  try {
    const YAML::Node root = kYaml.load(text);
    if (!root.IsMap()) throw Error("expected a YAML map");
    const fs::path dir = fs::path(source).parent_path();
    const std::string type = kYaml.readScalar(root["type"], "type");
    if (type == "moveit") {
      std::unique_ptr<Environment> env = makeMoveItEnvironment(readMoveItSpec(root, dir, source));
      env->source = source;
      return env;
    }
    State lower, upper;
    std::unique_ptr<WorldGeometry> geometry;
    if (type == "robot") {
      geometry = loadRobotWorld(root, dir, lower, upper);
    } else if (type == "point") {
      geometry = loadPointWorld(root, lower, upper);
    } else {
      throw Error("unknown type '" + type + "' (known: moveit, robot, point)");
    }
    RealVectorSpace space(lower, upper);
    const State start = kYaml.readVector(root["start"], "start");
    State goal;
    double tolerance = 0;
    readGoal(root["goal"], goal, tolerance);
    const int d = space.dimension();
    auto env = std::make_unique<Environment>(Environment{
        root["name"] ? kYaml.readScalar(root["name"], "name") : fs::path(source).stem().string(),
        Problem{std::move(space), start, std::make_unique<GoalState>(goal, tolerance),
                std::make_unique<PathLengthObjective>(d)},
        positive(root, "eta"),
        root["collision"] ? kYaml.readScalar(root["collision"], "collision")
                          : std::string(type == "robot" ? "bullet" : "cgal"),
        std::move(geometry)});
    env->problem.validate();
    env->source = source;
    return env;
  } catch (const Error& e) {
    throw Error(source + ": " + e.what());
  }
}

std::unique_ptr<Environment> loadRobotEnvironmentFile(const std::string& path) {
  return parseRobotEnvironmentYaml(readTextFile(path, "environment file"), path);
}

void registerRobotEnvironments(Registries& registries) {
  addFileEnvironment(registries, "panda-shelf", "panda-shelf.yaml",
                     "Franka Panda 7-DOF among a four-shelf bookcase; path length in joint space "
                     "(LES paper)");
  addFileEnvironment(registries, "baxter-pillar", "baxter-pillar.yaml",
                     "Baxter 14-DOF (both arms) around a pillar; path length in joint space "
                     "(LES paper)");
  addFileEnvironment(registries, "panda-shelf-spheres", "panda-shelf-spheres.yaml",
                     "panda-shelf with the Panda as 67 spheres (panda-spheres.urdf) and the "
                     "spheres collision backend; start moved 0.20 rad to be valid for them");
  addFileEnvironment(registries, "baxter-pillar-spheres", "baxter-pillar-spheres.yaml",
                     "baxter-pillar with the Baxter as 79 spheres (baxter-spheres.urdf) and the "
                     "spheres collision backend");
  addFileEnvironment(registries, "boxes-2d", "boxes-2d.yaml",
                     "point robot in [-5, 5]^2 among boxes, start (0, 0), goal (0, 4)");
  registries.environments.add(
      {"scene-file",
       "an environment from a YAML file (robot URDF + scene, or point world)",
       {{"path", ParamType::kString, std::string(""), "environment YAML file"}},
       [](const Params& p) {
         const std::string& path = p.getString("path");
         if (path.empty()) throw Error("environment 'scene-file' needs path=FILE.yaml");
         return loadRobotEnvironmentFile(path);
       }});
  registries.environments.add(
      {"moveit-problem",
       "one MoveIt problem: a `type: moveit` environment file with its scene and request "
       "replaced (what problem sets expand to)",
       {{"file", ParamType::kString, std::string(""), "the moveit environment file"},
        {"scene", ParamType::kString, std::string(""), "moveit_msgs/PlanningScene YAML"},
        {"request", ParamType::kString, std::string(""), "moveit_msgs/MotionPlanRequest YAML"},
        {"name", ParamType::kString, std::string(""), "the environment's name"}},
       [](const Params& p) {
         const std::string& file = p.getString("file");
         if (file.empty()) throw Error("environment 'moveit-problem' needs file=FILE.yaml");
         return loadMoveItProblem(file, p.getString("scene"), p.getString("request"),
                                  p.getString("name"));
       }});
}

}  // namespace lesplan
