#include "view/view_data.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <string>

#include "bench_lib/write_file_atomically.h"
#include "convex_hull.h"
#include "lesplan/collision/sphere_collision_checker.h"
#include "lesplan/robot/point_world.h"

namespace lesplan::view {
namespace {

using nlohmann::json;

json poseJson(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d p = pose.translation();
  const Eigen::Quaterniond q(pose.rotation());
  return json::array({p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()});
}

json vectorJson(ConstStateRef x) { return std::vector<double>(x.data(), x.data() + x.size()); }

/// The stride that keeps at most `cap` of `n` items (every k-th, starting with the first).
std::size_t strideFor(std::size_t n, std::size_t cap) {
  return cap == 0 || n <= cap ? 1 : (n + cap - 1) / cap;
}

json meshJson(const std::vector<Eigen::Vector3d>& all, const ViewDataLimits& limits) {
  const std::size_t stride = strideFor(all.size(), limits.maxMeshVertices);
  std::vector<Eigen::Vector3d> kept;
  for (std::size_t i = 0; i < all.size(); i += stride) kept.push_back(all[i]);
  json j = {{"type", "mesh"}, {"vertices_total", all.size()}};
  json vertices = json::array();
  json triangles = json::array();
  try {
    // The hull's triangles over the vertices they use (points inside the hull are dropped).
    const ConvexHull hull = convexHull(kept);
    std::vector<int> index(hull.points.size(), -1);
    int used = 0;
    for (const auto& t : hull.triangles) {
      for (int k : t) {
        int& slot = index[static_cast<std::size_t>(k)];
        if (slot < 0) {
          slot = used++;
          const Eigen::Vector3d& p = hull.points[static_cast<std::size_t>(k)];
          vertices.insert(vertices.end(), {p.x(), p.y(), p.z()});
        }
        triangles.push_back(slot);
      }
    }
  } catch (const Error&) {
    // A flat mesh has no solid hull: its vertices are drawn as points.
    for (const Eigen::Vector3d& p : kept) vertices.insert(vertices.end(), {p.x(), p.y(), p.z()});
  }
  j["vertices"] = std::move(vertices);
  j["triangles"] = std::move(triangles);
  return j;
}

json sphereShape(const Sphere& s) {
  return {{"type", "sphere"},
          {"radius", s.radius},
          {"pose", json::array({s.centre.x(), s.centre.y(), s.centre.z(), 0.0, 0.0, 0.0, 1.0})}};
}

json robotSceneJson(const RobotWorld& world, const ViewDataLimits& limits) {
  json j;
  j["padding"] = world.padding();
  json obstacles = json::array();
  for (const Obstacle& o : world.scene().obstacles) {
    obstacles.push_back({{"name", o.name}, {"shape", shapeJson(o.shape, limits)}});
  }
  j["obstacles"] = std::move(obstacles);
  std::size_t totalPoints = 0;
  for (const PointCloud& c : world.scene().pointClouds) totalPoints += c.points.size();
  const std::size_t stride = strideFor(totalPoints, limits.maxCloudPoints);
  json clouds = json::array();
  for (const PointCloud& c : world.scene().pointClouds) {
    json points = json::array();
    json radii = json::array();
    for (std::size_t i = 0; i < c.points.size(); i += stride) {
      points.insert(points.end(), {c.points[i].x(), c.points[i].y(), c.points[i].z()});
      radii.push_back(c.radii[i]);
    }
    clouds.push_back({{"name", c.name},
                      {"points", std::move(points)},
                      {"radii", std::move(radii)},
                      {"total", c.points.size()}});
  }
  j["point_clouds"] = std::move(clouds);
  return j;
}

json pointSceneJson(const PointWorld& world, double robotRadius) {
  json j;
  json boxes = json::array();
  for (const AxisBox& b : world.boxes()) {
    boxes.push_back({{"lower", vectorJson(b.lower)}, {"upper", vectorJson(b.upper)}});
  }
  j["boxes"] = std::move(boxes);
  json polygons = json::array();
  for (const auto& poly : world.polygons()) {
    json p = json::array();
    for (const Eigen::Vector2d& v : poly) p.push_back({v.x(), v.y()});
    polygons.push_back(std::move(p));
  }
  j["polygons"] = std::move(polygons);
  j["robot_radius"] = robotRadius;
  return j;
}

/// Per link, the shapes drawn for it (link frame).
json linkShapes(const RobotModel& robot, int link, const SphereModel* spheres,
                const ViewDataLimits& limits) {
  json shapes = json::array();
  if (spheres != nullptr) {
    for (const Sphere& s : spheres->spheres(link)) shapes.push_back(sphereShape(s));
    return shapes;
  }
  for (const CollisionPrimitive& p : robot.links()[static_cast<std::size_t>(link)].collisions) {
    shapes.push_back(shapeJson(p, limits));
  }
  return shapes;
}

/// The resolved parameters of collision backend `name` with the user's `given` ones.
Params resolvedCollisionParams(const Registries& registries, const std::string& name,
                               const Params& given) {
  const auto& entry = registries.collision.entry(name);
  return resolveParams(entry.params, given, "collision '" + name + "'");
}

}  // namespace

json shapeJson(const CollisionPrimitive& p, const ViewDataLimits& limits) {
  json j;
  switch (p.type) {
    case CollisionPrimitive::Type::kBox:
      j = {{"type", "box"}, {"size", {p.size.x(), p.size.y(), p.size.z()}}};
      break;
    case CollisionPrimitive::Type::kSphere:
      j = {{"type", "sphere"}, {"radius", p.size.x()}};
      break;
    case CollisionPrimitive::Type::kCylinder:
      j = {{"type", "cylinder"}, {"radius", p.size.x()}, {"length", p.size.y()}};
      break;
    case CollisionPrimitive::Type::kCapsule:
      j = {{"type", "capsule"}, {"radius", p.size.x()}, {"length", p.size.y()}};
      break;
    case CollisionPrimitive::Type::kCone:
      j = {{"type", "cone"}, {"radius", p.size.x()}, {"height", p.size.y()}};
      break;
    case CollisionPrimitive::Type::kConvexMesh:
      j = meshJson(p.vertices, limits);
      break;
  }
  j["pose"] = poseJson(p.origin);
  return j;
}

json sceneJson(const Environment& env, double robotRadius, const ViewDataLimits& limits) {
  json j;
  j["format"] = "lesplan-scene 1";
  j["env"] = env.name;
  j["dimension"] = env.problem.space.dimension();
  j["lower"] = vectorJson(env.problem.space.lower());
  j["upper"] = vectorJson(env.problem.space.upper());
  if (const auto* robot = dynamic_cast<const RobotWorld*>(env.geometry.get())) {
    j["kind"] = "robot";
    j.update(robotSceneJson(*robot, limits));
  } else if (const auto* point = dynamic_cast<const PointWorld*>(env.geometry.get())) {
    j["kind"] = "point";
    j.update(pointSceneJson(*point, robotRadius));
  } else {
    j["kind"] = "none";
  }
  return j;
}

std::vector<int> endEffectorLinks(const RobotModel& robot) {
  const std::vector<RobotLink>& links = robot.links();
  const int n = robot.numLinks();
  std::vector<bool> activeBelow(static_cast<std::size_t>(n), false);
  std::vector<std::vector<int>> children(static_cast<std::size_t>(n));
  for (int i = n - 1; i > 0; --i) {
    const RobotLink& l = links[static_cast<std::size_t>(i)];
    if (l.parent < 0) continue;
    children[static_cast<std::size_t>(l.parent)].insert(
        children[static_cast<std::size_t>(l.parent)].begin(), i);
    if (activeBelow[static_cast<std::size_t>(i)] || l.variable >= 0) {
      activeBelow[static_cast<std::size_t>(l.parent)] = true;
    }
  }
  std::vector<int> out;
  for (int i = 0; i < n; ++i) {
    if (links[static_cast<std::size_t>(i)].variable < 0 || activeBelow[static_cast<std::size_t>(i)])
      continue;
    int link = i;
    for (;;) {
      const std::vector<int>& c = children[static_cast<std::size_t>(link)];
      if (c.size() != 1 || links[static_cast<std::size_t>(c[0])].jointType != JointType::kFixed)
        break;
      link = c[0];
    }
    out.push_back(link);
  }
  std::sort(out.begin(), out.end());
  return out;
}

PathFrames pathFrames(const std::vector<State>& path, const ViewDataLimits& limits) {
  PathFrames f;
  if (path.empty()) return f;
  std::vector<double> lengths;
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    lengths.push_back((path[i] - path[i - 1]).norm());
    total += lengths.back();
  }
  double step = limits.frameStep > 0 ? limits.frameStep : 0.02;
  const double budget = std::max(1, limits.maxFrames - static_cast<int>(path.size()));
  if (total / step > budget) step = total / budget;
  double before = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int steps = std::max(1, static_cast<int>(std::ceil(lengths[i] / step)));
    for (int k = 0; k < steps; ++k) {
      const double u = static_cast<double>(k) / steps;
      f.q.push_back(k == 0 ? path[i] : State(path[i] + u * (path[i + 1] - path[i])));
      f.waypoint.push_back(k == 0 ? static_cast<int>(i) : -1);
      f.s.push_back(total > 0 ? (before + u * lengths[i]) / total : 0.0);
    }
    before += lengths[i];
  }
  f.q.push_back(path.back());
  f.waypoint.push_back(static_cast<int>(path.size()) - 1);
  f.s.push_back(total > 0 ? 1.0 : 0.0);
  return f;
}

namespace {

/// Appends `x` in its shortest round-trip form (std::to_chars); `x` is finite.
void appendNumber(std::string& out, double x) {
  char buf[32];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

/// Writes `x` rounded to a multiple of kPoseResolution, with at most six decimals and no
/// trailing zeros (-0 is written as 0), from its integer count of micro-units; beyond 1e12 in
/// magnitude, which no pose reaches, in its shortest round-trip form instead. `out` has room for
/// 32 characters; returns the end of what was written.
char* writeRounded(char* out, double x) {
  static_assert(kPoseResolution == 1e-6);
  if (!(std::abs(x) < 1e12)) return std::to_chars(out, out + 32, x).ptr;
  long long micro = std::llround(x * 1e6);
  if (micro < 0) {
    *out++ = '-';
    micro = -micro;
  }
  out = std::to_chars(out, out + 24, micro / 1000000).ptr;
  long long fraction = micro % 1000000;
  if (fraction == 0) return out;
  char digits[6];
  for (int i = 5; i >= 0; --i, fraction /= 10) digits[i] = static_cast<char>('0' + fraction % 10);
  int length = 6;
  while (digits[length - 1] == '0') --length;
  *out++ = '.';
  return std::copy(digits, digits + length, out);
}

/// Appends `x` rounded (writeRounded).
void appendRounded(std::string& out, double x) {
  char buf[32];
  out.append(buf, writeRounded(buf, x));
}

/// Appends "[a,b,...]" of `xs` (at most 8), rounded (writeRounded), with one append.
void appendRoundedArray(std::string& out, std::initializer_list<double> xs) {
  char buf[8 * 33 + 2];
  char* end = buf;
  *end++ = '[';
  for (const double x : xs) {
    end = writeRounded(end, x);
    *end++ = ',';
  }
  end[-1] = ']';
  out.append(buf, end);
}

void appendPose(std::string& out, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d p = pose.translation();
  const Eigen::Quaterniond q(pose.rotation());
  appendRoundedArray(out, {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()});
}

/// Appends the members "frames" and "ee_traces" of robot.json, with a trailing comma, to
/// `frames`.
void appendFrameMembers(std::string& frames, const RobotModel& robot, const std::vector<int>& ees,
                        const std::vector<State>& path, const ViewDataLimits& limits) {
  std::vector<Eigen::Isometry3d> poses(static_cast<std::size_t>(robot.numLinks()));
  const PathFrames f = pathFrames(path, limits);
  frames.reserve(frames.size() + f.q.size() * (poses.size() * 80 + 200) +
                 ees.size() * f.q.size() * 32);
  frames += "\"frames\":[";
  std::vector<std::string> traces(ees.size(), "[");
  for (std::size_t i = 0; i < f.q.size(); ++i) {
    robot.forwardKinematics(f.q[i], poses);
    frames += "{\"s\":";
    appendNumber(frames, f.s[i]);
    frames += ",\"waypoint\":";
    frames += std::to_string(f.waypoint[i]);
    frames += ",\"q\":[";
    for (const double x : f.q[i]) {
      appendNumber(frames, x);
      frames += ',';
    }
    frames.back() = ']';
    frames += ",\"poses\":[";
    for (const Eigen::Isometry3d& p : poses) {
      appendPose(frames, p);
      frames += ',';
    }
    frames.back() = ']';
    frames += "},";
    for (std::size_t e = 0; e < ees.size(); ++e) {
      const Eigen::Vector3d p = poses[static_cast<std::size_t>(ees[e])].translation();
      appendRoundedArray(traces[e], {p.x(), p.y(), p.z()});
      traces[e] += ',';
    }
  }
  if (f.q.empty()) {
    frames += ']';
  } else {
    frames.back() = ']';
  }
  frames += ",\"ee_traces\":[";
  for (std::string& t : traces) {
    if (t.size() > 1) t.pop_back();
    frames += t;
    frames += "],";
  }
  if (!traces.empty()) frames.pop_back();
  frames += "],";
}

/// Appends the members "tree_points", "tree_vertices" and "tree_points_kept" of robot.json to
/// `out`.
void appendTreeMembers(std::string& out, const RobotModel& robot, const std::vector<int>& ees,
                       const ConnectivityGraph& tree, const ViewDataLimits& limits) {
  std::vector<Eigen::Isometry3d> poses(static_cast<std::size_t>(robot.numLinks()));
  const std::size_t n = tree.numVertices();
  const std::size_t stride = strideFor(n, limits.maxTreePoints);
  std::vector<std::string> points(ees.size());
  std::size_t kept = 0;
  for (std::size_t v = 0; v < n; v += stride, ++kept) {
    robot.forwardKinematics(tree.state(VertexId(static_cast<std::uint32_t>(v))), poses);
    for (std::size_t e = 0; e < ees.size(); ++e) {
      const Eigen::Vector3d p = poses[static_cast<std::size_t>(ees[e])].translation();
      for (const double x : {p.x(), p.y(), p.z()}) {
        appendRounded(points[e], x);
        points[e] += ',';
      }
    }
  }
  out += "\"tree_points\":[";
  for (std::string& p : points) {
    if (!p.empty()) p.pop_back();
    out += '[';
    out += p;
    out += "],";
  }
  if (!points.empty()) out.pop_back();
  out +=
      "],\"tree_points_kept\":" + std::to_string(kept) + ",\"tree_vertices\":" + std::to_string(n);
}

}  // namespace

std::string robotJsonText(const RobotWorld& world, const RobotGeometryChoice& choice,
                          const std::vector<State>& path, const ConnectivityGraph& tree,
                          const ViewDataLimits& limits, bool solved) {
  const RobotModel& robot = world.robot();
  std::optional<SphereModel> spheres;
  if (choice.spheres) spheres = SphereModel::fromRobot(robot, *choice.spheres);
  json j;
  j["format"] = "lesplan-robot 1";
  j["robot"] = robot.name();
  j["joint_names"] = robot.jointNames();
  j["geometry"] = spheres ? "spheres" : "primitives";
  json links = json::array();
  for (int i = 0; i < robot.numLinks(); ++i) {
    const RobotLink& l = robot.links()[static_cast<std::size_t>(i)];
    links.push_back({{"name", l.name},
                     {"parent", l.parent},
                     {"shapes", linkShapes(robot, i, spheres ? &*spheres : nullptr, limits)}});
  }
  j["links"] = std::move(links);
  const std::vector<int> ees = endEffectorLinks(robot);
  j["end_effectors"] = ees;
  j["waypoints"] = path.size();
  j["solved"] = solved;
  // The motion (thousands of poses) is written directly, the rest through nlohmann::json.
  std::string text = j.dump();
  text.back() = ',';
  appendFrameMembers(text, robot, ees, path, limits);
  appendTreeMembers(text, robot, ees, tree, limits);
  text += '}';
  return text;
}

json robotJson(const RobotWorld& world, const RobotGeometryChoice& choice,
               const std::vector<State>& path, const ConnectivityGraph& tree,
               const ViewDataLimits& limits) {
  return json::parse(robotJsonText(world, choice, path, tree, limits));
}

std::vector<std::string> writeViewData(const std::filesystem::path& dir, const Environment& env,
                                       const Planner& planner, const Registries& registries,
                                       const ModuleSpec& collision) {
  const std::string backend = collision.name.empty() ? env.defaultCollision : collision.name;
  const Params params = resolvedCollisionParams(registries, backend, collision.params);
  const double robotRadius = params.has("point_radius") ? params.getDouble("point_radius") : 0.0;
  bench::writeFileAtomically(dir / "scene.json", sceneJson(env, robotRadius).dump() + "\n");
  std::vector<std::string> written{"scene.json"};
  if (const auto* robot = dynamic_cast<const RobotWorld*>(env.geometry.get())) {
    RobotGeometryChoice choice;
    if (backend == "spheres") {
      choice.spheres = SphereCheckerOptions::paramSet().read(params).spheres;
    }
    // Without a solution the robot is drawn at its start state.
    std::vector<State> path = planner.solutionPath();
    const bool solved = !path.empty();
    if (!solved) path.push_back(env.problem.start);
    bench::writeFileAtomically(
        dir / "robot.json",
        robotJsonText(*robot, choice, path, planner.graph(), {}, solved) + "\n");
    written.push_back("robot.json");
  }
  return written;
}

}  // namespace lesplan::view
