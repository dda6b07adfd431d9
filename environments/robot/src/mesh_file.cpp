#include "lesplan/robot/mesh_file.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "lesplan/core/types.h"

namespace lesplan {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::vector<Eigen::Vector3d> readObj(std::istream& in) {
  std::vector<Eigen::Vector3d> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t')) continue;
    std::istringstream ls(line.substr(2));
    Eigen::Vector3d v;
    if (ls >> v.x() >> v.y() >> v.z()) out.push_back(v);
  }
  return out;
}

std::vector<Eigen::Vector3d> readStl(const std::string& bytes) {
  std::vector<Eigen::Vector3d> out;
  // Binary STL: 80-byte header, uint32 count, 50 bytes per triangle. Decide by size, since
  // binary files may also begin with "solid".
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (bytes.size() == 84 + 50ull * n) {
      out.reserve(3ull * n);
      for (std::uint32_t t = 0; t < n; ++t) {
        const char* tri = bytes.data() + 84 + 50ull * t + 12;  // skip the normal
        for (int k = 0; k < 3; ++k) {
          float f[3];
          std::memcpy(f, tri + 12 * k, 12);
          out.emplace_back(f[0], f[1], f[2]);
        }
      }
      return out;
    }
  }
  std::istringstream in(bytes);
  std::string word;
  while (in >> word) {
    if (word == "vertex") {
      Eigen::Vector3d v;
      if (in >> v.x() >> v.y() >> v.z()) out.push_back(v);
    }
  }
  return out;
}

}  // namespace

std::vector<Eigen::Vector3d> readMeshVertices(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw Error("mesh file '" + path + "' not found");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read mesh file '" + path + "'");
  const std::string ext = lowerExtension(path);
  std::vector<Eigen::Vector3d> vertices;
  if (ext == ".obj") {
    vertices = readObj(in);
  } else if (ext == ".stl") {
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    vertices = readStl(bytes);
  } else {
    throw Error("mesh file '" + path + "': unsupported format '" + ext +
                "' (supported: .stl, .obj)");
  }
  if (vertices.size() < 4) {
    throw Error("mesh file '" + path + "' has fewer than 4 vertices (cannot span a volume)");
  }
  for (const auto& v : vertices) {
    if (!v.allFinite()) throw Error("mesh file '" + path + "' has a non-finite vertex");
  }
  return vertices;
}

}  // namespace lesplan
