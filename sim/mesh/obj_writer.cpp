#include <fstream>
#include <stdexcept>

#include "singletrack/number_format.hpp"
#include "singletrack/mesh_export.hpp"

namespace singletrack {

void write_obj(const std::filesystem::path& path, const TriangleMesh& mesh) {
  std::ofstream out(path, std::ios::trunc);
  out << "# Singletrack obstacle mesh: metres, z up\n";
  for (std::size_t i = 0; i + 2 < mesh.vertices.size(); i += 3)
    out << "v " << io::format_float(mesh.vertices[i]) << ' '
        << io::format_float(mesh.vertices[i + 1]) << ' ' << io::format_float(mesh.vertices[i + 2])
        << '\n';
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)  // OBJ counts vertices from 1
    out << "f " << mesh.indices[t] + 1 << ' ' << mesh.indices[t + 1] + 1 << ' '
        << mesh.indices[t + 2] + 1 << '\n';
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

}  // namespace singletrack
