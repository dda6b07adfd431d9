#pragma once
/// @file path_insertion.h
/// Inserting a refined path into the planner's graph as growth would.

#include <span>
#include <vector>

#include "lesplan/core/graph_context.h"

namespace lesplan {

/// Inserts a path (a refinement's output) into the graph so that the processing module connects
/// it as it connects growth's vertices: new vertices with g = lmc = infinity and no parent, added
/// to the nearest-neighbour structure, each with the edges to its path neighbours cost-cached and
/// listed in its NewVertex (the edge to its predecessor first, as `from`). Waypoints equal (bit for
/// bit) to a vertex of `known` (the vertices of the path that was refined, in order, matched in
/// order) reuse that vertex. An edge between two reused vertices that is not a tree edge, and any
/// edge longer than eta, is split into equal pieces by new vertices (at least one), so that every
/// new edge has a new endpoint and is at most eta long (the growth modules' bound).
/// Every new state is checked with isValid and every new edge with isValidMotion before the graph
/// is changed: when one fails (a discretisation difference between the refinement's edge and its
/// pieces), nothing is inserted. The path must start at known.front() and end at known.back(),
/// or, with `newEnd`, may end at a new state (a goal state shortenGoalEnd moved the end to),
/// which is then added like the other new states.
class PathInsertion final {
 public:
  /// The new vertices in the order they were added (valid until the next insert(); empty when the
  /// path added nothing or a check failed, see rejected()).
  std::span<const NewVertex> insert(std::span<const State> path, std::span<const VertexId> known,
                                    GraphContext& context, bool newEnd = false);
  /// True when the last insert() found an invalid state or edge.
  [[nodiscard]] bool rejected() const { return rejected_; }

 private:
  /// A node of the route to insert: a reused vertex or a new state.
  struct Node {
    VertexId vertex;  ///< kNoVertex for a new state
    State state;
  };
  void planRoute(std::span<const State> path, std::span<const VertexId> known,
                 const GraphContext& context, bool newEnd);
  void appendPieces(const Node& from, const Node& to, const GraphContext& context);
  [[nodiscard]] bool routeIsValid(GraphContext& context) const;
  void addToGraph(GraphContext& context);

  std::vector<Node> route_;
  std::vector<NewVertex> added_;
  std::vector<std::vector<NearEdge>> edges_;
  bool rejected_ = false;
};

}  // namespace lesplan
