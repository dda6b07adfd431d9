#include "lesplan/core/registry.h"

#include <dlfcn.h>

namespace lesplan {

void loadPlugin(const std::string& path, Registries& registries) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw Error("cannot load plugin '" + path + "': " + (why ? why : "unknown error"));
  }
  void* symbol = dlsym(handle, kPluginRegisterSymbol);
  if (symbol == nullptr) {
    throw Error("plugin '" + path + "' does not export " + kPluginRegisterSymbol);
  }
  reinterpret_cast<PluginRegisterFunction>(symbol)(registries);
}

}  // namespace lesplan
