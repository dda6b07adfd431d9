#include "lesplan/core/connect_growth.h"

#include <algorithm>
#include <cmath>

#include "lesplan/core/goal_roots.h"

namespace lesplan {

const ParamSet<ConnectOptions>& ConnectOptions::paramSet() {
  static const ParamSet<ConnectOptions> set =
      ParamSet<ConnectOptions>("growth 'connect'")
          .include(&ConnectOptions::extend, ExtendOptions::paramSet())
          .add("range", &ConnectOptions::range, ParamRange{0.0, kInfinity, true, false},
               "length a greedy CONNECT covers at most before the trees meet (at least one eta "
               "step; inf: until blocked or reached)",
               "state units")
          .add("goal_samples", &ConnectOptions::goalSamples,
               ParamRange::closed(1.0, static_cast<double>(kMaxGoalSamples)),
               "goal-tree roots of a goal region without explicit goal states: the valid ones "
               "nearest the start among 3x as many drawn");
  return set;
}

ConnectGrowth::ConnectGrowth(ConnectOptions options)
    : options_(ConnectOptions::paramSet().validated(options)), extend_(options_.extend) {}

ConnectGrowth::~ConnectGrowth() = default;

std::size_t ConnectGrowth::goalTreeSize() const {
  return goalGraph_ ? goalGraph_->numVertices() : 0;
}

std::size_t ConnectGrowth::unsettledRoots() const { return unsettled_; }

VertexId ConnectGrowth::addGoalVertex(ConstStateRef x, VertexId parent) {
  const VertexId v = goalGraph_->addVertex(x);
  goalNearest_->add(v);
  goalParent_.push_back(parent);
  if (parent.valid()) {
    goalRoot_.push_back(goalRoot_[parent.value()]);
  } else {
    goalRoot_.push_back(static_cast<std::uint32_t>(roots_.size()));
    roots_.emplace_back(x);
    settled_.push_back(false);
    ++unsettled_;
  }
  goalGraph_->changes().clear();  // the goal tree's log has no reader
  return v;
}

bool ConnectGrowth::addRoot(ConstStateRef x, GraphContext& context) {
  if (!context.view.space.contains(x) || !context.collision.isValid(x)) return false;
  const VertexId nearest = goalNearest_->nearest(x);
  if (nearest.valid() && (goalGraph_->state(nearest) - x).norm() < 1e-12) return false;
  addGoalVertex(x, kNoVertex);
  return true;
}

void ConnectGrowth::setupGoalTree(GraphContext& context, Rng& rng) {
  phase_ = Phase::kExtend;
  if (!context.view.goalVertices.empty()) return;
  const int d = context.view.space.dimension();
  goalGraph_ = std::make_unique<ConnectivityGraph>(d);
  goalNearest_ = context.nearest.makeEmpty(*goalGraph_);
  addGoalRoots(context.view.goal, context.view.startState, options_.goalSamples, rng, target_,
               [&](ConstStateRef x) { return addRoot(x, context); });
  if (goalGraph_->numVertices() == 0) {
    dropGoalTree();  // nothing to grow from: Extend (documented fallback)
    return;
  }
  phase_ = Phase::kBidirectional;
}

void ConnectGrowth::dropGoalTree() {
  goalNearest_.reset();
  goalGraph_.reset();
  goalParent_ = {};
  goalRoot_ = {};
  roots_ = {};
  settled_ = {};
  unsettled_ = 0;
  phase_ = Phase::kExtend;
}

void ConnectGrowth::settleRoot(std::uint32_t root, GraphContext& context) {
  settled_[root] = true;
  if (--unsettled_ == 0) return dropGoalTree();
  // Rebuild the goal tree without the root's subtree (parents precede their children, and a
  // subtree holds every descendant of its root: the kept vertices keep their parents).
  auto graph = std::make_unique<ConnectivityGraph>(goalGraph_->dimension());
  auto nearest = context.nearest.makeEmpty(*graph);
  std::vector<VertexId> parent, renamed(goalGraph_->numVertices(), kNoVertex);
  std::vector<std::uint32_t> roots;
  for (std::uint32_t i = 0; i < goalGraph_->numVertices(); ++i) {
    if (goalRoot_[i] == root) continue;
    renamed[i] = graph->addVertex(goalGraph_->state(VertexId(i)));
    nearest->add(renamed[i]);
    parent.push_back(goalParent_[i].valid() ? renamed[goalParent_[i].value()] : kNoVertex);
    roots.push_back(goalRoot_[i]);
  }
  graph->changes().clear();
  goalNearest_ = std::move(nearest);  // the old structure reads the old graph: replaced first
  goalGraph_ = std::move(graph);
  goalParent_ = std::move(parent);
  goalRoot_ = std::move(roots);
}

void ConnectGrowth::settleRootsOfNewGoalVertices(GraphContext& context) {
  const std::span<const VertexId> goals = context.view.goalVertices;
  for (; goalVerticesSeen_ < goals.size() && phase_ == Phase::kBidirectional; ++goalVerticesSeen_) {
    const auto x = context.graph.state(goals[goalVerticesSeen_]);
    std::uint32_t nearest = 0;
    for (std::uint32_t r = 1; r < roots_.size(); ++r) {
      if ((roots_[r] - x).squaredNorm() < (roots_[nearest] - x).squaredNorm()) nearest = r;
    }
    if (!settled_[nearest]) settleRoot(nearest, context);
  }
}

void ConnectGrowth::join(VertexId mainVertex, VertexId goalVertex, bool twin,
                         GraphContext& context) {
  const std::uint32_t root = goalRoot_[goalVertex.value()];
  VertexId from = mainVertex;
  VertexId v = twin ? goalParent_[goalVertex.value()] : goalVertex;
  for (; v.valid(); v = goalParent_[v.value()]) {
    from = extend_.addVertexWithNearSet(goalGraph_->state(v), from, context, batch_);
  }
  settleRoot(root, context);
}

namespace {

/// The number of eta steps a greedy CONNECT of length `range` may take (at least one).
double maxConnectSteps(double range, double eta) { return std::max(1.0, std::floor(range / eta)); }

}  // namespace

void ConnectGrowth::extendMainThenConnectGoal(ConstStateRef sample, GraphContext& context) {
  const VertexId nearest = context.nearest.nearest(sample);
  if (!nearest.valid()) return;
  const ExtendGrowth::Step s = extend_.step(nearest, sample, context, batch_);
  if (!s.vertex.valid()) return;
  target_ = context.graph.state(s.vertex);
  const double eta = context.view.eta;
  VertexId g = goalNearest_->nearest(target_);
  for (double k = 0, steps = maxConnectSteps(options_.range, eta); k < steps; ++k) {
    const auto gs = goalGraph_->state(g);
    if (!steerTowards(gs, target_, eta, steered_)) return join(s.vertex, g, true, context);
    const bool reached = steered_ == target_;
    if (!reached && !context.collision.isValid(steered_)) return;
    if (!context.collision.isValidMotion(gs, steered_)) return;
    if (reached) return join(s.vertex, g, false, context);
    g = addGoalVertex(steered_, g);
  }
}

void ConnectGrowth::extendGoalThenConnectMain(ConstStateRef sample, GraphContext& context) {
  const double eta = context.view.eta;
  const VertexId g = goalNearest_->nearest(sample);
  const auto gs = goalGraph_->state(g);
  if (!steerTowards(gs, sample, eta, steered_)) return;
  if (!context.collision.isValid(steered_) || !context.collision.isValidMotion(gs, steered_)) {
    return;
  }
  const VertexId gNew = addGoalVertex(steered_, g);
  target_ = goalGraph_->state(gNew);
  VertexId from = context.nearest.nearest(target_);
  for (double k = 0, steps = maxConnectSteps(options_.range, eta); k < steps; ++k) {
    const ExtendGrowth::Step s = extend_.step(from, target_, context, batch_);
    if (!s.vertex.valid()) return;
    if (s.reached) return join(s.vertex, gNew, true, context);
    from = s.vertex;
  }
}

std::span<const NewVertex> ConnectGrowth::doExtend(ConstStateRef sample, GraphContext& context,
                                                   Rng& rng) {
  if (phase_ == Phase::kUnset) setupGoalTree(context, rng);
  if (phase_ == Phase::kBidirectional) settleRootsOfNewGoalVertices(context);
  if (phase_ == Phase::kExtend) return extend_.extend(sample, context, rng);
  batch_.clear();
  if (mainExtendsNext_) {
    extendMainThenConnectGoal(sample, context);
  } else {
    extendGoalThenConnectMain(sample, context);
  }
  mainExtendsNext_ = !mainExtendsNext_;
  return batch_.finish();
}

}  // namespace lesplan
