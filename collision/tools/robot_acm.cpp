// lesplan_robot_acm: computes a robot's allowed-collision matrix by sampling and writes it as YAML
// beside the URDF (the file an environment's robot.allowed_collisions names).
//
//   lesplan_robot_acm --urdf panda.urdf --joints j1,j2,... --out panda-acm.yaml
//                     [--samples 10000] [--seed 1]

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "lesplan/collision/bullet_collision_checker.h"

int main(int argc, char** argv) {
  std::string urdf, out, joints;
  int samples = lesplan::kAllowedCollisionSamples;
  unsigned long long seed = lesplan::kAllowedCollisionSeed;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--urdf") {
      urdf = value;
    } else if (key == "--out") {
      out = value;
    } else if (key == "--joints") {
      joints = value;
    } else if (key == "--samples") {
      samples = std::atoi(value.c_str());
    } else if (key == "--seed") {
      seed = std::strtoull(value.c_str(), nullptr, 10);
    } else {
      std::cerr << "unknown option " << key << "\n";
      return 2;
    }
  }
  if (urdf.empty() || out.empty() || joints.empty()) {
    std::cerr << "usage: lesplan_robot_acm --urdf FILE --joints j1,j2,... --out FILE.yaml "
                 "[--samples N] [--seed S]\n";
    return 2;
  }
  try {
    std::vector<std::string> names;
    std::stringstream ss(joints);
    for (std::string name; std::getline(ss, name, ',');) {
      if (!name.empty()) names.push_back(name);
    }
    const auto robot = lesplan::RobotModel::fromUrdfFile(urdf, names);
    const auto acm = lesplan::computeAllowedCollisions(robot, samples, seed);
    acm.saveYamlFile(out, robot, samples, seed);
    std::cout << out << ": " << acm.entries().size() << " allowed pairs of " << robot.numLinks()
              << " links\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
