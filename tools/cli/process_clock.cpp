#include "process_clock.h"

#include <fcntl.h>
#include <time.h>
#include <unistd.h>

namespace lesplan::cli {
namespace {

/// The point processSeconds() counts from.
ProcessStart gStart;

long long monotonicNs() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<long long>(t.tv_sec) * 1000000000LL + t.tv_nsec;
}

/// The sum of the first two decimal numbers in text[0, n).
long long sumOfFirstTwoNumbers(const char* text, long n) {
  long long fields[2] = {0, 0};
  int field = 0;
  for (long i = 0; i < n && field < 2; ++i) {
    const bool digit = text[i] >= '0' && text[i] <= '9';
    if (digit) fields[field] = fields[field] * 10 + (text[i] - '0');
    if (!digit && i > 0 && text[i - 1] >= '0' && text[i - 1] <= '9') ++field;
  }
  return fields[0] + fields[1];
}

/// Time on a CPU plus time waiting for one, in ns, from /proc/self/schedstat ("run wait
/// timeslices"); 0 when the file is missing. System calls only: it runs before the libraries'
/// initialisers.
long long taskNs() {
  const int fd = open("/proc/self/schedstat", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char buf[96];
  const ssize_t n = read(fd, buf, sizeof buf);
  close(fd);
  return n > 0 ? sumOfFirstTwoNumbers(buf, static_cast<long>(n)) : 0;
}

}  // namespace

ProcessStart processStartNow() {
  ProcessStart p;
  p.taskNs = taskNs();
  p.clockNs = monotonicNs();
  return p;
}

void setProcessStart(const ProcessStart& start) { gStart = start; }

double processSeconds() {
  if (gStart.clockNs < 0) gStart = processStartNow();
  return static_cast<double>(monotonicNs() - gStart.clockNs + gStart.taskNs) * 1e-9;
}

}  // namespace lesplan::cli
