// Meshes from files: any format assimp reads (glTF/GLB, FBX, OBJ, ...), triangulated,
// validated (finite vertices, indices in bounds, sizes within limits.hpp) and brought into
// Singletrack's frame: metres, z up. Used by heightmap_bake (the ground and its obstacles) and
// by track loading (obstacle meshes named in track.toml).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace singletrack {

// Which axis of the file points up. `file` asks the file: glTF is y-up by its specification,
// FBX states its axis in its header; anything else (OBJ, PLY, ...) is taken as z-up.
enum class UpAxis { file, y, z };

// Row-major 4x4 affine transform (last row 0 0 0 1): world = M * local.
using Transform = std::array<double, 16>;
Transform identity_transform();
Transform multiply(const Transform& a, const Transform& b);
std::array<double, 3> apply(const Transform& m, const float* local_xyz);

struct ImportedMesh {
  std::string name;
  std::string material;                // the material's name ("" when it has none)
  std::vector<float> vertices;         // x, y, z per vertex, in the mesh's own frame
  std::vector<std::uint32_t> indices;  // three per triangle
  std::size_t triangle_count() const { return indices.size() / 3; }
};

// One placement of a mesh by a node of the file's scene graph.
struct MeshInstance {
  std::string node_name;
  std::size_t mesh = 0;  // index into ImportedScene::meshes
  Transform to_world;    // node transforms down from the root, then the up-axis turn
};

struct ImportedScene {
  std::vector<ImportedMesh> meshes;
  std::vector<MeshInstance> instances;
  UpAxis up = UpAxis::z;               // the axis that was found up in the file (before conversion)
  std::size_t triangle_count() const;  // over all instances
};

// Imports `path`. Errors (unreadable, malformed, empty, too large, NaN vertices) throw
// InputError naming `context_file`/`key` (the content file that named the mesh, or the mesh
// itself) and the reason.
ImportedScene import_mesh_file(const std::filesystem::path& path, UpAxis up,
                               const std::string& context_file, const std::string& key);

}  // namespace singletrack
