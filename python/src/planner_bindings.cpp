// lesplan.Planner: a planner built from modules given by name or as objects (Python samplers
// included), run with the GIL released, read as NumPy arrays.
#include <pybind11/stl.h>

#include <charconv>
#include <cmath>
#include <optional>

#include "graph_handle.h"
#include "python_sampler.h"

namespace lesplan::python {
namespace {

/// The planner with what it refers to, and the state that keeps Python's use of it safe: one
/// run() at a time, no reads while it plans, no run() while zero-copy arrays of it are alive, no
/// run() after a run() that an error of the C++ modules stopped midway (the graph may be
/// inconsistent then). An exception from Python code (KeyboardInterrupt between iterations, or
/// anything a Python sampler's sample() or update() raised) leaves the planner usable.
struct PyPlanner {
  std::shared_ptr<Environment> environment;
  std::unique_ptr<Planner> planner;
  /// The Python sampler among the planner's modules (owned by the planner), or null.
  PythonSampler* pythonSampler = nullptr;
  bool busy = false;
  std::string failure;
  int liveArrays = 0;

  [[nodiscard]] const Planner& readable() const {
    if (busy) throw Error("the planner is running: read it after run() returns");
    return *planner;
  }
};

/// Keeps the planner alive and counts the zero-copy arrays that refer to its memory.
struct ArrayGuard {
  explicit ArrayGuard(py::object owner) : owner_(std::move(owner)) {
    ++owner_.cast<PyPlanner&>().liveArrays;
  }
  ~ArrayGuard() { --owner_.cast<PyPlanner&>().liveArrays; }
  ArrayGuard(const ArrayGuard&) = delete;
  ArrayGuard& operator=(const ArrayGuard&) = delete;

 private:
  py::object owner_;
};

std::unique_ptr<Sampler> makeSampler(const py::object& sampler, const py::object& params,
                                     PythonSampler*& python) {
  if (py::isinstance<py::str>(sampler)) {
    const std::string name = sampler.cast<std::string>();
    return registries().samplers.create(name, toParams(params, "sampler '" + name + "'"));
  }
  if (!params.is_none()) throw Error("sampler_params apply to a sampler given by name");
  if (py::isinstance<SamplerModule>(sampler)) return sampler.cast<SamplerModule&>().take();
  if (!py::hasattr(sampler, "sample")) {
    throw Error("sampler must be a registered name, lesplan.sampler(...) or a lesplan.Sampler");
  }
  auto made = std::make_unique<PythonSampler>(sampler);
  python = made.get();
  return made;
}

/// A module given by name (with its `*_params`) goes into `spec`; one given as an object into
/// `given` (its params must be None).
template <class T>
void chooseModule(const py::object& module, const py::object& params, const std::string& kind,
                  ModuleSpec& spec, std::unique_ptr<T>& given) {
  if (py::isinstance<py::str>(module)) {
    const std::string name = module.cast<std::string>();
    spec = {name, toParams(params, kind + " '" + name + "'")};
    return;
  }
  if (!params.is_none()) throw Error(kind + "_params apply to a " + kind + " given by name");
  if (!py::isinstance<OwnedModule<T>>(module))
    throw Error(kind + " must be a registered name or lesplan." + kind + "(...)");
  given = module.cast<OwnedModule<T>&>().take();
}

/// The pipeline settings given as keywords (PipelineOptions; None: the setting's default), each
/// converted as the Python value says (an int as its decimal text, so that every uint64 seed
/// fits) and checked by its declaration.
PipelineOptions pipelineOptions(const py::dict& settings) {
  Params given;
  for (const auto& [key, value] : settings) {
    const std::string name = py::str(key);
    if (value.is_none()) continue;
    if (py::isinstance<py::bool_>(value)) {
      given.set(name, value.cast<bool>());
    } else if (PyIndex_Check(value.ptr()) && !PySequence_Check(value.ptr())) {
      given.set(name, std::string(py::str(py::int_(py::reinterpret_borrow<py::object>(value)))));
    } else if (py::isinstance<py::str>(value)) {
      given.set(name, value.cast<std::string>());
    } else {
      given.set(name, py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>());
    }
  }
  const ParamSet<PipelineOptions>& set = PipelineOptions::paramSet();
  return set.read(resolveParams(set.specs(), given, set.module()));
}

struct PlannerArgs {
  py::object sampler, growth, processing, refinement;
  std::optional<std::string> collision;
  py::object samplerParams, growthParams, processingParams, collisionParams, refinementParams;
  py::dict settings;
};

/// buildPlanner() of the spec the arguments describe, with the modules given as objects;
/// `python` is set to the Python sampler, if the sampler is one.
std::unique_ptr<Planner> build(const Environment& env, const PlannerArgs& a,
                               PythonSampler*& python) {
  PipelineSpec spec;
  static_cast<PipelineOptions&>(spec) = pipelineOptions(a.settings);
  PlannerModules given;
  if (py::isinstance<py::str>(a.sampler)) {
    const std::string name = a.sampler.cast<std::string>();
    spec.sampler = {name, toParams(a.samplerParams, "sampler '" + name + "'")};
  } else {
    given.sampler = makeSampler(a.sampler, a.samplerParams, python);
  }
  chooseModule(a.growth, a.growthParams, "growth", spec.growth, given.growth);
  chooseModule(a.processing, a.processingParams, "processing", spec.processing, given.processing);
  chooseModule(a.refinement, a.refinementParams, "refinement", spec.refinement, given.refinement);
  spec.collision = {a.collision.value_or(""),
                    toParams(a.collisionParams,
                             "collision '" + a.collision.value_or(env.defaultCollision) + "'")};
  return buildPlanner(registries(), env, spec, std::move(given));
}

PyPlanner makePlanner(std::shared_ptr<Environment> env, PlannerArgs args) {
  if (!env) throw Error("Planner needs an Environment");
  PyPlanner p;
  p.planner = build(*env, args, p.pythonSampler);
  p.environment = std::move(env);
  return p;
}

/// The pipeline settings as (name, Python default, type, doc): the default None for a setting
/// whose default is the text "default" (eta: the environment's), an int for an integer, a float
/// for a double, else the text.
py::list pipelineSettings() {
  py::list out;
  for (const ParamSpec& spec : PipelineOptions::paramSet().specs()) {
    py::object value;
    const ParamValue& d = spec.defaultValue;
    if (const auto* text = std::get_if<std::string>(&d)) {
      std::uint64_t n = 0;
      const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), n);
      if (*text == "default") {
        value = py::none();
      } else if (spec.check && !text->empty() && ec == std::errc() &&
                 end == text->data() + text->size()) {
        value = py::int_(n);
      } else {
        value = py::str(*text);
      }
    } else if (const auto* b = std::get_if<bool>(&d)) {
      value = py::bool_(*b);
    } else if (const auto* i = std::get_if<std::int64_t>(&d)) {
      value = py::int_(*i);
    } else {
      value = py::float_(std::get<double>(d));
    }
    out.append(py::make_tuple(spec.name, value, spec.typeSummary(), spec.description));
  }
  return out;
}

/// Planner.run(): plans with the GIL released; every 50 ms of planning time it takes the GIL to
/// let Python handle signals (Ctrl-C raises KeyboardInterrupt between iterations, the planner
/// intact; with a Python sampler, Python may raise it inside the sampler's call, which leaves the
/// planner intact too).
void run(PyPlanner& p, std::optional<double> seconds, std::optional<std::int64_t> iterations,
         std::optional<double> targetCost) {
  if (p.busy) throw Error("run(): the planner is already running");
  if (!p.failure.empty())
    throw Error("run(): an earlier run() stopped on an error (" + p.failure + ")");
  if (p.liveArrays > 0)
    throw Error(
        "run(): arrays from tree() still refer to the planner's memory; delete them or "
        "use tree(copy=True)");
  if (!seconds && !iterations) throw Error("run() needs a budget: seconds=... or iterations=...");
  Termination t;
  if (seconds) {
    if (!(*seconds > 0.0))
      throw Error("run(): seconds must be positive, got " + std::to_string(*seconds));
    t.seconds = *seconds;
  }
  if (iterations) {
    if (*iterations < 1)
      throw Error("run(): iterations must be >= 1, got " + std::to_string(*iterations));
    t.iterations = static_cast<std::uint64_t>(*iterations);
  }
  if (targetCost) {
    if (std::isnan(*targetCost)) throw Error("run(): target_cost is NaN");
    t.targetCost = *targetCost;
  }
  bool interrupted = false;
  const auto checkSignals = [&interrupted](const PlannerStats&) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      interrupted = true;
      throw py::error_already_set();
    }
  };
  p.busy = true;
  try {
    py::gil_scoped_release release;
    p.planner->run(t, checkSignals);
  } catch (const std::exception& e) {
    p.busy = false;
    const bool fromPython = p.pythonSampler != nullptr && p.pythonSampler->takeRaised();
    if (!interrupted && !fromPython) p.failure = e.what();
    throw;
  }
  p.busy = false;
}

py::dict statsDict(const PyPlanner& p) {
  const Planner& planner = p.readable();
  const PlannerStats& s = planner.stats();
  py::dict d;
  d["iterations"] = s.iterations;
  d["vertices"] = s.vertices;
  d["edges"] = s.edges;
  d["rewirings"] = s.rewirings;
  d["state_checks"] = s.stateChecks;
  d["motion_checks"] = s.motionChecks;
  d["planning_time"] = s.planningTime;
  d["first_solution_time"] = s.firstSolutionTime;
  d["first_solution_iteration"] = s.firstSolutionIteration;
  d["first_solution_cost"] = s.firstSolutionCost;
  d["best_cost"] = s.bestCost;
  d["best_unrefined_cost"] = s.bestUnrefinedCost;
  d["path_cost"] = planner.solutionPathCost();
  py::dict counters;
  for (const auto& [name, value] : planner.moduleCounters()) counters[py::str(name)] = value;
  d["counters"] = counters;
  const RefinementStats& r = s.refinement;
  py::dict refinement;
  refinement["calls"] = r.calls;
  refinement["improvements"] = r.improvements;
  refinement["skipped"] = r.skipped;
  refinement["deadline_hits"] = r.deadlineHits;
  refinement["rejected"] = r.rejected;
  refinement["inserted_vertices"] = r.insertedVertices;
  refinement["motion_checks"] = r.motionChecks;
  refinement["seconds"] = r.seconds;
  refinement["improvement"] = r.improvement;
  d["refinement"] = refinement;
  return d;
}

py::array_t<double> path(const PyPlanner& p) {
  const Planner& planner = p.readable();
  const std::vector<State> states = planner.solutionPath();
  const auto d = static_cast<py::ssize_t>(planner.problem().space.dimension());
  py::array_t<double> out({static_cast<py::ssize_t>(states.size()), d});
  auto r = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < states.size(); ++i)
    for (py::ssize_t j = 0; j < d; ++j) r(static_cast<py::ssize_t>(i), j) = states[i][j];
  return out;
}

/// (k, 3) rows of (time, cost, iteration) per improvement of the best cost.
py::array_t<double> trace(const PyPlanner& p) {
  const std::vector<TracePoint>& points = p.readable().stats().trace;
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto r = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    r(k, 0) = points[i].time;
    r(k, 1) = points[i].cost;
    r(k, 2) = static_cast<double>(points[i].iteration);
  }
  return out;
}

/// ids and parents (-1: none) as new arrays; g, lmc and states copied too, or, without `copy`,
/// read-only views of the graph's own storage (they pin the planner: run() refuses while a view
/// exists).
py::tuple tree(py::object self, bool copy) {
  const PyPlanner& p = self.cast<const PyPlanner&>();
  const ConnectivityGraph& g = p.readable().graph();
  const auto n = static_cast<py::ssize_t>(g.numVertices());
  const auto d = static_cast<py::ssize_t>(g.dimension());
  py::array_t<std::int64_t> ids(n), parents(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    ids.mutable_data()[i] = i;
    parents.mutable_data()[i] = idOf(g.parent(VertexId(static_cast<std::uint32_t>(i))));
  }
  if (copy) {
    py::array_t<double> gs(n), lmcs(n), states({n, d});
    std::copy(g.gData(), g.gData() + n, gs.mutable_data());
    std::copy(g.lmcData(), g.lmcData() + n, lmcs.mutable_data());
    std::copy(g.stateData(), g.stateData() + n * d, states.mutable_data());
    return py::make_tuple(ids, parents, gs, lmcs, states);
  }
  py::object guard = py::cast(std::make_unique<ArrayGuard>(self));
  auto view = [&guard](std::vector<py::ssize_t> shape, const double* data) {
    py::array_t<double> a(shape, data, guard);
    a.attr("flags").attr("writeable") = false;
    return a;
  };
  return py::make_tuple(ids, parents, view({n}, g.gData()), view({n}, g.lmcData()),
                        view({n, d}, g.stateData()));
}

}  // namespace

void bindPlanner(py::module_& m) {
  m.def("_pipeline_settings", &pipelineSettings,
        "the pipeline settings (Planner's keywords besides the modules) as (name, default, type, "
        "doc) tuples, from their one declaration");
  py::class_<ArrayGuard>(m, "_ArrayGuard");
  py::class_<PyPlanner>(m, "_Planner")
      .def(py::init([](std::shared_ptr<Environment> env, py::object sampler, py::object growth,
                       py::object processing, std::optional<std::string> collision,
                       py::object refinement, py::object samplerParams, py::object growthParams,
                       py::object processingParams, py::object collisionParams,
                       py::object refinementParams, py::dict settings) {
             return makePlanner(
                 std::move(env),
                 {sampler, growth, processing, refinement, collision, samplerParams, growthParams,
                  processingParams, collisionParams, refinementParams, std::move(settings)});
           }),
           py::arg("env"), py::kw_only(), py::arg("sampler") = "informed",
           py::arg("growth") = "extend", py::arg("processing") = "rrt-sharp",
           py::arg("collision") = py::none(), py::arg("refinement") = "none",
           py::arg("sampler_params") = py::none(), py::arg("growth_params") = py::none(),
           py::arg("processing_params") = py::none(), py::arg("collision_params") = py::none(),
           py::arg("refinement_params") = py::none(), py::arg("settings") = py::dict())
      .def("_run", &run, py::arg("seconds") = py::none(), py::arg("iterations") = py::none(),
           py::arg("target_cost") = py::none())
      .def("_stats", &statsDict)
      .def("path", &path, "the best path, start to goal, as an (n, d) array ((0, d): none)")
      .def("_trace", &trace)
      .def("_tree", &tree, py::arg("copy") = true)
      .def_property_readonly("graph",
                             [](py::object self) {
                               const auto* p = self.cast<const PyPlanner*>();
                               return GraphHandle{self, [p]() -> const ConnectivityGraph& {
                                                    return p->readable().graph();
                                                  }};
                             })
      .def_property_readonly("environment", [](const PyPlanner& p) { return p.environment; })
      .def_property_readonly("eta", [](const PyPlanner& p) { return p.readable().options().eta; })
      .def_property_readonly("seed",
                             [](const PyPlanner& p) { return p.readable().options().seed; });
}

}  // namespace lesplan::python
