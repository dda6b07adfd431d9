#include "lesplan/samplers/register_samplers.h"

#include "lesplan/samplers/informed_sampler.h"
#include "lesplan/samplers/les_sampler.h"
#include "lesplan/samplers/relevant_region_sampler.h"
#include "lesplan/samplers/uniform_sampler.h"

namespace lesplan {
namespace {

RelevantStepForm parseStepForm(const std::string& sampler, const std::string& text) {
  if (text == "published") return RelevantStepForm::kPublished;
  if (text == "stable") return RelevantStepForm::kStable;
  throw Error("sampler '" + sampler + "': gamma_rel_form must be 'published' or 'stable', got '" +
              text + "'");
}

std::size_t parseHeapSlots(const std::string& sampler, std::int64_t slots) {
  if (slots < 1) {
    throw Error("sampler '" + sampler + "': heap_slots must be >= 1, got " + std::to_string(slots));
  }
  return static_cast<std::size_t>(slots);
}

GradientChoice parseGradient(const std::string& text) {
  if (text == "auto") return GradientChoice::kAuto;
  if (text == "analytic") return GradientChoice::kAnalytic;
  if (text == "numeric") return GradientChoice::kNumeric;
  throw Error("sampler 'les': gradient must be 'auto', 'analytic' or 'numeric', got '" + text +
              "'");
}

ChildrenSubset parseChildrenSubset(const std::string& text) {
  if (text == "contiguous") return ChildrenSubset::kContiguous;
  if (text == "all") return ChildrenSubset::kAll;
  if (text == "bernoulli") return ChildrenSubset::kBernoulli;
  throw Error("sampler 'les': children_subset must be 'contiguous', 'all' or 'bernoulli', got '" +
              text + "'");
}

const ParamSpec kEpsilonFactor{"epsilon_factor", ParamType::kDouble, 1.5,
                               "epsilon = epsilon_factor * eta caps the step gamma_rel"};
const ParamSpec kHeapSlots{"heap_slots", ParamType::kInt, std::int64_t{10},
                           "chooseVertex picks uniformly among the first min(heap_slots, |heap|) "
                           "slots of the q_v heap"};
const ParamSpec kStepForm{"gamma_rel_form", ParamType::kString, std::string("published"),
                          "'published' (linear formula when |C(v) - 1| < 0.1, as the published "
                          "code) or 'stable' (the exact root for every C(v))"};

void registerRelevantRegion(Registries& registries) {
  registries.samplers.add(
      {"relevant-region",
       "Relevant Region sampling (Joshi & Tsiotras 2020) mixed with Informed sampling by p_rel",
       {{"p_rel", ParamType::kDouble, 0.5,
         "probability of a relevant-region sample once a solution exists"},
        kEpsilonFactor,
        kHeapSlots,
        kStepForm},
       [](const Params& p) -> std::unique_ptr<Sampler> {
         RelevantRegionOptions o;
         o.probability = p.getDouble("p_rel");
         o.epsilonFactor = p.getDouble("epsilon_factor");
         o.heapSlots = parseHeapSlots("relevant-region", p.getInt("heap_slots"));
         o.stepForm = parseStepForm("relevant-region", p.getString("gamma_rel_form"));
         return std::make_unique<RelevantRegionSampler>(o);
       }});
}

void registerLes(Registries& registries) {
  registries.samplers.add(
      {"les",
       "Locally Exploitative Sampling (Joshi, Hutchinson & Tsiotras) mixed with Informed sampling "
       "by p_les",
       {{"p_les", ParamType::kDouble, 0.5, "probability of an LES sample once a solution exists"},
        kEpsilonFactor,
        {"depth", ParamType::kString, std::string("2"),
         "depth k of the objective J-hat: '1', '2' (the paper's), '3', ... or 'exact' (J_T(v))"},
        {"gradient", ParamType::kString, std::string("auto"),
         "'auto' (analytic where the objective has it), 'analytic' or 'numeric' (central "
         "differences)"},
        {"delta", ParamType::kDouble, 1e-4, "the step search stops when gamma_max <= delta"},
        {"children_subset", ParamType::kString, std::string("contiguous"),
         "'contiguous' (the published code's index range), 'all' or 'bernoulli'"},
        kHeapSlots,
        kStepForm},
       [](const Params& p) -> std::unique_ptr<Sampler> {
         LesOptions o;
         o.probability = p.getDouble("p_les");
         o.epsilonFactor = p.getDouble("epsilon_factor");
         o.depth = parseLesDepth(p.getString("depth"));
         o.gradient = parseGradient(p.getString("gradient"));
         o.delta = p.getDouble("delta");
         o.childrenSubset = parseChildrenSubset(p.getString("children_subset"));
         o.heapSlots = parseHeapSlots("les", p.getInt("heap_slots"));
         o.stepForm = parseStepForm("les", p.getString("gamma_rel_form"));
         return std::make_unique<LesSampler>(o);
       }});
}

}  // namespace

void registerSamplers(Registries& registries) {
  registries.samplers.add({"uniform",
                           "uniform samples of the bounding box",
                           {},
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
  registerRelevantRegion(registries);
  registerLes(registries);
}

}  // namespace lesplan
