#include "lesplan/samplers/register_samplers.h"

#include "lesplan/samplers/informed_sampler.h"
#include "lesplan/samplers/uniform_sampler.h"

namespace lesplan {

void registerSamplers(Registries& registries) {
  registries.samplers.add({"uniform", "uniform samples of the bounding box", {},
                           [](const Params&) -> std::unique_ptr<Sampler> {
                             return std::make_unique<UniformSampler>();
                           }});
  registries.samplers.add(
      {"informed",
       "Informed sampling (Gammell et al. 2018): direct prolate-hyperspheroid sampling after the "
       "first solution, uniform before",
       {{"max_attempts", ParamType::kInt, std::int64_t{10000},
         "rejections at the bounds before falling back to a uniform sample"}},
       [](const Params& p) -> std::unique_ptr<Sampler> {
         InformedOptions o;
         o.maxAttempts = static_cast<int>(p.getInt("max_attempts"));
         if (o.maxAttempts < 1) throw Error("sampler 'informed': max_attempts must be >= 1");
         return std::make_unique<InformedSampler>(o);
       }});
}

}  // namespace lesplan
