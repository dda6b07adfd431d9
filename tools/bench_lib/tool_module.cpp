#include "bench_lib/tool_module.h"

#include <dlfcn.h>

#include <filesystem>
#include <system_error>

#include "lesplan/core/types.h"

#ifndef LESPLAN_MODULE_DIR
#define LESPLAN_MODULE_DIR "../lib"
#endif

namespace lesplan::bench {

std::vector<std::string> toolModuleDirectories() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  const std::filesystem::path dir = exe.parent_path();
  return {dir.string(), (dir / LESPLAN_MODULE_DIR).lexically_normal().string()};
}

void* loadToolModule(const ToolModule& module, std::string* missing) {
  std::string tried;
  for (const std::string& dir : toolModuleDirectories()) {
    const std::string path = (std::filesystem::path(dir) / module.file).string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      tried += (tried.empty() ? "" : ", ") + path;
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | (module.global ? RTLD_GLOBAL : RTLD_LOCAL));
    if (handle == nullptr) {
      const char* why = dlerror();
      throw Error("cannot load '" + path + "': " + (why ? why : "unknown error"));
    }
    void* entry = dlsym(handle, module.entry);
    if (entry == nullptr) throw Error("'" + path + "' does not export " + module.entry);
    return entry;
  }
  if (missing != nullptr) *missing = tried.empty() ? "(no executable path)" : tried;
  return nullptr;
}

}  // namespace lesplan::bench
