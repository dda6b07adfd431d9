#include "lesplan/robot/package_resolver.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "lesplan/core/types.h"

namespace lesplan {
namespace {

namespace fs = std::filesystem;

/// The non-empty entries of the colon-separated environment variable `var` (none when unset).
std::vector<std::string> pathList(const char* var) {
  std::vector<std::string> out;
  const char* value = std::getenv(var);
  if (!value) return out;
  std::stringstream ss(value);
  std::string entry;
  while (std::getline(ss, entry, ':')) {
    if (!entry.empty()) out.push_back(entry);
  }
  return out;
}

/// The package name a package.xml declares (its first <name> element outside comments), or ""
/// when the file cannot be read or declares none.
std::string declaredName(const fs::path& packageXml) {
  std::ifstream in(packageXml);
  if (!in) return "";
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  for (std::size_t c = text.find("<!--"); c != std::string::npos; c = text.find("<!--", c)) {
    const std::size_t end = text.find("-->", c);
    text.erase(c, end == std::string::npos ? std::string::npos : end + 3 - c);
  }
  const std::size_t open = text.find("<name>");
  if (open == std::string::npos) return "";
  const std::size_t begin = open + 6;
  const std::size_t close = text.find("</name>", begin);
  if (close == std::string::npos) return "";
  const std::string name = text.substr(begin, close - begin);
  const auto first = name.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return name.substr(first, name.find_last_not_of(" \t\r\n") - first + 1);
}

/// The subdirectories of `dir` that are not hidden, sorted; none when it cannot be listed.
std::vector<fs::path> sortedSubdirectories(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
       !ec && it != end; it.increment(ec)) {
    std::error_code typeEc;
    if (!it->is_directory(typeEc) || typeEc) continue;
    if (it->path().filename().string().starts_with(".")) continue;
    out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Depth-first, in sorted order: adds to `index` each package (a directory with a package.xml)
/// at or below `dir`, by declared name, the first one found winning; does not descend into
/// packages. `budget` counts down the directories still to visit.
void crawl(const fs::path& dir, int depth, int& budget, std::map<std::string, std::string>& index) {
  if (budget <= 0) return;
  --budget;
  std::error_code ec;
  if (fs::is_regular_file(dir / "package.xml", ec)) {
    const std::string name = declaredName(dir / "package.xml");
    if (!name.empty()) index.emplace(name, dir.lexically_normal().string());
    return;
  }
  if (depth >= PackageResolver::kMaxDepth) return;
  for (const fs::path& sub : sortedSubdirectories(dir)) crawl(sub, depth + 1, budget, index);
}

}  // namespace

PackageResolver::PackageResolver(std::vector<std::string> packagePaths)
    : searchPath_(std::move(packagePaths)) {
  for (auto& p : pathList("ROS_PACKAGE_PATH")) searchPath_.push_back(std::move(p));
  for (const auto& p : pathList("AMENT_PREFIX_PATH")) {
    searchPath_.push_back((fs::path(p) / "share").string());
  }
  crawled_.resize(searchPath_.size());
}

const std::map<std::string, std::string>& PackageResolver::crawled(std::size_t i) const {
  if (!crawled_[i]) {
    std::map<std::string, std::string> index;
    int budget = kMaxDirectories;
    std::error_code ec;
    if (fs::is_directory(searchPath_[i], ec)) crawl(searchPath_[i], 0, budget, index);
    crawled_[i] = std::move(index);
  }
  return *crawled_[i];
}

std::string PackageResolver::packageDirectory(const std::string& name) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (const auto it = found_.find(name); it != found_.end()) return it->second;
  for (std::size_t i = 0; i < searchPath_.size(); ++i) {
    std::error_code ec;
    const fs::path direct = fs::path(searchPath_[i]) / name;
    std::string dir;
    if (fs::is_directory(direct, ec)) {
      dir = direct.lexically_normal().string();
    } else if (const auto& index = crawled(i); index.count(name)) {
      dir = index.at(name);
    } else {
      continue;
    }
    found_.emplace(name, dir);
    return dir;
  }
  std::string searched;
  for (const auto& d : searchPath_) searched += (searched.empty() ? "" : ", ") + ("'" + d + "'");
  throw Error("package '" + name + "' not found; searched " +
              (searched.empty() ? std::string("no directories") : searched) +
              " (set package_paths, ROS_PACKAGE_PATH or AMENT_PREFIX_PATH)");
}

std::string PackageResolver::resolve(const std::string& uri, const std::string& baseDir) const {
  constexpr std::string_view kPackage = "package://";
  constexpr std::string_view kFile = "file://";
  fs::path path;
  if (uri.starts_with(kPackage)) {
    const std::string rest = uri.substr(kPackage.size());
    const std::size_t slash = rest.find('/');
    if (slash == 0 || slash == std::string::npos || slash + 1 == rest.size()) {
      throw Error("malformed URI '" + uri + "' (expected package://PACKAGE/PATH)");
    }
    return (fs::path(packageDirectory(rest.substr(0, slash))) / rest.substr(slash + 1))
        .lexically_normal()
        .string();
  }
  if (uri.starts_with(kFile)) {
    path = uri.substr(kFile.size());
  } else if (const std::size_t scheme = uri.find("://"); scheme != std::string::npos) {
    throw Error("unsupported URI scheme in '" + uri + "' (supported: package://, file://, paths)");
  } else {
    path = uri;
  }
  if (path.empty()) throw Error("empty resource path '" + uri + "'");
  if (path.is_relative()) path = fs::path(baseDir) / path;
  return path.lexically_normal().string();
}

}  // namespace lesplan
