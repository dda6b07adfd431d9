#pragma once
/// @file mesh_file.h
/// Reading the vertices of a triangle mesh file (for convex-hull collision volumes).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace lesplan {

/// The vertices of the mesh at `path`: STL (ASCII or binary) or Wavefront OBJ ("v x y z" lines),
/// chosen by extension (case-insensitive). Only the vertices are read, since collision backends
/// use the convex hull. Throws Error when the file is missing or unreadable, the format is
/// unsupported, or it holds fewer than 4 vertices.
[[nodiscard]] std::vector<Eigen::Vector3d> readMeshVertices(const std::string& path);

}  // namespace lesplan
