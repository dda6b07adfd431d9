#include "cli_common.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "lesplan/environments/environment_file.h"

namespace lesplan::cli {
namespace {

std::string shortest(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

/// The whole of `text` as an integer of type T (optional leading '-' for signed T), or nullopt.
template <class T>
std::optional<T> parseInteger(const std::string& text) {
  T value{};
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || end != last || first == last) return std::nullopt;
  return value;
}

}  // namespace

CLI::Validator unsignedAtLeast(std::uint64_t min) {
  const std::string desc = "integer >= " + std::to_string(min);
  return CLI::Validator(
      [min](std::string& text) -> std::string {
        const std::optional<std::uint64_t> v = parseInteger<std::uint64_t>(text);
        if (!text.empty() && text.front() == '-')
          return "must be >= " + std::to_string(min) + ", got " + text;
        if (!v) {
          return "expected an integer from " + std::to_string(min) + " to " +
                 std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", got '" + text + "'";
        }
        if (*v < min) return "must be >= " + std::to_string(min) + ", got " + text;
        return "";
      },
      desc);
}

CLI::Validator integerIn(long long min, long long max) {
  const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        const std::optional<long long> v = parseInteger<long long>(text);
        if (!v) return "expected an integer in " + range + ", got '" + text + "'";
        if (*v < min || *v > max) return "must be in " + range + ", got " + text;
        return "";
      },
      "integer in " + range);
}

CLI::Validator realIn(double min, double max, bool minOpen, bool allowInfinity) {
  const std::string range = std::string(minOpen ? "(" : "[") + shortest(min) + ", " +
                            shortest(max) + "]" + (allowInfinity ? " or inf" : "");
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        if (allowInfinity && (text == "inf" || text == "infinity")) return "";
        double v = 0.0;
        const char* first = text.data();
        const char* last = text.data() + text.size();
        const auto [end, ec] = std::from_chars(first, last, v);
        if (ec != std::errc() || end != last || first == last || !std::isfinite(v)) {
          return "expected a finite number in " + range + ", got '" + text + "'";
        }
        if (v < min || v > max || (minOpen && v == min)) {
          return "must be in " + range + ", got " + text;
        }
        return "";
      },
      "number in " + range);
}

Registries& registries() {
  static Registries* r = [] {
    auto* created = new Registries();
    registerBuiltins(*created);
    return created;
  }();
  return *r;
}

void loadPlugins(const std::vector<std::string>& paths) {
  for (const std::string& p : paths) loadPlugin(p, registries());
}

Params parseAssignments(const std::vector<std::string>& assignments) {
  Params p;
  for (const std::string& a : assignments) Params::parseAssignment(a, p);
  return p;
}

void prepareOutputDirectory(const std::filesystem::path& dir, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw Error(option + " '" + dir.string() + "' exists and is not a directory");
  }
  fs::create_directories(dir, ec);
  if (ec) throw Error(option + ": cannot create directory '" + dir.string() + "': " + ec.message());
  const fs::path probe = dir / ".lesplan-write-test";
  if (!std::ofstream(probe))
    throw Error(option + ": cannot write in directory '" + dir.string() + "'");
  fs::remove(probe, ec);
}

std::unique_ptr<Environment> makeEnvironment(const std::string& name, const std::string& file,
                                             const Params& params) {
  if (!file.empty()) {
    if (!params.empty())
      throw Error("--env-param applies to registered environments, not --env-file");
    return loadEnvironmentFile(file);
  }
  return registries().environments.create(name, params);
}

}  // namespace lesplan::cli
