#include <gtest/gtest.h>

#include "lesplan/lesplan.h"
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
