#pragma once
// The body shared by the libFuzzer targets: a reader either returns or throws (the command line
// turns any std::exception into one line and exit status 2); a crash, a sanitizer report, a hang
// (libFuzzer's -timeout) or unbounded memory (-rss_limit_mb) is a finding.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

namespace lesplan::fuzz {

/// Calls read(text) with the fuzzer's bytes as text and swallows the exceptions it throws.
template <class Read>
int readInput(const std::uint8_t* data, std::size_t size, Read&& read) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    read(text);
  } catch (const std::exception&) {
    // A refused input: what readers must do with bad files.
  }
  return 0;
}

}  // namespace lesplan::fuzz
