#pragma once
/// @file write_file_atomically.h
/// Whole-file output of the tools (reports, logs, `lesplan plan --out`).

#include <filesystem>
#include <string>

namespace lesplan::bench {

/// Writes `text` to `path` through a new temporary file beside it and a rename, so that a crash
/// never leaves a half-written file in place of a complete one: afterwards `path` holds exactly
/// `text` (replacing any previous file) and no temporary file is left. The temporary file
/// ("<path>.tmp.<pid>.<clock>.<n>") is created exclusively (O_CREAT | O_EXCL | O_NOFOLLOW): a
/// file or symbolic link planted at its name is never written through. Throws lesplan::Error
/// "cannot write '<path>': ..." when no temporary file can be created, "error writing '<path>'"
/// when writing it fails (the temporary file is then removed), and
/// std::filesystem::filesystem_error when the rename fails.
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace lesplan::bench
