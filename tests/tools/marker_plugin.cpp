// A shared library that creates the file named by $LESPLAN_MARKER_FILE as soon as it is loaded
// (and again if its registration function is called): the database-safety tests name it in a
// database and check that nothing loads it.
#include <cstdio>
#include <cstdlib>

namespace lesplan {
struct Registries;
}

namespace {

void touchMarker() {
  if (const char* path = std::getenv("LESPLAN_MARKER_FILE")) {
    if (std::FILE* f = std::fopen(path, "w")) std::fclose(f);
  }
}

[[gnu::constructor]] void markLoaded() { touchMarker(); }

}  // namespace

extern "C" [[gnu::visibility("default")]] void lesplan_register_plugin(lesplan::Registries&) {
  touchMarker();
}
