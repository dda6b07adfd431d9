#include "moveit_scene_limits.h"

#include <filesystem>

#include "lesplan/core/types.h"

namespace lesplan::moveit_yaml {
namespace {

/// The size of `node` when it is a list, else 0.
std::size_t listSize(const YAML::Node& node) {
  return node.IsDefined() && node.IsSequence() ? node.size() : 0;
}

/// Adds `n` to `total`; throws at `at` when the sum passes `cap`.
void count(std::size_t& total, std::size_t n, std::size_t cap, const char* what,
           const YAML::Node& at, const std::string& key, const YamlReader& reader) {
  total += n;
  if (total <= cap) return;
  reader.fail(at, key, "more than the " + std::to_string(cap) + " " + what + " a scene may have");
}

}  // namespace

void checkSceneFileSize(const std::string& path, const SceneLimits& limits) {
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  if (error || bytes <= limits.fileBytes) return;  // readFile() reports what is wrong otherwise
  throw Error("cannot read MoveIt scene file '" + path + "': " + std::to_string(bytes) +
              " bytes; at most " + std::to_string(limits.fileBytes));
}

void checkSceneSize(const YAML::Node& collisionObjects, const YamlReader& reader,
                    const SceneLimits& limits) {
  const std::string listKey = "world.collision_objects";
  std::size_t objects = 0;
  std::size_t shapes = 0;
  std::size_t vertices = 0;
  std::size_t triangles = 0;
  for (std::size_t i = 0; i < listSize(collisionObjects); ++i) {
    const YAML::Node object = collisionObjects[i];
    const std::string key = YamlReader::element(listKey, i);
    count(objects, 1, limits.objects, "collision objects", object, key, reader);
    if (!object.IsMap()) continue;
    const YAML::Node meshes = object["meshes"];
    count(shapes, listSize(object["primitives"]) + listSize(meshes), limits.shapes,
          "primitives and meshes", object, key, reader);
    for (std::size_t m = 0; m < listSize(meshes); ++m) {
      if (!meshes[m].IsMap()) continue;
      const std::string meshKey = YamlReader::element(YamlReader::child(key, "meshes"), m);
      count(vertices, listSize(meshes[m]["vertices"]), limits.meshVertices, "mesh vertices",
            meshes[m], meshKey, reader);
      count(triangles, listSize(meshes[m]["triangles"]), limits.meshTriangles, "mesh triangles",
            meshes[m], meshKey, reader);
    }
  }
}

}  // namespace lesplan::moveit_yaml
