// What the renderer draws of a track: its render mesh (glTF/FBX/OBJ through assimp, with
// materials and embedded textures), or -- for tracks without one (procedural, hills) -- the
// heightmap itself as chunks tinted by surface, with distance LOD (seed 001 sec. 7 found the
// track's polygon count its bottleneck). Obstacles without a render mesh are drawn from their
// triangles. Either way the ground's surfaces blend at their borders by the track's splat map
// (scene/splat_map.hpp): a mesh's ground triangles mix their own material with the looks of
// the surfaces around them, the heightmap's chunks mix the surfaces' colours; what stands off
// the ground (trees, stones, walls) keeps its material.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "gl/mesh.hpp"
#include "gl/shader.hpp"
#include "scene/splat_map.hpp"
#include "singletrack/track.hpp"

namespace singletrack::render {

// The texture units the lit shader samples the splat map (two units) and the slots' textures
// from; 0 is a material's texture, 1 the shadow map.
constexpr int kSplatUnit = 2;
constexpr int kSlotTextureUnit = 4;

struct DrawStats {
  int draw_calls = 0;
  std::size_t triangles = 0;
};

class TrackScene {
 public:
  // `folder`: where the track's files are ("" for procedural tracks).
  TrackScene(const Track& track, const std::filesystem::path& folder,
             const GroundBlend& blend = shipped_ground_blend());
  ~TrackScene();
  // Draws with the lit shader already bound; the camera position chooses terrain LOD.
  void draw(Shader& shader, const glm::vec3& camera, DrawStats& stats) const;
  // Draws depth only (shadow pass), same geometry.
  void draw_depth(Shader& shader, const glm::vec3& camera, DrawStats& stats) const;
  glm::vec3 centre() const { return centre_; }
  float radius() const { return radius_; }

 private:
  struct Part {
    std::unique_ptr<GpuMesh> mesh;
    glm::vec4 colour;
    GLuint texture = 0;
    glm::vec3 lo, hi;     // bounds
    bool ground = false;  // blended by the splat map
    int slot = -1;        // the splat slot of its own surface (-1: none)
  };
  // A material's look, kept on the CPU until the splat slots' looks are made from it.
  struct Look {
    glm::vec3 colour{1};
    std::vector<std::uint8_t> rgba;  // its texture, sRGB, or empty
    int w = 0, h = 0;
  };
  struct Chunk {
    std::unique_ptr<GpuMesh> lod[3];  // full, 1/2, 1/4 resolution
    glm::vec3 centre;
  };
  // Loads the render mesh; returns each material's look (for the splat slots).
  std::vector<Look> load_mesh(const std::filesystem::path& file, const Heightmap& heightmap,
                              double ground_tolerance_m);
  void build_chunks(const Track& track);
  // The splat map's textures and each slot's look (a material's colour and texture, or the
  // surface's colour where no ground material stands for it).
  void upload_splat(const std::vector<const Look*>& slot_looks);
  void draw_parts(Shader& shader, const glm::vec3& camera, DrawStats& stats, bool textured) const;
  std::vector<Part> parts_;
  std::vector<Chunk> chunks_;
  std::vector<GLuint> textures_;
  std::unique_ptr<SplatMap> splat_;
  GLuint splat_textures_[2] = {0, 0}, slot_textures_ = 0;
  std::vector<glm::vec3> slot_colours_;
  std::vector<int> slot_material_;  // the mesh material whose look each slot takes (-1: none)
  glm::vec3 centre_{0};
  float radius_ = 100;
};

}  // namespace singletrack::render
