#pragma once
// The readers under fuzzing, each as a function of the file's text: the libFuzzer targets
// (tests/fuzz/*_fuzzer.cpp) call them, and tests/tools/reader_regression_test.cpp feeds them the
// inputs fuzzing found (tests/data/fuzz/<reader>/) in the normal build. LESPLAN_FUZZ_ROBOT_DATA,
// LESPLAN_FUZZ_MOVEIT_DATA and LESPLAN_FUZZ_EXPERIMENTS are the directories relative paths resolve
// against (compile definitions).
#include <functional>
#include <map>
#include <string>

#include "bench_lib/experiment_config.h"
#include "lesplan/environments/environment_file.h"
#include "lesplan/robot/motion_plan_request.h"
#include "lesplan/robot/moveit_scene.h"
#include "lesplan/robot/register_robot_environments.h"
#include "lesplan/robot/robot_model.h"
#include "lesplan/robot/scene.h"
#include "lesplan/robot/srdf.h"

namespace lesplan::fuzz {

/// lesplan::parseEnvironmentYaml (every `type:`; robot and point forms go to lesplan::robot).
inline void readEnvironmentYaml(const std::string& text) {
  (void)parseEnvironmentYaml(text, LESPLAN_FUZZ_ROBOT_DATA "/fuzz.yaml");
}
/// lesplan::parseRobotEnvironmentYaml, relative paths in the shipped robot data.
inline void readRobotEnvironment(const std::string& text) {
  (void)parseRobotEnvironmentYaml(text, LESPLAN_FUZZ_ROBOT_DATA "/fuzz.yaml");
}
/// lesplan::Scene::fromYamlString.
inline void readScene(const std::string& text) {
  (void)Scene::fromYamlString(text, LESPLAN_FUZZ_ROBOT_DATA);
}
/// RobotModel::fromUrdfString with every joint of the parsed model active (fromUrdfString(text,
/// joints) is loadUrdfString(text).withActiveJoints(joints)).
inline void readUrdf(const std::string& text) {
  const RobotModel model = RobotModel::loadUrdfString(text, LESPLAN_FUZZ_ROBOT_DATA);
  (void)model.withActiveJoints(model.jointNames());
}
/// lesplan::Srdf::fromString.
inline void readSrdf(const std::string& text) { (void)Srdf::fromString(text, "fuzz"); }
/// lesplan::bench::parseExperiment.
inline void readExperiment(const std::string& text) {
  (void)bench::parseExperiment(text, LESPLAN_FUZZ_EXPERIMENTS "/fuzz.yaml");
}
/// MoveItScene::fromYamlString against the Panda of the shipped data.
inline void readMoveItScene(const std::string& text) {
  static const RobotModel robot = RobotModel::loadUrdfFile(LESPLAN_FUZZ_ROBOT_DATA "/panda.urdf");
  (void)MoveItScene::fromYamlString(text, robot, "fuzz");
}
/// MotionPlanRequest::fromYamlString.
inline void readMoveItRequest(const std::string& text) {
  (void)MotionPlanRequest::fromYamlString(text, "fuzz");
}

/// Every reader by the name of its fuzz target (and of its folder in tests/data/fuzz).
inline const std::map<std::string, std::function<void(const std::string&)>>& readers() {
  static const std::map<std::string, std::function<void(const std::string&)>> all{
      {"environment_yaml", readEnvironmentYaml},
      {"robot_environment", readRobotEnvironment},
      {"scene", readScene},
      {"urdf", readUrdf},
      {"srdf", readSrdf},
      {"experiment", readExperiment},
      {"moveit_scene", readMoveItScene},
      {"moveit_request", readMoveItRequest}};
  return all;
}

}  // namespace lesplan::fuzz
