// docs/python.md's Python sampler (path_bias.py, the twin of the C++ plugin path_bias_plugin.cpp)
// through the sampler conformance suite: this program embeds the interpreter, imports the
// `lesplan` module of the build tree and registers the Python class as the sampler "py-path-bias".
#include <pybind11/embed.h>

#include <memory>

#include "lesplan/testing/sampler_conformance.h"

namespace py = pybind11;

namespace {

/// Starts the interpreter once (never finalised: modules may hold Python objects until exit) with
/// the build tree's package and this folder on sys.path; releases nothing, the GIL stays with the
/// test thread.
void startPython() {
  static const bool started = [] {
    py::initialize_interpreter();
    py::module_ sys = py::module_::import("sys");
    py::list path = sys.attr("path");
    const std::string dirs = LESPLAN_PYTHON_PATH;
    std::size_t begin = 0;
    for (std::size_t end; (end = dirs.find(':', begin)) != std::string::npos; begin = end + 1)
      path.insert(0, dirs.substr(begin, end - begin));
    path.insert(0, dirs.substr(begin));
    return true;
  }();
  (void)started;
}

/// The Python sampler path_bias.PathBiasSampler(sigma) as a C++ Sampler.
std::unique_ptr<lesplan::Sampler> makePythonPathBias(double sigma) {
  startPython();
  py::gil_scoped_acquire gil;
  py::object sampler = py::module_::import("path_bias").attr("PathBiasSampler")(sigma);
  py::object capsule = py::module_::import("lesplan._lesplan").attr("_sampler_capsule")(sampler);
  auto* held = static_cast<std::unique_ptr<lesplan::Sampler>*>(
      PyCapsule_GetPointer(capsule.ptr(), "lesplan.Sampler"));
  if (held == nullptr) throw py::error_already_set();
  return std::move(*held);
}

const lesplan::Registries& pythonRegistries() {
  static const lesplan::Registries registries = [] {
    lesplan::Registries r;
    lesplan::registerBuiltins(r);
    r.samplers.add(
        {"py-path-bias",
         "the Python twin of the example path-bias plugin",
         {{"sigma", lesplan::ParamType::kDouble, 0.1, "standard deviation"}},
         [](const lesplan::Params& p) { return makePythonPathBias(p.getDouble("sigma")); }});
    return r;
  }();
  return registries;
}

}  // namespace

LESPLAN_SAMPLER_CONFORMANCE(PythonPathBias, pythonRegistries,
                            lesplan::testing::SamplerCase{"py-path-bias"},
                            lesplan::testing::SamplerCase{"py-path-bias", {{"sigma", 0.02}}});
