#pragma once
/// @file text_file.h
/// Reading a whole input file (environment, robot, scene, URDF, SRDF, experiment, ...) with one
/// error message per way it can fail.

#include <string>

namespace lesplan {

/// The bytes of the regular file at `path`. Throws Error "cannot read <what> '<path>': <reason>"
/// where reason is "no such file", "it is a directory", "not a regular file" or "not readable".
[[nodiscard]] std::string readTextFile(const std::string& path, const std::string& what);

}  // namespace lesplan
