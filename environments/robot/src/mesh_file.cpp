#include "lesplan/robot/mesh_file.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <dlfcn.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>

#include "lesplan/core/text_file.h"
#include "lesplan/core/types.h"

#ifndef LESPLAN_ASSIMP_SONAME
#define LESPLAN_ASSIMP_SONAME "libassimp.so.5"
#endif

namespace lesplan {
namespace {

/// assimp's C interface, loaded the first time a mesh is read: a process that reads no mesh (a
/// robot of spheres and primitives, a cost-map) does not pay the library's start-up (about 5 ms
/// with its own dependencies). The library is the one lesplan was built against, by its fixed
/// soname; nothing a data file names is loaded.
struct AssimpLibrary {
  using ImportFile = const aiScene* (*)(const char*, unsigned int);
  using ErrorString = const char* (*)();
  using ReleaseImport = void (*)(const aiScene*);
  ImportFile importFile = nullptr;
  ErrorString errorString = nullptr;
  ReleaseImport releaseImport = nullptr;
  std::string error;

  AssimpLibrary() {
    void* handle = dlopen(LESPLAN_ASSIMP_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      error = std::string("cannot load the mesh reader ") + LESPLAN_ASSIMP_SONAME + ": " +
              (why != nullptr ? why : "unknown error");
      return;
    }
    importFile = reinterpret_cast<ImportFile>(dlsym(handle, "aiImportFile"));
    errorString = reinterpret_cast<ErrorString>(dlsym(handle, "aiGetErrorString"));
    releaseImport = reinterpret_cast<ReleaseImport>(dlsym(handle, "aiReleaseImport"));
    if (!importFile || !errorString || !releaseImport) {
      error = std::string(LESPLAN_ASSIMP_SONAME) +
              " lacks aiImportFile, aiGetErrorString or aiReleaseImport";
    }
  }

  /// The loaded library; throws Error naming the problem when it could not be loaded.
  static const AssimpLibrary& get() {
    static const AssimpLibrary library;
    if (!library.error.empty()) throw Error(library.error);
    return library;
  }
};

/// A scene imported by assimp's C interface, released on destruction.
class ImportedScene {
 public:
  ImportedScene(const AssimpLibrary& library, const std::string& path)
      : library_(library), scene_(library.importFile(path.c_str(), aiProcess_Triangulate)) {}
  ~ImportedScene() {
    if (scene_ != nullptr) library_.releaseImport(scene_);
  }
  ImportedScene(const ImportedScene&) = delete;
  ImportedScene& operator=(const ImportedScene&) = delete;
  [[nodiscard]] const aiScene* get() const { return scene_; }

 private:
  const AssimpLibrary& library_;
  const aiScene* scene_;
};

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// The assimp matrix in double precision.
Eigen::Affine3d toAffine(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out(r, c) = static_cast<double>(m[r][c]);
  }
  return Eigen::Affine3d(out);
}

/// assimp turns COLLADA scenes to Y up (in the root node's transformation, with the unit scale);
/// this turns them back to the robot convention, Z up: (x, y, z) -> (x, -z, y).
Eigen::Affine3d yUpToZUp() {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return Eigen::Affine3d(Eigen::Matrix3d(r));
}

/// The distinct vertices of the triangles of `mesh`, placed by `toFile` and scaled, in order of
/// first use; empty when the mesh has no triangles.
std::vector<Eigen::Vector3d> triangleVertices(const aiMesh& mesh, const Eigen::Affine3d& toFile,
                                              const Eigen::Vector3d& scale) {
  std::vector<Eigen::Vector3d> out;
  std::set<std::array<double, 3>> seen;
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;
    for (unsigned k = 0; k < 3; ++k) {
      const aiVector3D& a = mesh.mVertices[face.mIndices[k]];
      const Eigen::Vector3d v =
          (toFile * Eigen::Vector3d(a.x, a.y, a.z)).cwiseProduct(scale).eval();
      if (seen.insert({v.x(), v.y(), v.z()}).second) out.push_back(v);
    }
  }
  return out;
}

/// Depth-first over the node tree (children in file order): appends one part per mesh instance
/// with triangles, placed by `parent` * the node's transformation.
void collectParts(const aiScene& scene, const aiNode& node, const Eigen::Affine3d& parent,
                  const Eigen::Vector3d& scale, std::vector<std::vector<Eigen::Vector3d>>& out) {
  const Eigen::Affine3d toFile = parent * toAffine(node.mTransformation);
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    auto part = triangleVertices(*scene.mMeshes[node.mMeshes[i]], toFile, scale);
    if (!part.empty()) out.push_back(std::move(part));
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    collectParts(scene, *node.mChildren[c], toFile, scale, out);
  }
}

}  // namespace

std::vector<std::vector<Eigen::Vector3d>> readMeshParts(const std::string& path,
                                                        const Eigen::Vector3d& scale) {
  if (!std::filesystem::is_regular_file(path)) {
    throw Error("mesh file '" + path + "' not found");
  }
  if (!std::ifstream(path, std::ios::binary)) throw Error("cannot read mesh file '" + path + "'");
  const std::string ext = lowerExtension(path);
  if (ext != ".stl" && ext != ".obj" && ext != ".dae") {
    throw Error("mesh file '" + path + "': unsupported format '" + ext +
                "' (supported: .stl, .obj, .dae)");
  }
  (void)readTextFile(path, "mesh file");  // its contents enter the thread's FileReadLog
  const AssimpLibrary& assimp = AssimpLibrary::get();
  // The C interface keeps its last error in one global string: imports are serialised.
  static std::mutex importMutex;
  std::unique_lock<std::mutex> lock(importMutex);
  const ImportedScene imported(assimp, path);
  const aiScene* scene = imported.get();
  if (!scene || !scene->mRootNode) {
    std::string why = assimp.errorString();
    std::replace(why.begin(), why.end(), '\n', ' ');
    throw Error("cannot read mesh file '" + path + "': " + why);
  }
  lock.unlock();
  const Eigen::Affine3d toLink = ext == ".dae" ? yUpToZUp() : Eigen::Affine3d::Identity();
  std::vector<std::vector<Eigen::Vector3d>> parts;
  collectParts(*scene, *scene->mRootNode, toLink, scale, parts);
  if (parts.empty()) throw Error("mesh file '" + path + "' has no triangles");
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string what = "mesh file '" + path + "' part " + std::to_string(i);
    if (parts[i].size() < 4) {
      throw Error(what + " has " + std::to_string(parts[i].size()) +
                  " distinct vertices, fewer than 4 (cannot span a volume)");
    }
    for (const auto& v : parts[i]) {
      if (!v.allFinite()) throw Error(what + " has a non-finite vertex");
    }
  }
  return parts;
}

}  // namespace lesplan
