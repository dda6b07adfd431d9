#include "lesplan/ompl/ompl_adapter.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/base/samplers/informed/PathLengthDirectInfSampler.h>
#include <ompl/base/samplers/informed/RejectionInfSampler.h>

#include <cmath>
#include <limits>

#include "lesplan/core/rng.h"

namespace lesplan::ompl_backend {

namespace ob = ::ompl::base;

namespace {

/// OMPL's direct prolate-hyperspheroid sampler applied to cost / C_min: the informed set of
/// lesplan's informed sampler for objectives with C(x) >= C_min (c_best / C_min bounds the
/// Euclidean length of any better path).
class ScaledPathLengthInfSampler final : public ob::InformedSampler {
 public:
  ScaledPathLengthInfSampler(const ob::ProblemDefinitionPtr& pdef, unsigned int maxCalls,
                             double minStateCost)
      : ob::InformedSampler(pdef, maxCalls),
        inner_(std::make_shared<ob::PathLengthDirectInfSampler>(pdef, maxCalls)),
        scale_(1.0 / minStateCost) {}

  bool sampleUniform(ob::State* s, const ob::Cost& maxCost) override {
    return inner_->sampleUniform(s, scaled(maxCost));
  }
  bool sampleUniform(ob::State* s, const ob::Cost& minCost, const ob::Cost& maxCost) override {
    return inner_->sampleUniform(s, scaled(minCost), scaled(maxCost));
  }
  bool hasInformedMeasure() const override { return inner_->hasInformedMeasure(); }
  double getInformedMeasure(const ob::Cost& currentCost) const override {
    return inner_->getInformedMeasure(scaled(currentCost));
  }

 private:
  [[nodiscard]] ob::Cost scaled(const ob::Cost& c) const { return ob::Cost(c.value() * scale_); }
  std::shared_ptr<ob::PathLengthDirectInfSampler> inner_;
  double scale_;
};

/// A lesplan goal that is not a point (GoalBox): satisfied where lesplan's distance is 0,
/// sampled by lesplan's Goal::sample with its own generator (seeded from OMPL's RNG).
class LesplanGoalRegion final : public ob::GoalSampleableRegion {
 public:
  LesplanGoalRegion(const ob::SpaceInformationPtr& si, const lesplan::Goal& goal)
      : ob::GoalSampleableRegion(si),
        goal_(goal),
        dimension_(goal.dimension()),
        rng_(::ompl::RNG().uniformInt(1, std::numeric_limits<int>::max())),
        scratch_(goal.dimension()) {
    setThreshold(0.0);
  }
  double distanceGoal(const ob::State* st) const override {
    return goal_.distance(asLesplanState(st, dimension_));
  }
  void sampleGoal(ob::State* st) const override {
    goal_.sample(rng_, scratch_);
    auto* values = st->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < dimension_; ++i) values[i] = scratch_[i];
  }
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned>::max(); }

 private:
  const lesplan::Goal& goal_;
  int dimension_;
  mutable Rng rng_;
  mutable State scratch_;
};

}  // namespace

// ---- LesplanObjective ----

LesplanObjective::LesplanObjective(const ob::SpaceInformationPtr& si, const Objective& objective,
                                   const lesplan::Goal& goal)
    : ob::OptimizationObjective(si),
      objective_(objective),
      goal_(goal),
      dimension_(objective.dimension()) {
  description_ = "lesplan " + objective.name();
  setCostThreshold(ob::Cost(0.0));
  setCostToGoHeuristic([this](const ob::State* s, const ob::Goal*) { return lesplanCostToGo(s); });
}

ob::Cost LesplanObjective::stateCost(const ob::State* s) const {
  return ob::Cost(objective_.stateCost(asLesplanState(s, dimension_)));
}

ob::Cost LesplanObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  return ob::Cost(
      objective_.edgeCost(asLesplanState(s1, dimension_), asLesplanState(s2, dimension_)));
}

ob::Cost LesplanObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const {
  return ob::Cost(
      objective_.heuristic(asLesplanState(s1, dimension_), asLesplanState(s2, dimension_)));
}

ob::Cost LesplanObjective::lesplanCostToGo(const ob::State* s) const {
  return ob::Cost(objective_.minStateCost() * goal_.distance(asLesplanState(s, dimension_)));
}

ob::InformedSamplerPtr LesplanObjective::allocInformedStateSampler(
    const ob::ProblemDefinitionPtr& probDefn, unsigned int maxNumberCalls) const {
  if (goal_.isPointGoal()) {
    return std::make_shared<ScaledPathLengthInfSampler>(probDefn, maxNumberCalls,
                                                        objective_.minStateCost());
  }
  return std::make_shared<ob::RejectionInfSampler>(probDefn, maxNumberCalls);
}

// ---- validity ----

LesplanValidityChecker::LesplanValidityChecker(const ob::SpaceInformationPtr& si,
                                               CollisionChecker& checker)
    : ob::StateValidityChecker(si),
      checker_(checker),
      dimension_(static_cast<int>(si->getStateDimension())) {}

bool LesplanValidityChecker::isValid(const ob::State* state) const {
  return si_->satisfiesBounds(state) && checker_.isValid(asLesplanState(state, dimension_));
}

LesplanMotionValidator::LesplanMotionValidator(const ob::SpaceInformationPtr& si,
                                               CollisionChecker& checker)
    : ob::MotionValidator(si),
      checker_(checker),
      dimension_(static_cast<int>(si->getStateDimension())) {}

bool LesplanMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const bool ok =
      si_->satisfiesBounds(s2) &&
      checker_.isValidMotion(asLesplanState(s1, dimension_), asLesplanState(s2, dimension_));
  // MotionValidator's counters are mutable-by-design; OMPL's own validators update them too.
  auto* self = const_cast<LesplanMotionValidator*>(this);
  ok ? ++self->valid_ : ++self->invalid_;
  return ok;
}

bool LesplanMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                         std::pair<ob::State*, double>& lastValid) const {
  if (checkMotion(s1, s2)) return true;
  const auto a = asLesplanState(s1, dimension_);
  const auto b = asLesplanState(s2, dimension_);
  const double length = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / checker_.resolution())));
  State x(dimension_);
  double lastT = 0.0;
  for (int i = 1; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    x = a + t * (b - a);
    if (!checker_.isValid(x)) break;
    lastT = t;
    if (i == n) lastT = static_cast<double>(n - 1) / n;  // exact backends: segment invalid
  }
  lastValid.second = lastT;
  if (lastValid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, lastT, lastValid.first);
  return false;
}

// ---- OmplAdapter ----

OmplAdapter::OmplAdapter(const Environment& environment, std::unique_ptr<CollisionChecker> checker)
    : environment_(environment),
      checker_(std::move(checker)),
      dimension_(environment.problem.space.dimension()) {
  if (!checker_) throw Error("ompl adapter: no collision checker");
  const Problem& problem = environment.problem;
  problem.validate();

  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(dimension_));
  ob::RealVectorBounds bounds(static_cast<unsigned>(dimension_));
  for (int i = 0; i < dimension_; ++i) {
    bounds.setLow(static_cast<unsigned>(i), problem.space.lower()[i]);
    bounds.setHigh(static_cast<unsigned>(i), problem.space.upper()[i]);
  }
  space->setBounds(bounds);
  setup_ = std::make_shared<::ompl::geometric::SimpleSetup>(space);
  const ob::SpaceInformationPtr& si = setup_->getSpaceInformation();
  setup_->setStateValidityChecker(std::make_shared<LesplanValidityChecker>(si, *checker_));
  si->setMotionValidator(std::make_shared<LesplanMotionValidator>(si, *checker_));

  ob::ScopedState<> start(space);
  toOmpl(problem.start, start.get());
  setup_->setStartState(start);

  const Goal& goal = *problem.goal;
  if (const auto* point = dynamic_cast<const GoalState*>(&goal)) {
    auto g = std::make_shared<ob::GoalState>(si);
    ob::ScopedState<> gs(space);
    toOmpl(point->representative(), gs.get());
    g->setState(gs);
    goalThreshold_ = std::max(point->tolerance(), kMinGoalThreshold);
    g->setThreshold(goalThreshold_);
    setup_->setGoal(g);
  } else {
    goalThreshold_ = 0.0;
    setup_->setGoal(std::make_shared<LesplanGoalRegion>(si, goal));
  }

  objective_ = std::make_shared<LesplanObjective>(si, *problem.objective, goal);
  setup_->setOptimizationObjective(objective_);
  // Only the space information: SimpleSetup::setup() would create a default planner.
  si->setup();
}

OmplAdapter::~OmplAdapter() = default;

const ob::SpaceInformationPtr& OmplAdapter::spaceInformation() const {
  return setup_->getSpaceInformation();
}

const ob::ProblemDefinitionPtr& OmplAdapter::problemDefinition() const {
  return setup_->getProblemDefinition();
}

void OmplAdapter::toOmpl(ConstStateRef x, ob::State* out) const {
  auto* values = out->as<ob::RealVectorStateSpace::StateType>()->values;
  for (int i = 0; i < dimension_; ++i) values[i] = x[i];
}

State OmplAdapter::fromOmpl(const ob::State* s) const { return asLesplanState(s, dimension_); }

}  // namespace lesplan::ompl_backend
