// `lesplan validate PATH.csv`: every state and every edge of a path checked by a collision
// backend, with the first collision (and the bodies in contact) reported.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>

#include "bench_lib/csv_text.h"
#include "cli_common.h"
#include "lesplan/core/text_file.h"

namespace lesplan::cli {
namespace {

struct ValidateOptions {
  std::string path;
  EnvironmentOptions environment;
  std::string collision;  ///< empty: the environment's default backend
  std::vector<std::string> collisionParams;
  double resolution = 0.0;  ///< used when --resolution is given
  bool resolutionGiven = false;
  std::vector<std::string> plugins;
};

/// A path read from CSV: its states in the environment's coordinate order, and the line of the
/// file each state is on.
struct PathFile {
  std::string file;
  std::vector<State> states;
  std::vector<std::size_t> lines;
};

/// `text` (spaces and tabs around it ignored) as a finite number, or nullopt.
std::optional<double> finiteNumber(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return std::nullopt;
  const std::size_t last = text.find_last_not_of(" \t") + 1;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data() + first, text.data() + last, v);
  if (ec != std::errc() || end != text.data() + last || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// Whether the record is a header: some field is not a number.
bool isHeader(const bench::CsvRecord& r) {
  for (const std::string& f : r.fields) {
    if (!finiteNumber(f)) return true;
  }
  return false;
}

std::string joinedNames(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

/// For each column of the header, the coordinate it holds (the header's names matched against
/// the environment's `names`). Throws Error for a name that is not a coordinate, a name given
/// twice or a coordinate without a column.
std::vector<int> columnsOf(const bench::CsvRecord& header, const std::vector<std::string>& names,
                           const std::string& file) {
  const std::string where = file + ":" + std::to_string(header.line) + ": ";
  std::vector<int> column(header.fields.size(), -1);
  std::vector<bool> seen(names.size(), false);
  for (std::size_t c = 0; c < header.fields.size(); ++c) {
    const std::string& name = header.fields[c];
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      throw Error(where + "column '" + name +
                  "' is not a joint of the planned group (joints: " + joinedNames(names) + ")");
    }
    const auto k = static_cast<std::size_t>(it - names.begin());
    if (seen[k]) throw Error(where + "column '" + name + "' appears twice");
    seen[k] = true;
    column[c] = static_cast<int>(k);
  }
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (!seen[k]) throw Error(where + "no column for joint '" + names[k] + "'");
  }
  return column;
}

/// The state of a data record; throws Error "file:line: ..." for a wrong number of values or a
/// value that is not a finite number.
State stateOf(const bench::CsvRecord& r, const std::vector<int>& column,
              const std::vector<std::string>& names, const std::string& file) {
  const std::string where = file + ":" + std::to_string(r.line) + ": ";
  if (r.fields.size() != column.size()) {
    throw Error(where + std::to_string(r.fields.size()) + " values, expected " +
                std::to_string(column.size()) + " (" + joinedNames(names) + ")");
  }
  State x(static_cast<Eigen::Index>(names.size()));
  for (std::size_t c = 0; c < column.size(); ++c) {
    const std::optional<double> v = finiteNumber(r.fields[c]);
    const std::string& name = names[static_cast<std::size_t>(column[c])];
    if (!v) throw Error(where + name + ": '" + r.fields[c] + "' is not a finite number");
    x[column[c]] = *v;
  }
  return x;
}

/// The path in `file`: an optional header row naming the coordinates (any order), then one
/// state per row. Without a header the columns are the coordinates in order.
PathFile readPath(const std::string& file, const std::vector<std::string>& names) {
  const std::vector<bench::CsvRecord> records = bench::parseCsv(readTextFile(file, "path"), file);
  PathFile path{file, {}, {}};
  std::size_t first = 0;
  std::vector<int> column(names.size());
  for (std::size_t k = 0; k < names.size(); ++k) column[k] = static_cast<int>(k);
  if (!records.empty() && isHeader(records.front())) {
    column = columnsOf(records.front(), names, file);
    first = 1;
  }
  for (std::size_t i = first; i < records.size(); ++i) {
    path.states.push_back(stateOf(records[i], column, names, file));
    path.lines.push_back(records[i].line);
  }
  if (path.states.empty()) throw Error(file + ": the path has no states");
  return path;
}

std::string configurationText(ConstStateRef x, const std::vector<std::string>& names) {
  std::string s;
  char buf[40];
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    std::snprintf(buf, sizeof buf, "=%.17g", x[i]);
    s += (i ? ", " : "") + names[static_cast<std::size_t>(i)] + buf;
  }
  return s;
}

std::string where(const PathFile& p, std::size_t state) {
  return p.file + ":" + std::to_string(p.lines[state]);
}

/// The first state outside the space's bounds (the joint limits), described; nullopt if none.
std::optional<std::string> outsideLimits(const PathFile& p, const RealVectorSpace& space,
                                         const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < p.states.size(); ++i) {
    const State& x = p.states[i];
    for (Eigen::Index k = 0; k < x.size(); ++k) {
      if (x[k] >= space.lower()[k] && x[k] <= space.upper()[k]) continue;
      char buf[160];
      std::snprintf(buf, sizeof buf, " = %.17g is outside its limits [%.17g, %.17g]", x[k],
                    space.lower()[k], space.upper()[k]);
      return "state " + std::to_string(i) + " (" + where(p, i) +
             "): " + names[static_cast<std::size_t>(k)] + buf;
    }
  }
  return std::nullopt;
}

/// The bodies in contact at x, as "'a' meets 'b'".
std::string contactText(CollisionChecker& checker, ConstStateRef x, const std::string& backend) {
  const std::optional<ContactPair> c = checker.contact(x);
  if (!c || (c->first.empty() && c->second.empty())) {
    return "collision '" + backend + "' does not name the bodies in contact";
  }
  return "'" + c->first + "' meets '" + (c->second.empty() ? "an obstacle" : c->second) + "'";
}

/// The first of the states a + (k/n)(b - a), k = 1 .. n, that collides (n as the motion check
/// samples the edge), or 0 when none does.
std::uint64_t firstCollidingSample(CollisionChecker& checker, const State& a, const State& b,
                                   std::uint64_t n) {
  for (std::uint64_t k = 1; k <= n; ++k) {
    const State x = a + (static_cast<double>(k) / static_cast<double>(n)) * (b - a);
    if (!checker.isValid(x)) return k;
  }
  return 0;
}

struct Checked {
  std::string backend;
  std::vector<std::string> names;
};

std::string stateCollision(CollisionChecker& checker, const PathFile& p, std::size_t i,
                           const Checked& c) {
  return "state " + std::to_string(i) + " (" + where(p, i) +
         ") collides: " + contactText(checker, p.states[i], c.backend) + "\n  at " +
         configurationText(p.states[i], c.names);
}

/// Edge i (states i and i + 1) found invalid by the motion check: where it collides.
std::string edgeCollision(CollisionChecker& checker, const PathFile& p, std::size_t i,
                          const Checked& c) {
  const State& a = p.states[i];
  const State& b = p.states[i + 1];
  const std::uint64_t n = checker.statesFor((b - a).norm());
  const std::uint64_t k = firstCollidingSample(checker, a, b, n);
  if (k == n) return stateCollision(checker, p, i + 1, c);
  const std::string edge = "edge " + std::to_string(i) + " (states " + std::to_string(i) + " to " +
                           std::to_string(i + 1) + ", " + where(p, i) + " to " +
                           std::to_string(p.lines[i + 1]) + ")";
  if (k == 0) {
    return edge + ": the motion check of collision '" + c.backend +
           "' fails, but no state sampled along it collides";
  }
  const double t = static_cast<double>(k) / static_cast<double>(n);
  const State x = a + t * (b - a);
  char buf[160];
  std::snprintf(buf, sizeof buf, " collides at t = %.9g (state %llu of %llu along it): ", t,
                static_cast<unsigned long long>(k), static_cast<unsigned long long>(n));
  return edge + buf + contactText(checker, x, c.backend) + "\n  at " +
         configurationText(x, c.names);
}

/// The first state or edge along the path that collides, described; nullopt if none.
std::optional<std::string> firstCollision(CollisionChecker& checker, const PathFile& p,
                                          const Checked& c) {
  if (!checker.isValid(p.states.front())) return stateCollision(checker, p, 0, c);
  for (std::size_t i = 0; i + 1 < p.states.size(); ++i) {
    if (!checker.isValidMotion(p.states[i], p.states[i + 1])) {
      return edgeCollision(checker, p, i, c);
    }
  }
  return std::nullopt;
}

std::unique_ptr<CollisionChecker> makeChecker(const ValidateOptions& o, const Environment& env,
                                              const std::string& backend) {
  Params params = parseAssignments(o.collisionParams);
  if (o.resolutionGiven) {
    if (params.has("resolution")) {
      throw Error("--resolution and --collision-param resolution=... both give the resolution");
    }
    params.set("resolution", o.resolution);
  }
  return registries().collision.create(backend, params, env);
}

void runValidate(const ValidateOptions& o) {
  loadPlugins(o.plugins);
  const std::unique_ptr<Environment> env = commandEnvironment(o.environment);
  Checked c{o.collision.empty() ? env->defaultCollision : o.collision, env->coordinateNames()};
  const std::unique_ptr<CollisionChecker> checker = makeChecker(o, *env, c.backend);
  const PathFile path = readPath(o.path, c.names);
  std::optional<std::string> invalid = outsideLimits(path, env->problem.space, c.names);
  if (!invalid) invalid = firstCollision(*checker, path, c);
  if (invalid) {
    std::printf("invalid: %s\n", invalid->c_str());
    throw ExitStatus{1};
  }
  std::printf("valid: %zu states, %zu edges at resolution %g (backend %s)\n", path.states.size(),
              path.states.size() - 1, checker->resolution(), c.backend.c_str());
}

}  // namespace

void addValidateCommand(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  auto* cmd = app.add_subcommand(
      "validate",
      "check a path (CSV: a header of joint names, then one state per row) state by state and "
      "edge by edge; exit 0 valid, 1 invalid, 2 bad input");
  cmd->add_option("path", o->path, "the path: CSV as `plan --out` writes path.csv")->required();
  addEnvironmentOptions(*cmd, std::shared_ptr<EnvironmentOptions>(o, &o->environment));
  cmd->add_option("--collision", o->collision, "collision backend (default: the environment's)");
  cmd->add_option("--collision-param", o->collisionParams, "collision parameter key=value");
  cmd->add_option("--resolution", o->resolution,
                  "motion-check resolution (default: the backend's, the environment's stated one)")
      ->check(realIn(0.0, kMaxFlagMagnitude, true))
      ->each([o](const std::string&) { o->resolutionGiven = true; });
  cmd->add_option("--plugin", o->plugins, "plugin shared library to load (repeatable)");
  cmd->callback([o] { runValidate(*o); });
}

}  // namespace lesplan::cli
