#pragma once
/// @file problem_generator.h
/// Seeded generation of arm problem sets in MotionBenchMaker's layout (DIR/sceneNNNN.yaml, a
/// moveit_msgs/PlanningScene, and DIR/requestNNNN.yaml, a moveit_msgs/MotionPlanRequest), behind
/// `lesplan generate-problems`.
///
/// Scenarios (the robot's root frame: z up, the base at the origin; lengths in metres, angles in
/// radians; every range is drawn uniformly; "U[a, b]" below). The sizes fit a Panda-sized arm
/// (reach about 0.85 m from a shoulder 0.33 m above the base).
/// - `shelf`: a bookshelf facing the robot, its front edge at distance U[0.45, 0.6] and bearing
///   U[-0.6, 0.6] from the base, turned to face the base; depth U[0.3, 0.4], width U[0.8, 1.1],
///   3 or 4 boards 0.02 thick, the lowest at height U[0.1, 0.3], spacing U[0.3, 0.4]; side walls
///   and a back panel 0.02 thick up to the top board. Goal region: the hand link's origin in one
///   compartment (chosen uniformly among those whose middle is below 1.0 m), from 0.05 to 3/4 of
///   the depth behind the front edge, 0.1 from the walls, 0.08 from the boards.
/// - `cage`: a square cage centred on the base, half-width U[0.55, 0.75], height U[0.9, 1.2],
///   turned U[0, pi/2) about z, of bars with a square section U[0.02, 0.04]: corner posts,
///   1 or 2 further posts per side, 1 or 2 rails per side at heights U[0.2, height - 0.2] and 1
///   or 2 top bars each way, the rest open. Start and goal regions: the hand inside the cage,
///   0.05 from its bars.
/// - `box`: a table (see below, top at height U[0.1, 0.3]) with an open-topped box on it: outer
///   size U[0.2, 0.35] x U[0.25, 0.4] x U[0.15, 0.25], walls and bottom 0.01 thick, centred at
///   table-frame x U[-L/2 + 0.2, 0.05], y U[-0.25, 0.25], turned U[-0.8, 0.8]. Goal region: the
///   hand inside the box, 0.03 from the walls, from 0.02 above the bottom to the rim.
/// - `table-pick`: a table (top at U[0.1, 0.3]) with 4 to 8 objects on its top, each a box (sides
///   U[0.04, 0.12]), an upright cylinder (radius U[0.02, 0.05], height U[0.06, 0.2]) or a sphere
///   (radius U[0.03, 0.06]), at a uniform point of the top 0.05 from its edges, turned U[0, pi).
///   Goal region: the hand 0.06 to 0.2 above the top, 0.05 inside its edges.
/// - `table-under`: a table with its top at U[0.45, 0.6]. Goal region: the hand under the top,
///   0.05 inside its edges and above the floor (z >= 0.05), 0.05 below the top's underside.
/// The table of the last three: its centre at distance U[0.55, 0.75] and bearing U[-0.6, 0.6]
/// from the base, its x axis pointing away from the base, length L = U[0.5, 0.7] (along x),
/// width U[0.8, 1.2], top 0.04 thick, four legs 0.04 x 0.04 from the floor (z = 0).
///
/// States: the start and the goal are drawn uniformly within the group's joint limits (rounded to
/// 1e-6 rad) until valid on the scene as makeMoveItEnvironment builds it (padding 0; adjacent
/// links, the SRDF's disable_collisions and the scene's matrix allowed) for both Bullet and the
/// spheres backend (spheres generated at its defaults: conservative, so these states are also
/// valid for Bullet on the link volumes) and, where the
/// scenario has a region for it, until the hand link's origin lies in the region. A problem whose
/// straight start-goal segment is free at the world's resolution is rejected (the goal is drawn
/// again, then the scene), so every problem needs planning. That a path exists is not checked.
/// With `goal: pose` the request's goal is the hand's pose at the goal state (position and
/// orientation constraints); other states meeting it may be joined to the start by a segment.
/// Determinism: problem i (1-based) draws from lesplan::Rng(problemSeed(seed, i)) only, so a seed
/// gives the same files, and problem i does not depend on the count.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lesplan/core/types.h"

namespace lesplan::bench {

/// What `lesplan generate-problems` is asked for.
struct ProblemGeneratorOptions {
  std::string scenario;
  int count = 0;  ///< >= 1
  std::uint64_t seed = 1;
  std::string urdf;
  std::string srdf;
  std::string group = "panda_arm";
  std::string hand = "panda_hand";  ///< the link whose origin must lie in the target regions
  /// "joint": the goal is the drawn goal state's joint values (tolerance 1e-3); "pose": the hand
  /// link's pose at that state (kPosePositionTolerance, kPoseAngleTolerance).
  std::string goal = "joint";
  std::vector<std::string> packagePaths;
  int maxSceneDraws = 40;      ///< scenes drawn per problem before giving up
  int maxStateDraws = 200000;  ///< joint draws per start or goal before drawing another scene
  int maxGoalDraws = 8;        ///< goals tried against one start before drawing another scene
};

/// The tolerances of a pose goal (`--goal pose`): the radius of the sphere the hand's origin must
/// lie in (metres) and the tolerance of each XYZ Euler angle of its orientation (radians).
inline constexpr double kPosePositionTolerance = 1e-3;
inline constexpr double kPoseAngleTolerance = 1e-2;

/// A box [lower, upper] in a frame posed in the robot's root frame.
struct TargetRegion {
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  Eigen::Vector3d lower = Eigen::Vector3d::Zero();
  Eigen::Vector3d upper = Eigen::Vector3d::Zero();
  /// Whether `point` (root frame) lies in the box.
  [[nodiscard]] bool contains(const Eigen::Vector3d& point) const;
  /// One line: the box bounds and the frame's origin and yaw.
  [[nodiscard]] std::string describe() const;
};

/// One generated problem: the two files' text and the regions its states were drawn in.
struct GeneratedProblem {
  std::string id;  ///< "0001"
  std::string sceneYaml;
  std::string requestYaml;
  TargetRegion goalRegion;
  bool hasStartRegion = false;
  TargetRegion startRegion;
  int sceneDraws = 0;  ///< scenes drawn until this one was accepted
};

/// The scenario names, in the order documented above.
[[nodiscard]] const std::vector<std::string>& problemScenarios();

/// The seed of problem `index` (1-based) of a set generated with `seed`.
[[nodiscard]] std::uint64_t problemSeed(std::uint64_t seed, int index);

/// The command line that generates a set (without output directory and robot files), written
/// into the files' header comments.
[[nodiscard]] std::string generatingCommand(const ProblemGeneratorOptions& options);

/// Generates problems 1..count. `progress` (optional) is called after each problem. Throws Error
/// (one line) for an unknown scenario, count < 1, a hand link the robot does not have, or a
/// problem not found within the attempt caps ("scenario 'x': problem 0003: ...").
[[nodiscard]] std::vector<GeneratedProblem> generateProblems(
    const ProblemGeneratorOptions& options,
    const std::function<void(const GeneratedProblem&)>& progress = {});

/// Writes DIR/sceneNNNN.yaml, DIR/requestNNNN.yaml and DIR/README.md (creating DIR).
void writeProblemSet(const ProblemGeneratorOptions& options, const std::string& directory,
                     const std::vector<GeneratedProblem>& problems);

}  // namespace lesplan::bench
