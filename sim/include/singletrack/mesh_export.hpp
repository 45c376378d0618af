// Writing meshes: Wavefront OBJ for obstacle meshes (z up, metres, triangles only) -- small,
// readable, and read back through assimp like any other mesh.
#pragma once

#include <filesystem>

#include "singletrack/track.hpp"

namespace singletrack {

// Writes `mesh` to `path` in shortest round-trip float format. Throws std::runtime_error.
void write_obj(const std::filesystem::path& path, const TriangleMesh& mesh);

}  // namespace singletrack
