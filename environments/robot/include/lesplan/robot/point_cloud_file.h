#pragma once
/// @file point_cloud_file.h
/// Reading point-cloud files (.xyz/.txt text and .ply) for scene point clouds.

#include <cstddef>
#include <optional>
#include <string>

#include "lesplan/robot/scene.h"

namespace lesplan {

/// The most points a point-cloud file may have (a depth camera's frame has about 300,000; each
/// point costs its collision index about 100 bytes).
inline constexpr std::size_t kMaxCloudPoints = 10000000;

/// The points of the point-cloud file at `path` (in the file's frame; the name is left empty),
/// with one radius each: the point's own radius where the file gives one, `defaultRadius`
/// otherwise. Formats, chosen by extension (case-insensitive):
/// - `.xyz`, `.txt`: one point a line, 3 (x y z) or 4 (x y z radius) whitespace-separated numbers;
///   `#` starts a comment; blank lines are skipped.
/// - `.ply`: `format ascii 1.0` or `binary_little_endian 1.0`; the `vertex` element's x, y, z
///   and optional `radius` properties (float or double) are read; every other element and property
///   (any PLY scalar type, or a list) is skipped.
/// An empty cloud (no points) is valid. Throws Error, one line naming the file and the line (text)
/// or vertex (binary PLY) at fault, when the file cannot be read, is malformed or truncated, has an
/// unsupported format, a non-finite coordinate or radius, a radius <= 0, or a point without radius
/// while `defaultRadius` is nullopt, or more than kMaxCloudPoints points (a PLY file's vertex count
/// is checked before its data is read). `defaultRadius`, when given, must be finite and > 0.
[[nodiscard]] PointCloud readPointCloudFile(const std::string& path,
                                            std::optional<double> defaultRadius);

}  // namespace lesplan
