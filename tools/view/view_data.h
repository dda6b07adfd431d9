#pragma once
/// @file view_data.h
/// What `lesplan view` draws of one planner run, as `lesplan plan --out` writes it: the scene in
/// the world frame (scene.json) and, for robots, the robot's collision geometry with each link's
/// pose along the path from the project's forward kinematics (robot.json), so that the viewer
/// needs no URDF parser.
///
/// Poses are [x, y, z, qx, qy, qz, qw]: the position and the unit quaternion of the frame in its
/// parent (world for obstacles and links, the link for a link's geometry). A shape is
/// {"type", "pose", ...}: box {"size": full edge lengths}, sphere {"radius"}, cylinder and capsule
/// {"radius", "length"} (axis = local z), cone {"radius", "height"} (axis = local z, apex towards
/// +z, the frame at half height), mesh {"vertices": [x, y, z, ...], "triangles": [i, j, k, ...]}:
/// the convex hull of the collision mesh's vertices, which is what the collision backends check
/// against.

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lesplan/lesplan.h"
#include "lesplan/robot/robot_world.h"
#include "lesplan/robot/sphere_model.h"

namespace lesplan::view {

/// Caps that keep the data of a large run drawable; every cap applied is stated in the output
/// (the "kept" and "total" counts).
struct ViewDataLimits {
  /// Path frames: each path segment is cut into ceil(|b - a| / frameStep) equal steps (Euclidean
  /// length in configuration space); when that gives more than maxFrames frames, frameStep grows
  /// so that it does not.
  double frameStep = 0.02;
  int maxFrames = 1000;
  /// Robots: at most this many tree vertices give end-effector points (every k-th vertex, the
  /// smallest k that keeps at most this many).
  std::size_t maxTreePoints = 20000;
  /// Point clouds: at most this many points over all clouds (every k-th point of each cloud).
  std::size_t maxCloudPoints = 50000;
  /// Meshes: the hull is of at most this many of the mesh's vertices (every k-th).
  std::size_t maxMeshVertices = 4000;
};

/// The JSON of one collision primitive (see the file comment), its pose = primitive.origin.
/// A convex mesh gets the triangles of its vertices' convex hull (of every k-th vertex beyond
/// limits.maxMeshVertices, then "vertices_total" states the count); a flat mesh, which has no
/// hull, gets its vertices and no triangles.
[[nodiscard]] nlohmann::json shapeJson(const CollisionPrimitive& primitive,
                                       const ViewDataLimits& limits = {});

/// scene.json: {"format", "env", "kind" ("robot", "point" or "none"), "dimension", "lower",
/// "upper"} plus, for robot worlds, "padding", "obstacles" ([{"name", "shape"}], world frame) and
/// "point_clouds" ([{"name", "points": [x, y, z, ...], "radii", "total"}]); for point worlds,
/// "boxes" ([{"lower", "upper"}]), "polygons" ([[[x, y], ...]]) and "robot_radius" (the
/// collision backend's point_radius; 0 for a point).
[[nodiscard]] nlohmann::json sceneJson(const Environment& env, double robotRadius = 0.0,
                                       const ViewDataLimits& limits = {});

/// How the robot is drawn: its collision primitives, or the spheres of the `spheres` backend.
struct RobotGeometryChoice {
  /// Set: the robot as SphereModel::fromRobot(robot, *spheres) (what the `spheres` backend
  /// checks); unset: the links' collision primitives (what `bullet` checks).
  std::optional<SphereGenerationOptions> spheres;
};

/// The links at whose frames the path's end-effector traces are drawn: the end of each chain of
/// active joints (a link moved by an active joint with no active joint below it), followed down
/// while it has exactly one child link and that child is attached by a fixed joint (the Panda's
/// panda_link7 -> panda_hand). Indices into robot.links(), in link order.
[[nodiscard]] std::vector<int> endEffectorLinks(const RobotModel& robot);

/// The configurations the viewer animates: every waypoint of `path` and the equal steps between
/// them (see ViewDataLimits::frameStep). `waypoint[i]` is the index of the path waypoint frame i
/// is, or -1 between waypoints; `s[i]` in [0, 1] is the share of the path's length before it.
struct PathFrames {
  std::vector<State> q;
  std::vector<int> waypoint;
  std::vector<double> s;
};
[[nodiscard]] PathFrames pathFrames(const std::vector<State>& path, const ViewDataLimits& limits);

/// The resolution of robot.json's link poses, end-effector traces and tree points: each number
/// is rounded to a multiple of 1e-6 (a micrometre; 1e-6 of a unit quaternion's component), far
/// below what a picture resolves, which keeps the file and its writing small. Joint values (q)
/// are written exactly.
inline constexpr double kPoseResolution = 1e-6;

/// robot.json of a robot world: {"format", "robot", "joint_names", "geometry" ("primitives" or
/// "spheres"), "links": [{"name", "parent", "shapes"}], "end_effectors" (link indices),
/// "frames": [{"s", "waypoint", "q", "poses": one pose per link}], "waypoints",
/// "ee_traces" (per end effector, [x, y, z] per frame), "tree_points" (per end effector,
/// [x, y, z, ...] at the kept tree vertices), "tree_vertices" (total), "tree_points_kept" and
/// "solved"}. Poses are the world-frame link poses of RobotModel::forwardKinematics at each
/// frame's q, rounded to kPoseResolution. The text is compact JSON; the path's thousands of
/// poses are written directly (std::to_chars), not through a JSON document.
[[nodiscard]] std::string robotJsonText(const RobotWorld& world, const RobotGeometryChoice& choice,
                                        const std::vector<State>& path,
                                        const ConnectivityGraph& tree,
                                        const ViewDataLimits& limits = {}, bool solved = true);
/// robotJsonText parsed.
[[nodiscard]] nlohmann::json robotJson(const RobotWorld& world, const RobotGeometryChoice& choice,
                                       const std::vector<State>& path,
                                       const ConnectivityGraph& tree,
                                       const ViewDataLimits& limits = {});

/// Writes `dir`/scene.json and, for robot worlds, `dir`/robot.json for the planner's solution and
/// tree. `collision` is the backend the run used (its name and the user's parameters, which are
/// resolved against `registries`): `spheres` draws the robot as its spheres and point robots get
/// the backend's point_radius. Without a solution, robot.json has the start state as its one
/// frame and "solved": false. Returns the names of the files written.
std::vector<std::string> writeViewData(const std::filesystem::path& dir, const Environment& env,
                                       const Planner& planner, const Registries& registries,
                                       const ModuleSpec& collision);

}  // namespace lesplan::view
