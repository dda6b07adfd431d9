#include "bench_lib/problem_generator.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <optional>

#include "bench_lib/csv_text.h"
#include "bench_lib/write_file_atomically.h"
#include "lesplan/collision/bullet_collision_checker.h"
#include "lesplan/collision/sphere_collision_checker.h"
#include "lesplan/core/rng.h"
#include "lesplan/robot/moveit_environment.h"
#include "lesplan/robot/package_resolver.h"
#include "lesplan/robot/robot_world.h"
#include "lesplan/robot/srdf.h"

namespace lesplan::bench {
namespace {

namespace fs = std::filesystem;

constexpr double kBoard = 0.02;      // shelf boards, walls and back panel
constexpr double kTableTop = 0.04;   // table top thickness
constexpr double kLeg = 0.04;        // table leg section
constexpr double kBoxWall = 0.01;    // walls and bottom of the open box
constexpr double kTolerance = 1e-3;  // goal joint tolerance, as MotionBenchMaker writes

/// A primitive posed in its object's frame by a translation and a turn about z.
struct Shape {
  std::string type;  ///< box, cylinder or sphere
  std::vector<double> dimensions;
  Eigen::Vector3d position;
  double yaw = 0.0;
};

/// A moveit_msgs/CollisionObject posed in the root frame by a translation and a turn about z.
struct SceneObject {
  std::string id;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double yaw = 0.0;
  std::vector<Shape> shapes;
};

/// One drawn scene and the regions of its states.
struct ScenarioDraw {
  std::vector<SceneObject> objects;
  TargetRegion goal;
  std::optional<TargetRegion> start;
};

/// A table of the `box`, `table-pick` and `table-under` scenarios.
struct Table {
  Eigen::Isometry3d frame;  ///< floor below the top's centre, x away from the base
  double bearing = 0.0;
  double length = 0.0;
  double width = 0.0;
  double top = 0.0;  ///< height of the top surface
};

/// Uniform in [a, b], rounded to 1e-4 (the scenario dimensions and poses).
double draw(Rng& rng, double a, double b) { return std::round(rng.uniform(a, b) * 1e4) / 1e4; }

Eigen::Isometry3d posed(const Eigen::Vector3d& position, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(position);
  t.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return t;
}

Shape box(double sx, double sy, double sz, const Eigen::Vector3d& at, double yaw = 0.0) {
  return {"box", {sx, sy, sz}, at, yaw};
}

/// The table object; its frame, sizes and top height in `table`.
SceneObject drawTable(Rng& rng, double topLow, double topHigh, Table& table) {
  const double distance = draw(rng, 0.55, 0.75);
  table.bearing = draw(rng, -0.6, 0.6);
  table.length = draw(rng, 0.5, 0.7);
  table.width = draw(rng, 0.8, 1.2);
  table.top = draw(rng, topLow, topHigh);
  table.frame =
      posed(distance * Eigen::Vector3d(std::cos(table.bearing), std::sin(table.bearing), 0.0),
            table.bearing);
  SceneObject t{"table", table.frame, table.bearing, {}};
  const double legHeight = table.top - kTableTop;
  t.shapes.push_back(
      box(table.length, table.width, kTableTop, {0.0, 0.0, table.top - 0.5 * kTableTop}));
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const Eigen::Vector3d at(sx * (0.5 * table.length - 0.5 * kLeg),
                               sy * (0.5 * table.width - 0.5 * kLeg), 0.5 * legHeight);
      t.shapes.push_back(box(kLeg, kLeg, legHeight, at));
    }
  }
  return t;
}

TargetRegion region(const Eigen::Isometry3d& frame, const Eigen::Vector3d& lower,
                    const Eigen::Vector3d& upper) {
  return {frame, lower, upper};
}

ScenarioDraw drawShelf(Rng& rng) {
  const double distance = draw(rng, 0.45, 0.6), bearing = draw(rng, -0.6, 0.6);
  const double depth = draw(rng, 0.3, 0.4), width = draw(rng, 0.8, 1.1);
  const int boards = static_cast<int>(rng.uniformInt(3, 4));
  const double lowest = draw(rng, 0.1, 0.3), spacing = draw(rng, 0.3, 0.4);
  const Eigen::Isometry3d frame =
      posed(distance * Eigen::Vector3d(std::cos(bearing), std::sin(bearing), 0.0), bearing);
  SceneObject shelf{"shelf", frame, bearing, {}};
  for (int i = 0; i < boards; ++i) {
    shelf.shapes.push_back(box(depth, width, kBoard, {0.5 * depth, 0.0, lowest + i * spacing}));
  }
  const double height = lowest + (boards - 1) * spacing + 0.5 * kBoard;
  for (const double side : {-1.0, 1.0}) {
    shelf.shapes.push_back(
        box(depth, kBoard, height, {0.5 * depth, side * 0.5 * (width + kBoard), 0.5 * height}));
  }
  shelf.shapes.push_back(
      box(kBoard, width + 2 * kBoard, height, {depth + 0.5 * kBoard, 0.0, 0.5 * height}));
  int reachable = 0;  // compartments whose middle is below 1 m: 0 .. reachable-1
  while (reachable < boards - 1 && lowest + (reachable + 0.5) * spacing < 1.0) ++reachable;
  const int k = static_cast<int>(rng.uniformIndex(static_cast<std::uint64_t>(reachable)));
  const double floor = lowest + k * spacing + 0.5 * kBoard;
  const double ceiling = lowest + (k + 1) * spacing - 0.5 * kBoard;
  ScenarioDraw out{{shelf}, {}, std::nullopt};
  out.goal = region(frame, {0.05, -0.5 * width + 0.1, floor + 0.08},
                    {0.75 * depth, 0.5 * width - 0.1, ceiling - 0.08});
  return out;
}

/// `count` offsets along a cage side of half-width a, 0.1 from its corners.
std::vector<double> offsets(Rng& rng, double a, int count) {
  std::vector<double> out;
  for (int i = 0; i < count; ++i) out.push_back(draw(rng, -a + 0.1, a - 0.1));
  return out;
}

ScenarioDraw drawCage(Rng& rng) {
  const double a = draw(rng, 0.55, 0.75), h = draw(rng, 0.9, 1.2);
  const double yaw = draw(rng, 0.0, 0.5 * std::numbers::pi), t = draw(rng, 0.02, 0.04);
  const Eigen::Isometry3d frame = posed(Eigen::Vector3d::Zero(), yaw);
  SceneObject cage{"cage", frame, yaw, {}};
  // Each side is a face x = +-a or y = +-a; `along` gives a point of the side at offset u.
  for (int face = 0; face < 4; ++face) {
    const double s = face % 2 == 0 ? 1.0 : -1.0;
    const bool xFace = face < 2;
    auto along = [&](double u, double z) {
      return xFace ? Eigen::Vector3d(s * a, u, z) : Eigen::Vector3d(u, s * a, z);
    };
    std::vector<double> posts = offsets(rng, a, static_cast<int>(rng.uniformInt(1, 2)));
    // One corner per face, (a, -a), (-a, a), (a, a), (-a, -a): the four faces cover the four.
    posts.push_back(xFace ? -s * a : s * a);
    for (const double u : posts) cage.shapes.push_back(box(t, t, h, along(u, 0.5 * h)));
    const int rails = static_cast<int>(rng.uniformInt(1, 2));
    for (int r = 0; r < rails; ++r) {
      const double z = draw(rng, 0.2, h - 0.2);
      cage.shapes.push_back(xFace ? box(t, 2 * a, t, along(0.0, z))
                                  : box(2 * a, t, t, along(0.0, z)));
    }
    cage.shapes.push_back(xFace ? box(t, 2 * a, t, along(0.0, h))
                                : box(2 * a, t, t, along(0.0, h)));
  }
  for (int direction = 0; direction < 2; ++direction) {
    for (const double u : offsets(rng, a, static_cast<int>(rng.uniformInt(1, 2)))) {
      cage.shapes.push_back(direction == 0 ? box(2 * a, t, t, {0.0, u, h})
                                           : box(t, 2 * a, t, {u, 0.0, h}));
    }
  }
  const double inset = 0.5 * t + 0.05;
  const TargetRegion inside =
      region(frame, {-a + inset, -a + inset, 0.05}, {a - inset, a - inset, h - inset});
  return {{cage}, inside, inside};
}

ScenarioDraw drawBox(Rng& rng) {
  Table table;
  SceneObject t = drawTable(rng, 0.1, 0.3, table);
  const double bx = draw(rng, 0.2, 0.35), by = draw(rng, 0.25, 0.4), bh = draw(rng, 0.15, 0.25);
  const double cx = draw(rng, -0.5 * table.length + 0.2, 0.05), cy = draw(rng, -0.25, 0.25);
  const double yaw = draw(rng, -0.8, 0.8);
  const Eigen::Isometry3d frame = table.frame * posed({cx, cy, table.top}, yaw);
  SceneObject b{"box", frame, table.bearing + yaw, {}};
  b.shapes.push_back(box(bx, by, kBoxWall, {0.0, 0.0, 0.5 * kBoxWall}));
  for (const double s : {-1.0, 1.0}) {
    b.shapes.push_back(box(bx, kBoxWall, bh, {0.0, s * 0.5 * (by - kBoxWall), 0.5 * bh}));
    b.shapes.push_back(
        box(kBoxWall, by - 2 * kBoxWall, bh, {s * 0.5 * (bx - kBoxWall), 0.0, 0.5 * bh}));
  }
  const double inset = kBoxWall + 0.03;
  ScenarioDraw out{{t, b}, {}, std::nullopt};
  out.goal = region(frame, {-0.5 * bx + inset, -0.5 * by + inset, kBoxWall + 0.02},
                    {0.5 * bx - inset, 0.5 * by - inset, bh});
  return out;
}

/// One clutter object standing on the table top at a uniform point 0.05 inside its edges.
Shape drawClutter(Rng& rng, const Table& table) {
  const double x = draw(rng, -0.5 * table.length + 0.05, 0.5 * table.length - 0.05);
  const double y = draw(rng, -0.5 * table.width + 0.05, 0.5 * table.width - 0.05);
  const double yaw = draw(rng, 0.0, std::numbers::pi);
  switch (rng.uniformIndex(3)) {
    case 0: {
      const double sx = draw(rng, 0.04, 0.12), sy = draw(rng, 0.04, 0.12);
      const double sz = draw(rng, 0.04, 0.12);
      return box(sx, sy, sz, {x, y, table.top + 0.5 * sz}, yaw);
    }
    case 1: {
      const double r = draw(rng, 0.02, 0.05), h = draw(rng, 0.06, 0.2);
      return {"cylinder", {h, r}, {x, y, table.top + 0.5 * h}, yaw};
    }
    default: {
      const double r = draw(rng, 0.03, 0.06);
      return {"sphere", {r}, {x, y, table.top + r}, 0.0};
    }
  }
}

ScenarioDraw drawTablePick(Rng& rng) {
  Table table;
  SceneObject t = drawTable(rng, 0.1, 0.3, table);
  SceneObject clutter{"clutter", table.frame, table.bearing, {}};
  const int n = static_cast<int>(rng.uniformInt(4, 8));
  for (int i = 0; i < n; ++i) clutter.shapes.push_back(drawClutter(rng, table));
  ScenarioDraw out{{t, clutter}, {}, std::nullopt};
  const double hx = 0.5 * table.length - 0.05, hy = 0.5 * table.width - 0.05;
  out.goal = region(table.frame, {-hx, -hy, table.top + 0.06}, {hx, hy, table.top + 0.2});
  return out;
}

ScenarioDraw drawTableUnder(Rng& rng) {
  Table table;
  SceneObject t = drawTable(rng, 0.45, 0.6, table);
  ScenarioDraw out{{t}, {}, std::nullopt};
  const double hx = 0.5 * table.length - 0.05, hy = 0.5 * table.width - 0.05;
  out.goal = region(table.frame, {-hx, -hy, 0.05}, {hx, hy, table.top - kTableTop - 0.05});
  return out;
}

ScenarioDraw drawScenario(const std::string& scenario, Rng& rng) {
  if (scenario == "shelf") return drawShelf(rng);
  if (scenario == "cage") return drawCage(rng);
  if (scenario == "box") return drawBox(rng);
  if (scenario == "table-pick") return drawTablePick(rng);
  return drawTableUnder(rng);
}

// ---- YAML text ---------------------------------------------------------------------------------

/// A number as written: at most 10 significant digits (nanometres at these scales; joint values
/// are rounded to 1e-6 rad, so they read back exactly), no negative zero.
std::string generatorNum(double x) {
  if (std::abs(x) < 5e-13) return "0";
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 10).ptr;
  return std::string(buf, end);
}

std::string list(const std::vector<double>& values) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + generatorNum(values[i]);
  return s + "]";
}

std::string pose(const Eigen::Vector3d& p, double yaw) {
  return "{position: " + list({p.x(), p.y(), p.z()}) +
         ", orientation: " + list({0.0, 0.0, std::sin(0.5 * yaw), std::cos(0.5 * yaw)}) + "}";
}

std::vector<double> values(const State& q) { return {q.data(), q.data() + q.size()}; }

std::string jointState(const std::vector<std::string>& joints, const State& q,
                       const std::string& indent) {
  return indent + "joint_state:\n" + indent + "  name: " + bench::yamlList(joints) + "\n" + indent +
         "  position: " + list(values(q)) + "\n";
}

/// The scene's text; `robotState` (optional) becomes robot_state.
std::string sceneText(const std::string& header, const std::string& name,
                      const std::string& robotName, const ScenarioDraw& scene,
                      const std::vector<std::string>& joints, const State* robotState) {
  std::string s = header + "name: " + bench::yamlScalar(name) +
                  "\nrobot_model_name: " + bench::yamlScalar(robotName) + "\n";
  if (robotState) s += "robot_state:\n" + jointState(joints, *robotState, "  ");
  s += "world:\n  collision_objects:\n";
  for (const SceneObject& o : scene.objects) {
    s += "    - id: " + bench::yamlScalar(o.id) + "\n      header: {frame_id: world}\n";
    s += "      pose: " + pose(o.pose.translation(), o.yaw) + "\n      primitives:\n";
    for (const Shape& p : o.shapes) {
      s += "        - {type: " + p.type + ", dimensions: " + list(p.dimensions) + "}\n";
    }
    s += "      primitive_poses:\n";
    for (const Shape& p : o.shapes) s += "        - " + pose(p.position, p.yaw) + "\n";
    s += "      operation: 0\n";
  }
  return s;
}

std::string requestText(const std::string& header, const std::string& group,
                        const std::vector<std::string>& joints, const State& start,
                        const State& goal) {
  std::string s = header + "group_name: " + bench::yamlScalar(group) +
                  "\nallowed_planning_time: 10\nnum_planning_attempts: 1\nstart_state:\n" +
                  jointState(joints, start, "  ") + "goal_constraints:\n  - joint_constraints:\n";
  for (std::size_t i = 0; i < joints.size(); ++i) {
    s += "      - {joint_name: " + bench::yamlScalar(joints[i]) +
         ", position: " + generatorNum(goal[static_cast<Eigen::Index>(i)]) +
         ", tolerance_above: " + generatorNum(kTolerance) +
         ", tolerance_below: " + generatorNum(kTolerance) + ", weight: 1}\n";
  }
  return s +
         "    position_constraints: []\n    orientation_constraints: []\n"
         "    visibility_constraints: []\n";
}

/// A request whose goal is the pose of link `hand` (root frame, 'world'): its origin within a
/// sphere of radius kPosePositionTolerance, its orientation within kPoseAngleTolerance per XYZ
/// Euler angle (the constraints MoveIt's constructGoalConstraints builds).
std::string poseRequestText(const std::string& header, const std::string& group,
                            const std::vector<std::string>& joints, const State& start,
                            const std::string& hand, const Eigen::Isometry3d& goal) {
  const Eigen::Quaterniond q(goal.linear());
  const Eigen::Vector3d p = goal.translation();
  const std::string frame = "header: {frame_id: world}, link_name: " + bench::yamlScalar(hand);
  return header + "group_name: " + bench::yamlScalar(group) +
         "\nallowed_planning_time: 10\nnum_planning_attempts: 1\nstart_state:\n" +
         jointState(joints, start, "  ") +
         "goal_constraints:\n  - joint_constraints: []\n    position_constraints:\n      - {" +
         frame + ",\n         constraint_region: {primitives: [{type: 2, dimensions: [" +
         generatorNum(kPosePositionTolerance) +
         "]}],\n           primitive_poses: [{position: " + list({p.x(), p.y(), p.z()}) +
         "}]}, weight: 1}\n    orientation_constraints:\n      - {" + frame +
         ",\n         orientation: " + list({q.x(), q.y(), q.z(), q.w()}) +
         ",\n         absolute_x_axis_tolerance: " + generatorNum(kPoseAngleTolerance) +
         ", absolute_y_axis_tolerance: " + generatorNum(kPoseAngleTolerance) +
         ",\n         absolute_z_axis_tolerance: " + generatorNum(kPoseAngleTolerance) +
         ", parameterization: 0, weight: 1}\n    visibility_constraints: []\n";
}

// ---- checking ----------------------------------------------------------------------------------

/// A scratch file for the scene being checked: created exclusively (mkstemps: a unique name, mode
/// 0600, never an existing file or a symlink planted there) and written through its descriptor;
/// removed on destruction.
class ScratchFile {
 public:
  ScratchFile() {
    std::string name =
        (fs::temp_directory_path() / "lesplan-generate-problems-XXXXXX-scene.yaml").string();
    fd_ = ::mkstemps(name.data(), static_cast<int>(std::strlen("-scene.yaml")));
    if (fd_ < 0) {
      throw Error("cannot create a scratch scene in '" + fs::temp_directory_path().string() +
                  "': " + std::strerror(errno));
    }
    path_ = name;
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  ~ScratchFile() {
    ::close(fd_);
    std::error_code ignored;
    fs::remove(path_, ignored);
  }
  [[nodiscard]] const fs::path& path() const { return path_; }
  void write(const std::string& text) const {
    bool ok = ::ftruncate(fd_, 0) == 0;
    for (std::size_t done = 0; ok && done < text.size();) {
      const ssize_t n =
          ::pwrite(fd_, text.data() + done, text.size() - done, static_cast<off_t>(done));
      ok = n > 0;
      if (ok) done += static_cast<std::size_t>(n);
    }
    if (!ok) throw Error("cannot write the scratch scene '" + path_.string() + "'");
  }

 private:
  fs::path path_;
  int fd_ = -1;
};

/// The robot as the problems see it: the group's joints, limits and the hand link.
struct RobotInfo {
  std::string name;
  std::vector<std::string> joints;
  State lower, upper;
  int hand = -1;
};

RobotInfo robotInfo(const ProblemGeneratorOptions& o) {
  const PackageResolver resolver(o.packagePaths);
  const RobotModel full =
      RobotModel::loadUrdfFile(resolver.resolve(o.urdf, "."), UrdfLoadOptions{o.packagePaths});
  const Srdf srdf = Srdf::fromFile(resolver.resolve(o.srdf, "."));
  for (const std::string& w : srdf.validate(full)) {
    std::fprintf(stderr, "lesplan: warning: %s\n", w.c_str());
  }
  RobotInfo info;
  info.joints = srdf.groupJoints(o.group, full);
  const RobotModel robot = full.withActiveJoints(info.joints);
  info.name = robot.name();
  info.lower = robot.lower();
  info.upper = robot.upper();
  info.hand = robot.linkIndex(o.hand);
  return info;
}

/// The scene's world as makeMoveItEnvironment builds it, with a Bullet checker and a spheres
/// checker (its spheres generated from the link volumes, conservative) on it: a state is valid
/// when both find it free, so the problems suit either backend.
class CheckedWorld {
 public:
  CheckedWorld(const ProblemGeneratorOptions& o, const RobotInfo& info,
               const std::string& scenePath) {
    MoveItProblemSpec spec;
    spec.urdf = o.urdf;
    spec.srdf = o.srdf;
    spec.group = o.group;
    spec.scene = scenePath;
    spec.packagePaths = o.packagePaths;
    spec.collision = "bullet";
    // No request: start and goal are placeholders (the limits' middle); the drawn states are
    // checked by this class.
    const State middle = 0.5 * (info.lower + info.upper);
    spec.start.values = values(middle);
    spec.goal.values = spec.start.values;
    env_ = makeMoveItEnvironment(spec);
    world_ = dynamic_cast<const RobotWorld*>(env_->geometry.get());
    if (world_ == nullptr) throw Error("the moveit environment has no robot world");
    checker_ = std::make_unique<BulletCollisionChecker>(*world_, world_->resolution());
    spheres_ = std::make_unique<SphereCollisionChecker>(*world_);
    poses_.resize(static_cast<std::size_t>(world_->robot().numLinks()));
  }

  /// The root-frame pose of link `link` at q.
  Eigen::Isometry3d linkPose(const State& q, int link) {
    world_->robot().forwardKinematics(q, poses_);
    return poses_[static_cast<std::size_t>(link)];
  }
  Eigen::Vector3d linkPosition(const State& q, int link) { return linkPose(q, link).translation(); }
  bool valid(const State& q) { return checker_->isValid(q) && spheres_->isValid(q); }
  bool validMotion(const State& a, const State& b) { return checker_->isValidMotion(a, b); }

 private:
  std::unique_ptr<Environment> env_;
  const RobotWorld* world_ = nullptr;
  std::unique_ptr<BulletCollisionChecker> checker_;
  std::unique_ptr<SphereCollisionChecker> spheres_;
  std::vector<Eigen::Isometry3d> poses_;
};

/// A uniform state within the limits, each value rounded to 1e-6 (kept within the limits).
State drawState(Rng& rng, const RobotInfo& info) {
  State q(info.lower.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double x = std::round(rng.uniform(info.lower[i], info.upper[i]) * 1e6) / 1e6;
    q[i] = std::clamp(x, info.lower[i], info.upper[i]);
  }
  return q;
}

/// A valid state with the hand in `target` (when given), or nullopt after `draws` draws.
std::optional<State> sampleState(Rng& rng, const RobotInfo& info, CheckedWorld& world,
                                 const std::optional<TargetRegion>& target, int draws) {
  for (int i = 0; i < draws; ++i) {
    State q = drawState(rng, info);
    if (target && !target->contains(world.linkPosition(q, info.hand))) continue;
    if (world.valid(q)) return q;
  }
  return std::nullopt;
}

std::string problemId(int index) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04d", index);
  return buf;
}

std::string header(const ProblemGeneratorOptions& o, const std::string& id,
                   const GeneratedProblem& p) {
  std::string s = "# " + o.scenario + " problem " + id + " of `" + generatingCommand(o) +
                  "`\n# (problem seed " + std::to_string(problemSeed(o.seed, std::stoi(id))) +
                  ", scene draw " + std::to_string(p.sceneDraws) + ").\n# Goal region of " +
                  o.hand + ": " + p.goalRegion.describe() + "\n";
  if (p.hasStartRegion) s += "# Start region of " + o.hand + ": " + p.startRegion.describe() + "\n";
  return s;
}

/// Problem `index`: scenes drawn until one has a start, and a goal whose straight segment from
/// the start collides.
GeneratedProblem generateOne(const ProblemGeneratorOptions& o, const RobotInfo& info,
                             const ScratchFile& scratch, int index) {
  Rng rng(problemSeed(o.seed, index));
  const std::string id = problemId(index);
  for (int draw = 1; draw <= o.maxSceneDraws; ++draw) {
    const ScenarioDraw scene = drawScenario(o.scenario, rng);
    scratch.write(sceneText("", o.scenario + "_" + id, info.name, scene, info.joints, nullptr));
    CheckedWorld world(o, info, scratch.path().string());
    const std::optional<State> start = sampleState(rng, info, world, scene.start, o.maxStateDraws);
    if (!start) continue;
    for (int g = 0; g < o.maxGoalDraws; ++g) {
      const std::optional<State> goal = sampleState(rng, info, world, scene.goal, o.maxStateDraws);
      if (!goal) break;
      if (world.validMotion(*start, *goal)) continue;
      GeneratedProblem p{
          id,  "", "", scene.goal, scene.start.has_value(), scene.start.value_or(TargetRegion{}),
          draw};
      const std::string h = header(o, id, p);
      p.sceneYaml = sceneText(h, o.scenario + "_" + id, info.name, scene, info.joints, &*start);
      p.requestYaml = o.goal == "pose" ? poseRequestText(h, o.group, info.joints, *start, o.hand,
                                                         world.linkPose(*goal, info.hand))
                                       : requestText(h, o.group, info.joints, *start, *goal);
      return p;
    }
  }
  throw Error("scenario '" + o.scenario + "': problem " + id + ": no valid start and goal in " +
              std::to_string(o.maxSceneDraws) + " scenes (" + std::to_string(o.maxStateDraws) +
              " joint draws per state, " + std::to_string(o.maxGoalDraws) +
              " goals per start) with the hand link '" + o.hand + "'");
}

void checkOptions(const ProblemGeneratorOptions& o) {
  const auto& all = problemScenarios();
  if (std::find(all.begin(), all.end(), o.scenario) == all.end()) {
    std::string known;
    for (const std::string& s : all) known += (known.empty() ? "" : ", ") + s;
    throw Error("unknown scenario '" + o.scenario + "' (known: " + known + ")");
  }
  if (o.goal != "joint" && o.goal != "pose") {
    throw Error("unknown goal kind '" + o.goal + "' (known: joint, pose)");
  }
  if (o.count < 1) throw Error("--count must be >= 1 (got " + std::to_string(o.count) + ")");
  if (o.count > 9999) throw Error("--count must be <= 9999 (4-digit problem numbers)");
  if (o.maxSceneDraws < 1 || o.maxStateDraws < 1 || o.maxGoalDraws < 1) {
    throw Error("attempt caps must be >= 1");
  }
}

std::string readme(const ProblemGeneratorOptions& o, const std::vector<GeneratedProblem>& ps) {
  std::string s = "# Problem set `" + o.scenario + "`\n\n" + std::to_string(ps.size()) +
                  " problems (sceneNNNN.yaml, a moveit_msgs/PlanningScene, and requestNNNN.yaml,"
                  " a\nmoveit_msgs/MotionPlanRequest, as MotionBenchMaker writes them) of the "
                  "scenario `" +
                  o.scenario + "`,\nseed " + std::to_string(o.seed) + ", planning group `" +
                  o.group + "`, hand link `" + o.hand + "`, written by\n\n    " +
                  generatingCommand(o) +
                  " -o DIR --urdf URDF --srdf SRDF\n\n"
                  "The scenario, its ranges and the rejection rules are documented in\n"
                  "tools/bench_lib/problem_generator.h and docs/moveit.md, \"Problems as MoveIt"
                  " writes them\".\nEach file's header comment gives its goal region.\n\n"
                  "| problem | scene draws |\n|---|---|\n";
  for (const GeneratedProblem& p : ps) {
    s += "| " + p.id + " | " + std::to_string(p.sceneDraws) + " |\n";
  }
  return s;
}

}  // namespace

bool TargetRegion::contains(const Eigen::Vector3d& point) const {
  const Eigen::Vector3d local = frame.inverse() * point;
  return (local.array() >= lower.array()).all() && (local.array() <= upper.array()).all();
}

std::string TargetRegion::describe() const {
  const Eigen::Vector3d o = frame.translation();
  const Eigen::Matrix3d r = frame.rotation();
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return "box " + list({lower.x(), lower.y(), lower.z()}) + " .. " +
         list({upper.x(), upper.y(), upper.z()}) + " in the frame at " +
         list({o.x(), o.y(), o.z()}) + " turned " + generatorNum(yaw) + " rad about z";
}

const std::vector<std::string>& problemScenarios() {
  static const std::vector<std::string> names = {"shelf", "cage", "box", "table-pick",
                                                 "table-under"};
  return names;
}

std::uint64_t problemSeed(std::uint64_t seed, int index) {
  return seed ^ (static_cast<std::uint64_t>(index) * 0x9E3779B97F4A7C15ULL);
}

std::string generatingCommand(const ProblemGeneratorOptions& o) {
  std::string s = "lesplan generate-problems --scenario " + o.scenario + " --count " +
                  std::to_string(o.count) + " --seed " + std::to_string(o.seed);
  if (o.group != "panda_arm") s += " --group " + o.group;
  if (o.hand != "panda_hand") s += " --hand " + o.hand;
  if (o.goal != "joint") s += " --goal " + o.goal;
  return s;
}

std::vector<GeneratedProblem> generateProblems(
    const ProblemGeneratorOptions& options,
    const std::function<void(const GeneratedProblem&)>& progress) {
  checkOptions(options);
  const RobotInfo info = robotInfo(options);
  const ScratchFile scratch;
  std::vector<GeneratedProblem> out;
  for (int i = 1; i <= options.count; ++i) {
    out.push_back(generateOne(options, info, scratch, i));
    if (progress) progress(out.back());
  }
  return out;
}

void writeProblemSet(const ProblemGeneratorOptions& options, const std::string& directory,
                     const std::vector<GeneratedProblem>& problems) {
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (!fs::is_directory(directory)) throw Error("cannot create directory '" + directory + "'");
  for (const GeneratedProblem& p : problems) {
    writeFileAtomically(fs::path(directory) / ("scene" + p.id + ".yaml"), p.sceneYaml);
    writeFileAtomically(fs::path(directory) / ("request" + p.id + ".yaml"), p.requestYaml);
  }
  writeFileAtomically(fs::path(directory) / "README.md", readme(options, problems));
}

}  // namespace lesplan::bench
