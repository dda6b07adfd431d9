// lesplan.bench.run(): an experiment file into its database, as `lesplan bench` runs it.
#include <pybind11/stl.h>

#include <filesystem>

#include "bench_lib/bench_runner.h"
#include "bindings.h"

namespace lesplan::python {
namespace {

py::dict runExperiment(const std::string& experiment, const std::string& database,
                       std::optional<int> trials, unsigned jobs,
                       const std::vector<std::string>& pipelines,
                       const std::vector<std::string>& environments, bool quiet) {
  bench::ExperimentConfig config = bench::loadExperimentFile(experiment);
  bench::BenchOptions options;
  options.database = database.empty() ? "results/" + config.name + ".db" : database;
  if (trials) {
    if (*trials < 1)
      throw Error("bench.run(): trials must be >= 1, got " + std::to_string(*trials));
    options.trials = *trials;
  }
  options.jobs = jobs;
  options.pipelines = pipelines;
  options.environments = environments;
  options.quiet = quiet;
  const std::filesystem::path parent = std::filesystem::path(options.database).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  bench::BenchSummary s;
  {
    py::gil_scoped_release release;
    s = bench::runBenchmark(std::move(config), registries(), options);
  }
  py::dict out;
  out["database"] = options.database;
  out["planned"] = s.planned;
  out["skipped"] = s.skipped;
  out["completed"] = s.completed;
  out["interrupted"] = s.interrupted;
  out["wall_seconds"] = s.wallSeconds;
  return out;
}

}  // namespace

void bindBench(py::module_& m) {
  m.def("_bench_run", &runExperiment, py::arg("experiment"), py::arg("database") = "",
        py::arg("trials") = py::none(), py::arg("jobs") = 0u,
        py::arg("pipelines") = std::vector<std::string>{},
        py::arg("environments") = std::vector<std::string>{}, py::arg("quiet") = true);
}

}  // namespace lesplan::python
