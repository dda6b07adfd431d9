#pragma once
/// @file moveit_scene_limits.h
/// Private to lesplan::robot: the size caps of a MoveIt planning scene (docs/cli.md, "Limits"),
/// checked before its objects are read. A real scene has tens of objects and primitives (a
/// MotionBenchMaker scene: under 100); at the caps a scene loads in seconds, far beyond them the
/// reader and Bullet ran minutes into gigabytes.

#include <cstddef>
#include <cstdint>
#include <string>

#include "lesplan/environments/yaml_reader.h"

namespace lesplan::moveit_yaml {

struct SceneLimits {
  /// Bytes of a scene file (read and parsed as YAML whole: about 100 bytes of memory each).
  std::uintmax_t fileBytes = std::uintmax_t{32} << 20;
  /// Entries of world.collision_objects.
  std::size_t objects = 10000;
  /// Primitives and meshes over all objects.
  std::size_t shapes = 10000;
  /// Vertices and triangles over all meshes.
  std::size_t meshVertices = 1000000;
  std::size_t meshTriangles = 1000000;
};

/// Throws Error "cannot read MoveIt scene file 'PATH': N bytes; at most M" for a larger file.
void checkSceneFileSize(const std::string& path, const SceneLimits& limits = {});

/// Counts the entries of `collisionObjects` (world.collision_objects), their primitives and
/// meshes and the meshes' vertices and triangles (list sizes only, nothing is read); throws
/// reader's Error at the entry that passes a cap of `limits`, naming the count and the cap.
void checkSceneSize(const YAML::Node& collisionObjects, const YamlReader& reader,
                    const SceneLimits& limits = {});

}  // namespace lesplan::moveit_yaml
