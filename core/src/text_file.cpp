#include "lesplan/core/text_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "lesplan/core/types.h"

namespace lesplan {

std::string readTextFile(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  const auto fail = [&](const std::string& reason) -> std::string {
    throw Error("cannot read " + what + " '" + path + "': " + reason);
  };
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) return fail("no such file");
  if (fs::is_directory(status)) return fail("it is a directory");
  if (!fs::is_regular_file(status)) return fail("not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail("not readable");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return fail("not readable");
  return text.str();
}

}  // namespace lesplan
