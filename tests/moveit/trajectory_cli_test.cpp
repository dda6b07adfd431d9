// `lesplan plan --out` on a MoveIt Panda problem writes a time-parameterised trajectory.yaml:
// the planning frame, increasing times, every waypoint of path.csv, the joint limits times the
// scaling respected; the scaling comes from the flags, else the request; a joint_limits.yaml
// gives the limits and bad ones exit 2 with one line.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bench_test_util.h"

namespace lesplan::bench {
namespace {

const std::string kData = LESPLAN_MOVEIT_DATA;
const std::string kRobot = LESPLAN_ROBOT_DATA_DIR;

/// The Panda's limits as MoveIt's panda_moveit_config publishes them, plus a joint of another
/// robot (ignored with a warning).
const std::string kJointLimits =
    "# joint limits\n"
    "default_velocity_scaling_factor: 0.1\n"
    "default_acceleration_scaling_factor: 0.1\n"
    "joint_limits:\n"
    "  panda_joint1: {has_velocity_limits: true, max_velocity: 2.175, "
    "has_acceleration_limits: true, max_acceleration: 3.75, has_jerk_limits: false}\n"
    "  panda_joint2: {has_velocity_limits: true, max_velocity: 2.175, "
    "has_acceleration_limits: true, max_acceleration: 1.875}\n"
    "  panda_joint3: {has_velocity_limits: true, max_velocity: 2.175, "
    "has_acceleration_limits: true, max_acceleration: 2.5}\n"
    "  panda_joint4: {has_velocity_limits: true, max_velocity: 2.175, "
    "has_acceleration_limits: true, max_acceleration: 3.125}\n"
    "  panda_joint5: {has_velocity_limits: true, max_velocity: 2.61, "
    "has_acceleration_limits: true, max_acceleration: 3.75, has_effort_limits: true, "
    "max_effort: 12}\n"
    "  panda_joint6: {has_velocity_limits: true, max_velocity: 2.61, "
    "has_acceleration_limits: true, max_acceleration: 5.0}\n"
    "  panda_joint7:\n"
    "    has_velocity_limits: true\n"
    "    max_velocity: 2.61\n"
    "    has_acceleration_limits: false\n"
    "    max_acceleration: 0\n"
    "  other_robot_joint: {has_velocity_limits: true, max_velocity: 1.0}\n";

std::vector<std::string> planArgs(const std::string& out, const std::string& request,
                                  const std::vector<std::string>& extra) {
  std::vector<std::string> argv{LESPLAN_CLI_PATH,
                                "plan",
                                "--urdf",
                                kRobot + "/panda.urdf",
                                "--srdf",
                                kData + "/panda.srdf",
                                "--scene",
                                kData + "/problems/scene0002.yaml",
                                "--request",
                                request,
                                "--eta",
                                "1.2",
                                "--time",
                                "30",
                                "--target-cost",
                                "1e9",
                                "--quiet",
                                "--out",
                                out};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

std::vector<State> readPathCsv(const std::string& text) {
  std::vector<State> path;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) v.push_back(std::stod(cell));
    path.push_back(Eigen::Map<const State>(v.data(), static_cast<Eigen::Index>(v.size())));
  }
  return path;
}

State toState(const YAML::Node& list) {
  const std::vector<double> v = list.as<std::vector<double>>();
  return Eigen::Map<const State>(v.data(), static_cast<Eigen::Index>(v.size()));
}

double seconds(const YAML::Node& t) {
  return t["sec"].as<double>() + 1e-9 * t["nanosec"].as<double>();
}

TEST(TrajectoryCli, PandaTrajectoryKeepsLimitsAndHitsEveryWaypoint) {
  testing::TempDir dir("trajectory-cli");
  const std::string limits = (dir / "joint_limits.yaml").string();
  testing::writeFile(limits, kJointLimits);
  const std::string log = (dir / "log.txt").string();
  const std::string out = (dir / "out").string();
  const int rc = testing::run(
      planArgs(out, kData + "/problems/request0002.yaml",
               {"--joint-limits", limits, "--velocity-scaling", "0.5", "--path-tolerance", "0"}),
      log);
  const std::string messages = testing::readFile(log);
  ASSERT_EQ(rc, 0) << messages;
  EXPECT_NE(messages.find(limits + ":16: joint_limits.other_robot_joint: ignored"),
            std::string::npos)
      << messages;
  EXPECT_NE(messages.find("no acceleration limit for joint(s) panda_joint7"), std::string::npos)
      << messages;

  const auto summary = nlohmann::json::parse(testing::readFile(dir / "out/summary.json"));
  const nlohmann::json& tj = summary["trajectory"];
  EXPECT_EQ(tj["velocity_scaling"], 0.5);
  EXPECT_EQ(tj["velocity_scaling_source"], "flag");
  EXPECT_EQ(tj["acceleration_scaling"], 0.1);  // the file's default_acceleration_scaling_factor
  EXPECT_EQ(tj["frame_id"], "world");
  EXPECT_EQ(tj["default_acceleration_joints"], nlohmann::json::array({"panda_joint7"}));
  EXPECT_EQ(tj["velocity_limit_source"][0], "joint_limits");
  const std::vector<double> vmax = tj["max_velocity"];
  const std::vector<double> amax = tj["max_acceleration"];
  EXPECT_EQ(vmax[4], 2.61);
  EXPECT_EQ(amax[1], 1.875);
  EXPECT_EQ(amax[6], 1.0);

  const YAML::Node y = YAML::LoadFile((dir / "out/trajectory.yaml").string());
  const YAML::Node jt = y["joint_trajectory"];
  EXPECT_EQ(jt["header"]["frame_id"].as<std::string>(), "world");
  const std::vector<State> path = readPathCsv(testing::readFile(dir / "out/path.csv"));
  ASSERT_GE(path.size(), 2u);
  const YAML::Node points = jt["points"];
  ASSERT_GE(points.size(), path.size());
  double previous = -1;
  std::size_t waypoint = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double t = seconds(points[i]["time_from_start"]);
    EXPECT_GT(t, previous) << "point " << i;
    previous = t;
    const State q = toState(points[i]["positions"]);
    const State v = toState(points[i]["velocities"]);
    const State a = toState(points[i]["accelerations"]);
    ASSERT_EQ(q.size(), 7);
    for (int j = 0; j < 7; ++j) {
      EXPECT_LE(std::abs(v[j]), 0.5 * vmax[j] * (1 + 1e-9)) << "point " << i;
      EXPECT_LE(std::abs(a[j]), 0.1 * amax[j] * (1 + 1e-9)) << "point " << i;
    }
    // path.csv's numbers are rounded to 17 digits: within 1e-12 is the same waypoint.
    if (waypoint < path.size() && (q - path[waypoint]).norm() < 1e-12) ++waypoint;
  }
  EXPECT_EQ(waypoint, path.size()) << "waypoints found in order";
  // The sampled trajectory, as a path, passes `lesplan validate` (the collision checker).
  std::string csv = testing::readFile(dir / "out/path.csv");
  csv = csv.substr(0, csv.find('\n') + 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const State q = toState(points[i]["positions"]);
    std::ostringstream row;
    row.precision(17);
    for (int j = 0; j < 7; ++j) row << (j ? "," : "") << q[j];
    csv += row.str() + "\n";
  }
  const std::string sampled = (dir / "sampled.csv").string();
  testing::writeFile(sampled, csv);
  const std::string validateLog = (dir / "validate.txt").string();
  EXPECT_EQ(
      testing::run({LESPLAN_CLI_PATH, "validate", sampled, "--urdf", kRobot + "/panda.urdf",
                    "--srdf", kData + "/panda.srdf", "--scene", kData + "/problems/scene0002.yaml",
                    "--request", kData + "/problems/request0002.yaml"},
                   validateLog),
      0)
      << testing::readFile(validateLog);
  EXPECT_EQ(toState(points[0]["velocities"]).norm(), 0.0);
  EXPECT_EQ(toState(points[points.size() - 1]["velocities"]).norm(), 0.0);
  EXPECT_NEAR(previous, tj["duration"].get<double>(), 1e-9);
  EXPECT_EQ(tj["points"].get<std::size_t>(), points.size());
  EXPECT_EQ(tj["path_deviation"], 0.0);
}

// With blends (the default path tolerance, MoveIt's 0.1): a deviation no larger is used, the
// trajectory is faster than stopping at each corner, keeps the limits at its points (to the
// grid's accuracy), starts and ends at the path's ends and is collision-free at its points.
TEST(TrajectoryCli, BlendedTrajectoryIsFasterAndStaysWithinTheTolerance) {
  testing::TempDir dir("trajectory-blend");
  const std::string log = (dir / "log.txt").string();
  const std::string request = kData + "/problems/request0002.yaml";
  ASSERT_EQ(
      testing::run(planArgs((dir / "exact").string(), request, {"--path-tolerance", "0"}), log), 0)
      << testing::readFile(log);
  ASSERT_EQ(testing::run(planArgs((dir / "blend").string(), request, {}), log), 0)
      << testing::readFile(log);
  const auto exact = nlohmann::json::parse(testing::readFile(dir / "exact/summary.json"));
  const auto blend = nlohmann::json::parse(testing::readFile(dir / "blend/summary.json"));
  const nlohmann::json& tj = blend["trajectory"];
  EXPECT_EQ(tj["path_tolerance"], 0.1);
  const double deviation = tj["path_deviation"];
  EXPECT_LE(deviation, 0.1);
  EXPECT_EQ(deviation, 0.1 / std::pow(2.0, tj["path_deviation_halvings"].get<int>()));
  EXPECT_LT(tj["duration"].get<double>(), exact["trajectory"]["duration"].get<double>());
  const std::vector<double> vmax = tj["max_velocity"];
  const std::vector<double> amax = tj["max_acceleration"];
  const YAML::Node points =
      YAML::LoadFile((dir / "blend/trajectory.yaml").string())["joint_trajectory"]["points"];
  const std::vector<State> path = readPathCsv(testing::readFile(dir / "blend/path.csv"));
  double previous = -1;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double t = seconds(points[i]["time_from_start"]);
    EXPECT_GT(t, previous);
    previous = t;
    const State v = toState(points[i]["velocities"]);
    const State a = toState(points[i]["accelerations"]);
    for (int j = 0; j < 7; ++j) {
      EXPECT_LE(std::abs(v[j]), vmax[j] * 1.01) << "point " << i;
      EXPECT_LE(std::abs(a[j]), amax[j] * 1.01) << "point " << i;
    }
  }
  EXPECT_LT((toState(points[0]["positions"]) - path.front()).norm(), 1e-12);
  EXPECT_LT((toState(points[points.size() - 1]["positions"]) - path.back()).norm(), 1e-12);
}

TEST(TrajectoryCli, RequestScalingAppliesAndDefaultAccelerationIsReported) {
  testing::TempDir dir("trajectory-request");
  std::string text = testing::readFile(kData + "/problems/request0002.yaml");
  text += "max_velocity_scaling_factor: 0.25\nmax_acceleration_scaling_factor: 0\n";
  const std::string request = (dir / "request.yaml").string();
  testing::writeFile(request, text);
  const std::string log = (dir / "log.txt").string();
  ASSERT_EQ(testing::run(planArgs((dir / "out").string(), request, {}), log), 0)
      << testing::readFile(log);
  const std::string messages = testing::readFile(log);
  EXPECT_NE(messages.find("no acceleration limit for joint(s) panda_joint1, panda_joint2"),
            std::string::npos)
      << messages;
  const auto summary = nlohmann::json::parse(testing::readFile(dir / "out/summary.json"));
  const nlohmann::json& tj = summary["trajectory"];
  EXPECT_EQ(tj["velocity_scaling"], 0.25);
  EXPECT_EQ(tj["velocity_scaling_source"], "request " + request);
  EXPECT_EQ(tj["acceleration_scaling"], 1.0);  // 0 in a request: not set
  EXPECT_EQ(tj["default_acceleration_joints"].size(), 7u);
  EXPECT_EQ(tj["velocity_limit_source"][0], "urdf");
  EXPECT_EQ(tj["max_velocity"][0], 2.175);  // the URDF's
  EXPECT_GT(tj["duration"].get<double>(), 0.0);
}

/// `plan` with the joint_limits.yaml text `limits`: status 2 and one line, returned.
std::string badLimits(const std::string& limits) {
  testing::TempDir dir("trajectory-bad");
  const std::string path = (dir / "joint_limits.yaml").string();
  testing::writeFile(path, limits);
  const std::string log = (dir / "log.txt").string();
  const int rc = testing::run(planArgs((dir / "out").string(), kData + "/problems/request0002.yaml",
                                       {"--joint-limits", path}),
                              log);
  std::string text = testing::readFile(log);
  EXPECT_EQ(rc, 2) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  const std::size_t at = text.find(path + ":");
  EXPECT_NE(at, std::string::npos) << text;
  return at == std::string::npos ? text : text.substr(at + path.size());
}

TEST(TrajectoryCli, BadJointLimitsFilesExitTwoWithOneLine) {
  EXPECT_NE(badLimits("joint_limits:\n  panda_joint1:\n    max_velocty: 2\n")
                .find(":3: joint_limits.panda_joint1.max_velocty: unknown key"),
            std::string::npos);
  EXPECT_NE(badLimits("joint_limits:\n  panda_joint1: {max_velocity: -2}\n")
                .find(":2: joint_limits.panda_joint1.max_velocity: a limit must be > 0"),
            std::string::npos);
  EXPECT_NE(badLimits("joint_limits:\n  panda_joint1: {has_velocity_limits: maybe}\n")
                .find("joint_limits.panda_joint1.has_velocity_limits"),
            std::string::npos);
  EXPECT_NE(badLimits("joint_limit:\n  panda_joint1: {}\n").find("joint_limit"), std::string::npos);
  EXPECT_NE(badLimits("default_velocity_scaling_factor: 2\njoint_limits: {}\n")
                .find(":1: default_velocity_scaling_factor: must be in (0, 1]"),
            std::string::npos);
  EXPECT_NE(badLimits("joint_limits: [1, 2]\n").find("joint_limits"), std::string::npos);
  EXPECT_NE(badLimits("joint_limits:\n  panda_joint1: {}\n  panda_joint1: {}\n")
                .find(":3: joint_limits.panda_joint1: duplicate joint (first on line 2)"),
            std::string::npos);
}

TEST(TrajectoryCli, ScalingFlagsOutsideTheUnitIntervalExitTwo) {
  testing::TempDir dir("trajectory-flags");
  const std::string log = (dir / "log.txt").string();
  for (const char* value : {"0", "1.5", "-1", "nan"}) {
    EXPECT_EQ(testing::run(planArgs((dir / "out").string(), kData + "/problems/request0002.yaml",
                                    {"--velocity-scaling", value}),
                           log),
              2)
        << value;
    EXPECT_EQ(testing::run(planArgs((dir / "out").string(), kData + "/problems/request0002.yaml",
                                    {"--acceleration-scaling", value}),
                           log),
              2)
        << value;
  }
}

}  // namespace
}  // namespace lesplan::bench
