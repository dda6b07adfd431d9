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
///   - {type: mesh, file: part.stl, scale: [1, 1, 1], centre: [...], rpy: [...]}  # convex hulls
/// ```
/// `rpy` is optional (URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)); mesh paths are relative
/// to the scene file. A mesh (.stl, .obj, .dae: see readMeshParts) gives one convex-hull obstacle
/// per part, named "<name>[i]" when there are several.
struct Scene {
  std::vector<Obstacle> obstacles;
  std::vector<PointCloud> pointClouds;

  /// Reads a scene file; throws Error naming the file and the offending entry.
  static Scene fromYamlFile(const std::string& path);
  /// Parses YAML text; relative mesh paths are resolved against baseDir.
  static Scene fromYamlString(const std::string& text, const std::string& baseDir = ".");
};

}  // namespace lesplan
