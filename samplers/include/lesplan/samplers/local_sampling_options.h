#pragma once
/// @file local_sampling_options.h
/// The parameters the Relevant Region and LES samplers share.

#include <cstddef>

#include "lesplan/core/params.h"

namespace lesplan {

/// How gamma_rel is evaluated.
enum class RelevantStepForm {
  /// The published code: the linear formula when |c - 1| < 0.1 (exact only for c = 1), the
  /// quadratic root (b - sqrt(b^2 - a k)) / a otherwise.
  kPublished,
  /// The same root written as k / (b + sqrt(b^2 - a k)): exact for every c (including the flat
  /// band) and free of cancellation.
  kStable,
};

/// The parameters of local sampling around relevant vertices (Relevant Region, LES); names,
/// ranges and docs in paramSet() (`lesplan list`).
struct LocalSamplingOptions {
  double epsilonFactor = 1.5;                                ///< epsilon_factor
  std::size_t heapSlots = 10;                                ///< heap_slots
  RelevantStepForm stepForm = RelevantStepForm::kPublished;  ///< gamma_rel_form

  [[nodiscard]] static const ParamSet<LocalSamplingOptions>& paramSet();
};

}  // namespace lesplan
