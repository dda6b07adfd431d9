#pragma once
/// @file pipeline_options.h
/// The pipeline's own settings (besides its modules' parameters), each declared once.

#include <cstdint>
#include <optional>

#include "lesplan/core/params.h"

namespace lesplan {

/// Nearest-neighbour structures (nearest_neighbors.h): the bucket k-d tree, nanoflann's dynamic
/// k-d tree, or a linear scan (tests, baselines).
enum class NearestIndex { kBucketKdTree, kNanoflann, kBruteForce };

/// The settings of a pipeline that are not a module's parameters: what `lesplan plan`'s flags,
/// an experiment file's pipeline keys, Python's Planner keywords and `lesplan list` show, all
/// generated from paramSet(). buildPlanner() applies them.
///
/// Adding a setting: a field with its default here and its line in paramSet() (name, range or
/// choices, doc), then its use in buildPlanner() (pipeline_builder.cpp) or the Planner.
struct PipelineOptions {
  /// Probability of sampling the goal (buildPlanner() wraps the sampler in a GoalBiasSampler
  /// when > 0). OMPL's planners default to the same.
  double goalBias = 0.05;
  /// The range: maximum edge length; unset ("default"): the environment's default.
  std::optional<double> eta;
  /// With a refinement module: the share of the run's motion checks it may use after the first
  /// solution. The planner refines the first solution in full (deadline: the run's), then each
  /// new best solution while refinement's motion checks so far are below refineShare x the run's
  /// motion checks so far. Counting checks rather than seconds keeps runs under an iteration
  /// budget reproducible; motion checks are most of what refinement costs, so the share is also
  /// about its share of time.
  double refineShare = 0.1;
  /// Seed of the planner's generator: every random choice of every module draws from it.
  std::uint64_t seed = 1;
  /// The nearest-neighbour structure: every choice returns the same answers (the
  /// NearestNeighbors contract), so the choice changes speed only.
  NearestIndex nearestIndex = NearestIndex::kBucketKdTree;

  [[nodiscard]] static const ParamSet<PipelineOptions>& paramSet() {
    static const ParamSet<PipelineOptions> set =
        ParamSet<PipelineOptions>("pipeline")
            .add("goal_bias", &PipelineOptions::goalBias, ParamRange::closed(0.0, 1.0),
                 "probability of sampling the goal (0: none)")
            .add("eta", &PipelineOptions::eta,
                 optionalNumberCodec(ParamRange::greaterThan(0.0), "default"),
                 "range: maximum edge length (default: the environment's)")
            .add("refine_share", &PipelineOptions::refineShare, {0.0, 1.0, true, false},
                 "share of the run's motion checks refinement may use after the first solution "
                 "(it runs on each new best solution while its motion checks so far are below "
                 "share x the run's)")
            .add("seed", &PipelineOptions::seed, unsignedCodec(),
                 "seed of the planner's generator (every random choice draws from it)")
            .add("nearest_index", &PipelineOptions::nearestIndex,
                 {{"bucket-kd-tree", NearestIndex::kBucketKdTree},
                  {"nanoflann", NearestIndex::kNanoflann},
                  {"brute-force", NearestIndex::kBruteForce}},
                 "nearest-neighbour structure (same answers; speed only)");
    return set;
  }
};

}  // namespace lesplan
