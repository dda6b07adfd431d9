#include "lesplan/collision/register_collision.h"
#include "lesplan/environments/register_environments.h"
#include "lesplan/lesplan.h"
#include "lesplan/processing/register_processing.h"
#include "lesplan/robot/register_robot_environments.h"
#include "lesplan/samplers/register_samplers.h"

namespace lesplan {

void registerBuiltins(Registries& registries) {
  registerGrowth(registries);
  registerRefinement(registries);
  registerSamplers(registries);
  registerProcessing(registries);
  registerCollisionBackends(registries);
  registerEnvironments(registries);
  registerRobotEnvironments(registries);
}

const Registries& builtinRegistries() {
  static const Registries registries = [] {
    Registries r;
    registerBuiltins(r);
    return r;
  }();
  return registries;
}

}  // namespace lesplan
