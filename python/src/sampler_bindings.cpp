// What a Python sampler sees (lesplan.View, lesplan.Rng, lesplan.Changes) and the registered
// modules as Python objects (lesplan.sampler(), lesplan.growth(), ...).
#include <pybind11/stl.h>

#include "graph_handle.h"
#include "python_sampler.h"

namespace lesplan::python {
namespace {

py::array_t<std::int64_t> ids(const std::vector<VertexId>& vertices) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(vertices.size()));
  std::int64_t* p = out.mutable_data();
  for (std::size_t i = 0; i < vertices.size(); ++i) p[i] = idOf(vertices[i]);
  return out;
}

py::array_t<std::int64_t> reparented(const std::vector<ParentChange>& changes) {
  py::array_t<std::int64_t> out({static_cast<py::ssize_t>(changes.size()), py::ssize_t{3}});
  auto r = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < changes.size(); ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    r(k, 0) = idOf(changes[i].vertex);
    r(k, 1) = idOf(changes[i].oldParent);
    r(k, 2) = idOf(changes[i].newParent);
  }
  return out;
}

double heuristic(const ViewHandle& h, const py::object& x) {
  const PlannerView& view = h.get();
  if (PyIndex_Check(x.ptr()) && !PySequence_Check(x.ptr()))
    return view.heuristic(h.vertex(py::cast<std::int64_t>(x)));
  return view.heuristic(toState(x, view.space.dimension(), "heuristic(x)"));
}

void bindView(py::module_& m) {
  using V = ViewHandle;
  py::class_<V>(m, "View",
                "The read-only planner view a Python sampler receives (valid during the call): "
                "the graph with g, lmc, parents and children, c_best, the heuristic and eta.")
      .def_property_readonly(
          "graph",
          [](py::object self) {
            const V* h = self.cast<const V*>();
            h->get();
            return GraphHandle{self, [h]() -> const ConnectivityGraph& { return h->get().graph; }};
          })
      .def_property_readonly("dimension", [](const V& h) { return h.get().space.dimension(); })
      .def_property_readonly("num_vertices", [](const V& h) { return h.get().graph.numVertices(); })
      .def_property_readonly("c_best", [](const V& h) { return h.get().bestCost; })
      .def_property_readonly("has_solution", [](const V& h) { return h.get().hasSolution(); })
      .def_property_readonly("eta", [](const V& h) { return h.get().eta; })
      .def_property_readonly("start", [](const V& h) { return h.get().start.value(); })
      .def_property_readonly("best_goal", [](const V& h) { return idOf(h.get().bestGoal); })
      .def_property_readonly("goal_vertices", [](const V& h) { return ids(h.get().goalVertices); })
      .def_property_readonly("start_state", [](const V& h) { return toArray(h.get().startState); })
      .def_property_readonly("goal_state",
                             [](const V& h) { return toArray(h.get().goal.representative()); })
      .def_property_readonly("lower", [](const V& h) { return toArray(h.get().space.lower()); })
      .def_property_readonly("upper", [](const V& h) { return toArray(h.get().space.upper()); })
      .def("heuristic", &heuristic, py::arg("x"),
           "admissible cost-to-go C_min * distance(x, X_goal) of a state or a vertex id")
      .def(
          "state",
          [](const V& h, std::int64_t v) { return toArray(h.get().graph.state(h.vertex(v))); },
          py::arg("v"))
      .def(
          "g", [](const V& h, std::int64_t v) { return h.get().graph.g(h.vertex(v)); },
          py::arg("v"))
      .def(
          "lmc", [](const V& h, std::int64_t v) { return h.get().graph.lmc(h.vertex(v)); },
          py::arg("v"))
      .def(
          "parent",
          [](const V& h, std::int64_t v) { return idOf(h.get().graph.parent(h.vertex(v))); },
          py::arg("v"))
      .def(
          "children",
          [](const V& h, std::int64_t v) {
            py::list out;
            h.get().graph.forEachChild(h.vertex(v), [&](VertexId c) { out.append(c.value()); });
            return out;
          },
          py::arg("v"));
}

void bindRng(py::module_& m) {
  using R = RngHandle;
  py::class_<R>(m, "Rng",
                "The planner's seeded generator (xoshiro256**) during a sampler call, or one of "
                "its own: Rng(seed). Every random choice of a sampler must draw from it.")
      .def(py::init<std::uint64_t>(), py::arg("seed"))
      .def("next_u64", [](const R& r) { return r.get().nextU64(); })
      .def("uniform01", [](const R& r) { return r.get().uniform01(); })
      .def(
          "uniform", [](const R& r, double a, double b) { return r.get().uniform(a, b); },
          py::arg("a"), py::arg("b"))
      .def(
          "uniform_index",
          [](const R& r, std::uint64_t n) {
            if (n == 0) throw Error("uniform_index(n) needs n > 0");
            return r.get().uniformIndex(n);
          },
          py::arg("n"))
      .def(
          "normal",
          [](const R& r, std::optional<py::ssize_t> size) -> py::object {
            if (!size) return py::float_(r.get().normal());
            if (*size < 0) throw Error("normal(size): size must be >= 0");
            py::array_t<double> out(*size);
            for (py::ssize_t i = 0; i < *size; ++i) out.mutable_data()[i] = r.get().normal();
            return std::move(out);
          },
          py::arg("size") = py::none(), "a standard normal value, or `size` of them in order")
      .def(
          "unit_ball",
          [](const R& r, int d) {
            if (d < 1) throw Error("unit_ball(d) needs d >= 1");
            State x(d);
            r.get().unitBall(x);
            return toArray(x);
          },
          py::arg("d"))
      .def(
          "unit_direction",
          [](const R& r, int d) {
            if (d < 1) throw Error("unit_direction(d) needs d >= 1");
            State x(d);
            r.get().unitDirection(x);
            return toArray(x);
          },
          py::arg("d"));
}

void bindChanges(py::module_& m) {
  using C = ChangesHandle;
  py::class_<C>(m, "Changes",
                "One iteration's graph changes, valid during update(): added vertices, parent "
                "changes (vertex, old parent, new parent; -1: none), vertices whose g changed.")
      .def_property_readonly("added", [](const C& c) { return ids(c.get().added); })
      .def_property_readonly("reparented",
                             [](const C& c) { return reparented(c.get().reparented); })
      .def_property_readonly("cost_changed", [](const C& c) { return ids(c.get().costChanged); })
      .def_property_readonly("view", [](const C& c) {
        c.get();
        return c.view;
      });
}

py::dict countersDict(const CounterList& counters) {
  py::dict out;
  for (const auto& [name, value] : counters) out[py::str(name)] = value;
  return out;
}

void bindSamplerModule(py::module_& m) {
  using S = SamplerModule;
  py::class_<S>(m, "SamplerModule",
                "A registered sampler (lesplan.sampler(name, **params)): give it to a Planner, "
                "or drive it from a Python sampler with setup, sample and update.")
      .def_property_readonly("name", &S::name)
      .def(
          "setup", [](const S& s, const ViewHandle& v) { s.get().setup(v.get()); }, py::arg("view"))
      .def(
          "sample",
          [](const S& s, const ViewHandle& v, const RngHandle& r) {
            State x(v.get().space.dimension());
            s.get().sample(v.get(), r.get(), x);
            return toArray(x);
          },
          py::arg("view"), py::arg("rng"))
      .def(
          "update",
          [](const S& s, const ChangesHandle& c) {
            s.get().update(py::cast<const ViewHandle&>(c.view).get(), c.get());
          },
          py::arg("changes"))
      .def("counters", [](const S& s) {
        CounterList out;
        s.get().counters(out);
        return countersDict(out);
      });
}

template <class T, class R>
void bindOwnedModule(py::module_& m, const char* type, const char* factory, const R& registry) {
  using M = OwnedModule<T>;
  py::class_<M>(m, type).def_property_readonly("name", &M::name);
  m.def(
      factory,
      [&registry](const std::string& name, const py::kwargs& params) {
        return M(registry.kind(), name,
                 registry.create(name, toParams(params, registry.kind() + " '" + name + "'")));
      },
      py::arg("name"));
}

}  // namespace

void bindSamplers(py::module_& m) {
  bindGraph(m);
  bindView(m);
  bindRng(m);
  bindChanges(m);
  bindSamplerModule(m);
  m.def(
      "sampler",
      [](const std::string& name, const py::kwargs& params) {
        return SamplerModule(
            "sampler", name,
            registries().samplers.create(name, toParams(params, "sampler '" + name + "'")));
      },
      py::arg("name"), "a registered sampler with its parameters");
  // For C++ hosts that embed the interpreter (the conformance test): a Python sampler as a C++
  // Sampler, in a capsule holding a std::unique_ptr<Sampler> to move out.
  m.def("_sampler_capsule", [](py::object sampler) {
    auto* held = new std::unique_ptr<Sampler>(std::make_unique<PythonSampler>(std::move(sampler)));
    return py::capsule(held, kSamplerCapsuleName, [](PyObject* capsule) {
      delete static_cast<std::unique_ptr<Sampler>*>(
          PyCapsule_GetPointer(capsule, kSamplerCapsuleName));
    });
  });
  bindOwnedModule<Growth>(m, "GrowthModule", "growth", registries().growth);
  bindOwnedModule<Processing>(m, "ProcessingModule", "processing", registries().processing);
  py::class_<RefinementModule>(m, "RefinementModule")
      .def_property_readonly("name", &RefinementModule::name);
  m.def(
      "refinement",
      [](const std::string& name, const py::kwargs& params) {
        return RefinementModule(
            "refinement", name,
            makeRefinement(registries(), {name, toParams(params, "refinement '" + name + "'")}));
      },
      py::arg("name"), "a refinement module (stages joined by '+', parameters STAGE.KEY)");
}

}  // namespace lesplan::python
