// A small glTF 2.0 binary (.glb) writer for the content generators: meshes with positions,
// normals and UVs, materials with a base colour and an optional embedded PNG texture, and
// nodes with translation/rotation/scale. Geometry is given in Singletrack's frame (metres,
// z up) and written in glTF's y-up frame (glTF 2.0 sec. 3.4), which heightmap_bake and the
// renderer turn back on import.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace singletrack::tools {

struct GltfMaterial {
  std::string name;  // heightmap_bake maps it to a surface (content/bake/materials.toml)
  std::array<float, 4> base_color{1, 1, 1, 1};  // linear RGBA
  float roughness = 0.9f;
  float metallic = 0.0f;
  std::vector<std::uint8_t> texture_png;  // encoded PNG; empty: no texture
};

struct GltfPrimitive {
  std::vector<float> positions;  // x, y, z per vertex, z up, m
  std::vector<float> normals;    // unit, per vertex (empty: computed from the faces)
  std::vector<float> uvs;        // u, v per vertex (empty: none)
  std::vector<std::uint32_t> indices;
  int material = -1;
  // Skinning (optional): four joint indices (into the skin's joint list) and four weights per
  // vertex, the weights summing to 1.
  std::vector<std::uint16_t> joints;
  std::vector<float> weights;
};

struct GltfMesh {
  std::string name;
  std::vector<GltfPrimitive> primitives;
};

struct GltfNode {
  std::string name;  // heightmap_bake keeps nodes named "obstacle*" out of the ground
  int mesh = -1;
  std::array<double, 3> translation{0, 0, 0};  // z-up frame, m
  double yaw_rad = 0;                          // about z
  std::array<double, 3> scale{1, 1, 1};
  int parent = -1;       // -1: a root of the scene
  int skin = -1;         // a skinned mesh's skin
  double pitch_rad = 0;  // about y, after the yaw (the node's z tilts towards +x)
};

// A skeleton: its joints are nodes (translation only in the bind pose, so the inverse bind
// matrices follow from their positions).
struct GltfSkin {
  std::string name;
  std::vector<int> joints;  // node indices; a vertex's joint index j means joints[j]
};

class GltfDocument {
 public:
  int add_material(GltfMaterial material);
  int add_mesh(GltfMesh mesh);
  int add_node(GltfNode node);
  int add_skin(GltfSkin skin);
  std::size_t triangle_count() const;
  // Writes the .glb file. Throws std::runtime_error on I/O failure.
  void write_glb(const std::filesystem::path& path) const;

 private:
  std::vector<GltfMaterial> materials_;
  std::vector<GltfMesh> meshes_;
  std::vector<GltfNode> nodes_;
  std::vector<GltfSkin> skins_;
};

// Per-vertex normals from the area-weighted face normals.
std::vector<float> smooth_normals(const std::vector<float>& positions,
                                  const std::vector<std::uint32_t>& indices);

// Encodes an RGB(A) image as PNG (stb_image_write).
std::vector<std::uint8_t> encode_png(int width, int height, int channels,
                                     const std::vector<std::uint8_t>& pixels);

}  // namespace singletrack::tools
