// lesplan.Environment: a registered environment by name, or one from a file (every `type:` the
// loader knows, MoveIt ones included), or a MoveIt problem given as files.
#include <pybind11/stl.h>

#include "bindings.h"
#include "lesplan/environments/environment_file.h"
#include "lesplan/robot/moveit_environment.h"

namespace lesplan::python {
namespace {

std::shared_ptr<Environment> registered(const std::string& name, const py::kwargs& params) {
  return registries().environments.create(name, toParams(params, "environment '" + name + "'"));
}

std::shared_ptr<Environment> moveit(const std::string& urdf, const std::string& srdf,
                                    const std::string& group, const std::string& scene,
                                    const std::string& request,
                                    const std::vector<std::string>& packagePaths,
                                    const std::string& collision, bool strict) {
  MoveItProblemSpec spec;
  spec.urdf = urdf;
  spec.srdf = srdf;
  spec.group = group;
  spec.scene = scene;
  spec.request = request;
  spec.packagePaths = packagePaths;
  spec.collision = collision;
  spec.strict = strict;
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
                  py::arg("collision") = "bullet", py::arg("strict") = false)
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
