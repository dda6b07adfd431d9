// Tests of loadEnvironmentFile / parseEnvironmentYaml: a valid round trip, equality with the
// registered potential-2d, and one-line errors naming the file, line and key for bad input.

#include "lesplan/environments/environment_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "lesplan/core/goal.h"
#include "lesplan/core/registry.h"
#include "lesplan/environments/potential_costmap.h"
#include "lesplan/environments/register_environments.h"

namespace lesplan {
namespace {

const std::string kDataDir = LESPLAN_ENVIRONMENTS_DATA_DIR;

/// A valid 3-D document, one key per line (line numbers in comments).
const std::vector<std::string> kBase = {
    "name: t",                                          // 1
    "type: potential",                                  // 2
    "dimension: 3",                                     // 3
    "bounds: {lower: [0, 0, 0], upper: [10, 10, 10]}",  // 4
    "start: [1, 1, 1]",                                 // 5
    "goal: {state: [9, 9, 9], tolerance: 0.0}",         // 6
    "eta: 0.5",                                         // 7
    "cost:",                                            // 8
    "  amplitude: 9",                                   // 9
    "  width: 1",                                       // 10
    "  closed_form: true",                              // 11
    "  centres:",                                       // 12
    "    - [2, 3, 5]",                                  // 13
    "    - [5, 5, 5]",                                  // 14
};

/// The base document with some lines (1-based) replaced; "" comments a line out (keeps numbering).
std::string document(const std::map<int, std::string>& replace = {}) {
  std::ostringstream out;
  for (std::size_t i = 0; i < kBase.size(); ++i) {
    const auto it = replace.find(static_cast<int>(i) + 1);
    if (it == replace.end()) {
      out << kBase[i] << "\n";
    } else {
      out << (it->second.empty() ? "# removed" : it->second) << "\n";
    }
  }
  return out.str();
}

/// The Error message of parsing `text` (fails the test when nothing is thrown).
std::string errorOf(const std::string& text) {
  try {
    (void)parseEnvironmentYaml(text, "dir/bad.yaml");
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "multi-line: " << message;
    return message;
  }
  ADD_FAILURE() << "no Error for:\n" << text;
  return "";
}

#define EXPECT_HAS(message, part) \
  EXPECT_NE((message).find(part), std::string::npos) << "message: " << (message)

TEST(EnvironmentFile, ValidDocument) {
  const auto env = parseEnvironmentYaml(document(), "dir/good.yaml");
  EXPECT_EQ(env->name, "t");
  EXPECT_DOUBLE_EQ(env->defaultEta, 0.5);
  EXPECT_EQ(env->defaultCollision, "none");
  EXPECT_EQ(env->geometry, nullptr);
  EXPECT_EQ(env->problem.space.dimension(), 3);
  EXPECT_EQ(env->problem.space.upper(), State::Constant(3, 10.0));
  EXPECT_EQ(env->problem.start, State::Constant(3, 1.0));
  const auto* goal = dynamic_cast<const GoalState*>(env->problem.goal.get());
  ASSERT_NE(goal, nullptr);
  EXPECT_EQ(goal->representative(), State::Constant(3, 9.0));
  EXPECT_EQ(goal->tolerance(), 0.0);
  const auto* objective =
      dynamic_cast<const PotentialCostmapObjective*>(env->problem.objective.get());
  ASSERT_NE(objective, nullptr);
  EXPECT_EQ(objective->numCentres(), 2);
  EXPECT_TRUE(objective->hasAnalyticGradient());
  // C at the second centre: 1 + 9 (1 + exp(-||(2,3,5)-(5,5,5)||^2)).
  EXPECT_DOUBLE_EQ(objective->stateCost(State::Constant(3, 5.0)),
                   1.0 + 9.0 * (1.0 + std::exp(-13.0)));
}

TEST(EnvironmentFile, OptionalKeysAndGoalBox) {
  const auto env =
      parseEnvironmentYaml(document({{1, ""},
                                     {6, "goal: {lower: [8, 8, 8], upper: [9, 9, 9.5]}"},
                                     {9, ""},
                                     {11, "  closed_form: false"}}),
                           "dir/unnamed.yaml");
  EXPECT_EQ(env->name, "unnamed");
  EXPECT_NE(dynamic_cast<const GoalBox*>(env->problem.goal.get()), nullptr);
  EXPECT_FALSE(env->problem.goal->isPointGoal());
  const auto& objective = dynamic_cast<const PotentialCostmapObjective&>(*env->problem.objective);
  EXPECT_EQ(objective.options().amplitude, 9.0);
  EXPECT_FALSE(objective.hasAnalyticGradient());
  // Empty centre list: path length.
  const auto flat =
      parseEnvironmentYaml(document({{12, "  centres: []"}, {13, ""}, {14, ""}}), "flat.yaml");
  EXPECT_DOUBLE_EQ(flat->problem.objective->edgeCost(State::Zero(3), State::Constant(3, 2.0)),
                   std::sqrt(12.0));
}

TEST(EnvironmentFile, ShippedExampleLoads) {
  const auto env = loadEnvironmentFile(kDataDir + "/potential-3d-example.yaml");
  EXPECT_EQ(env->name, "potential-3d-example");
  EXPECT_EQ(env->problem.space.dimension(), 3);
  EXPECT_DOUBLE_EQ(env->defaultEta, 0.5);
  EXPECT_EQ(dynamic_cast<const PotentialCostmapObjective&>(*env->problem.objective).numCentres(),
            5);
  EXPECT_NO_THROW(env->problem.validate());
}

TEST(EnvironmentFile, FileRoundTripThroughDisk) {
  const std::string path = ::testing::TempDir() + "/lesplan_env_roundtrip.yaml";
  {
    std::ofstream out(path);
    out << document();
  }
  const auto fromFile = loadEnvironmentFile(path);
  const auto fromText = parseEnvironmentYaml(document(), "t.yaml");
  const State a = State::Constant(3, 1.5), b = State::Constant(3, 5.5);
  EXPECT_EQ(fromFile->problem.objective->edgeCost(a, b),
            fromText->problem.objective->edgeCost(a, b));
  std::remove(path.c_str());
}

TEST(EnvironmentFile, FileMapEqualsRegisteredPotential2d) {
  Registries registries;
  registerEnvironments(registries);
  const auto registered = registries.environments.create("potential-2d", Params{});
  const auto fromFile = loadEnvironmentFile(kDataDir + "/potential-2d.yaml");
  EXPECT_DOUBLE_EQ(fromFile->defaultEta, registered->defaultEta);
  EXPECT_EQ(fromFile->problem.space.lower(), registered->problem.space.lower());
  EXPECT_EQ(fromFile->problem.space.upper(), registered->problem.space.upper());
  EXPECT_EQ(fromFile->problem.start, registered->problem.start);
  EXPECT_EQ(fromFile->problem.goal->representative(), registered->problem.goal->representative());
  const Objective& f = *fromFile->problem.objective;
  const Objective& r = *registered->problem.objective;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uniform(0.0, 10.0);
  State g1(2), g2(2);
  for (int i = 0; i < 200; ++i) {
    State a(2), b(2);
    a << uniform(rng), uniform(rng);
    b << uniform(rng), uniform(rng);
    EXPECT_EQ(f.stateCost(a), r.stateCost(a));
    EXPECT_EQ(f.edgeCost(a, b), r.edgeCost(a, b));
    f.edgeCostGradient(a, b, EdgeEnd::kFrom, g1);
    r.edgeCostGradient(a, b, EdgeEnd::kFrom, g2);
    EXPECT_EQ(g1, g2);
  }
}

TEST(EnvironmentFile, MissingFile) {
  try {
    (void)loadEnvironmentFile("/nonexistent/dir/env.yaml");
    FAIL() << "no Error";
  } catch (const Error& e) {
    EXPECT_HAS(std::string(e.what()),
               "cannot read environment file '/nonexistent/dir/env.yaml': no such file");
  }
}

TEST(EnvironmentFile, SyntaxError) {
  const std::string m = errorOf(document({{5, "start: [1, 1, 1"}}));
  EXPECT_HAS(m, "dir/bad.yaml:");
  EXPECT_HAS(m, "YAML syntax error");
}

TEST(EnvironmentFile, TopLevelNotAMap) {
  EXPECT_HAS(errorOf("- 1\n- 2\n"), "expected a map");
  EXPECT_HAS(errorOf(""), "dir/bad.yaml");
}

TEST(EnvironmentFile, UnknownTopLevelKey) {
  const std::string m = errorOf(document() + "colour: red\n");
  EXPECT_HAS(m, "dir/bad.yaml:15: colour: unknown key");
  EXPECT_HAS(m, "name, type, dimension, bounds, start, goal, eta, cost");
}

TEST(EnvironmentFile, UnknownNestedKey) {
  const std::string m = errorOf(document({{10, "  widht: 1"}}));
  EXPECT_HAS(m, "dir/bad.yaml:10: cost.widht: unknown key");
  EXPECT_HAS(m, "amplitude, width, centres, closed_form");
  EXPECT_HAS(errorOf(document({{6, "goal: {state: [9, 9, 9], radius: 1}"}})),
             "dir/bad.yaml:6: goal.radius: unknown key");
}

TEST(EnvironmentFile, UnknownType) {
  const std::string m = errorOf(document({{2, "type: robotz"}}));
  EXPECT_HAS(m,
             "dir/bad.yaml:2: type: unknown environment type 'robotz'; did you mean 'robot'? "
             "(known: potential, moveit, point, robot)");
}

TEST(EnvironmentFile, MissingKeys) {
  EXPECT_HAS(errorOf(document({{7, ""}})), "eta: missing key");
  EXPECT_HAS(errorOf(document({{2, ""}})), "type: missing key");
  EXPECT_HAS(errorOf(document({{3, ""}})), "dimension: missing key");
  EXPECT_HAS(errorOf(document({{10, ""}})), "cost.width: missing key in cost");
  EXPECT_HAS(errorOf(document({{4, "bounds: {lower: [0, 0, 0]}"}})),
             "dir/bad.yaml:4: bounds.upper: missing key in bounds");
  EXPECT_HAS(errorOf(document({{6, "goal: {tolerance: 0.1}"}})), "dir/bad.yaml:6: goal:");
}

TEST(EnvironmentFile, WrongTypes) {
  EXPECT_HAS(errorOf(document({{7, "eta: fast"}})),
             "dir/bad.yaml:7: eta: expected a number, got 'fast'");
  EXPECT_HAS(errorOf(document({{3, "dimension: 2.5"}})),
             "dir/bad.yaml:3: dimension: expected an integer");
  EXPECT_HAS(errorOf(document({{11, "  closed_form: maybe"}})),
             "dir/bad.yaml:11: cost.closed_form: expected true or false");
  EXPECT_HAS(errorOf(document({{5, "start: 1"}})),
             "dir/bad.yaml:5: start: expected a list of 3 numbers");
  EXPECT_HAS(errorOf(document(
                 {{8, "cost: 3"}, {9, ""}, {10, ""}, {11, ""}, {12, ""}, {13, ""}, {14, ""}})),
             "dir/bad.yaml:8: cost: expected a map");
  EXPECT_HAS(errorOf(document({{13, "    - [2, x, 5]"}})),
             "dir/bad.yaml:13: cost.centres[0][1]: expected a number, got 'x'");
}

TEST(EnvironmentFile, WrongVectorLengths) {
  EXPECT_HAS(errorOf(document({{5, "start: [1, 1]"}})),
             "dir/bad.yaml:5: start: expected 3 numbers (the dimension), got 2");
  EXPECT_HAS(errorOf(document({{14, "    - [5, 5, 5, 5]"}})),
             "dir/bad.yaml:14: cost.centres[1]: expected 3 numbers");
  EXPECT_HAS(errorOf(document({{4, "bounds: {lower: [0, 0], upper: [10, 10, 10]}"}})),
             "bounds.lower: expected 3 numbers");
}

TEST(EnvironmentFile, NonFiniteNumbers) {
  EXPECT_HAS(errorOf(document({{10, "  width: .nan"}})),
             "dir/bad.yaml:10: cost.width: expected a finite number");
  EXPECT_HAS(errorOf(document({{4, "bounds: {lower: [0, 0, 0], upper: [10, .inf, 10]}"}})),
             "dir/bad.yaml:4: bounds.upper[1]: expected a finite number");
}

TEST(EnvironmentFile, InconsistentValues) {
  EXPECT_HAS(errorOf(document({{5, "start: [1, 11, 1]"}})),
             "dir/bad.yaml:5: start: coordinate 1 = 11");
  EXPECT_HAS(errorOf(document({{4, "bounds: {lower: [0, 0, 0], upper: [10, 0, 10]}"}})),
             "dir/bad.yaml:4: bounds: lower[1]");
  EXPECT_HAS(errorOf(document({{7, "eta: -1"}})), "dir/bad.yaml:7: eta: must be > 0");
  EXPECT_HAS(errorOf(document({{10, "  width: 0"}})), "dir/bad.yaml:10: cost.width: must be > 0");
  EXPECT_HAS(errorOf(document({{3, "dimension: 0"}})), "dir/bad.yaml:3: dimension:");
  EXPECT_HAS(errorOf(document({{6, "goal: {state: [9, 9, 9], tolerance: -1}"}})),
             "goal.tolerance: must be >= 0");
  EXPECT_HAS(errorOf(document({{6, "goal: {state: [9, 9, 9], lower: [1, 1, 1]}"}})),
             "dir/bad.yaml:6: goal: expected either");
  EXPECT_HAS(errorOf(document({{6, "goal: {lower: [9, 9, 9], upper: [8, 9, 9]}"}})),
             "dir/bad.yaml:6: goal: lower[0]");
  EXPECT_HAS(errorOf(document() + "eta: 0.7\n"), "eta: duplicate key");
}

TEST(EnvironmentFile, KnownTypes) {
  EXPECT_EQ(environmentFileTypes(), std::vector<std::string>{"potential"});
}

}  // namespace
}  // namespace lesplan
