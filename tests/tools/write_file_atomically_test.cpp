// writeFileAtomically: the one whole-file writer of reports, logs and `lesplan plan --out`.
#include "bench_lib/write_file_atomically.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "lesplan/core/types.h"

namespace lesplan::bench {
namespace {

namespace fs = std::filesystem;

std::string contentOf(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(WriteFileAtomically, WritesAndReplacesWithoutLeavingATemporaryFile) {
  const fs::path dir = fs::path(::testing::TempDir()) / "lesplan_atomic_write";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path path = dir / "out.txt";
  writeFileAtomically(path, "first\n");
  EXPECT_EQ(contentOf(path), "first\n");
  writeFileAtomically(path, "second");
  EXPECT_EQ(contentOf(path), "second");
  EXPECT_FALSE(fs::exists(dir / "out.txt.tmp"));  // only out.txt is left (below)
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

TEST(WriteFileAtomically, UnwritableDirectoryThrows) {
  const fs::path path = fs::path(::testing::TempDir()) / "lesplan_no_such_dir" / "out.txt";
  try {
    writeFileAtomically(path, "x");
    FAIL() << "no Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write '" + path.string() + "'"), std::string::npos)
        << e.what();
  }
}

// A symbolic link planted at the name the temporary file had before ("<path>.tmp") is not
// written through, and nothing is written through a link to a file outside the directory.
TEST(WriteFileAtomically, DoesNotWriteThroughAPlantedSymbolicLink) {
  const fs::path dir = fs::path(::testing::TempDir()) / "lesplan_atomic_symlink";
  fs::remove_all(dir);
  fs::create_directories(dir / "out");
  const fs::path victim = dir / "victim.txt";
  std::ofstream(victim) << "keep";
  fs::create_symlink(victim, dir / "out" / "summary.json.tmp");
  const fs::path path = dir / "out" / "summary.json";
  for (int i = 0; i < 3; ++i) writeFileAtomically(path, "new");
  EXPECT_EQ(contentOf(victim), "keep");
  EXPECT_EQ(contentOf(path), "new");
  EXPECT_TRUE(fs::is_symlink(dir / "out" / "summary.json.tmp"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "out"), fs::directory_iterator()), 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lesplan::bench
