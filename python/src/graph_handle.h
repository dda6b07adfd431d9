#pragma once
/// @file graph_handle.h
/// The connectivity graph as Python sees it: read-only, through its owner (a planner, or the
/// planner view of a sampler call), every accessor copying what it returns.

#include <functional>

#include "bindings.h"

namespace lesplan::python {

/// A vertex id for Python: its value, -1 for kNoVertex.
inline std::int64_t idOf(VertexId v) {
  return v.valid() ? static_cast<std::int64_t>(v.value()) : -1;
}

/// The vertex `id` of `graph`; throws Error when there is no such vertex.
VertexId checkedVertex(const ConnectivityGraph& graph, std::int64_t id);

/// A graph reached through `get`, which throws Error when the graph may not be read now (a view
/// after its call, a planner while it plans). `owner` keeps what `get` refers to alive.
struct GraphHandle {
  py::object owner;
  std::function<const ConnectivityGraph&()> get;
};

/// Registers lesplan.Graph.
void bindGraph(py::module_& m);

}  // namespace lesplan::python
