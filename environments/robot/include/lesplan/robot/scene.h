#pragma once
/// @file scene.h
/// Static obstacles of a robot's workspace, read from YAML.

#include <string>
#include <vector>

#include "lesplan/robot/robot_model.h"

namespace lesplan {

/// One obstacle: a primitive whose `origin` is its pose in the world (robot root) frame.
struct Obstacle {
  std::string name;
  CollisionPrimitive shape;
};

/// Points with a radius each (a sensor's point cloud, or voxels): the union of the balls.
struct PointCloud {
  std::string name;
  std::vector<Eigen::Vector3d> points;  ///< world frame
  std::vector<double> radii;            ///< one per point, > 0
};

/// The obstacles of a scene. YAML format (metres, radians; `centre` or `center`):
/// ```
/// obstacles:
///   - {name: shelf, type: box, size: [sx, sy, sz], centre: [x, y, z], rpy: [r, p, y]}
///   - {type: sphere, radius: r, centre: [x, y, z]}
///   - {type: cylinder, radius: r, length: l, centre: [x, y, z], rpy: [...]}   # axis = local z
///   - {type: capsule, radius: r, length: l, centre: [...], rpy: [...]}  # segment along local z
///   - {type: mesh, file: part.stl, scale: [1, 1, 1], centre: [...], rpy: [...]}  # convex hulls
///   - {name: cloud, type: points, radius: r, points: [[x, y, z], [x, y, z, r_i], ...]}
///   - {name: scan, type: points, radius: r, file: cloud.ply, centre: [...], rpy: [...]}
/// ```
/// `rpy` is optional (URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)); mesh and point-cloud
/// paths are relative to the scene file. A mesh (.stl, .obj, .dae: see readMeshParts) gives one
/// convex-hull obstacle per part, named "<name>[i]" when there are several. A capsule is the
/// points within `radius` of the segment of length `length` along its local z axis, centred at
/// `centre`. The entry name defaults to "obstacle <index>".
///
/// `type: points` gives a PointCloud (Scene::pointClouds, not an obstacle): exactly one of inline
/// `points` or a `file` (.xyz/.txt or .ply: see readPointCloudFile), whose points are moved by the
/// optional `centre` and `rpy` (file frame to world). A point's own radius (a 4th number inline or
/// in .xyz, a `radius` vertex property in PLY) overrides the entry's `radius`, which is then
/// optional; every coordinate and radius must be finite and every radius > 0. An empty cloud is
/// valid. Unknown keys (at the top level and in every entry) are errors listing the valid ones;
/// every number must be finite, and sizes and coordinates at most kMaxGeometryMagnitude.
struct Scene {
  std::vector<Obstacle> obstacles;
  std::vector<PointCloud> pointClouds;

  /// Reads a scene file; throws Error naming the file and the offending entry.
  static Scene fromYamlFile(const std::string& path);
  /// Parses YAML text; relative mesh paths are resolved against baseDir.
  static Scene fromYamlString(const std::string& text, const std::string& baseDir = ".");
};

}  // namespace lesplan
