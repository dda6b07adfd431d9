#include "bench_lib/ompl_trial.h"

#include <atomic>
#include <string>

#include "bench_lib/ompl_backend_api.h"
#include "bench_lib/tool_module.h"

namespace lesplan::bench {
namespace {

/// The backend a program linked in (provideOmplBackend), if any.
std::atomic<const OmplBackendApi*> gProvidedBackend{nullptr};

#ifdef LESPLAN_HAVE_OMPL
/// Loads kOmplBackendFile (tool_module.h); nullptr, with `why` saying why, when it is missing,
/// cannot be loaded or comes from another build.
const OmplBackendApi* loadBackendLibrary(std::string& why) {
  void* entry = nullptr;
  try {
    entry = loadToolModule({kOmplBackendFile, kOmplBackendEntry}, &why);
  } catch (const Error& e) {
    why = e.what();
    return nullptr;
  }
  if (entry == nullptr) {
    why = "its library " + std::string(kOmplBackendFile) + " is not installed (looked for " + why +
          ")";
    return nullptr;
  }
  const OmplBackendApi* api = reinterpret_cast<OmplBackendEntry>(entry)();
  if (api->abi == kOmplBackendAbi) return api;
  why = std::string(kOmplBackendFile) + " is from another build of lesplan";
  return nullptr;
}
#endif

/// The loaded backend, or nullptr with `why` saying why there is none. Loads the library once.
const OmplBackendApi* loadedBackend(std::string& why) {
  if (const OmplBackendApi* api = gProvidedBackend.load()) return api;
#ifdef LESPLAN_HAVE_OMPL
  struct Loaded {
    const OmplBackendApi* api = nullptr;
    std::string why;
  };
  static const Loaded loaded = [] {  // once per process (thread-safe)
    Loaded l;
    l.api = loadBackendLibrary(l.why);
    return l;
  }();
  why = loaded.why;
  return loaded.api;
#else
  why =
      "configure with -DLESPLAN_WITH_OMPL=ON (cmake --preset release does) after "
      "tools/install-deps";
  return nullptr;
#endif
}

/// The backend; throws Error naming the pipeline when there is none.
const OmplBackendApi& backendFor(const PipelineConfig& pipeline) {
  std::string why;
  const OmplBackendApi* api = loadedBackend(why);
  if (api == nullptr) {
    throw Error("pipeline '" + pipeline.name + "' needs the OMPL comparison backend: " + why);
  }
  return *api;
}

}  // namespace

void provideOmplBackend(const OmplBackendApi* api) { gProvidedBackend.store(api); }

bool omplBackendAvailable() {
  std::string why;
  return loadedBackend(why) != nullptr;
}

std::vector<std::pair<std::string, std::string>> omplPipelineSettings(
    const Registries& registries, const Environment& environment, const PipelineConfig& pipeline,
    double eta) {
  return backendFor(pipeline).pipelineSettings(registries, environment, pipeline, eta);
}

TrialResult runOmplTrial(const Registries& registries, const Environment& environment,
                         const PipelineConfig& pipeline, std::uint64_t seed, double eta,
                         double seconds, double period) {
  const OmplBackendApi* api = nullptr;
  std::string error;
  try {
    api = &backendFor(pipeline);
  } catch (const Error& e) {
    error = e.what();
  }
  if (api != nullptr)
    return api->runTrial(registries, environment, pipeline, seed, eta, seconds, period);
  TrialResult r;
  r.seed = seed;
  r.status = RunStatus::kCrash;
  r.error = error;
  return r;
}

}  // namespace lesplan::bench
