#include "bench_lib/write_file_atomically.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>

#include "lesplan/core/types.h"

namespace lesplan::bench {
namespace {

/// Creates a new temporary file beside `path` with O_CREAT | O_EXCL | O_NOFOLLOW, so that it
/// is never a file or a symbolic link that existed before (a planted link at a predictable name
/// is refused, not followed); its name, "<path>.tmp.<pid>.<clock>.<n>", goes to `tmp`. Returns
/// the descriptor, or -1 with errno set.
int createTemporary(const std::filesystem::path& path, std::filesystem::path& tmp) {
  static std::atomic<unsigned> counter{0};
  const auto clock = std::chrono::steady_clock::now().time_since_epoch().count();
  for (int attempt = 0; attempt < 100; ++attempt) {
    tmp = path.string() + ".tmp." + std::to_string(getpid()) + "." + std::to_string(clock) + "." +
          std::to_string(counter.fetch_add(1));
    const int fd = open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  return -1;
}

/// Writes all of `text` to `fd`; false on an error.
bool writeAll(int fd, const std::string& text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path tmp;
  const int fd = createTemporary(path, tmp);
  if (fd < 0) {
    throw Error("cannot write '" + path.string() + "': cannot create a temporary file beside it (" +
                std::strerror(errno) + ")");
  }
  const bool written = writeAll(fd, text);
  const bool closed = close(fd) == 0;
  if (!written || !closed) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw Error("error writing '" + path.string() + "'");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace lesplan::bench
