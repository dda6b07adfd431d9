#include "lesplan/samplers/register_samplers.h"

#include "lesplan/samplers/informed_sampler.h"
#include "lesplan/samplers/les_sampler.h"
#include "lesplan/samplers/relevant_region_sampler.h"
#include "lesplan/samplers/uniform_sampler.h"

namespace lesplan {

void registerSamplers(Registries& registries) {
  registries.samplers.addModule<UniformSampler>("uniform", "uniform samples of the bounding box");
  registries.samplers.addModule<InformedSampler>(
      "informed",
      "Informed sampling (Gammell et al. 2018): direct prolate-hyperspheroid sampling after the "
      "first solution, uniform before");
  registries.samplers.addModule<RelevantRegionSampler>(
      "relevant-region",
      "Relevant Region sampling (Joshi & Tsiotras 2020) mixed with Informed sampling by p_rel");
  registries.samplers.addModule<LesSampler>(
      "les",
      "Locally Exploitative Sampling (Joshi, Hutchinson & Tsiotras) mixed with Informed sampling "
      "by p_les");
}

}  // namespace lesplan
