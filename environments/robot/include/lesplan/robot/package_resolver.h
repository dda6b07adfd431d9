#pragma once
/// @file package_resolver.h
/// Resolving the resource URIs of robot descriptions (package://, file:// and plain paths) to
/// files, the way ROS finds packages.

#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace lesplan {

/// Finds ROS-style packages and resolves resource URIs to file paths.
///
/// The search path is `packagePaths` (in order), then the entries of ROS_PACKAGE_PATH
/// (colon-separated, in order), then `<entry>/share` for each entry of AMENT_PREFIX_PATH; the
/// environment is read once, by the constructor. In each search directory, in that order, a
/// package PKG is
/// - the directory `<search dir>/PKG`, else
/// - the first directory, in sorted order, at or below the search directory whose `package.xml`
///   declares `<name>PKG</name>`. The crawl does not descend into a package (a directory with a
///   package.xml), skips hidden directories and stops at depth kMaxDepth and after
///   kMaxDirectories directories per search directory.
/// The first search directory that has the package wins. Results are cached (also across
/// packages: each search directory is crawled at most once); lookups are thread-safe.
class PackageResolver final {
 public:
  /// How deep below a search directory the crawl looks for package.xml files.
  static constexpr int kMaxDepth = 8;
  /// How many directories the crawl of one search directory visits at most.
  static constexpr int kMaxDirectories = 20000;

  /// Search path: `packagePaths` (in order), then ROS_PACKAGE_PATH entries (colon-separated),
  /// then each AMENT_PREFIX_PATH entry's share/.
  explicit PackageResolver(std::vector<std::string> packagePaths = {});

  PackageResolver(const PackageResolver&) = delete;
  PackageResolver& operator=(const PackageResolver&) = delete;

  /// The search directories, in search order.
  [[nodiscard]] const std::vector<std::string>& searchPath() const { return searchPath_; }

  /// The directory of package `name`; throws Error naming the package and every directory
  /// searched when no search directory has it.
  [[nodiscard]] std::string packageDirectory(const std::string& name) const;

  /// package://PKG/rest -> <dir of PKG>/rest; file:///abs and file://rel -> the path (a relative
  /// one against baseDir); a plain path relative to baseDir (an absolute one as it is). The
  /// result is lexically normalised; whether the file exists is not checked. Throws Error for a
  /// package:// URI without a package or a path, another URI scheme, or an unknown package
  /// (naming the package and every directory searched).
  [[nodiscard]] std::string resolve(const std::string& uri, const std::string& baseDir) const;

 private:
  /// The package directories found below searchPath_[i] by package.xml name (crawled once).
  const std::map<std::string, std::string>& crawled(std::size_t i) const;

  std::vector<std::string> searchPath_;
  mutable std::mutex mutex_;
  mutable std::map<std::string, std::string> found_;
  mutable std::vector<std::optional<std::map<std::string, std::string>>> crawled_;
};

}  // namespace lesplan
