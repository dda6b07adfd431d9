// lesplan.Graph: the connectivity graph, read-only, one vertex at a time or as copied arrays.
#include <pybind11/stl.h>

#include "graph_handle.h"

namespace lesplan::python {

VertexId checkedVertex(const ConnectivityGraph& graph, std::int64_t id) {
  if (id < 0 || static_cast<std::uint64_t>(id) >= graph.numVertices()) {
    throw Error("vertex " + std::to_string(id) + " does not exist (the graph has " +
                std::to_string(graph.numVertices()) + " vertices)");
  }
  return VertexId(static_cast<std::uint32_t>(id));
}

namespace {

py::list children(const ConnectivityGraph& graph, std::int64_t id) {
  py::list out;
  graph.forEachChild(checkedVertex(graph, id), [&](VertexId c) { out.append(idOf(c)); });
  return out;
}

py::list neighbors(const ConnectivityGraph& graph, std::int64_t id) {
  py::list out;
  graph.forEachNeighbor(checkedVertex(graph, id), [&](VertexId u, double cost) {
    out.append(py::make_tuple(idOf(u), cost));
  });
  return out;
}

template <class F>
py::array_t<double> perVertex(const ConnectivityGraph& graph, F value) {
  py::array_t<double> out(static_cast<py::ssize_t>(graph.numVertices()));
  double* p = out.mutable_data();
  for (std::uint32_t i = 0; i < graph.numVertices(); ++i) p[i] = value(VertexId(i));
  return out;
}

py::array_t<std::int64_t> parents(const ConnectivityGraph& graph) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(graph.numVertices()));
  std::int64_t* p = out.mutable_data();
  for (std::uint32_t i = 0; i < graph.numVertices(); ++i) p[i] = idOf(graph.parent(VertexId(i)));
  return out;
}

py::array_t<double> states(const ConnectivityGraph& graph) {
  const auto n = static_cast<py::ssize_t>(graph.numVertices());
  py::array_t<double> out({n, static_cast<py::ssize_t>(graph.dimension())});
  std::copy(graph.stateData(), graph.stateData() + n * graph.dimension(), out.mutable_data());
  return out;
}

}  // namespace

void bindGraph(py::module_& m) {
  using G = GraphHandle;
  py::class_<G>(m, "Graph",
                "The planner's connectivity graph, read-only: vertices 0..num_vertices-1 with "
                "their state, cost-to-come g, lmc, tree parent (-1: none), children and "
                "neighbours. Every accessor returns a copy.")
      .def_property_readonly("num_vertices", [](const G& h) { return h.get().numVertices(); })
      .def_property_readonly("num_edges", [](const G& h) { return h.get().numEdges(); })
      .def_property_readonly("dimension", [](const G& h) { return h.get().dimension(); })
      .def_property_readonly("rewirings", [](const G& h) { return h.get().rewirings(); })
      .def(
          "state",
          [](const G& h, std::int64_t v) {
            return toArray(h.get().state(checkedVertex(h.get(), v)));
          },
          py::arg("v"))
      .def(
          "g", [](const G& h, std::int64_t v) { return h.get().g(checkedVertex(h.get(), v)); },
          py::arg("v"))
      .def(
          "lmc", [](const G& h, std::int64_t v) { return h.get().lmc(checkedVertex(h.get(), v)); },
          py::arg("v"))
      .def(
          "parent",
          [](const G& h, std::int64_t v) {
            return idOf(h.get().parent(checkedVertex(h.get(), v)));
          },
          py::arg("v"))
      .def(
          "children", [](const G& h, std::int64_t v) { return children(h.get(), v); }, py::arg("v"))
      .def(
          "neighbors", [](const G& h, std::int64_t v) { return neighbors(h.get(), v); },
          py::arg("v"), "(neighbour, edge cost) pairs in insertion order")
      .def("g_values",
           [](const G& h) {
             const ConnectivityGraph& g = h.get();
             return perVertex(g, [&](VertexId v) { return g.g(v); });
           })
      .def("lmc_values",
           [](const G& h) {
             const ConnectivityGraph& g = h.get();
             return perVertex(g, [&](VertexId v) { return g.lmc(v); });
           })
      .def("parents", [](const G& h) { return parents(h.get()); })
      .def("states", [](const G& h) { return states(h.get()); });
}

}  // namespace lesplan::python
