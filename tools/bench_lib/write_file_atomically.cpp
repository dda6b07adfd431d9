#include "bench_lib/write_file_atomically.h"

#include <fstream>

#include "lesplan/core/types.h"

namespace lesplan::bench {

void writeFileAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw Error("cannot write '" + tmp.string() + "'");
    f << text;
    f.close();
    if (!f) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw Error("error writing '" + tmp.string() + "'");
    }
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace lesplan::bench
