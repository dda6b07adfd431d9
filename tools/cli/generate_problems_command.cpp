// `lesplan generate-problems --scenario NAME --count N --seed S -o DIR`: a seeded set of arm
// problems (sceneNNNN.yaml + requestNNNN.yaml, as MotionBenchMaker writes them) and its README.
#include <chrono>
#include <cstdio>

#include "bench_lib/problem_generator.h"
#include "cli_common.h"

namespace lesplan::cli {
namespace {

struct GenerateOptions {
  bench::ProblemGeneratorOptions generator;
  std::string out;
  bool quiet = false;
};

void runGenerate(GenerateOptions& o) {
  if (o.out.empty()) throw Error("-o DIR is required");
  const auto begin = std::chrono::steady_clock::now();
  const std::vector<bench::GeneratedProblem> problems =
      bench::generateProblems(o.generator, [&](const bench::GeneratedProblem& p) {
        if (!o.quiet) {
          std::printf("%s %s: %d scene draw%s\n", o.generator.scenario.c_str(), p.id.c_str(),
                      p.sceneDraws, p.sceneDraws == 1 ? "" : "s");
          std::fflush(stdout);
        }
      });
  bench::writeProblemSet(o.generator, o.out, problems);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  std::printf("wrote %zu problems of scenario '%s' (seed %llu) to %s in %.1f s\n", problems.size(),
              o.generator.scenario.c_str(), static_cast<unsigned long long>(o.generator.seed),
              o.out.c_str(), seconds);
}

}  // namespace

void addGenerateProblemsCommand(CLI::App& app) {
  auto o = std::make_shared<GenerateOptions>();
  auto* cmd = app.add_subcommand(
      "generate-problems",
      "write a seeded set of arm problems (MoveIt scene + request YAML pairs) of a scenario: "
      "shelf, cage, box, table-pick, table-under");
  cmd->add_option("--scenario", o->generator.scenario,
                  "shelf, cage, box, table-pick or table-under")
      ->required();
  cmd->add_option("--count", o->generator.count, "number of problems (>= 1)")->required();
  cmd->add_option("--seed", o->generator.seed, "seed of lesplan::Rng")
      ->capture_default_str()
      ->check(unsignedAtLeast(0));
  cmd->add_option("-o,--out", o->out, "output directory (created)")->required();
  // The project's Panda, relative to the source tree's top (where docs/moveit.md runs the command).
  o->generator.urdf = "environments/robot/data/panda.urdf";
  o->generator.srdf = "tests/data/moveit/panda.srdf";
  cmd->add_option("--urdf", o->generator.urdf, "the robot's URDF")->capture_default_str();
  cmd->add_option("--srdf", o->generator.srdf, "the robot's SRDF")->capture_default_str();
  cmd->add_option("--group", o->generator.group, "the SRDF planning group")->capture_default_str();
  cmd->add_option("--hand", o->generator.hand,
                  "the link whose origin must lie in the scenario's target regions")
      ->capture_default_str();
  cmd->add_option("--goal", o->generator.goal,
                  "joint: the goal state's joint values; pose: the hand link's pose there")
      ->capture_default_str();
  cmd->add_option("-p,--package-path", o->generator.packagePaths,
                  "directory searched for package:// URIs (repeatable)");
  cmd->add_option("--max-scenes", o->generator.maxSceneDraws,
                  "scenes drawn per problem before giving up")
      ->capture_default_str()
      ->check(integerIn(1, 1000000));
  cmd->add_option("--max-state-draws", o->generator.maxStateDraws,
                  "joint draws per start or goal before drawing another scene")
      ->capture_default_str()
      ->check(integerIn(1, 1000000000));
  cmd->add_flag("-q,--quiet", o->quiet, "print only the summary line");
  cmd->callback([o] { runGenerate(*o); });
}

}  // namespace lesplan::cli
