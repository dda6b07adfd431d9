#include "view/view_page.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "lesplan/core/types.h"
#include "view/viewer_assets.h"

#ifndef LESPLAN_THREE_DIR
#define LESPLAN_THREE_DIR "/usr/share/javascript/three"
#endif

namespace lesplan::view {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string readText(const fs::path& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!fs::is_regular_file(path) || !in)
    throw Error("cannot read " + what + " '" + path.string() + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// nlohmann's message without its "[json.exception.<kind>.<id>] " prefix, its "parse error "
/// and the "; last read: '...'" echo of the file's text.
std::string jsonReason(const json::exception& e) {
  std::string s = e.what();
  if (s.rfind("[json.exception.", 0) == 0 && s.find("] ") != std::string::npos) {
    s.erase(0, s.find("] ") + 2);
  }
  if (s.rfind("parse error ", 0) == 0) s.erase(0, 12);
  if (const auto at = s.find("; last read: '"); at != std::string::npos) {
    const auto end = s.find("'; ", at + 14);
    s.erase(at, end == std::string::npos ? std::string::npos : end + 1 - at);
  }
  return s;
}

/// The JSON object in the file `path`; Error "<path>: not valid JSON at line L, column C: ..."
/// or "<path>: not a JSON object" otherwise.
json readJson(const fs::path& path) {
  json j;
  try {
    j = json::parse(readText(path, "file"));
  } catch (const json::parse_error& e) {
    throw Error(path.string() + ": not valid JSON " + jsonReason(e));
  }
  if (!j.is_object()) {
    throw Error(path.string() + ": not a JSON object (it holds " + std::string(j.type_name()) +
                ")");
  }
  return j;
}

/// `read()`, which reads fields of the JSON of file `path`; a field of the wrong type is Error
/// "<path>: unexpected content: <reason>".
template <class F>
auto fieldsOf(const fs::path& path, F&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const json::exception& e) {
    throw Error(path.string() + ": unexpected content: " + jsonReason(e));
  }
}

/// The numbers of a CSV file with a header line, row by row.
std::vector<std::vector<double>> readCsv(const fs::path& path) {
  std::istringstream in(readText(path, "file"));
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str()) {
        throw Error(path.string() + ":" + std::to_string(number) + ": not a number: '" + cell +
                    "'");
      }
      row.push_back(v);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

/// A value with about 7 significant digits (shorter page text; drawing needs no more).
double shortened(double v) {
  if (v == 0.0 || !std::isfinite(v)) return v;
  const double scale = std::pow(10.0, 6 - std::floor(std::log10(std::fabs(v))));
  return std::round(v * scale) / scale;
}

/// A state as three drawn coordinates: (x0, x1, 0) in 2-D, the first three otherwise.
void appendPoint(json& flat, const std::vector<double>& row, std::size_t first) {
  for (std::size_t k = 0; k < 3; ++k) {
    flat.push_back(first + k < row.size() ? shortened(row[first + k]) : 0.0);
  }
}

json treeJson(const fs::path& path, int dimension, std::size_t maxEdges) {
  const std::vector<std::vector<double>> rows = readCsv(path);
  const std::size_t columns = 4 + static_cast<std::size_t>(dimension);
  std::size_t edges = 0;
  for (const auto& r : rows) {
    if (r.size() != columns)
      throw Error(path.string() + ": expected " + std::to_string(columns) + " columns");
    if (r[1] >= 0) ++edges;
  }
  const std::size_t stride =
      maxEdges == 0 || edges <= maxEdges ? 1 : (edges + maxEdges - 1) / maxEdges;
  json flat = json::array();
  std::size_t seen = 0, kept = 0;
  for (const auto& r : rows) {
    if (r[1] < 0) continue;
    if (seen++ % stride != 0) continue;
    const auto parent = static_cast<std::size_t>(r[1]);
    if (parent >= rows.size())
      throw Error(path.string() + ": parent " + std::to_string(parent) + " out of range");
    appendPoint(flat, rows[parent], 4);
    appendPoint(flat, r, 4);
    ++kept;
  }
  return {{"edges", std::move(flat)}, {"total", edges}, {"kept", kept}};
}

json costmapJson(const fs::path& path) {
  const std::vector<std::vector<double>> rows = readCsv(path);
  const auto n =
      static_cast<std::size_t>(std::llround(std::sqrt(static_cast<double>(rows.size()))));
  if (n == 0 || n * n != rows.size()) throw Error(path.string() + ": expected an n x n grid");
  json values = json::array();
  double lo = kInfinity, hi = -kInfinity;
  for (const auto& r : rows) {
    if (r.size() != 3) throw Error(path.string() + ": expected columns x0,x1,cost");
    values.push_back(shortened(r[2]));
    lo = std::min(lo, r[2]);
    hi = std::max(hi, r[2]);
  }
  return {{"n", n}, {"values", std::move(values)}, {"min", lo}, {"max", hi}};
}

std::string defaultLabel(const json& summary) {
  return summary.value("sampler", "?") + " + " + summary.value("processing", "?") + ", seed " +
         std::to_string(summary.value("seed", 0ULL));
}

/// The text of `file` in the three.js folder; Error naming the package when missing.
std::string threeFile(const std::string& dir, const std::string& file) {
  const fs::path path = fs::path(dir) / file;
  if (!fs::is_regular_file(path)) {
    throw Error("three.js not found: '" + path.string() +
                "' is missing (install Debian's libjs-three, e.g. with tools/install-deps, or set "
                "LESPLAN_THREE_DIR)");
  }
  std::string text = readText(path, "three.js file");
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (lower.find("</script") != std::string::npos) {
    throw Error("'" + path.string() + "' contains '</script' and cannot be inlined");
  }
  return text;
}

/// JSON for a <script type="application/json"> element: '<' written as \u003c, so that no
/// "</script" or "<!--" can end or change the element.
std::string scriptSafeJson(const json& j) {
  const std::string text = j.dump();
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// The template with each placeholder replaced (placeholders are looked up in the template
/// only, never in the text put in).
std::string fillTemplate(const std::string& page,
                         const std::vector<std::pair<std::string, std::string>>& values) {
  std::string out;
  std::size_t at = 0;
  for (;;) {
    std::size_t best = std::string::npos;
    const std::pair<std::string, std::string>* which = nullptr;
    for (const auto& v : values) {
      const std::size_t p = page.find(v.first, at);
      if (p < best) {
        best = p;
        which = &v;
      }
    }
    if (which == nullptr) break;
    out.append(page, at, best - at).append(which->second);
    at = best + which->first.size();
  }
  return out.append(page, at, std::string::npos);
}

}  // namespace

std::string defaultThreeDir() {
  if (const char* env = std::getenv("LESPLAN_THREE_DIR"); env && *env) return env;
  return LESPLAN_THREE_DIR;
}

json runJson(const ViewRun& run, const ViewPageOptions& options) {
  const fs::path& dir = run.dir;
  if (!fs::is_directory(dir)) throw Error("'" + dir.string() + "' is not a directory");
  if (!fs::is_regular_file(dir / "summary.json")) {
    throw Error("'" + dir.string() + "' is not a `lesplan plan --out` directory (no summary.json)");
  }
  if (!fs::is_regular_file(dir / "scene.json")) {
    throw Error(
        "'" + dir.string() +
        "' has no scene.json (written by an older lesplan): run `lesplan plan --out` again");
  }
  json j;
  j["summary"] = readJson(dir / "summary.json");
  j["scene"] = readJson(dir / "scene.json");
  j["label"] = run.label.empty()
                   ? fieldsOf(dir / "summary.json", [&] { return defaultLabel(j["summary"]); })
                   : run.label;
  j["note"] = run.note;
  const auto [kind, dimension] = fieldsOf(dir / "scene.json", [&] {
    return std::pair{j["scene"].value("kind", std::string()), j["scene"].value("dimension", 0)};
  });
  if (kind == "robot") {
    if (!fs::is_regular_file(dir / "robot.json")) {
      throw Error("'" + dir.string() + "' has a robot scene but no robot.json");
    }
    j["robot"] = readJson(dir / "robot.json");
    return j;
  }
  json path = json::array();
  for (const auto& row : readCsv(dir / "path.csv")) {
    json point = json::array();
    for (double v : row) point.push_back(v);
    path.push_back(std::move(point));
  }
  j["path"] = std::move(path);
  if (fs::is_regular_file(dir / "tree.csv")) {
    j["tree"] = treeJson(dir / "tree.csv", dimension, options.maxTreeEdges);
  }
  if (dimension == 2 && fs::is_regular_file(dir / "costmap.csv")) {
    j["costmap"] = costmapJson(dir / "costmap.csv");
  }
  return j;
}

std::string viewPage(const std::vector<ViewRun>& runs, const ViewPageOptions& options) {
  if (runs.empty()) throw Error("lesplan view: no run to show");
  const std::string threeDir = options.threeDir.empty() ? defaultThreeDir() : options.threeDir;
  const std::string three = threeFile(threeDir, "three.min.js");
  const std::string orbit = threeFile(threeDir, "examples/js/controls/OrbitControls.js");
  json data;
  data["runs"] = json::array();
  for (const ViewRun& run : runs) {
    json r = runJson(run, options);
    if (data.contains("scene") && r["scene"] != data["scene"]) {
      throw Error("'" + run.dir.string() + "' shows another scene than '" + runs[0].dir.string() +
                  "': one page shows runs of one environment");
    }
    data["scene"] = r["scene"];
    r.erase("scene");
    data["runs"].push_back(std::move(r));
  }
  const std::string title = options.title.empty()
                                ? "lesplan view: " + data["scene"].value("env", std::string("?"))
                                : options.title;
  data["title"] = title;
  return fillTemplate(viewerPageTemplate(), {{"@LESPLAN_TITLE@", htmlEscape(title)},
                                             {"@LESPLAN_DATA@", scriptSafeJson(data)},
                                             {"@LESPLAN_THREE@", three},
                                             {"@LESPLAN_ORBIT@", orbit},
                                             {"@LESPLAN_VIEWER@", viewerScript()}});
}

}  // namespace lesplan::view
