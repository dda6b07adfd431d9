#include "bench_lib/ompl_log_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "bench_lib/csv_text.h"
#include "bench_lib/output_paths.h"
#include "bench_lib/write_file_atomically.h"

namespace lesplan::bench {
namespace {

/// A property of the log: its name with spaces (the database column with '_' as ' ') and type.
struct Property {
  std::string column;
  std::string name;
  std::string type;
};

std::vector<Property> propertiesOf(SqliteConnection& db, const std::string& table,
                                   const std::vector<std::string>& skip) {
  std::vector<Property> out;
  for (const auto& [column, type] : db.columns(table)) {
    if (std::find(skip.begin(), skip.end(), column) != skip.end()) continue;
    std::string name = column;
    std::replace(name.begin(), name.end(), '_', ' ');
    out.push_back({column, name, type.empty() ? "REAL" : type});
  }
  std::sort(out.begin(), out.end(),
            [](const Property& a, const Property& b) { return a.name < b.name; });
  return out;
}

/// A value as the log writes it: empty for NULL, %.17g for reals, no separators inside text.
std::string formatValue(const SqlValue& v) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&v)) {
    if (std::isnan(*d)) return "nan";
    if (std::isinf(*d)) return "inf";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", *d);
    return buf;
  }
  if (const auto* s = std::get_if<std::string>(&v)) {
    std::string t = *s;
    for (char& c : t) {
      if (c == ';' || c == ',' || c == '\n' || c == '\r') c = ' ';
    }
    return t;
  }
  return "";
}

std::string selectList(const std::vector<Property>& props) {
  std::string s;
  for (const Property& p : props) s += (s.empty() ? "" : ", ") + p.column;
  return s;
}

void appendHeader(std::string& out, const ExperimentRecord& e) {
  char buf[128];
  const std::string version = e.version.rfind("lesplan ", 0) == 0 ? e.version.substr(8) : "0.1.0";
  out += "lesplan version " + version + "\n";
  out += "Experiment " + oneLine(e.name) + "\n";
  // ompl_benchmark_statistics makes each experiment property a column of `experiments`, which
  // Planner Arena lists as a problem parameter: the dimension only, not lesplan's bookkeeping.
  out += "1 experiment properties\n";
  out += "dimension INTEGER = " + std::to_string(e.dimension) + "\n";
  out += "Running on " + (e.hostname.empty() ? std::string("unknown") : oneLine(e.hostname)) + "\n";
  out += "Starting at " + e.date + "\n";
  out += "<<<|\n" + e.setup + "\n|>>>\n";
  out += "<<<|\n" + e.cpuinfo + "\n|>>>\n";
  out += (e.seed.empty() ? std::string("0") : e.seed) + " is the random seed\n";
  std::snprintf(buf, sizeof buf, "%.17g seconds per run\n0 MB per run\n", e.timeLimit);
  out += buf;
  out += std::to_string(e.runCount) + " runs per planner\n";
  std::snprintf(buf, sizeof buf, "%.17g seconds spent to collect the data\n", e.totalTime);
  out += buf;
}

void appendEnums(std::string& out, SqliteConnection& db) {
  std::map<std::string, std::vector<std::string>> enums;
  SqliteStatement s = db.prepare("SELECT name, description FROM enums ORDER BY name, value");
  while (s.step()) enums[s.columnText(0)].push_back(s.columnText(1));
  out += std::to_string(enums.size()) + " enum type" + (enums.size() == 1 ? "" : "s") + "\n";
  for (const auto& [name, values] : enums) {
    out += name;
    for (const std::string& v : values) out += "|" + v;
    out += "\n";
  }
}

void appendRuns(std::string& out, SqliteConnection& db, std::int64_t experimentId,
                const PlannerRecord& planner, const std::vector<Property>& runProps,
                const std::vector<Property>& progressProps) {
  out += std::to_string(runProps.size()) + " properties for each run\n";
  for (const Property& p : runProps) out += p.name + " " + p.type + "\n";
  SqliteStatement runs = db.prepare("SELECT id, " + selectList(runProps) +
                                    " FROM runs WHERE experimentid = ? AND plannerid = ? "
                                    "ORDER BY trial, id");
  runs.bind(1, experimentId).bind(2, planner.id);
  std::vector<std::int64_t> ids;
  std::string lines;
  while (runs.step()) {
    ids.push_back(runs.columnInt(0));
    for (int i = 1; i < runs.columnCount(); ++i) lines += formatValue(runs.column(i)) + "; ";
    lines += "\n";
  }
  out += std::to_string(ids.size()) + " runs\n" + lines;
  out += std::to_string(progressProps.size()) + " progress properties for each run\n";
  for (const Property& p : progressProps) out += p.name + " " + p.type + "\n";
  out += std::to_string(ids.size()) + " runs\n";
  SqliteStatement progress = db.prepare("SELECT " + selectList(progressProps) +
                                        " FROM progress WHERE runid = ? ORDER BY time");
  for (std::int64_t id : ids) {
    progress.bind(1, id);
    while (progress.step()) {
      for (int i = 0; i < progress.columnCount(); ++i) out += formatValue(progress.column(i)) + ",";
      out += ";";
    }
    progress.reset();
    out += "\n";
  }
  out += ".\n";
}

}  // namespace

std::string omplLogText(BenchmarkDatabase& db, const ExperimentRecord& experiment) {
  SqliteConnection& c = db.connection();
  std::string out;
  appendHeader(out, experiment);
  appendEnums(out, c);
  const std::vector<PlannerRecord> planners = db.planners(experiment.id);
  const std::vector<Property> runProps =
      propertiesOf(c, "runs", {"id", "experimentid", "plannerid"});
  const std::vector<Property> progressProps = propertiesOf(c, "progress", {"runid"});
  out += std::to_string(planners.size()) + " planners\n";
  for (const PlannerRecord& p : planners) {
    const auto settings = parsePlannerSettings(p.settings);
    out += oneLine(p.name) + "\n" + std::to_string(settings.size()) + " common properties\n";
    for (const auto& [k, v] : settings) out += oneLine(k) + " = " + oneLine(v) + "\n";
    appendRuns(out, c, experiment.id, p, runProps, progressProps);
  }
  return out;
}

std::vector<std::string> exportOmplLogs(BenchmarkDatabase& db, const std::string& filter,
                                        const std::string& directory) {
  const std::vector<ExperimentRecord> experiments = db.experiments(filter);
  if (experiments.empty()) {
    throw Error("no experiment" + (filter.empty() ? std::string() : " named '" + filter + "'") +
                " in '" + db.connection().path() + "'");
  }
  std::filesystem::create_directories(directory);
  std::vector<std::string> paths;
  for (const ExperimentRecord& e : experiments) {
    const std::filesystem::path path = requireInside(
        directory, std::filesystem::path(directory) / (safePathComponent(e.name) + ".log"));
    writeFileAtomically(path, omplLogText(db, e));
    paths.push_back(path.string());
  }
  return paths;
}

}  // namespace lesplan::bench
