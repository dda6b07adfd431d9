#pragma once
/// @file counters.h
/// Named counters that modules report.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace lesplan {

/// Named counters a module reports (e.g. LES step-search outcomes), appended by counters().
using CounterList = std::vector<std::pair<std::string, std::int64_t>>;

}  // namespace lesplan
