#pragma once
/// @file tool_module.h
/// The parts of `lesplan bench` that link large libraries (the OMPL comparison backend: OMPL and
/// Boost's libraries; MPI: OpenMPI and its plugins) are shared libraries of their own, loaded
/// only by a run that uses them, so that every other command starts without mapping them.
///
/// A module is a file of a FIXED name, looked up in fixed places only, in this order:
///  1. next to the running executable (/proc/self/exe): the build tree, where the modules are
///     built beside `lesplan`;
///  2. the install tree's library directory, <executable's directory>/LESPLAN_MODULE_DIR (the
///     relative path from the install bindir to the libdir, compiled in).
/// No part of the path comes from a data file, an option or an environment variable.

#include <string>
#include <vector>

namespace lesplan::bench {

/// A module: its file name (e.g. "liblesplan_bench_ompl.so") and the extern "C" function it
/// exports, which returns the module's table of entry points.
struct ToolModule {
  const char* file;
  const char* entry;
  /// Load with RTLD_GLOBAL (for libraries that dlopen plugins of their own which resolve
  /// symbols against them, as OpenMPI's components do); RTLD_LOCAL otherwise.
  bool global = false;
};

/// The directories searched for modules, in order (see the file comment).
[[nodiscard]] std::vector<std::string> toolModuleDirectories();

/// Loads `module` from the first directory of toolModuleDirectories() that has its file and
/// returns the address of its entry function. Returns nullptr, with `*missing` naming the paths
/// tried, when no directory has the file. Throws Error when a file exists but cannot be loaded
/// (a missing dependency: dlerror()'s message) or lacks the entry function. A module stays
/// loaded until the process ends.
[[nodiscard]] void* loadToolModule(const ToolModule& module, std::string* missing);

}  // namespace lesplan::bench
