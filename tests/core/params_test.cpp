#include <gtest/gtest.h>

#include <cmath>

#include "lesplan/lesplan.h"
#include "lesplan/samplers/informed_sampler.h"
#include "lesplan/samplers/les_sampler.h"
#include "lesplan/samplers/relevant_region_sampler.h"
#include "test_util.h"

namespace lesplan {
namespace {

using lesplan::testing::errorOf;

TEST(Params, ResolveFillsDefaultsAndConvertsStrings) {
  const std::vector<ParamSpec> specs = {{"p", ParamType::kDouble, 0.5, ""},
                                        {"k", ParamType::kInt, std::int64_t{2}, ""},
                                        {"on", ParamType::kBool, true, ""},
                                        {"mode", ParamType::kString, std::string("a"), ""}};
  Params given;
  Params::parseAssignment("p=0.25", given);
  Params::parseAssignment("on=false", given);
  given.set("k", std::int64_t{3});
  const Params r = resolveParams(specs, given, "sampler 'x'");
  EXPECT_EQ(r.getDouble("p"), 0.25);
  EXPECT_EQ(r.getInt("k"), 3);
  EXPECT_FALSE(r.getBool("on"));
  EXPECT_EQ(r.getString("mode"), "a");
  EXPECT_EQ(r.getDouble("k"), 3.0);  // an int reads as a double
}

TEST(Params, UnknownAndIllTypedKeysListWhatExists) {
  const std::vector<ParamSpec> specs = {{"p", ParamType::kDouble, 0.5, ""},
                                        {"depth", ParamType::kInt, std::int64_t{2}, ""}};
  const std::string unknown = errorOf([&] {
    (void)resolveParams(specs, {{"q", 1.0}}, "sampler 'les'");
  });
  EXPECT_NE(unknown.find("unknown parameter 'q'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("valid: p, depth"), std::string::npos) << unknown;
  const std::string typed = errorOf([&] {
    (void)resolveParams(specs, {{"depth", std::string("deep")}}, "sampler 'les'");
  });
  EXPECT_NE(typed.find("expects a int"), std::string::npos) << typed;
  EXPECT_FALSE(errorOf([&] {
                 (void)resolveParams(specs, {{"p", std::string("nan")}}, "x");
               }).empty());
  EXPECT_FALSE(errorOf([] {
                 Params p;
                 Params::parseAssignment("novalue", p);
               }).empty());
}

TEST(Params, RangesChoicesAndChecksAreEnforcedByTheOneValidation) {
  ParamSpec p{"p", ParamType::kDouble, 0.5, ""};
  p.range = ParamRange::closed(0.0, 1.0);
  ParamSpec slots{"slots", ParamType::kInt, std::int64_t{10}, ""};
  slots.range = ParamRange::atLeast(1);
  ParamSpec mode{"mode", ParamType::kEnum, std::string("a"), ""};
  mode.choices = {"a", "b"};
  ParamSpec even{"even", ParamType::kString, std::string("2"), ""};
  even.check = [](const ParamValue& v) {
    return std::stoi(std::get<std::string>(v)) % 2 == 0 ? std::string() : "must be even";
  };
  const std::vector<ParamSpec> specs{p, slots, mode, even};
  auto error = [&](Params given) {
    return errorOf([&] { (void)resolveParams(specs, given, "sampler 'x'"); });
  };
  EXPECT_EQ(error({{"p", 1.5}}), "sampler 'x': parameter 'p' must be in [0, 1], got 1.5");
  EXPECT_EQ(error({{"slots", std::int64_t{0}}}),
            "sampler 'x': parameter 'slots' must be in [1, inf), got 0");
  EXPECT_EQ(error({{"mode", std::string("c")}}),
            "sampler 'x': parameter 'mode' must be one of a, b; got 'c'");
  EXPECT_EQ(error({{"even", std::string("3")}}), "sampler 'x': parameter 'even' must be even");
  EXPECT_EQ(error({{"p", std::string("inf")}}),
            "sampler 'x': parameter 'p' must be in [0, 1], got inf");
  EXPECT_EQ(error({{"p", 1.0}, {"slots", std::int64_t{3}}, {"mode", std::string("b")}}), "");
  EXPECT_EQ(p.typeSummary(), "double in [0, 1]");
  EXPECT_EQ(mode.typeSummary(), "enum {a, b}");
  EXPECT_FALSE(ParamRange::greaterThan(0).contains(0.0));
  EXPECT_FALSE(ParamRange::greaterThan(0).contains(kInfinity));
  EXPECT_TRUE(ParamRange::any().contains(kInfinity));
  EXPECT_FALSE(ParamRange::any().contains(std::nan("")));
  EXPECT_EQ(ParamRange::greaterThan(0).toString(), "(0, inf)");
}

/// An options struct as a module declares it: defaults in the struct, everything else in the set.
enum class Flavour { kPlain, kFancy };
struct DemoOptions {
  double radius = 2.5;
  std::size_t count = 4;
  bool loud = true;
  Flavour flavour = Flavour::kFancy;
  struct Inner {
    double gain = 0.25;
    static const ParamSet<Inner>& paramSet() {
      static const ParamSet<Inner> set =
          ParamSet<Inner>("inner").add("gain", &Inner::gain, ParamRange::closed(0, 1), "gain");
      return set;
    }
  } inner;
  static const ParamSet<DemoOptions>& paramSet() {
    static const ParamSet<DemoOptions> set =
        ParamSet<DemoOptions>("sampler 'demo'")
            .add("radius", &DemoOptions::radius, ParamRange::greaterThan(0), "ball radius", "m")
            .add("count", &DemoOptions::count, ParamRange::atLeast(1), "how many")
            .add("loud", &DemoOptions::loud, "say it")
            .add("flavour", &DemoOptions::flavour,
                 {{"plain", Flavour::kPlain}, {"fancy", Flavour::kFancy}}, "which")
            .include(&DemoOptions::inner, Inner::paramSet());
    return set;
  }
};

TEST(ParamSet, SpecsTakeTheStructDefaultsAndReadWriteRoundTrips) {
  const auto& set = DemoOptions::paramSet();
  const std::vector<ParamSpec> specs = set.specs();
  ASSERT_EQ(specs.size(), 5u);
  EXPECT_EQ(specs[0].name, "radius");
  EXPECT_EQ(std::get<double>(specs[0].defaultValue), 2.5);
  EXPECT_EQ(specs[0].typeSummary(), "double in (0, inf) [m]");
  EXPECT_EQ(std::get<std::int64_t>(specs[1].defaultValue), 4);
  EXPECT_EQ(std::get<bool>(specs[2].defaultValue), true);
  EXPECT_EQ(std::get<std::string>(specs[3].defaultValue), "fancy");
  EXPECT_EQ(specs[3].choices, (std::vector<std::string>{"plain", "fancy"}));
  EXPECT_EQ(specs[4].name, "gain");
  EXPECT_EQ(std::get<double>(specs[4].defaultValue), 0.25);

  Params given;
  Params::parseAssignment("radius=0.5", given);
  Params::parseAssignment("flavour=plain", given);
  Params::parseAssignment("gain=1", given);
  const DemoOptions o = set.read(resolveParams(specs, given, set.module()));
  EXPECT_EQ(o.radius, 0.5);
  EXPECT_EQ(o.count, 4u);
  EXPECT_EQ(o.flavour, Flavour::kPlain);
  EXPECT_EQ(o.inner.gain, 1.0);
  const DemoOptions again = set.read(set.write(o));
  EXPECT_EQ(again.radius, o.radius);
  EXPECT_EQ(again.flavour, o.flavour);
  EXPECT_EQ(again.inner.gain, o.inner.gain);

  DemoOptions bad;
  bad.inner.gain = 2.0;
  EXPECT_EQ(errorOf([&] { set.validate(bad); }),
            "sampler 'demo': parameter 'gain' must be in [0, 1], got 2");
  bad = DemoOptions{};
  bad.count = 0;
  EXPECT_NE(errorOf([&] { set.validate(bad); }).find("'count' must be in [1, inf)"),
            std::string::npos);
}

// Every parameter of every built-in module is documented, its default passes its own
// validation, and its default survives the command line's text form.
TEST(Registry, EveryBuiltinParameterIsDeclaredConsistently) {
  Registries r;
  registerBuiltins(r);
  auto checkAll = [](const auto& registry) {
    for (const auto& [name, entry] : registry.entries()) {
      const std::string context = registry.kind() + " '" + name + "'";
      for (const ParamSpec& spec : entry.params) {
        EXPECT_FALSE(spec.description.empty()) << context << " " << spec.name;
        EXPECT_EQ(spec.type == ParamType::kEnum, !spec.choices.empty()) << context;
        Params text;
        Params::parseAssignment(spec.name + "=" + formatParamValue(spec.defaultValue), text);
        const Params resolved = resolveParams(entry.params, text, context);
        EXPECT_EQ(resolved.values().at(spec.name), spec.defaultValue)
            << context << " " << spec.name;
      }
    }
  };
  checkAll(r.samplers);
  checkAll(r.growth);
  checkAll(r.processing);
  checkAll(r.collision);
  checkAll(r.environments);
}

// The registry's declarations are generated from the options structs: their defaults are the
// structs' defaults, and creating a module with no parameters gives default options.
TEST(Registry, DefaultsAreTheOptionsStructsDefaults) {
  Registries r;
  registerBuiltins(r);
  auto defaultOf = [&](const std::string& sampler, const std::string& key) {
    for (const ParamSpec& s : r.samplers.entry(sampler).params) {
      if (s.name == key) return s.defaultValue;
    }
    return ParamValue(std::string("missing"));
  };
  EXPECT_EQ(std::get<double>(defaultOf("les", "p_les")), LesOptions{}.probability);
  EXPECT_EQ(std::get<double>(defaultOf("les", "epsilon_factor")), LesOptions{}.local.epsilonFactor);
  EXPECT_EQ(std::get<std::string>(defaultOf("les", "depth")), "2");
  EXPECT_EQ(std::get<double>(defaultOf("relevant-region", "epsilon_factor")),
            RelevantRegionOptions{}.local.epsilonFactor);
  EXPECT_EQ(std::get<std::int64_t>(defaultOf("informed", "max_attempts")),
            InformedOptions{}.maxAttempts);
  auto les = r.samplers.create("les", {{"depth", std::string("exact")}});
  EXPECT_EQ(dynamic_cast<const LesSampler&>(*les).options().depth, kExactDepth);
  EXPECT_EQ(dynamic_cast<const LesSampler&>(*les).options().local.heapSlots,
            LesOptions{}.local.heapSlots);
  EXPECT_NE(errorOf([&] {
              (void)r.samplers.create("les", {{"depth", std::string("0")}});
            }).find("sampler 'les': parameter 'depth' must be an integer >= 1 or 'exact'"),
            std::string::npos);
  LesOptions bad;
  bad.probability = 2.0;
  EXPECT_NE(errorOf([&] {
              (void)LesSampler(bad);
            }).find("sampler 'les': parameter 'p_les' must be in [0, 1], got 2"),
            std::string::npos);
}

TEST(Registry, UnknownModuleListsRegisteredOnes) {
  Registries r;
  registerBuiltins(r);
  const std::string e = errorOf([&] { (void)r.samplers.create("bogus", {}); });
  EXPECT_NE(e.find("unknown sampler 'bogus'"), std::string::npos) << e;
  EXPECT_NE(e.find("informed"), std::string::npos) << e;
  EXPECT_NE(e.find("uniform"), std::string::npos) << e;
  EXPECT_FALSE(errorOf([&] { (void)r.processing.create("rrt-sharp", {{"eta", 1.0}}); }).empty());
  EXPECT_FALSE(errorOf([&] { registerGrowth(r); }).empty());  // duplicate names are errors
}

TEST(Registry, UserModuleInAFewLines) {
  Registries r;
  registerBuiltins(r);
  struct CornerSampler final : Sampler {
    void doSample(const PlannerView& view, Rng&, StateRef out) override {
      out = view.space.lower();
    }
  };
  r.samplers.add(
      {"corner", "always the lower corner", {}, [](const Params&) -> std::unique_ptr<Sampler> {
         return std::make_unique<CornerSampler>();
       }});
  EXPECT_TRUE(r.samplers.contains("corner"));
  EXPECT_NE(r.samplers.create("corner", {}), nullptr);
}

}  // namespace
}  // namespace lesplan
