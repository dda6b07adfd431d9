#include "trajectory_output.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "bench_lib/csv_text.h"
#include "lesplan/robot/robot_world.h"

namespace lesplan::cli {
namespace {

/// The shortest text that reads back as `v` (std::to_chars); -0 is written 0.
void appendNumber(std::string& s, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v + 0.0);
  s.append(buf, r.ptr);
}

void appendList(std::string& s, const State& x) {
  s += "[";
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (i > 0) s += ", ";
    appendNumber(s, x[i]);
  }
  s += "]";
}

/// time_from_start as builtin_interfaces/Duration {sec, nanosec}, nanosec in [0, 1e9).
std::string durationYaml(double t) {
  long long ns = std::llround(t * 1e9);
  const long long sec = ns / 1000000000LL;
  ns -= sec * 1000000000LL;
  return "{sec: " + std::to_string(sec) + ", nanosec: " + std::to_string(ns) + "}";
}

/// A scaling factor: the flag's, else the request's, else the joint_limits file's default, else
/// 1.0; `source` says which.
double pickScaling(std::optional<double> flag, std::optional<double> request,
                   const std::string& requestFile, std::optional<double> fileDefault,
                   const std::string& limitsFile, std::string& source) {
  if (flag) return source = "flag", *flag;
  if (request) return source = "request " + requestFile, *request;
  if (fileDefault) return source = "joint_limits " + limitsFile, *fileDefault;
  source = "default";
  return 1.0;
}

}  // namespace

std::optional<TrajectorySetup> trajectorySetup(const Environment& env,
                                               const TrajectoryOptions& options) {
  const auto* world = dynamic_cast<const RobotWorld*>(env.geometry.get());
  if (!world) {
    if (!options.jointLimits.empty()) {
      throw Error("--joint-limits: environment '" + env.name + "' is not a robot");
    }
    return std::nullopt;
  }
  std::optional<JointLimitsFile> file;
  if (!options.jointLimits.empty()) file = JointLimitsFile::fromYamlFile(options.jointLimits);
  TrajectorySetup s;
  s.jointNames = world->robot().jointNames();
  const TrajectorySettings& ts = world->trajectorySettings();
  s.frameId = ts.planningFrame;
  s.limits = resolveJointMotionLimits(world->robot(), file ? &*file : nullptr);
  s.jointLimitsFile = options.jointLimits;
  s.velocityScaling = pickScaling(options.velocityScaling, ts.velocityScaling, ts.scalingSource,
                                  file ? file->defaultVelocityScaling : std::nullopt,
                                  options.jointLimits, s.velocityScalingSource);
  s.accelerationScaling =
      pickScaling(options.accelerationScaling, ts.accelerationScaling, ts.scalingSource,
                  file ? file->defaultAccelerationScaling : std::nullopt, options.jointLimits,
                  s.accelerationScalingSource);
  s.resampleDt = options.resampleDt;
  s.pathTolerance = options.pathTolerance;
  return s;
}

std::optional<TimedPath> parameterizePath(const TrajectorySetup& setup,
                                          const std::vector<State>& path,
                                          const std::function<bool(const Trajectory&)>& valid) {
  if (path.empty()) return std::nullopt;
  for (const std::string& w : setup.limits.warnings) {
    std::fprintf(stderr, "lesplan: warning: %s\n", w.c_str());
  }
  const MotionLimits limits{setup.limits.maxVelocity, setup.limits.maxAcceleration,
                            setup.velocityScaling, setup.accelerationScaling};
  double deviation = setup.pathTolerance;
  for (int halvings = 0;; ++halvings) {
    Trajectory t = Trajectory::timeOptimal(path, limits, deviation);
    if (t.maxDeviation() == 0 || valid(t)) return TimedPath{std::move(t), halvings};
    deviation = deviation / 2 < 1e-4 ? 0.0 : deviation / 2;
  }
}

std::string trajectoryYaml(const TrajectorySetup& setup, const std::optional<TimedPath>& t) {
  const std::string header = "header: {frame_id: " + bench::yamlQuoted(setup.frameId) + "}";
  std::string y = "joint_trajectory:\n  " + header +
                  "\n  joint_names: " + bench::yamlList(setup.jointNames) + "\n  points:";
  const std::vector<TrajectoryPoint> points =
      t ? t->trajectory.resample(setup.resampleDt) : std::vector<TrajectoryPoint>{};
  if (points.empty()) y += " []";
  y += "\n";
  for (const TrajectoryPoint& p : points) {
    y += "    - positions: ";
    appendList(y, p.position);
    y += "\n      velocities: ";
    appendList(y, p.velocity);
    y += "\n      accelerations: ";
    appendList(y, p.acceleration);
    y += "\n      effort: []\n      time_from_start: " + durationYaml(p.time) + "\n";
  }
  y += "multi_dof_joint_trajectory: {" + header + ", joint_names: [], points: []}\n";
  return y;
}

nlohmann::json trajectoryJson(const TrajectorySetup& setup, const std::optional<TimedPath>& t) {
  const auto vec = [](const State& x) {
    return std::vector<double>(x.data(), x.data() + x.size());
  };
  nlohmann::json j;
  j["duration"] = t ? nlohmann::json(t->trajectory.duration()) : nlohmann::json();
  j["points"] = t ? t->trajectory.resample(setup.resampleDt).size() : 0;
  j["resample_dt"] = setup.resampleDt;
  j["frame_id"] = setup.frameId;
  j["path_tolerance"] = setup.pathTolerance;
  // The blend deviation used (0: the polyline exactly, at rest at each corner).
  j["path_deviation"] = t ? nlohmann::json(t->trajectory.maxDeviation()) : nlohmann::json();
  j["path_deviation_halvings"] = t ? t->halvings : 0;
  j["velocity_scaling"] = setup.velocityScaling;
  j["velocity_scaling_source"] = setup.velocityScalingSource;
  j["acceleration_scaling"] = setup.accelerationScaling;
  j["acceleration_scaling_source"] = setup.accelerationScalingSource;
  j["joint_limits_file"] =
      setup.jointLimitsFile.empty() ? nlohmann::json() : nlohmann::json(setup.jointLimitsFile);
  j["max_velocity"] = vec(setup.limits.maxVelocity);
  j["velocity_limit_source"] = setup.limits.velocitySource;
  j["max_acceleration"] = vec(setup.limits.maxAcceleration);
  j["acceleration_limit_source"] = setup.limits.accelerationSource;
  std::vector<std::string> defaultVelocity, defaultAcceleration;
  for (std::size_t i = 0; i < setup.jointNames.size(); ++i) {
    if (setup.limits.velocitySource[i] == "default") defaultVelocity.push_back(setup.jointNames[i]);
    if (setup.limits.accelerationSource[i] == "default") {
      defaultAcceleration.push_back(setup.jointNames[i]);
    }
  }
  j["default_velocity_joints"] = defaultVelocity;
  j["default_acceleration_joints"] = defaultAcceleration;
  j["default_max_velocity"] = kDefaultMaxVelocity;
  j["default_max_acceleration"] = kDefaultMaxAcceleration;
  j["warnings"] = setup.limits.warnings;
  return j;
}

}  // namespace lesplan::cli
