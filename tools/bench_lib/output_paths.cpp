#include "bench_lib/output_paths.h"

#include <algorithm>
#include <string_view>

#include "lesplan/core/text_file.h"
#include "lesplan/core/types.h"

namespace lesplan::bench {
namespace {

namespace fs = std::filesystem;

/// ASCII letters, digits and the punctuation that names keep as they are.
bool keptAsIs(char c) {
  constexpr std::string_view kPunctuation = "-+=,.:@[]%";
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         kPunctuation.find(c) != std::string_view::npos;
}

/// `path` absolute, its symbolic links resolved, without a trailing separator.
fs::path resolved(const fs::path& path) {
  fs::path p = fs::weakly_canonical(fs::absolute(path));
  if (p.filename().empty() && p.has_parent_path()) p = p.parent_path();
  return p;
}

}  // namespace

std::string safePathComponent(const std::string& name) {
  std::string out;
  bool changed = name.empty() || name.size() > kMaxPathComponent;
  for (const char c : name.substr(0, kMaxPathComponent)) {
    const bool badDot = c == '.' && (out.empty() || out.back() == '.');
    if (c == '/') {
      out.push_back('_');
    } else if (keptAsIs(c) && !badDot) {
      out.push_back(c);
    } else {
      out.push_back('_');
      changed = true;  // '_' of the name itself too: '/' also maps to '_'
    }
  }
  if (out.empty()) out = "_";
  if (changed) out += "~" + fnv1aHex(name).substr(0, 8);
  return out;
}

fs::path requireInside(const fs::path& root, const fs::path& path) {
  const fs::path r = resolved(root);
  const fs::path p = resolved(path);
  const auto [rootEnd, pathAt] = std::mismatch(r.begin(), r.end(), p.begin(), p.end());
  if (rootEnd != r.end() || pathAt == p.end()) {
    throw Error("refusing to write or remove '" + path.string() +
                "': it is not inside the output directory '" + root.string() + "'");
  }
  return path;
}

}  // namespace lesplan::bench
