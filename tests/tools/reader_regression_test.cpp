// Inputs the fuzz targets found (tests/fuzz), fed to their readers in the normal build: each file
// of tests/data/fuzz/<reader>/ must be read or refused with an exception, never crash or hang
// (ctest's timeout). Files in tests/data/fuzz/<reader>/pending/ reproduce a failure not fixed
// yet: they are listed by PendingInputsAreListed (skipped, with the reason in <file>.reason) and
// move up one folder with the fix.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "readers.h"

namespace lesplan {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ReaderRegression, EveryInputFuzzingFoundIsReadOrRefused) {
  const fs::path root = LESPLAN_FUZZ_REGRESSIONS;
  ASSERT_TRUE(fs::is_directory(root)) << root;
  int fed = 0;
  for (const auto& entry : fs::directory_iterator(root)) {
    if (!entry.is_directory()) continue;
    const std::string reader = entry.path().filename().string();
    const auto it = fuzz::readers().find(reader);
    ASSERT_NE(it, fuzz::readers().end()) << "tests/data/fuzz/" << reader << ": no such reader";
    for (const auto& file : fs::directory_iterator(entry.path())) {
      if (!file.is_regular_file() || file.path().extension() == ".reason") continue;
      SCOPED_TRACE(file.path().string());
      try {
        it->second(slurp(file.path()));
      } catch (const std::exception&) {
        // Refused: what a reader does with a bad file.
      }
      ++fed;
    }
  }
  std::printf("fed %d inputs\n", fed);
}

TEST(ReaderRegression, PendingInputsAreListed) {
  std::ostringstream pending;
  for (const auto& entry : fs::directory_iterator(fs::path(LESPLAN_FUZZ_REGRESSIONS))) {
    const fs::path dir = entry.path() / "pending";
    if (!fs::is_directory(dir)) continue;
    for (const auto& file : fs::directory_iterator(dir)) {
      if (file.path().extension() == ".reason") continue;
      fs::path reason = file.path();
      reason += ".reason";
      pending << "\n  " << file.path().lexically_relative(LESPLAN_FUZZ_REGRESSIONS).string() << ": "
              << (fs::exists(reason) ? slurp(reason) : std::string("(no reason given)"));
    }
  }
  if (!pending.str().empty()) GTEST_SKIP() << "inputs not fixed yet:" << pending.str();
}

}  // namespace
}  // namespace lesplan
