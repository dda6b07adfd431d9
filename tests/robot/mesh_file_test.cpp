// readMeshParts: the fixture's meshes (binary and ASCII STL, OBJ, COLLADA with units, up axis and
// node transformations) give the vertices make_meshes.py wrote; scale; one part per sub-mesh
// instance; and the one-line errors of bad files. Also scene files' mesh obstacles.
#include "lesplan/robot/mesh_file.h"

#include <gtest/gtest.h>

#include "lesplan/robot/scene.h"
#include "robot_test_util.h"
#include "test_util.h"

namespace lesplan {
namespace {

using testing::boxCorners;
using testing::errorOf;
using testing::expectSameVertices;
using testing::TempDir;
using testing::writeFile;
using V = Eigen::Vector3d;

std::string mesh(const std::string& name) {
  return (testing::fixturePackage() / "meshes" / name).string();
}

TEST(MeshFile, BinaryStl) {
  const auto parts = readMeshParts(mesh("base.stl"));
  ASSERT_EQ(parts.size(), 1u);
  expectSameVertices(parts[0], boxCorners(V(-0.1, -0.1, 0), V(0.1, 0.1, 0.1)), "base.stl");
}

TEST(MeshFile, AsciiStlWithScale) {
  const auto parts = readMeshParts(mesh("link1.stl"), V(2, 1, 0.5));
  ASSERT_EQ(parts.size(), 1u);
  expectSameVertices(parts[0], boxCorners(V(-0.08, -0.04, 0), V(0.08, 0.04, 0.15)), "link1.stl");
}

TEST(MeshFile, ObjObjectsAreSeparateParts) {
  const auto parts = readMeshParts(mesh("link2.obj"), V::Constant(0.5));
  ASSERT_EQ(parts.size(), 2u);
  expectSameVertices(parts[0], boxCorners(V(-0.03, -0.03, 0), V(0.03, 0.03, 0.12)), "upper");
  expectSameVertices(parts[1], boxCorners(V(-0.03, -0.03, 0.13), V(0.03, 0.03, 0.25)), "lower");
}

// link3.dae: millimetres, Y_UP, geometry X in [-20, 20], Y in [-50, 50], Z in [-30, 20] under a
// node translated by Y = +50. In metres, Z up: x = X, y = -Z, z = Y + 50.
TEST(MeshFile, ColladaUnitUpAxisAndNodeTransform) {
  const auto parts = readMeshParts(mesh("link3.dae"));
  ASSERT_EQ(parts.size(), 1u);
  expectSameVertices(parts[0], boxCorners(V(-0.02, -0.02, 0), V(0.02, 0.03, 0.1)), "link3.dae");
  // With the URDF scale on top (applied in the link frame).
  const auto scaled = readMeshParts(mesh("link3.dae"), V(1, 2, 3));
  expectSameVertices(scaled[0], boxCorners(V(-0.02, -0.04, 0), V(0.02, 0.06, 0.3)), "scaled");
}

// fingers.dae: metres, Z_UP (taken as it is), one geometry instanced by two nodes.
TEST(MeshFile, ColladaNodeInstancesAreSeparateParts) {
  const auto parts = readMeshParts(mesh("fingers.dae"));
  ASSERT_EQ(parts.size(), 2u);
  expectSameVertices(parts[0], boxCorners(V(-0.01, 0.025, 0), V(0.01, 0.035, 0.06)), "left");
  expectSameVertices(parts[1], boxCorners(V(-0.01, -0.035, 0), V(0.01, -0.025, 0.06)), "right");
}

TEST(MeshFile, ErrorsAreOneLineNamingTheFile) {
  TempDir tmp("mesh_errors");
  const std::string points = (tmp / "points.obj").string();
  writeFile(points, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nl 1 2\nl 3 4\n");
  const std::string triangle = (tmp / "triangle.obj").string();
  writeFile(triangle, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n");
  const std::string ply = (tmp / "part.ply").string();
  writeFile(ply, "ply\nformat ascii 1.0\nend_header\n");
  const std::string garbage = (tmp / "garbage.dae").string();
  writeFile(garbage, "this is not COLLADA\n");
  const std::string missing = (tmp / "missing.stl").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {points, "mesh file '" + points + "' has no triangles"},
      {triangle, "mesh file '" + triangle + "' part 0 has 3 distinct vertices, fewer than 4"},
      {ply, "mesh file '" + ply + "': unsupported format '.ply' (supported: .stl, .obj, .dae)"},
      {garbage, "cannot read mesh file '" + garbage + "'"},
      {missing, "mesh file '" + missing + "' not found"},
  };
  for (const auto& [name, expected] : cases) {
    const std::string& file = name;  // clang 14 cannot capture a structured binding
    const std::string msg = errorOf([&] { (void)readMeshParts(file); });
    EXPECT_NE(msg.find(expected), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(MeshFile, SceneMeshObstaclesUseTheSameReader) {
  const Scene scene = Scene::fromYamlString(
      "obstacles:\n"
      "  - {name: grip, type: mesh, file: fingers.dae, scale: [1, 1, 2], centre: [1, 0, 0]}\n"
      "  - {name: post, type: mesh, file: link3.dae, centre: [0, 1, 0]}\n",
      (testing::fixturePackage() / "meshes").string());
  ASSERT_EQ(scene.obstacles.size(), 3u);
  EXPECT_EQ(scene.obstacles[0].name, "grip[0]");
  EXPECT_EQ(scene.obstacles[1].name, "grip[1]");
  EXPECT_EQ(scene.obstacles[2].name, "post");
  expectSameVertices(scene.obstacles[1].shape.vertices,
                     boxCorners(V(-0.01, -0.035, 0), V(0.01, -0.025, 0.12)), "grip[1]");
  EXPECT_EQ(scene.obstacles[1].shape.origin.translation(), V(1, 0, 0));
  EXPECT_EQ(scene.obstacles[2].shape.type, CollisionPrimitive::Type::kConvexMesh);
}

}  // namespace
}  // namespace lesplan
