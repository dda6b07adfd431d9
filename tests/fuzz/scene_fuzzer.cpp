// libFuzzer target: the scene reader (lesplan::Scene::fromYamlString: boxes, spheres, cylinders,
// capsules, meshes and point clouds).
#include "fuzz_util.h"
#include "lesplan/robot/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lesplan::fuzz::readInput(data, size, [](const std::string& text) {
    (void)lesplan::Scene::fromYamlString(text, LESPLAN_FUZZ_BASE_DIR);
  });
}
