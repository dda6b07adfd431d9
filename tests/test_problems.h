#pragma once
// Small problems built in code, shared by the tests.
#include <memory>

#include "lesplan/core/collision_checker.h"
#include "lesplan/core/extend_growth.h"
#include "lesplan/core/planner.h"
#include "lesplan/core/problem.h"

namespace lesplan::testing {

/// The obstacle-free unit-cost box [0, 1]^d from (0.1, ...) to (0.9, ...).
inline Problem unitSquareProblem(int d = 2) {
  Problem p{RealVectorSpace(State::Zero(d), State::Ones(d)), State::Constant(d, 0.1),
            std::make_unique<GoalState>(State::Constant(d, 0.9), 0.0),
            std::make_unique<PathLengthObjective>(d)};
  return p;
}

inline PlannerModules modules(std::unique_ptr<Sampler> sampler,
                              std::unique_ptr<Processing> processing,
                              ExtendOptions extend = {}) {
  PlannerModules m;
  m.sampler = std::move(sampler);
  m.growth = std::make_unique<ExtendGrowth>(extend);
  m.processing = std::move(processing);
  m.collision = std::make_unique<NoCollisionChecker>();
  return m;
}

}  // namespace lesplan::testing
