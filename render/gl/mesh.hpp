// A mesh on the GPU: interleaved position, normal, uv, colour; 32-bit indices.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "gl/gl.hpp"

namespace singletrack::render {

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv;
  glm::vec3 colour{1, 1, 1};
};

struct MeshData {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  // Appends another mesh's triangles transformed by m (normals by its inverse transpose).
  void append(const MeshData& other, const glm::mat4& m);
};

class GpuMesh {
 public:
  explicit GpuMesh(const MeshData& data);
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
  void draw() const;
  std::size_t triangles() const { return count_ / 3; }

 private:
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
  GLsizei count_ = 0;
};

// Unit shapes for the procedural models.
MeshData box_mesh(glm::vec3 half_extents, glm::vec3 colour);
MeshData cylinder_mesh(float radius, float length, int sides,
                       glm::vec3 colour);  // along +x, centred
MeshData torus_mesh(float major, float minor, int ring, int tube,
                    glm::vec3 colour);  // in the x-z plane
MeshData sphere_mesh(float radius, int rings, glm::vec3 colour);

}  // namespace singletrack::render
