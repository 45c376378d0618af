// What the renderer draws of a track: its render mesh (glTF/FBX/OBJ through assimp, with
// materials and embedded textures), or -- for tracks without one (procedural, hills) -- the
// heightmap itself as chunks tinted by surface, with distance LOD (seed 001 sec. 7 found the
// track's polygon count its bottleneck). Obstacles without a render mesh are drawn from their
// triangles.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "gl/mesh.hpp"
#include "gl/shader.hpp"
#include "singletrack/track.hpp"

namespace singletrack::render {

struct DrawStats {
  int draw_calls = 0;
  std::size_t triangles = 0;
};

class TrackScene {
 public:
  // `folder`: where the track's files are ("" for procedural tracks).
  TrackScene(const Track& track, const std::filesystem::path& folder);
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
    glm::vec3 lo, hi;  // bounds
  };
  struct Chunk {
    std::unique_ptr<GpuMesh> lod[3];  // full, 1/2, 1/4 resolution
    glm::vec3 centre;
  };
  void load_mesh(const std::filesystem::path& file);
  void build_chunks(const Track& track);
  void draw_parts(Shader& shader, const glm::vec3& camera, DrawStats& stats, bool textured) const;
  std::vector<Part> parts_;
  std::vector<Chunk> chunks_;
  std::vector<GLuint> textures_;
  glm::vec3 centre_{0};
  float radius_ = 100;
};

}  // namespace singletrack::render
