#pragma once
/// @file uniform_sampler.h

#include "lesplan/core/sampler.h"

namespace lesplan {

/// Uniform samples of the space's bounding box.
class UniformSampler final : public Sampler {
 protected:
  void doSample(const PlannerView& view, Rng& rng, StateRef out) override {
    view.space.sampleUniform(rng, out);
  }
};

}  // namespace lesplan
