#include "lesplan/core/lean_connect_growth.h"

#include <algorithm>
#include <cmath>

#include "lesplan/core/goal_roots.h"

namespace lesplan {

const ParamSet<LeanConnectOptions>& LeanConnectOptions::paramSet() {
  using O = LeanConnectOptions;
  static const ParamSet<LeanConnectOptions> set =
      ParamSet<LeanConnectOptions>("growth 'lean-connect'")
          .include(&O::extend, ExtendOptions::paramSet())
          .add("balance", &O::balance,
               "the smaller tree keeps extending while the other is more than tree_ratio larger")
          .add("tree_ratio", &O::treeRatio, ParamRange::greaterThan(0.0),
               "balance: |size A - size B| / size A below which the trees alternate")
          .add("dynamic_domain", &O::dynamicDomain,
               "reject samples beyond a vertex's dynamic-domain radius (Yershova et al. 2005)")
          .add("dd_radius", &O::radius, ParamRange::greaterThan(0.0),
               "dynamic domain: a vertex's radius after its first failed extension", "state units")
          .add("dd_alpha", &O::alpha, ParamRange{0.0, 1.0, false, true},
               "dynamic domain: a radius grows by 1 + alpha on success, shrinks by 1 - alpha on "
               "failure")
          .add("dd_min_radius", &O::minRadius, ParamRange::greaterThan(0.0),
               "dynamic domain: the smallest radius", "state units")
          .add("goal_samples", &O::goalSamples,
               ParamRange::closed(1.0, static_cast<double>(kMaxGoalSamples)),
               "goal-tree roots of a goal region without explicit goal states: the valid ones "
               "nearest the start among 3x as many drawn");
  return set;
}

LeanConnectGrowth::LeanConnectGrowth(LeanConnectOptions options)
    : options_(LeanConnectOptions::paramSet().validated(options)), extend_(options_.extend) {}

LeanConnectGrowth::~LeanConnectGrowth() = default;

std::size_t LeanConnectGrowth::startTreeSize() const { return start_.size(); }

std::size_t LeanConnectGrowth::goalTreeSize() const { return goal_.size(); }

std::uint32_t LeanConnectGrowth::Tree::add(ConstStateRef x, std::uint32_t parentIndex) {
  const VertexId v = states->addVertex(x);
  nearest->add(v);
  states->changes().clear();  // the trees' logs have no reader
  parent.push_back(parentIndex == kNoParent ? v.value() : parentIndex);
  radius.push_back(kInfinity);
  return v.value();
}

LeanConnectGrowth::Tree LeanConnectGrowth::makeTree(const GraphContext& context) const {
  Tree t;
  t.states = std::make_unique<ConnectivityGraph>(context.view.space.dimension());
  t.nearest = context.nearest.makeEmpty(*t.states);
  constexpr std::size_t kInitialCapacity = 1024;
  t.states->reserve(kInitialCapacity);
  t.parent.reserve(kInitialCapacity);
  t.radius.reserve(kInitialCapacity);
  return t;
}

void LeanConnectGrowth::setup(GraphContext& context, Rng& rng) {
  phase_ = Phase::kExtend;
  if (!context.view.goalVertices.empty()) return;
  const int d = context.view.space.dimension();
  steered_.resize(d);
  prior_.resize(d);
  next_.resize(d);
  start_ = makeTree(context);
  goal_ = makeTree(context);
  start_.add(context.view.startState, Tree::kNoParent);
  const auto addRoot = [&](ConstStateRef x) {
    if (!context.view.space.contains(x) || !context.collision.isValid(x)) return false;
    const VertexId near = goal_.nearest->nearest(x);
    if (near.valid() && (goal_.states->state(near) - x).norm() < 1e-12) return false;
    goal_.add(x, Tree::kNoParent);
    return true;
  };
  addGoalRoots(context.view.goal, context.view.startState, options_.goalSamples, rng, steered_,
               addRoot);
  if (goal_.size() == 0) return dropTrees();  // nothing to grow from: Extend (documented)
  phase_ = Phase::kBidirectional;
  a_ = &goal_;
  b_ = &start_;
  joinStraight(context);
}

bool LeanConnectGrowth::joinStraight(GraphContext& context) {
  const auto s = start_.states->state(VertexId(0));
  for (std::uint32_t r = 0; r < goal_.size(); ++r) {
    if (context.collision.isValidMotion(s, goal_.states->state(VertexId(r)))) {
      a_ = &start_;
      b_ = &goal_;
      join(0, r, context);
      return true;
    }
  }
  return false;
}

void LeanConnectGrowth::dropTrees() {
  start_ = Tree{};
  goal_ = Tree{};
  a_ = &goal_;
  b_ = &start_;
  phase_ = Phase::kExtend;
}

void LeanConnectGrowth::failedExtension(std::uint32_t vertex) {
  if (!options_.dynamicDomain) return;
  double& r = a_->radius[vertex];
  r = std::isinf(r) ? options_.radius : std::max(r * (1.0 - options_.alpha), options_.minRadius);
}

void LeanConnectGrowth::step(ConstStateRef sample, GraphContext& context) {
  const double as = static_cast<double>(a_->size()), bs = static_cast<double>(b_->size());
  if (!options_.balance || std::abs(as - bs) / as < options_.treeRatio) std::swap(a_, b_);
  Tree& a = *a_;
  const VertexId nearest = a.nearest->nearest(sample);
  const auto from = a.states->state(nearest);
  const double distance = (sample - from).norm();
  const std::uint32_t n = nearest.value();
  if (options_.dynamicDomain && a.radius[n] < distance) return;
  const double eta = context.view.eta;
  if (!steerTowards(from, sample, eta, steered_)) return;
  if (!context.collision.isValidMotion(from, steered_)) return failedExtension(n);
  if (options_.dynamicDomain && !std::isinf(a.radius[n])) a.radius[n] *= 1.0 + options_.alpha;
  connect(a.add(steered_, n), context);
}

bool LeanConnectGrowth::connect(std::uint32_t from, GraphContext& context) {
  Tree& a = *a_;
  Tree& b = *b_;
  prior_ = a.states->state(VertexId(from));
  const VertexId target = b.nearest->nearest(prior_);
  const auto goal = b.states->state(target);
  const double distance = (goal - prior_).norm();
  const double steps = std::max(1.0, std::ceil(distance / context.view.eta));
  std::uint32_t last = from;
  for (double k = 1; k <= steps; ++k) {
    if (k == steps) {
      next_ = goal;
    } else {
      next_ = prior_ + (goal - prior_) / (steps - k + 1);
    }
    if (!context.collision.isValidMotion(prior_, next_)) return false;
    if (k == steps) break;
    last = a.add(next_, last);
    prior_ = next_;
  }
  join(last, target.value(), context);
  return true;
}

void LeanConnectGrowth::join(std::uint32_t aVertex, std::uint32_t bVertex, GraphContext& context) {
  path_.clear();
  for (std::uint32_t v = aVertex;; v = a_->parent[v]) {
    path_.emplace_back(a_->states->state(VertexId(v)));
    if (a_->parent[v] == v) break;
  }
  std::reverse(path_.begin(), path_.end());
  for (std::uint32_t v = bVertex;; v = b_->parent[v]) {
    path_.emplace_back(b_->states->state(VertexId(v)));
    if (b_->parent[v] == v) break;
  }
  if (a_ == &goal_) std::reverse(path_.begin(), path_.end());
  insertPath(context);
  dropTrees();
}

void LeanConnectGrowth::insertPath(GraphContext& context) {
  VertexId prev = context.view.start;
  const double eta = context.view.eta;
  for (std::size_t i = 1; i < path_.size(); ++i) {
    const State& a = path_[i - 1];
    const State& b = path_[i];
    // A straight start-goal motion may be longer than eta: it enters in equal pieces.
    const double pieces = std::max(1.0, std::ceil((b - a).norm() / eta));
    for (double k = 1; k <= pieces; ++k) {
      if (k == pieces) {
        next_ = b;
      } else {
        next_ = a + (k / pieces) * (b - a);
      }
      const double cost = context.view.objective.edgeCost(context.graph.state(prev), next_);
      const VertexId v = context.graph.addVertex(next_);
      context.nearest.add(v);
      context.graph.addEdge(prev, v, cost);
      batch_.beginVertex(v, prev);
      batch_.addEdge(prev, cost);
      prev = v;
    }
  }
}

std::span<const NewVertex> LeanConnectGrowth::doExtend(ConstStateRef sample, GraphContext& context,
                                                       Rng& rng) {
  batch_.clear();
  if (phase_ == Phase::kUnset) {
    setup(context, rng);
    if (batch_.size() > 0) return batch_.finish();
  }
  if (phase_ == Phase::kExtend) return extend_.extend(sample, context, rng);
  step(sample, context);
  return batch_.finish();
}

}  // namespace lesplan
