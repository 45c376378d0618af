#include "gl/mesh.hpp"

#include <cmath>
#include <cstddef>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_inverse.hpp>

namespace singletrack::render {

void MeshData::append(const MeshData& other, const glm::mat4& m) {
  const auto base = std::uint32_t(vertices.size());
  const glm::mat3 nm = glm::inverseTranspose(glm::mat3(m));
  for (Vertex v : other.vertices) {
    v.position = glm::vec3(m * glm::vec4(v.position, 1));
    v.normal = glm::normalize(nm * v.normal);
    vertices.push_back(v);
  }
  for (std::uint32_t i : other.indices) indices.push_back(base + i);
}

GpuMesh::GpuMesh(const MeshData& d) : count_(GLsizei(d.indices.size())) {
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(d.vertices.size() * sizeof(Vertex)), d.vertices.data(),
               GL_STATIC_DRAW);
  glGenBuffers(1, &ibo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(d.indices.size() * 4), d.indices.data(),
               GL_STATIC_DRAW);
  const auto attrib = [](GLuint i, GLint n, std::size_t offset) {
    glEnableVertexAttribArray(i);
    glVertexAttribPointer(i, n, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offset));
  };
  attrib(0, 3, offsetof(Vertex, position));
  attrib(1, 3, offsetof(Vertex, normal));
  attrib(2, 2, offsetof(Vertex, uv));
  attrib(3, 3, offsetof(Vertex, colour));
  glBindVertexArray(0);
}

GpuMesh::~GpuMesh() {
  glDeleteBuffers(1, &ibo_);
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void GpuMesh::draw() const {
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
}

MeshData box_mesh(glm::vec3 h, glm::vec3 colour) {
  MeshData m;
  const glm::vec3 n[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::vec3& f : n) {
    // Two axes spanning the face, so that (u x v) = f: counter-clockwise seen from outside.
    const glm::vec3 u = std::fabs(f.z) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
    const glm::vec3 v = glm::cross(f, u);
    const auto base = std::uint32_t(m.vertices.size());
    for (int k = 0; k < 4; ++k) {
      const float a = (k == 1 || k == 2) ? 1.f : -1.f, b = k >= 2 ? 1.f : -1.f;
      m.vertices.push_back({(f + u * a + v * b) * h, f, {0.5f * (a + 1), 0.5f * (b + 1)}, colour});
    }
    // With u x v = -f for this choice, wind (0, 2, 1) (0, 3, 2) so faces point along f.
    if (glm::dot(glm::cross(u, v), f) > 0)
      m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    else
      m.indices.insert(m.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
  }
  return m;
}

MeshData cylinder_mesh(float r, float len, int sides, glm::vec3 colour) {
  MeshData m;
  for (int i = 0; i <= sides; ++i) {
    const float a = glm::two_pi<float>() * float(i) / float(sides);
    const glm::vec3 n(0, std::cos(a), std::sin(a));
    m.vertices.push_back(
        {glm::vec3(-len / 2, 0, 0) + n * r, n, {0, float(i) / float(sides)}, colour});
    m.vertices.push_back(
        {glm::vec3(len / 2, 0, 0) + n * r, n, {1, float(i) / float(sides)}, colour});
  }
  for (int i = 0; i < sides; ++i) {
    const auto a = std::uint32_t(2 * i);
    m.indices.insert(m.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
  }
  return m;
}

MeshData torus_mesh(float R, float r, int ring, int tube, glm::vec3 colour) {
  MeshData m;
  for (int i = 0; i <= ring; ++i) {
    const float a = glm::two_pi<float>() * float(i) / float(ring);
    const glm::vec3 c(std::cos(a), 0, std::sin(a));
    for (int j = 0; j <= tube; ++j) {
      const float b = glm::two_pi<float>() * float(j) / float(tube);
      const glm::vec3 n = c * std::cos(b) + glm::vec3(0, std::sin(b), 0);
      m.vertices.push_back(
          {c * R + n * r, n, {float(i) / float(ring), float(j) / float(tube)}, colour});
    }
  }
  for (int i = 0; i < ring; ++i)
    for (int j = 0; j < tube; ++j) {
      const auto a = std::uint32_t(i * (tube + 1) + j), b = a + std::uint32_t(tube + 1);
      m.indices.insert(m.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
    }
  return m;
}

MeshData sphere_mesh(float r, int rings, glm::vec3 colour) {
  MeshData m;
  const int seg = rings * 2;
  for (int i = 0; i <= rings; ++i) {
    const float t = glm::pi<float>() * float(i) / float(rings);
    for (int j = 0; j <= seg; ++j) {
      const float p = glm::two_pi<float>() * float(j) / float(seg);
      const glm::vec3 n(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
      m.vertices.push_back({n * r, n, {float(j) / float(seg), float(i) / float(rings)}, colour});
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < seg; ++j) {
      const auto a = std::uint32_t(i * (seg + 1) + j), b = a + std::uint32_t(seg + 1);
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  return m;
}

}  // namespace singletrack::render
