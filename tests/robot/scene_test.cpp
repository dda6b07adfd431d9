// Scene YAML: capsules and point clouds (inline, .xyz and .ply files) and their errors.
#include "lesplan/robot/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "../test_util.h"
#include "lesplan/robot/point_cloud_file.h"
#include "moveit_scene_limits.h"

namespace lesplan {
namespace {

using testing::errorOf;
using testing::TempDir;
using testing::writeFile;

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

/// Expects `f` to throw one line containing every part.
void expectError(const std::function<void()>& f, std::initializer_list<std::string> parts) {
  const std::string msg = errorOf(f);
  ASSERT_FALSE(msg.empty()) << "no error";
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  for (const auto& p : parts) EXPECT_TRUE(contains(msg, p)) << "'" << p << "' not in: " << msg;
}

TEST(SceneCapsule, ParsedWithPose) {
  const Scene s = Scene::fromYamlString(
      "obstacles:\n  - {name: rod, type: capsule, radius: 0.05, length: 0.4, centre: [1, 2, 3], "
      "rpy: [0, 1.5707963267948966, 0]}\n");
  ASSERT_EQ(s.obstacles.size(), 1u);
  const CollisionPrimitive& c = s.obstacles[0].shape;
  EXPECT_EQ(s.obstacles[0].name, "rod");
  EXPECT_EQ(c.type, CollisionPrimitive::Type::kCapsule);
  EXPECT_EQ(c.size, Eigen::Vector3d(0.05, 0.4, 0));
  EXPECT_EQ(c.origin.translation(), Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE((c.origin.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(s.pointClouds.empty());
}

TEST(SceneCapsule, Errors) {
  expectError(
      [] {
        (void)Scene::fromYamlString(
            "obstacles:\n  - {type: capsule, radius: 0.1, length: 0, centre: [0, 0, 0]}");
      },
      {"obstacle 0.length must be > 0"});
  expectError(
      [] {
        (void)Scene::fromYamlString(
            "obstacles:\n  - {type: capsule, radius: 0.1, length: 1, centre: [0, 0, 0], "
            "size: [1, 1, 1]}");
      },
      {"obstacle 0.size: unknown key", "valid keys"});
  expectError(
      [] {
        (void)Scene::fromYamlString("obstacles:\n  - {type: capsule, radius: 0.1, length: 1}");
      },
      {"obstacle 0.centre"});
  // Every type rejects keys it does not know, and the top level too.
  for (const char* entry :
       {"{type: box, size: [1, 1, 1], centre: [0, 0, 0], colour: red}",
        "{type: sphere, radius: 1, centre: [0, 0, 0], colour: red}",
        "{type: cylinder, radius: 1, length: 1, centre: [0, 0, 0], colour: red}"}) {
    expectError([&] { (void)Scene::fromYamlString(std::string("obstacles:\n  - ") + entry); },
                {"obstacle 0.colour: unknown key", "valid keys"});
  }
  expectError([] { (void)Scene::fromYamlString("obstacle: []"); }, {"obstacle: unknown key"});
  expectError(
      [] {
        (void)Scene::fromYamlString(
            "obstacles:\n  - {type: box, size: [1, 1, 1], centre: [0, 0, 0], center: [1, 1, 1]}");
      },
      {"one of 'centre' and 'center'"});
}

TEST(SceneFile, NonFiniteOrAbsurdNumbersAreErrors) {
  for (const char* entry : {"{type: box, size: [1, .nan, 1], centre: [0, 0, 0]}",
                            "{type: box, size: [1, 1e300, 1], centre: [0, 0, 0]}",
                            "{type: box, size: [1, 1, 1], centre: [0, 1e300, 0]}",
                            "{type: box, size: [1, 1, 1], centre: [0, 0, 0], rpy: [0, .inf, 0]}",
                            "{type: box, size: [1, 1, 1], centre: [0, 0, 0], rpy: [0, 1e300, 0]}",
                            "{type: sphere, radius: 1e300, centre: [0, 0, 0]}",
                            "{type: points, radius: 0.1, points: [[0, 0, 1e300]]}"}) {
    expectError([&] { (void)Scene::fromYamlString(std::string("obstacles:\n  - ") + entry); },
                {"obstacle 0"});
  }
}

TEST(ScenePoints, InlineWithOwnRadiiAndPose) {
  const Scene s = Scene::fromYamlString(
      "obstacles:\n"
      "  - {type: box, size: [1, 1, 1], centre: [0, 0, 0]}\n"
      "  - {name: cloud, type: points, radius: 0.02, centre: [1, 0, 0], rpy: [0, 0, "
      "1.5707963267948966],\n"
      "     points: [[1, 0, 0], [0, 0, 1, 0.5]]}\n"
      "  - {type: points, points: []}\n");
  EXPECT_EQ(s.obstacles.size(), 1u);
  ASSERT_EQ(s.pointClouds.size(), 2u);
  const PointCloud& c = s.pointClouds[0];
  EXPECT_EQ(c.name, "cloud");
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_TRUE(c.points[0].isApprox(Eigen::Vector3d(1, 1, 0)));  // turned 90° about z, then moved
  EXPECT_TRUE(c.points[1].isApprox(Eigen::Vector3d(1, 0, 1)));
  EXPECT_EQ(c.radii, (std::vector<double>{0.02, 0.5}));
  EXPECT_EQ(s.pointClouds[1].name, "obstacle 2");
  EXPECT_TRUE(s.pointClouds[1].points.empty());
}

TEST(ScenePoints, InlineErrors) {
  auto parse = [](const std::string& entry) {
    return [entry] { (void)Scene::fromYamlString(std::string("obstacles:\n  - ") + entry + "\n"); };
  };
  expectError(parse("{type: points, points: [[0, 0, 0]]}"), {"obstacle 0.points[0]", "no radius"});
  expectError(parse("{type: points, radius: 0.1, points: [[0, 0, 0], [1, .nan, 0]]}"),
              {"obstacle 0.points[1]"});
  expectError(parse("{type: points, points: [[0, 0, 0, -1]]}"),
              {"obstacle 0.points[0] radius must be > 0"});
  expectError(parse("{type: points, radius: 0.1, points: [[0, 0]]}"),
              {"obstacle 0.points[0]", "expected 3 or 4 numbers"});
  expectError(parse("{type: points, radius: 0, points: [[0, 0, 0]]}"),
              {"obstacle 0.radius must be > 0"});
  expectError(parse("{type: points, radius: 0.1}"), {"exactly one of 'points' and 'file'"});
  expectError(parse("{type: points, radius: 0.1, points: [], file: a.xyz}"),
              {"exactly one of 'points' and 'file'"});
  expectError(parse("{type: points, radius: 0.1, points: [], scale: 2}"),
              {"obstacle 0.scale: unknown key"});
}

TEST(ScenePoints, XyzFile) {
  TempDir dir("scene_xyz");
  writeFile(dir / "clouds/a.xyz",
            "# a scan\n"
            "0 0 0\n"
            "\n"
            "1.5\t-2 3e-1   # trailing comment\r\n"
            "+1 1 1 0.25\n");
  writeFile(dir / "scene.yaml",
            "obstacles:\n  - {name: scan, type: points, radius: 0.01, file: clouds/a.xyz, "
            "centre: [0, 0, 1]}\n");
  const Scene s = Scene::fromYamlFile((dir / "scene.yaml").string());
  ASSERT_EQ(s.pointClouds.size(), 1u);
  const PointCloud& c = s.pointClouds[0];
  ASSERT_EQ(c.points.size(), 3u);
  EXPECT_EQ(c.points[1], Eigen::Vector3d(1.5, -2, 1.3));
  EXPECT_EQ(c.points[2], Eigen::Vector3d(1, 1, 2));
  EXPECT_EQ(c.radii, (std::vector<double>{0.01, 0.01, 0.25}));
}

TEST(ScenePoints, XyzFileErrors) {
  TempDir dir("scene_xyz_errors");
  auto check = [&](const std::string& text, std::optional<double> radius,
                   std::initializer_list<std::string> parts) {
    writeFile(dir / "c.txt", text);
    expectError([&] { (void)readPointCloudFile((dir / "c.txt").string(), radius); }, parts);
  };
  check("0 0 0\n1 2\n", 0.1, {"c.txt', line 2", "expected 3 or 4 numbers"});
  check("0 0 0\n1 2 x\n", 0.1, {"line 2", "'x' is not a number"});
  check("0 0 0\n\n1 nan 0\n", 0.1, {"line 3", "non-finite coordinate"});
  check("0 0 0 inf\n", std::nullopt, {"line 1", "non-finite radius"});
  check("0 0 0 0\n", std::nullopt, {"line 1", "radius must be > 0"});
  check("0 0 0 1\n1 1 1\n", std::nullopt, {"line 2", "no radius"});
  check("0 0 0 1 2\n", 0.1, {"line 1", "got 5 fields"});
  expectError([&] { (void)readPointCloudFile((dir / "missing.xyz").string(), 0.1); },
              {"cannot read point cloud file", "missing.xyz"});
  writeFile(dir / "c.pcd", "");
  expectError([&] { (void)readPointCloudFile((dir / "c.pcd").string(), 0.1); },
              {"unsupported format '.pcd'"});
  // Through a scene file: prefixed by the scene file and the entry.
  writeFile(dir / "scene.yaml", "obstacles:\n  - {type: points, radius: 0.1, file: c.txt}\n");
  expectError([&] { (void)Scene::fromYamlFile((dir / "scene.yaml").string()); },
              {"scene file '", "obstacle 0.file: point cloud file '", "line 1"});
}

constexpr const char* kAsciiPly =
    "ply\n"
    "format ascii 1.0\n"
    "comment made by hand\n"
    "element face 2\n"
    "property list uchar int vertex_indices\n"
    "element vertex 3\n"
    "property uchar red\n"
    "property float x\n"
    "property float y\n"
    "property double z\n"
    "property int flags\n"
    "end_header\n"
    "3 0 1 2\n"
    "4 0 1 2 0\n"
    "255 1 2 3 7\n"
    "0 -1 -2 -3.5 7\n"
    "12 0.5 0 0 0\n";

TEST(PlyFile, AsciiSkipsOtherElementsAndProperties) {
  TempDir dir("scene_ply_ascii");
  writeFile(dir / "c.PLY", kAsciiPly);
  const PointCloud c = readPointCloudFile((dir / "c.PLY").string(), 0.03);
  ASSERT_EQ(c.points.size(), 3u);
  EXPECT_EQ(c.points[0], Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(c.points[1], Eigen::Vector3d(-1, -2, -3.5));
  EXPECT_EQ(c.points[2], Eigen::Vector3d(0.5, 0, 0));
  EXPECT_EQ(c.radii, (std::vector<double>{0.03, 0.03, 0.03}));
  expectError([&] { (void)readPointCloudFile((dir / "c.PLY").string(), std::nullopt); },
              {"vertex 0", "no radius"});
}

TEST(PlyFile, AsciiErrors) {
  TempDir dir("scene_ply_ascii_errors");
  auto check = [&](const std::string& text, std::initializer_list<std::string> parts) {
    writeFile(dir / "c.ply", text);
    expectError([&] { (void)readPointCloudFile((dir / "c.ply").string(), 0.1); }, parts);
  };
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
      "property float z\nproperty float radius\nend_header\n";
  check(header + "0 0 0 1\n0 0\n", {"vertex 1", "truncated"});
  check(header + "0 0 0 1\n0 nan 0 1\n", {"line 10 (vertex 1)", "non-finite coordinate"});
  check(header + "0 0 0 1\n0 0 0 -1\n", {"vertex 1", "radius must be > 0"});
  check("ply\nformat binary_big_endian 1.0\nelement vertex 0\nend_header\n",
        {"line 2", "unsupported PLY format 'binary_big_endian'"});
  check(
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty int x\nproperty float y\n"
      "property float z\nend_header\n1 2 3\n",
      {"'x' must be float or double"});
  check(
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "end_header\n1 2\n",
      {"lacks x, y or z"});
  check("ply\nformat ascii 1.0\nelement face 0\nend_header\n", {"no 'vertex' element"});
  check("ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n",
        {"line 4", "unknown property type"});
  check("ply\nformat ascii 1.0\nelement vertex 1\n", {"no 'end_header'"});
  check("solid x\n", {"line 1", "not a PLY file"});
}

// A point cloud beyond kMaxCloudPoints is refused; a PLY file by its header, before its data.
TEST(PlyFile, MoreThanTheCapOfPointsIsAnError) {
  TempDir dir("scene_ply_cap");
  writeFile(dir / "c.ply", "ply\nformat ascii 1.0\nelement vertex " +
                               std::to_string(kMaxCloudPoints + 1) +
                               "\nproperty float x\nproperty float y\nproperty float z\n"
                               "end_header\n0 0 0\n");
  expectError([&] { (void)readPointCloudFile((dir / "c.ply").string(), 0.1); },
              {"c.ply", std::to_string(kMaxCloudPoints) + " points"});
}

// The caps of a MoveIt scene's collision objects, shapes and mesh vertices and triangles, under
// small limits (the real ones are tested through `lesplan plan` in cli_errors_test).
TEST(MoveItSceneLimits, EachCapIsCountedOverTheScene) {
  const YAML::Node objects = YAML::Load(
      "- {id: a, primitives: [{type: box}, {type: box}]}\n"
      "- {id: b, meshes: [{vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "
      "triangles: [[0, 1, 2], [0, 1, 2]]}]}\n"
      "- {id: c, meshes: [{vertices: [[0, 0, 0], [1, 0, 0]], triangles: [[0, 1, 1]]}]}\n");
  const YamlReader reader("s.yaml");
  moveit_yaml::SceneLimits limits;
  EXPECT_EQ(errorOf([&] { moveit_yaml::checkSceneSize(objects, reader, limits); }), "");
  auto expectCap = [&](moveit_yaml::SceneLimits l, const std::string& what,
                       const std::string& where) {
    expectError([&] { moveit_yaml::checkSceneSize(objects, reader, l); }, {what, where});
  };
  limits.objects = 2;
  expectCap(limits, "more than the 2 collision objects a scene may have",
            "world.collision_objects[2]");
  limits = {};
  limits.shapes = 3;
  expectCap(limits, "the 3 primitives and meshes", "world.collision_objects[2]");
  limits = {};
  limits.meshVertices = 4;
  expectCap(limits, "the 4 mesh vertices", "world.collision_objects[2].meshes[0]");
  limits = {};
  limits.meshTriangles = 1;
  expectCap(limits, "the 1 mesh triangles", "world.collision_objects[1].meshes[0]");
}

/// Little-endian bytes of a value.
template <class T>
std::string le(T v) {
  std::string s(sizeof(T), '\0');
  std::memcpy(s.data(), &v, sizeof(T));  // the test hosts are little-endian
  return s;
}

TEST(PlyFile, BinaryLittleEndian) {
  TempDir dir("scene_ply_binary");
  std::string data =
      "ply\r\nformat binary_little_endian 1.0\r\nelement material 1\r\nproperty short id\r\n"
      "property list ushort uint ids\r\nelement vertex 2\r\nproperty double x\r\n"
      "property double y\r\nproperty double z\r\nproperty uchar intensity\r\n"
      "property float radius\r\nproperty list uchar float extra\r\nend_header\r\n";
  data += le<std::int16_t>(-3) + le<std::uint16_t>(2) + le<std::uint32_t>(10) +
          le<std::uint32_t>(20);  // the material
  data += le(0.25) + le(-1.0) + le(2.0) + le<std::uint8_t>(9) + le(0.125f) + le<std::uint8_t>(1) +
          le(5.0f);
  data += le(1.0) + le(2.0) + le(3.0) + le<std::uint8_t>(9) + le(0.5f) + le<std::uint8_t>(0);
  writeFile(dir / "c.ply", data);
  const PointCloud c = readPointCloudFile((dir / "c.ply").string(), std::nullopt);
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_EQ(c.points[0], Eigen::Vector3d(0.25, -1, 2));
  EXPECT_EQ(c.points[1], Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(c.radii, (std::vector<double>{0.125, 0.5}));
  // Truncated in the second vertex; then a NaN radius in it.
  writeFile(dir / "t.ply", data.substr(0, data.size() - 3));
  expectError([&] { (void)readPointCloudFile((dir / "t.ply").string(), std::nullopt); },
              {"t.ply', vertex 1", "truncated"});
  std::string nan = data;
  nan.replace(nan.size() - 5, 4, le(std::numeric_limits<float>::quiet_NaN()));
  writeFile(dir / "n.ply", nan);
  expectError([&] { (void)readPointCloudFile((dir / "n.ply").string(), std::nullopt); },
              {"n.ply', vertex 1", "non-finite radius"});
}

}  // namespace
}  // namespace lesplan
