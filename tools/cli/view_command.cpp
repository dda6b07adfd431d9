// `lesplan view OUT_DIR [OUT_DIR ...] [-o view.html]`: one self-contained HTML file (three.js
// inlined) showing the runs written by `lesplan plan --out`.
#include <cstdio>
#include <filesystem>

#include "bench_lib/write_file_atomically.h"
#include "cli_common.h"
#include "view/view_page.h"

namespace lesplan::cli {
namespace {

struct ViewOptions {
  std::vector<std::string> runs;
  std::string out;
  std::string title;
  std::string threeDir;
};

void runView(const ViewOptions& o) {
  std::vector<view::ViewRun> runs;
  for (const std::string& dir : o.runs) runs.push_back({dir, "", ""});
  view::ViewPageOptions page;
  page.threeDir = o.threeDir;
  page.title = o.title;
  const std::string html = view::viewPage(runs, page);
  const std::filesystem::path out = o.out.empty()
                                        ? std::filesystem::path(o.runs.front()) / "view.html"
                                        : std::filesystem::path(o.out);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  bench::writeFileAtomically(out, html);
  std::printf("wrote %s\n", out.string().c_str());
}

}  // namespace

void addViewCommand(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  auto* cmd = app.add_subcommand(
      "view",
      "one self-contained HTML file (works offline) showing `lesplan plan --out` runs in 3-D: "
      "the obstacles, the robot moving along the path, the end-effector trace and the tree");
  cmd->add_option("out_dir", o->runs,
                  "directories written by `lesplan plan --out` (several: runs of one environment, "
                  "chosen in the page)")
      ->required();
  cmd->add_option("-o,--output", o->out, "the HTML file (default: OUT_DIR/view.html)");
  cmd->add_option("--title", o->title, "the page's title (default: the environment's name)");
  cmd->add_option("--three-dir", o->threeDir,
                  "folder of three.js r111 (three.min.js, examples/js/controls/OrbitControls.js; "
                  "default: $LESPLAN_THREE_DIR or Debian's libjs-three)");
  cmd->callback([o] { runView(*o); });
}

}  // namespace lesplan::cli
