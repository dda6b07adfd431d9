#pragma once
/// @file view_page.h
/// `lesplan view`: one self-contained HTML file that draws runs of `lesplan plan --out` with
/// three.js, read from Debian's libjs-three and inlined, so that the page needs no network.
///
/// The page shows the scene's obstacles; for robots, the robot's collision geometry posed along
/// the path (robot.json, see view_data.h), the end-effector traces and optionally the tree's
/// vertices as end-effector points; for point robots and other environments, the tree (tree.csv)
/// and the path (path.csv) in the first two or three coordinates, over the cost-map of 2-D
/// cost-map environments (costmap.csv). Play, pause, a scrubber, speed, camera orbit (left
/// drag), pan (right drag) and zoom (wheel); the URL hash #t=0..1 sets the scrubber, #run=K the
/// run, #tree=0|1 the tree.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace lesplan::view {

/// One run of a page: a `lesplan plan --out` directory, with the label of its entry in the
/// page's run list (empty: "sampler + processing, seed S") and a note shown with it.
struct ViewRun {
  std::filesystem::path dir;
  std::string label;
  std::string note;
};

struct ViewPageOptions {
  /// three.js r111: the folder holding three.min.js and examples/js/controls/OrbitControls.js
  /// (empty: defaultThreeDir()).
  std::string threeDir;
  /// The page's title (empty: the environment's name).
  std::string title;
  /// Point-robot and cost-map runs: at most this many tree edges (every k-th vertex's edge to
  /// its parent), stated on the page when fewer than all are drawn.
  std::size_t maxTreeEdges = 100000;
};

/// $LESPLAN_THREE_DIR when set, else the folder configured at build time
/// (/usr/share/javascript/three, Debian's libjs-three).
[[nodiscard]] std::string defaultThreeDir();

/// The data of one run (summary, label, note, and robot, path, tree and costmap as they apply).
/// Throws Error naming the directory and the file when it is not a `lesplan plan --out`
/// directory, lacks scene.json (written by lesplan before the viewer existed) or a file is
/// malformed.
[[nodiscard]] nlohmann::json runJson(const ViewRun& run, const ViewPageOptions& options = {});

/// The page of `runs` (at least one, all of one environment: their scene.json must be equal).
/// Throws Error for no runs, runs of different scenes, unreadable run data, or three.js missing
/// (naming the file and the Debian package).
[[nodiscard]] std::string viewPage(const std::vector<ViewRun>& runs,
                                   const ViewPageOptions& options = {});

}  // namespace lesplan::view
