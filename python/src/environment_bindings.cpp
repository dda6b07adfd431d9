// lesplan.Environment: a registered environment by name, or one from a file (every `type:` the
// loader knows, MoveIt ones included), or a MoveIt problem given as files.
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <optional>

#include "bindings.h"
#include "lesplan/environments/environment_file.h"
#include "lesplan/robot/moveit_environment.h"

namespace lesplan::python {
namespace {

std::shared_ptr<Environment> registered(const std::string& name, const py::kwargs& params) {
  return registries().environments.create(name, toParams(params, "environment '" + name + "'"));
}

/// goal_pose=(LINK, [x, y, z, qx, qy, qz, qw]) with its tolerances, as `lesplan plan --goal-pose`
/// takes it (makePoseTarget).
MoveItPoseTarget poseTarget(const py::tuple& goalPose, const std::optional<double>& position,
                            const std::optional<double>& orientation) {
  if (goalPose.size() != 2) {
    throw Error("goal_pose takes (link, [x, y, z, qx, qy, qz, qw]), got " +
                std::to_string(goalPose.size()) + " items");
  }
  const auto v = goalPose[1].cast<std::vector<double>>();
  if (v.size() != 7) {
    throw Error("goal_pose: the pose takes 7 values (x y z qx qy qz qw), got " +
                std::to_string(v.size()));
  }
  std::array<double, 7> pose{};
  std::copy(v.begin(), v.end(), pose.begin());
  return makePoseTarget(goalPose[0].cast<std::string>(), pose, position, orientation, "goal_pose",
                        {"position_tolerance", "orientation_tolerance"});
}

std::shared_ptr<Environment> moveit(const std::string& urdf, const std::string& srdf,
                                    const std::string& group, const std::string& scene,
                                    const std::string& request,
                                    const std::vector<std::string>& packagePaths,
                                    const std::string& collision, bool strict,
                                    const std::optional<py::tuple>& goalPose,
                                    const std::optional<double>& positionTolerance,
                                    const std::optional<double>& orientationTolerance,
                                    const std::string& poseGoalMode, int nearestIkSolutions) {
  MoveItProblemSpec spec;
  spec.urdf = urdf;
  spec.srdf = srdf;
  spec.group = group;
  spec.scene = scene;
  spec.request = request;
  spec.packagePaths = packagePaths;
  spec.collision = collision;
  spec.strict = strict;
  if (goalPose) {
    spec.goalPose = poseTarget(*goalPose, positionTolerance, orientationTolerance);
  } else if (positionTolerance || orientationTolerance) {
    throw Error("position_tolerance and orientation_tolerance apply to goal_pose only");
  }
  spec.poseGoalMode = parsePoseGoalMode(poseGoalMode);
  if (nearestIkSolutions < 1) {
    throw Error("nearest_ik_solutions must be >= 1, got " + std::to_string(nearestIkSolutions));
  }
  spec.nearestIkSolutions = nearestIkSolutions;
  return makeMoveItEnvironment(spec);
}

}  // namespace

void bindEnvironment(py::module_& m) {
  using E = Environment;
  py::class_<E, std::shared_ptr<E>>(
      m, "Environment",
      "A planning problem with its experiment's defaults: Environment(name, **params) for a "
      "registered one (see modules()['environments']), Environment.from_file(path) for an "
      "environment file, Environment.from_moveit(urdf=..., srdf=..., ...) for a MoveIt problem.")
      .def(py::init(&registered), py::arg("name"))
      .def_static(
          "from_file",
          [](const std::string& path) -> std::shared_ptr<E> { return loadEnvironmentFile(path); },
          py::arg("path"))
      .def_static("from_moveit", &moveit, py::kw_only(), py::arg("urdf"), py::arg("srdf"),
                  py::arg("group") = "", py::arg("scene") = "", py::arg("request") = "",
                  py::arg("package_paths") = std::vector<std::string>{},
                  py::arg("collision") = "bullet", py::arg("strict") = false,
                  py::arg("goal_pose") = py::none(), py::arg("position_tolerance") = py::none(),
                  py::arg("orientation_tolerance") = py::none(),
                  py::arg("pose_goal_mode") = "region",
                  py::arg("nearest_ik_solutions") = kDefaultNearestIkSolutions,
                  "A MoveIt problem: the URDF, SRDF and group, a scene and a request; goal_pose="
                  "(link, [x, y, z, qx, qy, qz, qw]) replaces the request's goal with that pose "
                  "of the link (tolerances: MoveIt's defaults 1e-4 m and 1e-3 rad), "
                  "pose_goal_mode 'region' or 'nearest-ik' (of nearest_ik_solutions IK "
                  "solutions, the one nearest the start), as `lesplan plan` takes them")
      .def_readonly("name", &E::name)
      .def_readonly("default_eta", &E::defaultEta)
      .def_readonly("default_collision", &E::defaultCollision)
      .def_readonly("ignored_joints", &E::ignoredJoints,
                    "joints the URDF declares fixed whose values the files gave (ignored)")
      .def_readonly("warnings", &E::warnings,
                    "one line each for what the files give that was ignored (file:line: field)")
      .def_property_readonly("dimension", [](const E& e) { return e.problem.space.dimension(); })
      .def_property_readonly("coordinates", &Environment::coordinateNames)
      .def_property_readonly("lower", [](const E& e) { return toArray(e.problem.space.lower()); })
      .def_property_readonly("upper", [](const E& e) { return toArray(e.problem.space.upper()); })
      .def_property_readonly("start", [](const E& e) { return toArray(e.problem.start); })
      .def_property_readonly("goal",
                             [](const E& e) { return toArray(e.problem.goal->representative()); })
      .def(
          "state_cost",
          [](const E& e, const py::object& x) {
            return e.problem.objective->stateCost(
                toState(x, e.problem.space.dimension(), "state_cost(x)"));
          },
          py::arg("x"))
      .def(
          "goal_distance",
          [](const E& e, const py::object& x) {
            return e.problem.goal->distance(
                toState(x, e.problem.space.dimension(), "goal_distance(x)"));
          },
          py::arg("x"))
      .def("__repr__", [](const E& e) {
        return "<lesplan.Environment '" + e.name +
               "' d=" + std::to_string(e.problem.space.dimension()) + ">";
      });
}

}  // namespace lesplan::python
