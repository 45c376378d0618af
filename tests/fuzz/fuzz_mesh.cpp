// Fuzz target: mesh import through assimp (as track and obstacle meshes are read), as OBJ and
// as glTF.
#include "fuzz_support.hpp"
#include "singletrack/error.hpp"
#include "singletrack/mesh_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace singletrack;
  for (const char* name : {"mesh.obj", "mesh.gltf"}) {
    try {
      import_mesh_file(fuzz::write(name, data, size), UpAxis::file, "track.toml", "mesh");
    } catch (const InputError&) {
    }
  }
  return 0;
}
