// Partial shortcutting against a reference that keeps no bookkeeping: the module keeps the path's
// arc lengths and edge costs up to date across accepted shortcuts (PartialShortcutRefinement::
// accept), the reference recomputes both from the path before every attempt. With the same
// generator they draw the same points and joints, so every accepted shortcut must be the same and
// the two results equal bit for bit; a stale arc length or edge cost after an accepted shortcut
// makes them part.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include "lesplan/core/partial_shortcut_refinement.h"
#include "lesplan/lesplan.h"
#include "lesplan/testing/test_problems.h"

namespace lesplan {
namespace {

using testing::state3;

std::vector<double> arcLengths(const std::vector<State>& path) {
  std::vector<double> arc(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i)
    arc[i] = arc[i - 1] + (path[i] - path[i - 1]).norm();
  return arc;
}

/// The arc length t, or that of a waypoint within `reach` of it (the earlier one first).
double snapped(const std::vector<double>& arc, double t, double reach) {
  const auto next = std::upper_bound(arc.begin(), arc.end(), t);
  if (t - *(next - 1) <= reach) return *(next - 1);
  if (next != arc.end() && *next - t <= reach) return *next;
  return t;
}

State pointAt(const std::vector<State>& path, const std::vector<double>& arc, std::size_t i,
              double t) {
  const double u = (t - arc[i]) / (arc[i + 1] - arc[i]);
  return path[i] + u * (path[i + 1] - path[i]);
}

/// The chosen coordinates (a permutation's first `count` entries), drawn as the module draws them.
std::vector<Eigen::Index> drawJoints(Rng& rng, std::int64_t joints, Eigen::Index d,
                                     Eigen::Index& count) {
  count = joints == 0 ? static_cast<Eigen::Index>(rng.uniformInt(1, d))
                      : std::min<Eigen::Index>(static_cast<Eigen::Index>(joints), d);
  std::vector<Eigen::Index> perm(static_cast<std::size_t>(d));
  std::iota(perm.begin(), perm.end(), Eigen::Index{0});
  if (count == d) return perm;
  for (Eigen::Index k = 0; k < count; ++k) {
    const auto pick =
        k + static_cast<Eigen::Index>(rng.uniformIndex(static_cast<std::uint64_t>(d - k)));
    std::swap(perm[static_cast<std::size_t>(k)], perm[static_cast<std::size_t>(pick)]);
  }
  return perm;
}

double costOf(const Objective& objective, const std::vector<State>& path, std::size_t from,
              std::size_t to) {
  double c = 0.0;
  for (std::size_t e = from; e < to; ++e) c += objective.edgeCost(path[e], path[e + 1]);
  return c;
}

/// One attempt of partial shortcutting (Geraerts & Overmars 2007), everything recomputed.
void referenceAttempt(std::vector<State>& path, const RefinementContext& context, Rng& rng,
                      const PartialShortcutOptions& options, double margin) {
  const std::vector<double> arc = arcLengths(path);
  const double reach = options.snap * arc.back();
  double t0 = snapped(arc, rng.uniform(0.0, arc.back()), reach);
  double t1 = snapped(arc, rng.uniform(0.0, arc.back()), reach);
  if (t0 > t1) std::swap(t0, t1);
  if (!(t1 > t0)) return;
  const auto first =
      static_cast<std::size_t>(std::upper_bound(arc.begin(), arc.end(), t0) - arc.begin());
  const auto after =
      static_cast<std::size_t>(std::lower_bound(arc.begin(), arc.end(), t1) - arc.begin());
  if (after < first + 1) return;  // one edge
  const std::size_t before = first - 1;
  const bool newA = t0 > arc[before], newB = t1 < arc[after];
  const State a = newA ? pointAt(path, arc, before, t0) : path[before];
  const State b = newB ? pointAt(path, arc, after - 1, t1) : path[after];
  Eigen::Index count = 0;
  const auto joints = drawJoints(rng, options.joints, a.size(), count);
  std::vector<State> replaced{path[before]};
  if (newA) replaced.push_back(a);
  const double scale = 1.0 / (t1 - t0);
  for (std::size_t j = before + 1; j < after; ++j) {
    State q = path[j];
    const double u = (arc[j] - t0) * scale;
    for (Eigen::Index k = 0; k < count; ++k) {
      const Eigen::Index c = joints[static_cast<std::size_t>(k)];
      q(c) = a(c) + u * (b(c) - a(c));
    }
    replaced.push_back(q);
  }
  if (newB) replaced.push_back(b);
  for (std::size_t k = 1; k < replaced.size(); ++k) context.space.clamp(replaced[k]);
  replaced.push_back(path[after]);
  const double old = costOf(context.objective, path, before, after);
  if (!(costOf(context.objective, replaced, 0, replaced.size() - 1) < old - margin)) return;
  for (std::size_t e = 0; e + 1 < replaced.size(); ++e) {
    if (!context.collision.isValidMotion(replaced[e], replaced[e + 1])) return;
  }
  std::vector<State> next(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(before));
  next.insert(next.end(), replaced.begin(), replaced.end());
  next.insert(next.end(), path.begin() + static_cast<std::ptrdiff_t>(after) + 1, path.end());
  path = std::move(next);
}

TEST(PartialShortcutReference, EveryAcceptedShortcutMatchesARecomputedReference) {
  const auto env = testing::boxWorld(3);
  const Problem& p = env->problem;
  const auto checker = builtinRegistries().collision.create(env->defaultCollision, {}, *env);
  const RefinementContext context{p.space, *p.objective, *checker};
  const std::vector<State> input{
      state3(0.1, 0.1, 0.1), state3(0.2, 0.3, 0.6),  state3(0.35, 0.6, 0.8), state3(0.4, 0.95, 0.3),
      state3(0.5, 0.9, 0.2), state3(0.6, 0.95, 0.7), state3(0.9, 0.9, 0.9)};
  const double margin = kRefinementMargin * pathCost(*p.objective, input);
  for (std::int64_t joints : {0, 1, 2}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const PartialShortcutOptions options{.attempts = 300, .joints = joints};
      Rng moduleRng(seed), referenceRng(seed);
      PartialShortcutRefinement module(options);
      const RefinedPath out = module.refine(input, context, moduleRng, Deadline::never());
      std::vector<State> reference = input;
      for (std::int64_t i = 0; i < options.attempts; ++i) {
        referenceAttempt(reference, context, referenceRng, options, margin);
      }
      ASSERT_EQ(out.states.size(), reference.size()) << "joints " << joints << " seed " << seed;
      EXPECT_LT(pathCost(*p.objective, reference), pathCost(*p.objective, input))
          << "some shortcut was accepted";
      for (std::size_t i = 0; i < reference.size(); ++i) {
        EXPECT_EQ(out.states[i], reference[i])
            << "joints " << joints << " seed " << seed << " waypoint " << i;
      }
      EXPECT_EQ(moduleRng.nextU64(), referenceRng.nextU64()) << "the same draws";
    }
  }
}

}  // namespace
}  // namespace lesplan
