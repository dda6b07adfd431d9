#pragma once
/// @file register_robot_environments.h
/// Environments described by YAML files: panda-shelf, baxter-pillar, boxes-2d and any user file.

#include <memory>
#include <string>

#include "lesplan/core/problem.h"
#include "lesplan/core/registry.h"

namespace lesplan {

/// The directory of the shipped robot data (URDFs, scenes, environment files): the environment
/// variable LESPLAN_ROBOT_DATA when set, else the source tree's data directory when it exists,
/// else the installed share/lesplan/robot.
[[nodiscard]] std::string robotDataDirectory();

/// Loads an environment file (YAML) of type `moveit`, `robot` or `point`. MoveIt form (a robot
/// package as published, and a problem as MoveIt writes it; see moveit_environment.h):
/// ```
/// type: moveit
/// name: panda-box              # optional; default: the file name without extension
/// urdf: package://franka_description/robots/panda.urdf   # or a path relative to the file
/// srdf: package://panda_moveit_config/config/panda.srdf
/// package_paths: [../ros]      # searched before ROS_PACKAGE_PATH and AMENT_PREFIX_PATH/share
/// group: panda_arm             # default: the request's group_name
/// scene: scene0001.yaml        # moveit_msgs/PlanningScene YAML (optional)
/// request: request0001.yaml    # moveit_msgs/MotionPlanRequest YAML
/// start: {named: ready}        # optional, instead of the request's start (or a list)
/// goal: [...]                  # optional, instead of the request's goal (or {named: ...})
/// goal_pose: {link: panda_hand, pose: [x, y, z, qx, qy, qz, qw],  # optional: a pose goal, as
///             position_tolerance: 1e-4, orientation_tolerance: 1e-3}  # plan --goal-pose
/// pose_goal_mode: region       # or nearest-ik (nearest_ik_solutions: 32)
/// resolution: 0.01             # edge-check spacing in joint space (default 0.01)
/// eta: 1.5                     # default: 0.2 x the joint-limit box's diagonal (OMPL's)
/// padding: 0.0                 # clearance around the scene's obstacles, metres
/// collision: bullet
/// strict: false                # true: values of URDF-fixed joints in the scene's robot_state
///                              # or the request's start_state are an error (default: ignored)
/// ```
/// Robot form:
/// ```
/// type: robot
/// name: panda-shelf            # optional; default: the file name without extension
/// robot: {urdf: panda.urdf, joints: [j1, ...], allowed_collisions: panda-acm.yaml}
/// package_paths: [descriptions]  # optional: directories searched first for package:// URIs
///                              # (then ROS_PACKAGE_PATH, AMENT_PREFIX_PATH; see PackageResolver);
///                              # robot.urdf may be a package:// URI too
/// scene: shelf.yaml            # a scene file (see scene.h) or an inline {obstacles: [...]}
/// padding: 0.004               # clearance around obstacles, metres (default 0)
/// resolution: 0.05             # stated edge-check spacing, joint space
/// start: [...]
/// goal: [...]                  # or {state: [...], tolerance: 0}
/// eta: 1.2
/// collision: bullet            # default backend (robot: bullet, point: cgal)
/// ```
/// Point form (a point robot in R^2 or R^3): `type: point`, `bounds: {lower, upper}`,
/// `obstacles: [{type: box, lower, upper} | {type: polygon, vertices: [[x, y], ...]}]`,
/// `resolution`, start, goal, eta. Relative paths are resolved against the file's directory.
/// The state space is the joint limits (robot) or the bounds (point); the objective is path
/// length; start and goal are checked against the bounds only (obstacles need a collision
/// backend; the planner rejects a start in collision). Unknown keys (at the top level, in
/// `robot`, `bounds`, `goal` and each obstacle) are errors listing the valid keys; resolution and
/// eta must be > 0, padding in [0, 1e4] m, a goal tolerance >= 0; a file or scene path that is a
/// directory is an error naming it. Throws Error naming the file and the problem.
/// (lesplan::loadEnvironmentFile of lesplan::environments can dispatch these types here.)
[[nodiscard]] std::unique_ptr<Environment> loadRobotEnvironmentFile(const std::string& path);
/// The same for YAML text; `source` is the file name (errors, default name, relative paths).
[[nodiscard]] std::unique_ptr<Environment> parseRobotEnvironmentYaml(const std::string& text,
                                                                     const std::string& source);

/// Registers panda-shelf, baxter-pillar, boxes-2d (shipped files in robotDataDirectory()),
/// `scene-file` (parameter `path`: any environment file, so users add robots and scenes without
/// recompiling) and `moveit-problem` (parameters `file`, `scene`, `request`, `name`: a moveit
/// environment file with another scene and request, one problem of a problem set).
void registerRobotEnvironments(Registries& registries);

}  // namespace lesplan
