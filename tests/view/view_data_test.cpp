// The viewer's data: link poses against RobotModel's forward kinematics, the scene round trip
// (every primitive kind, meshes as their convex hulls, point clouds), path frames in closed form,
// and `lesplan plan --out` / `lesplan view` / `lesplan bench -o` end to end.
#include "view/view_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "lesplan/lesplan.h"
#include "lesplan/robot/allowed_collision_matrix.h"
#include "lesplan/robot/robot_world.h"
#include "lesplan/robot/scene.h"
#include "test_util.h"
#include "view/view_page.h"

namespace lesplan::view {
namespace {

using lesplan::testing::errorOf;
using lesplan::testing::runCommand;
using lesplan::testing::TempDir;
using lesplan::testing::writeFile;
using nlohmann::json;

const Registries& builtins() {
  static const Registries r = [] {
    Registries out;
    registerBuiltins(out);
    return out;
  }();
  return r;
}

std::unique_ptr<Environment> environment(const std::string& name) {
  return builtins().environments.create(name, {});
}

const RobotWorld& robotWorld(const Environment& env) {
  const auto* w = dynamic_cast<const RobotWorld*>(env.geometry.get());
  if (w == nullptr) throw Error(env.name + " is not a robot world");
  return *w;
}

Eigen::Isometry3d poseOf(const json& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  t.linear() = Eigen::Quaterniond(p[6], p[3], p[4], p[5]).toRotationMatrix();
  return t;
}

void expectSamePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tol) {
  EXPECT_LE((a.translation() - b.translation()).norm(), tol);
  EXPECT_LE((a.linear() - b.linear()).norm(), tol);
}

/// A path from start to goal through the middle of the joint box, and a tree of a few states.
struct PathAndTree {
  std::vector<State> path;
  ConnectivityGraph tree;
};
PathAndTree pathAndTree(const Environment& env) {
  PathAndTree p{{}, ConnectivityGraph(env.problem.space.dimension())};
  const State mid = 0.5 * (env.problem.space.lower() + env.problem.space.upper());
  p.path = {env.problem.start, mid, env.problem.goal->representative()};
  for (const State& x : p.path) p.tree.addVertex(x);
  p.tree.addVertex(0.25 * env.problem.space.lower() + 0.75 * env.problem.space.upper());
  return p;
}

TEST(ViewData, PandaPosesAreTheForwardKinematicsAtEveryFrame) {
  const auto env = environment("panda-shelf");
  const RobotWorld& world = robotWorld(*env);
  const RobotModel& robot = world.robot();
  const PathAndTree pt = pathAndTree(*env);
  const json j = robotJson(world, {}, pt.path, pt.tree);
  EXPECT_EQ(j["joint_names"].get<std::vector<std::string>>(), robot.jointNames());
  EXPECT_EQ(j["geometry"], "primitives");
  ASSERT_EQ(j["links"].size(), static_cast<std::size_t>(robot.numLinks()));
  ASSERT_EQ(j["end_effectors"].size(), 1u);
  const int ee = j["end_effectors"][0];
  EXPECT_EQ(robot.links()[static_cast<std::size_t>(ee)].name, "panda_hand");
  std::vector<Eigen::Isometry3d> fk(static_cast<std::size_t>(robot.numLinks()));
  std::size_t waypoint = 0;
  double lastS = -1.0;
  const json& frames = j["frames"];
  ASSERT_GT(frames.size(), pt.path.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const json& f = frames[i];
    const std::vector<double> qv = f["q"];
    const State q = Eigen::Map<const State>(qv.data(), static_cast<Eigen::Index>(qv.size()));
    EXPECT_GE(f["s"].get<double>(), lastS);
    lastS = f["s"];
    if (f["waypoint"].get<int>() >= 0) {
      EXPECT_EQ(f["waypoint"].get<std::size_t>(), waypoint);
      EXPECT_EQ(q, pt.path[waypoint]);
      ++waypoint;
    }
    robot.forwardKinematics(q, fk);
    ASSERT_EQ(f["poses"].size(), fk.size());
    for (std::size_t k = 0; k < fk.size(); ++k) {
      expectSamePose(poseOf(f["poses"][k]), fk[k], 4 * kPoseResolution);
    }
    const std::vector<double> trace = j["ee_traces"][0][i];
    EXPECT_LT((Eigen::Vector3d(trace[0], trace[1], trace[2]) -
               fk[static_cast<std::size_t>(ee)].translation())
                  .norm(),
              kPoseResolution);
  }
  EXPECT_EQ(waypoint, pt.path.size());
  EXPECT_EQ(frames.back()["s"].get<double>(), 1.0);
  // The tree's vertices as end-effector points.
  ASSERT_EQ(j["tree_vertices"], pt.tree.numVertices());
  const std::vector<double> points = j["tree_points"][0];
  ASSERT_EQ(points.size(), 3 * pt.tree.numVertices());
  for (std::uint32_t v = 0; v < pt.tree.numVertices(); ++v) {
    robot.forwardKinematics(pt.tree.state(VertexId(v)), fk);
    EXPECT_LT((Eigen::Vector3d(points[3 * v], points[3 * v + 1], points[3 * v + 2]) -
               fk[static_cast<std::size_t>(ee)].translation())
                  .norm(),
              kPoseResolution);
  }
  // Link geometry: the links' collision primitives in the link frame.
  for (int k = 0; k < robot.numLinks(); ++k) {
    const auto& prims = robot.links()[static_cast<std::size_t>(k)].collisions;
    ASSERT_EQ(j["links"][static_cast<std::size_t>(k)]["shapes"].size(), prims.size());
    for (std::size_t m = 0; m < prims.size(); ++m) {
      expectSamePose(poseOf(j["links"][static_cast<std::size_t>(k)]["shapes"][m]["pose"]),
                     prims[m].origin, 1e-12);
    }
  }
}

// A robot whose base is moved (MoveIt's virtual joint pose): robot.json's link poses are in the
// world frame, the base pose times the poses of the robot at the identity.
TEST(ViewData, MovedBaseMovesEveryLinkPose) {
  const auto env = environment("panda-shelf");
  const RobotModel& still = robotWorld(*env).robot();
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() << 1.0, -0.5, 0.2;
  base.linear() = Eigen::AngleAxisd(0.6, Eigen::Vector3d(0, 0.6, 0.8)).toRotationMatrix();
  RobotModel moved = still.withBasePose(base);
  AllowedCollisionMatrix acm = adjacentLinkPairs(moved);
  const RobotWorld world(std::move(moved), Scene{}, 0.0, 0.01, std::move(acm));
  const PathAndTree pt = pathAndTree(*env);
  const json j = robotJson(world, {}, pt.path, pt.tree);
  std::vector<Eigen::Isometry3d> fk(static_cast<std::size_t>(still.numLinks()));
  for (const json& f : j["frames"]) {
    const std::vector<double> qv = f["q"];
    still.forwardKinematics(
        Eigen::Map<const State>(qv.data(), static_cast<Eigen::Index>(qv.size())), fk);
    // Each quaternion component is rounded to kPoseResolution: its rotation matrix is within
    // about 4 such steps per component, 8 in norm.
    expectSamePose(poseOf(f["poses"][0]), base, 8 * kPoseResolution);
    for (std::size_t k = 0; k < fk.size(); ++k) {
      expectSamePose(poseOf(f["poses"][k]), base * fk[k], 8 * kPoseResolution);
    }
  }
}

TEST(ViewData, SpheresBackendDrawsTheSphereModel) {
  const auto env = environment("panda-shelf");
  const RobotWorld& world = robotWorld(*env);
  const PathAndTree pt = pathAndTree(*env);
  RobotGeometryChoice choice;
  choice.spheres = SphereGenerationOptions{};
  const json j = robotJson(world, choice, pt.path, pt.tree);
  EXPECT_EQ(j["geometry"], "spheres");
  const SphereModel model = SphereModel::fromRobot(world.robot(), *choice.spheres);
  std::size_t drawn = 0;
  for (int k = 0; k < model.numLinks(); ++k) {
    const json& shapes = j["links"][static_cast<std::size_t>(k)]["shapes"];
    ASSERT_EQ(shapes.size(), model.spheres(k).size());
    for (std::size_t m = 0; m < shapes.size(); ++m) {
      EXPECT_EQ(shapes[m]["type"], "sphere");
      EXPECT_EQ(shapes[m]["radius"].get<double>(), model.spheres(k)[m].radius);
      EXPECT_EQ(poseOf(shapes[m]["pose"]).translation(), model.spheres(k)[m].centre);
    }
    drawn += shapes.size();
  }
  EXPECT_EQ(drawn, static_cast<std::size_t>(model.numSpheres()));
}

TEST(ViewData, BaxterHasOneEndEffectorPerArm) {
  const auto env = environment("baxter-pillar");
  const RobotModel& robot = robotWorld(*env).robot();
  const std::vector<int> ees = endEffectorLinks(robot);
  ASSERT_EQ(ees.size(), 2u);
  for (int e : ees) {
    // Below an active joint's link, with no active joint further down.
    int link = e;
    bool active = false;
    while (link >= 0) {
      active = active || robot.links()[static_cast<std::size_t>(link)].variable >= 0;
      link = robot.links()[static_cast<std::size_t>(link)].parent;
    }
    EXPECT_TRUE(active) << robot.links()[static_cast<std::size_t>(e)].name;
  }
}

TEST(ViewData, PathFramesInClosedForm) {
  ViewDataLimits limits;
  limits.frameStep = 0.25;
  const std::vector<State> path{State::Zero(2), (State(2) << 1, 0).finished(),
                                (State(2) << 1, 0.5).finished()};
  const PathFrames f = pathFrames(path, limits);
  const std::vector<double> s{0, 1 / 1.5, 0.25 / 1.5, 0.5 / 1.5, 0.75 / 1.5};
  ASSERT_EQ(f.q.size(), 7u);  // 4 steps, 2 steps, the last waypoint
  EXPECT_EQ(f.waypoint, (std::vector<int>{0, -1, -1, -1, 1, -1, 2}));
  const std::vector<double> expected{0, 0.25 / 1.5, 0.5 / 1.5, 0.75 / 1.5, 1 / 1.5, 1.25 / 1.5, 1};
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(f.s[i], expected[i], 1e-15);
  EXPECT_NEAR((f.q[5] - (State(2) << 1, 0.25).finished()).norm(), 0, 1e-15);
  limits.maxFrames = 5;  // the step grows: at most 5 frames
  EXPECT_LE(pathFrames(path, limits).q.size(), 5u);
  EXPECT_TRUE(pathFrames({}, limits).q.empty());
}

/// A unit cube as an ASCII STL with an extra vertex inside it (not on the hull).
void writeCubeStl(const std::filesystem::path& file) {
  std::string stl = "solid cube\n";
  const int faces[12][3][3] = {
      {{0, 0, 0}, {1, 1, 0}, {1, 0, 0}}, {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}},
      {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}}, {{0, 0, 1}, {1, 1, 1}, {0, 1, 1}},
      {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}}, {{0, 0, 0}, {1, 0, 1}, {0, 0, 1}},
      {{0, 1, 0}, {1, 1, 1}, {1, 1, 0}}, {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}},
      {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}}, {{0, 0, 0}, {0, 1, 1}, {0, 1, 0}},
      {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}}, {{1, 0, 0}, {1, 1, 1}, {1, 0, 1}}};
  for (const auto& f : faces) {
    stl += "facet normal 0 0 0\nouter loop\n";
    for (const auto& v : f) {
      stl += "vertex " + std::to_string(v[0]) + " " + std::to_string(v[1]) + " " +
             std::to_string(v[2]) + "\n";
    }
    stl += "endloop\nendfacet\n";
  }
  stl +=
      "facet normal 0 0 1\nouter loop\nvertex 0.5 0.5 0.5\nvertex 0.6 0.5 0.5\n"
      "vertex 0.5 0.6 0.5\nendloop\nendfacet\nendsolid cube\n";
  writeFile(file, stl);
}

TEST(ViewData, SceneRoundTripOfEveryKind) {
  TempDir dir("view_scene");
  writeCubeStl(dir / "cube.stl");
  writeFile(
      dir / "scene.yaml",
      "obstacles:\n"
      "  - {name: b, type: box, size: [0.1, 0.2, 0.3], centre: [1, 2, 3], rpy: [0.1, 0.2, 0.3]}\n"
      "  - {name: s, type: sphere, radius: 0.25, centre: [0, 1, 0]}\n"
      "  - {name: c, type: cylinder, radius: 0.1, length: 0.5, centre: [0, 0, 1], rpy: [1, 0, 0]}\n"
      "  - {name: k, type: capsule, radius: 0.05, length: 0.4, centre: [1, 0, 0]}\n"
      "  - {name: m, type: mesh, file: cube.stl, scale: [2, 2, 2], centre: [0, 0, 2]}\n"
      "  - {name: p, type: points, radius: 0.02, points: [[0, 0, 0], [1, 1, 1, 0.5]]}\n");
  Scene scene = Scene::fromYamlFile((dir / "scene.yaml").string());
  // A cone, which MoveIt scenes have (the YAML scene format has none).
  Obstacle cone{"cone", {}};
  cone.shape.type = CollisionPrimitive::Type::kCone;
  cone.shape.size = Eigen::Vector3d(0.2, 0.6, 0);
  cone.shape.origin.translation() = Eigen::Vector3d(-1, 0, 0.3);
  scene.obstacles.push_back(cone);
  const auto env = environment("panda-shelf");
  RobotModel robot = robotWorld(*env).robot();
  env->geometry = std::make_unique<RobotWorld>(std::move(robot), scene, 0.01, 0.01, std::nullopt);
  const json j = json::parse(sceneJson(*env).dump());  // through the text, as the viewer reads it
  EXPECT_EQ(j["kind"], "robot");
  EXPECT_EQ(j["padding"], 0.01);
  ASSERT_EQ(j["obstacles"].size(), scene.obstacles.size());
  const std::map<CollisionPrimitive::Type, std::string> names{
      {CollisionPrimitive::Type::kBox, "box"},
      {CollisionPrimitive::Type::kSphere, "sphere"},
      {CollisionPrimitive::Type::kCylinder, "cylinder"},
      {CollisionPrimitive::Type::kCapsule, "capsule"},
      {CollisionPrimitive::Type::kCone, "cone"},
      {CollisionPrimitive::Type::kConvexMesh, "mesh"}};
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Obstacle& o = scene.obstacles[i];
    const json& s = j["obstacles"][i]["shape"];
    EXPECT_EQ(j["obstacles"][i]["name"], o.name);
    EXPECT_EQ(s["type"], names.at(o.shape.type));
    expectSamePose(poseOf(s["pose"]), o.shape.origin, 1e-15);
    switch (o.shape.type) {
      case CollisionPrimitive::Type::kBox:
        EXPECT_EQ(s["size"], json::array({o.shape.size.x(), o.shape.size.y(), o.shape.size.z()}));
        break;
      case CollisionPrimitive::Type::kSphere:
        EXPECT_EQ(s["radius"], o.shape.size.x());
        break;
      case CollisionPrimitive::Type::kCylinder:
      case CollisionPrimitive::Type::kCapsule:
        EXPECT_EQ(s["radius"], o.shape.size.x());
        EXPECT_EQ(s["length"], o.shape.size.y());
        break;
      case CollisionPrimitive::Type::kCone:
        EXPECT_EQ(s["radius"], o.shape.size.x());
        EXPECT_EQ(s["height"], o.shape.size.y());
        break;
      case CollisionPrimitive::Type::kConvexMesh: {
        // The hull of the cube's 8 corners and the inner vertex: 12 triangles over the corners,
        // every mesh vertex on or inside each triangle's plane (outward orientation).
        const std::vector<double> v = s["vertices"];
        const std::vector<int> t = s["triangles"];
        EXPECT_EQ(s["vertices_total"], o.shape.vertices.size());
        ASSERT_EQ(t.size(), 36u);
        auto at = [&v](int k) {
          return Eigen::Vector3d(v[3 * static_cast<std::size_t>(k)],
                                 v[3 * static_cast<std::size_t>(k) + 1],
                                 v[3 * static_cast<std::size_t>(k) + 2]);
        };
        ASSERT_EQ(v.size(), 24u);  // the 8 corners of the cube scaled by 2
        for (double x : v) EXPECT_TRUE(x == 0.0 || x == 2.0) << x;
        for (std::size_t k = 0; k < t.size(); k += 3) {
          const Eigen::Vector3d a = at(t[k]), b = at(t[k + 1]), c = at(t[k + 2]);
          const Eigen::Vector3d n = (b - a).cross(c - a);
          for (const Eigen::Vector3d& q : o.shape.vertices) EXPECT_LE(n.dot(q - a), 1e-9);
        }
        break;
      }
    }
  }
  ASSERT_EQ(j["point_clouds"].size(), 1u);
  EXPECT_EQ(j["point_clouds"][0]["points"], json::array({0, 0, 0, 1, 1, 1}));
  EXPECT_EQ(j["point_clouds"][0]["radii"], json::array({0.02, 0.5}));
  EXPECT_EQ(j["point_clouds"][0]["total"], 2);
}

TEST(ViewData, PandaShelfSceneRoundTrip) {
  const auto env = environment("panda-shelf");
  const json j = json::parse(sceneJson(*env).dump());
  const Scene& scene = robotWorld(*env).scene();
  ASSERT_EQ(j["obstacles"].size(), scene.obstacles.size());
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    EXPECT_EQ(j["obstacles"][i]["name"], scene.obstacles[i].name);
    expectSamePose(poseOf(j["obstacles"][i]["shape"]["pose"]), scene.obstacles[i].shape.origin, 0);
  }
  EXPECT_EQ(j["env"], "panda-shelf");
}

TEST(ViewData, PointWorldScene) {
  const auto env = environment("boxes-2d");
  const json j = sceneJson(*env, 0.1);
  EXPECT_EQ(j["kind"], "point");
  EXPECT_EQ(j["dimension"], 2);
  EXPECT_EQ(j["robot_radius"], 0.1);
  EXPECT_FALSE(j["boxes"].empty());
}

TEST(ViewPage, ErrorsNameTheProblem) {
  TempDir dir("view_page_errors");
  EXPECT_NE(errorOf([&] { (void)viewPage({}); }).find("no run"), std::string::npos);
  EXPECT_NE(errorOf([&] {
              (void)runJson({dir / "missing", "", ""});
            }).find("not a directory"),
            std::string::npos);
  std::filesystem::create_directories(dir / "empty");
  EXPECT_NE(errorOf([&] {
              (void)runJson({dir / "empty", "", ""});
            }).find("no summary.json"),
            std::string::npos);
  writeFile(dir / "old" / "summary.json", "{}");
  EXPECT_NE(errorOf([&] {
              (void)runJson({dir / "old", "", ""});
            }).find("no scene.json"),
            std::string::npos);
  ViewPageOptions o;
  o.threeDir = (dir / "no-three").string();
  EXPECT_NE(errorOf([&] {
              (void)viewPage({{dir / "old", "", ""}}, o);
            }).find("libjs-three"),
            std::string::npos);
}

// A corrupt `plan --out` directory: a file that is not JSON is named with the line and column,
// without nlohmann's exception prefix or an echo of the file's text; JSON of another form (not
// an object, a field of the wrong type) names the file too.
TEST(ViewPage, CorruptRunFilesNameTheFileAndLine) {
  TempDir dir("view_page_corrupt");
  const std::filesystem::path run = dir / "run";
  writeFile(run / "summary.json", "{\"env\": garbage\n");
  writeFile(run / "scene.json", "{\"kind\": \"points\", \"dimension\": 2}");
  const std::string summary = (run / "summary.json").string();
  const std::string bad = errorOf([&] { (void)runJson({run, "", ""}); });
  EXPECT_EQ(bad.rfind(summary + ": not valid JSON at line 1, column 9: syntax error", 0), 0u)
      << bad;
  EXPECT_EQ(bad.find("json.exception"), std::string::npos) << bad;
  EXPECT_EQ(bad.find("garbage"), std::string::npos) << bad;
  writeFile(run / "summary.json", "[1, 2]");
  EXPECT_EQ(errorOf([&] {
              (void)runJson({run, "", ""});
            }),
            summary + ": not a JSON object (it holds array)");
  writeFile(run / "summary.json", "{\"sampler\": 3}");
  const std::string type = errorOf([&] { (void)runJson({run, "", ""}); });
  EXPECT_EQ(type.rfind(summary + ": unexpected content: type must be string", 0), 0u) << type;
  writeFile(run / "summary.json", "{}");
  writeFile(run / "scene.json", "{\"kind\": \"robot\"}");
  writeFile(run / "robot.json", "");
  const std::string robot = errorOf([&] { (void)runJson({run, "", ""}); });
  EXPECT_EQ(robot.rfind((run / "robot.json").string() + ": not valid JSON at line 1", 0), 0u)
      << robot;
}

const std::string kCli = LESPLAN_CLI_PATH;

/// The data JSON of a page (std::regex overflows its stack on pages this long).
json pageData(const std::string& html) {
  const std::string open = "id=\"lesplan-data\">";
  const std::size_t begin = html.find(open);
  if (begin == std::string::npos) throw Error("no data in the page");
  const std::size_t end = html.find("</script>", begin);
  return json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

bool haveThree() {
  return std::filesystem::is_regular_file(std::filesystem::path(defaultThreeDir()) /
                                          "three.min.js");
}

TEST(ViewCli, PlanOutThenViewWritesOnePageWithTheData) {
  if (!haveThree()) GTEST_SKIP() << "three.js (Debian libjs-three) not installed";
  TempDir dir("view_cli");
  const std::string out = (dir / "run").string();
  auto r = runCommand(kCli + " plan --env boxes-2d --iterations 400 --quiet --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "run" / "scene.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / "robot.json"));
  r = runCommand(kCli + " view " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir / "run" / "view.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("REVISION=\"111\""), std::string::npos);  // three.js inlined
  EXPECT_NE(html.find("OrbitControls"), std::string::npos);
  EXPECT_EQ(html.find("<script src"), std::string::npos);  // nothing loaded from elsewhere
  const json data = pageData(html);
  EXPECT_EQ(data["scene"]["env"], "boxes-2d");
  ASSERT_EQ(data["runs"].size(), 1u);
  EXPECT_GT(data["runs"][0]["tree"]["total"].get<int>(), 0);
  // Errors: one line, exit status 2.
  r = runCommand(kCli + " view " + (dir / "nothing").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  r = runCommand("LESPLAN_THREE_DIR=" + (dir / "none").string() + " " + kCli + " view " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("libjs-three"), std::string::npos) << r.output;
  writeFile(dir / "run" / "summary.json", "{\"env\": ");
  r = runCommand(kCli + " view " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find(out + "/summary.json: not valid JSON at line 1"), std::string::npos)
      << r.output;
}

TEST(ViewCli, BenchOutWritesAViewOfTheBestTrialOfEachPipeline) {
  if (!haveThree()) GTEST_SKIP() << "three.js (Debian libjs-three) not installed";
  TempDir dir("view_bench");
  writeFile(dir / "exp.yaml",
            "name: viewtest\ntime: 0.3\ntrials: 2\nseed: 1\nperiod: 0.05\n"
            "environments: [boxes-2d]\n"
            "pipelines:\n  - {name: informed, sampler: informed, processing: rrt-sharp}\n"
            "  - {name: uniform, sampler: uniform, processing: rrt-sharp}\n");
  const auto r = runCommand(kCli + " bench " + (dir / "exp.yaml").string() + " --db " +
                            (dir / "x.db").string() + " -j 2 --quiet -o " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir / "out" / "views" / "viewtest_boxes-2d.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const json data = pageData(html);
  ASSERT_EQ(data["runs"].size(), 2u);
  for (const json& run : data["runs"]) {
    // The re-run under the trial's iteration count repeats it (lesplan is deterministic under
    // an iteration budget).
    EXPECT_NE(run["note"].get<std::string>().find("same best cost"), std::string::npos)
        << run["note"];
  }
}

}  // namespace
}  // namespace lesplan::view
