#pragma once
/// @file write_file_atomically.h
/// Whole-file output of the tools (reports, logs, `lesplan plan --out`).

#include <filesystem>
#include <string>

namespace lesplan::bench {

/// Writes `text` to `path` through the temporary file "<path>.tmp" and a rename, so that a crash
/// never leaves a half-written file in place of a complete one: afterwards `path` holds exactly
/// `text` (replacing any previous file) and no temporary file is left. Throws lesplan::Error
/// "cannot write '<path>.tmp'" when the temporary file cannot be opened, "error writing
/// '<path>.tmp'" when writing it fails (the temporary file is then removed), and
/// std::filesystem::filesystem_error when the rename fails.
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace lesplan::bench
