#pragma once
/// @file output_paths.h
/// File names made from names that come from experiment files or databases (pipelines,
/// environments, experiments, problems), and the check that an output path lies inside the
/// directory the user named. Every tool that writes or deletes files named after such names
/// (`bench -o`, `plot`, the views, `export`) goes through these two functions.

#include <cstddef>
#include <filesystem>
#include <string>

namespace lesplan::bench {

/// The longest component safePathComponent() returns before its hash suffix (in bytes).
inline constexpr std::size_t kMaxPathComponent = 80;

/// Maps `name` to one path component that is safe to create inside an output directory: never
/// empty, no '/', no NUL or other control character, no leading '.', no "..", at most
/// kMaxPathComponent bytes plus a 9-byte suffix. '/' becomes '_' ("tiny/potential-2d" ->
/// "tiny_potential-2d"); letters, digits and "-+=,.:@[]%" are kept. Any other change (another
/// character, a '_' of the name itself, a leading '.', a '.' after a '.', an empty or too long
/// name) replaces the character by '_' (or truncates) and appends '~' and the first 8 hex digits
/// of the name's FNV-1a hash, so that distinct names give distinct components ('~' appears only
/// in that suffix). tools/plot_bench.py's safe_path_component() is the same function.
[[nodiscard]] std::string safePathComponent(const std::string& name);

/// Returns `path` when it lies strictly inside `root` once both are made absolute and their
/// symbolic links resolved (std::filesystem::weakly_canonical); otherwise throws Error naming
/// both. Call before writing or deleting anything at `path` on behalf of names read from a file.
std::filesystem::path requireInside(const std::filesystem::path& root,
                                    const std::filesystem::path& path);

}  // namespace lesplan::bench
