#pragma once
/// @file mesh_file.h
/// Reading the vertices of triangle mesh files (for convex-hull collision volumes), with assimp.
/// assimp is used only inside mesh_file.cpp, loaded when the first mesh is read.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace lesplan {

/// The vertices of each part of the mesh file at `path`, in metres in the frame the file is
/// placed in (a URDF link frame or a scene obstacle's frame), multiplied by `scale` per axis.
/// Formats, chosen by extension (case-insensitive): STL (binary or ASCII), Wavefront OBJ and
/// COLLADA (.dae). A part is one sub-mesh of the file as placed by one node of its scene
/// (aiMesh per node instance, so a geometry instanced twice gives two parts), with every node
/// transformation from the scene root applied. COLLADA's `<unit meter="...">` is honoured and its
/// `<up_axis>` too: the file's up axis becomes +Z (Z_UP files are taken as they are; Y_UP ones are
/// turned by (x, y, z) -> (x, -z, y)). Polygons are triangulated; each part keeps the distinct
/// vertices of its triangles (points and lines are ignored), in the order they are first used.
/// Throws Error, one line naming the file, when the file is missing or unreadable, its format is
/// not one of these, it has no triangles, or a part has fewer than 4 distinct vertices (cannot
/// span a volume) or a non-finite one.
[[nodiscard]] std::vector<std::vector<Eigen::Vector3d>> readMeshParts(
    const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace lesplan
