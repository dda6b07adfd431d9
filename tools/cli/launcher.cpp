// lesplan: the executable. It answers `lesplan --version` itself and hands every other command
// line to liblesplan_cli.so (cli_entry.h), which links the framework, so that a command pays only
// for the libraries it loads. libc only: no C++ runtime, no static initialisers.
#include <dlfcn.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

#include "cli_entry.h"

#ifndef LESPLAN_VERSION
#define LESPLAN_VERSION "unknown"
#endif
#ifndef LESPLAN_MODULE_DIR
#define LESPLAN_MODULE_DIR "../lib"
#endif

namespace {

lesplan::cli::ProcessStart gStart;

/// Marks the start of the process before any library's initialiser runs.
void markStart(int, char**, char**) { gStart = lesplan::cli::processStartNow(); }
[[gnu::section(".preinit_array"), gnu::used]] void (*const kMarkStart)(int, char**,
                                                                       char**) = &markStart;

/// The directory of this executable (/proc/self/exe) with a trailing '/', in `dir`; false when the
/// kernel does not say.
bool executableDirectory(char (&dir)[4096]) {
  const ssize_t n = readlink("/proc/self/exe", dir, sizeof dir - 1);
  if (n <= 0) return false;
  dir[n] = '\0';
  char* slash = std::strrchr(dir, '/');
  if (slash == nullptr) return false;
  slash[1] = '\0';
  return true;
}

/// Loads LESPLAN_CLI_LIBRARY from next to the executable, else from the install libdir
/// (<executable's directory>/LESPLAN_MODULE_DIR), and returns its entry; nullptr after printing
/// why on stderr.
LesplanCliEntry loadCli() {
  char dir[4096];
  if (!executableDirectory(dir)) {
    std::fprintf(stderr, "lesplan: error: cannot find the executable's directory\n");
    return nullptr;
  }
  char path[8192];
  const char* const subdirectories[] = {"", LESPLAN_MODULE_DIR "/"};
  for (const char* sub : subdirectories) {
    std::snprintf(path, sizeof path, "%s%s%s", dir, sub, LESPLAN_CLI_LIBRARY);
    if (access(path, F_OK) != 0) continue;
    void* handle = dlopen(path, RTLD_LAZY | RTLD_GLOBAL);
    void* entry = handle != nullptr ? dlsym(handle, LESPLAN_CLI_ENTRY) : nullptr;
    if (entry != nullptr) return reinterpret_cast<LesplanCliEntry>(entry);
    std::fprintf(stderr, "lesplan: error: cannot load %s: %s\n", path, dlerror());
    return nullptr;
  }
  std::fprintf(stderr, "lesplan: error: %s is neither in %s nor in %s%s\n", LESPLAN_CLI_LIBRARY,
               dir, dir, LESPLAN_MODULE_DIR);
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "--version") == 0) {
    std::printf("lesplan %s\n", LESPLAN_VERSION);
    return 0;
  }
  const LesplanCliEntry cli = loadCli();
  return cli != nullptr ? cli(argc, argv, &gStart) : 2;
}
