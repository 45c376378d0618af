#include "scene/track_scene.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <stb_image.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <map>
#include <stdexcept>

#include "singletrack/surfaces.hpp"

namespace singletrack::render {

namespace {

// A surface's display colour (content/surfaces.toml, sRGB 0..255) in the linear RGB the
// shaders light.
glm::vec3 surface_colour(const Surface& surface) {
  glm::vec3 linear;
  for (int i = 0; i < 3; ++i) {
    const double c = surface.colour_srgb[std::size_t(i)] / 255.0;
    linear[i] = float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
  }
  return linear;
}

// Chunk size in cells and LOD switch distances (m).
constexpr int kChunkCells = 64;
constexpr float kLodDistance[2] = {120.0f, 300.0f};

GLuint upload_texture(const unsigned char* rgba, int w, int h) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return t;
}

}  // namespace

TrackScene::TrackScene(const Track& track, const std::filesystem::path& folder) {
  const Heightmap& hm = track.heightmap;
  centre_ = {0.5 * (hm.origin_x() + hm.max_x()), 0.5 * (hm.origin_y() + hm.max_y()),
             0.5 * (hm.min_height() + hm.max_height())};
  radius_ = float(0.5 * std::hypot(hm.max_x() - hm.origin_x(), hm.max_y() - hm.origin_y()));
  if (!track.mesh_file.empty() && !folder.empty()) {
    load_mesh(folder / track.mesh_file);
  } else {
    build_chunks(track);
    // Obstacles from their triangles (a render mesh would hold them otherwise).
    for (const Obstacle& o : track.obstacles) {
      const TriangleMesh t = obstacle_world_triangles(o);
      MeshData d;
      const glm::vec3 c = surface_colour(SurfaceTable::standard().by_id(o.surface));
      for (std::size_t i = 0; i < t.indices.size(); i += 3) {
        glm::vec3 p[3];
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t v = t.indices[i + std::size_t(k)];
          p[k] = {t.vertices[3 * v], t.vertices[3 * v + 1], t.vertices[3 * v + 2]};
        }
        const glm::vec3 n = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
        for (int k = 0; k < 3; ++k) {
          d.vertices.push_back({p[k], n, {0, 0}, c});
          d.indices.push_back(std::uint32_t(d.indices.size()));
        }
      }
      Part part;
      part.lo = glm::vec3(1e9f), part.hi = glm::vec3(-1e9f);
      for (const Vertex& v : d.vertices)
        part.lo = glm::min(part.lo, v.position), part.hi = glm::max(part.hi, v.position);
      part.mesh = std::make_unique<GpuMesh>(d);
      part.colour = {1, 1, 1, 1};
      parts_.push_back(std::move(part));
    }
  }
}

TrackScene::~TrackScene() {
  if (!textures_.empty()) glDeleteTextures(GLsizei(textures_.size()), textures_.data());
}

void TrackScene::load_mesh(const std::filesystem::path& file) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_ValidateDataStructure |
                                           aiProcess_GenSmoothNormals);
  if (!scene || !scene->mRootNode)
    throw std::runtime_error(file.string() + ": " + importer.GetErrorString());
  // Materials: base colour and an embedded (or beside-the-file) texture.
  std::vector<glm::vec4> colours(scene->mNumMaterials, glm::vec4(1));
  std::vector<GLuint> material_texture(scene->mNumMaterials, 0);
  for (unsigned i = 0; i < scene->mNumMaterials; ++i) {
    const aiMaterial* m = scene->mMaterials[i];
    aiColor4D c;
    if (m->Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS ||
        m->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
      colours[i] = {c.r, c.g, c.b, c.a};
    aiString path;
    if (m->GetTexture(aiTextureType_BASE_COLOR, 0, &path) == AI_SUCCESS ||
        m->GetTexture(aiTextureType_DIFFUSE, 0, &path) == AI_SUCCESS) {
      int w = 0, h = 0, n = 0;
      unsigned char* px = nullptr;
      if (const aiTexture* t = scene->GetEmbeddedTexture(path.C_Str())) {
        if (t->mHeight == 0)
          px = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(t->pcData),
                                     int(t->mWidth), &w, &h, &n, 4);
      } else {
        px = stbi_load((file.parent_path() / path.C_Str()).string().c_str(), &w, &h, &n, 4);
      }
      if (px) {
        material_texture[i] = upload_texture(px, w, h);
        textures_.push_back(material_texture[i]);
        stbi_image_free(px);
      }
    }
  }
  // glTF is y-up (glTF 2.0 sec. 3.4): turn it to z-up, as heightmap_bake does.
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return std::tolower(ch); });
  const bool y_up = ext == ".glb" || ext == ".gltf";
  const glm::mat4 root =
      y_up ? glm::mat4(1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1) : glm::mat4(1);
  struct Pending {
    const aiNode* node;
    glm::mat4 parent;
  };
  std::vector<Pending> stack{{scene->mRootNode, root}};
  std::map<unsigned, MeshData> by_material;
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    const aiMatrix4x4& a = p.node->mTransformation;
    const glm::mat4 local(a.a1, a.b1, a.c1, a.d1, a.a2, a.b2, a.c2, a.d2, a.a3, a.b3, a.c3, a.d3,
                          a.a4, a.b4, a.c4, a.d4);
    const glm::mat4 world = p.parent * local;
    for (unsigned i = 0; i < p.node->mNumMeshes; ++i) {
      const aiMesh* am = scene->mMeshes[p.node->mMeshes[i]];
      MeshData d;
      const glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(world)));
      for (unsigned v = 0; v < am->mNumVertices; ++v) {
        Vertex vx;
        vx.position = glm::vec3(
            world * glm::vec4(am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z, 1));
        vx.normal = am->mNormals
                        ? glm::normalize(nm * glm::vec3(am->mNormals[v].x, am->mNormals[v].y,
                                                        am->mNormals[v].z))
                        : glm::vec3(0, 0, 1);
        vx.uv = am->mTextureCoords[0]
                    ? glm::vec2(am->mTextureCoords[0][v].x, am->mTextureCoords[0][v].y)
                    : glm::vec2(0);
        d.vertices.push_back(vx);
      }
      for (unsigned f = 0; f < am->mNumFaces; ++f)
        if (am->mFaces[f].mNumIndices == 3)
          for (int k = 0; k < 3; ++k) d.indices.push_back(am->mFaces[f].mIndices[k]);
      // Static batching: everything of one material is one mesh, one draw call (the offroad
      // track's seventy trees and stones would otherwise be 140 calls).
      if (!d.indices.empty()) by_material[am->mMaterialIndex].append(d, glm::mat4(1));
    }
    for (unsigned c = 0; c < p.node->mNumChildren; ++c)
      stack.push_back({p.node->mChildren[c], world});
  }
  for (auto& [material, d] : by_material) {
    Part part;
    part.lo = glm::vec3(1e9f), part.hi = glm::vec3(-1e9f);
    for (const Vertex& v : d.vertices)
      part.lo = glm::min(part.lo, v.position), part.hi = glm::max(part.hi, v.position);
    part.mesh = std::make_unique<GpuMesh>(d);
    part.colour = material < colours.size() ? colours[material] : glm::vec4(1);
    part.texture = material < material_texture.size() ? material_texture[material] : 0;
    parts_.push_back(std::move(part));
  }
}

void TrackScene::build_chunks(const Track& track) {
  const Heightmap& hm = track.heightmap;
  const auto& surfaces = SurfaceTable::standard();
  for (int r0 = 0; r0 < hm.height() - 1; r0 += kChunkCells)
    for (int c0 = 0; c0 < hm.width() - 1; c0 += kChunkCells) {
      Chunk chunk;
      const int c1 = std::min(c0 + kChunkCells, hm.width() - 1),
                r1 = std::min(r0 + kChunkCells, hm.height() - 1);
      for (int lod = 0; lod < 3; ++lod) {
        const int step = 1 << lod;
        MeshData d;
        std::vector<int> cols, rows;
        for (int c = c0; c < c1; c += step) cols.push_back(c);
        cols.push_back(c1);
        for (int r = r0; r < r1; r += step) rows.push_back(r);
        rows.push_back(r1);
        for (int r : rows)
          for (int c : cols) {
            const double x = hm.origin_x() + c * hm.cell_m(), y = hm.origin_y() + r * hm.cell_m();
            const Vec3d n = hm.normal(x, y);
            d.vertices.push_back({{x, y, hm.sample(c, r)},
                                  {n.x, n.y, n.z},
                                  {x / 4, y / 4},
                                  surface_colour(surfaces.by_id(hm.surface(c, r)))});
          }
        const auto w = std::uint32_t(cols.size());
        for (std::uint32_t j = 0; j + 1 < rows.size(); ++j)
          for (std::uint32_t i = 0; i + 1 < w; ++i) {
            const std::uint32_t a = j * w + i;
            // The heightmap's own diagonal: (c+1, r)-(c, r+1).
            d.indices.insert(d.indices.end(), {a, a + 1, a + w, a + 1, a + w + 1, a + w});
          }
        chunk.lod[lod] = std::make_unique<GpuMesh>(d);
      }
      const double cx = hm.origin_x() + 0.5 * (c0 + c1) * hm.cell_m(),
                   cy = hm.origin_y() + 0.5 * (r0 + r1) * hm.cell_m();
      chunk.centre = {cx, cy, hm.height(cx, cy)};
      chunks_.push_back(std::move(chunk));
    }
}

void TrackScene::draw_parts(Shader& shader, const glm::vec3& camera, DrawStats& stats,
                            bool textured) const {
  for (const Chunk& c : chunks_) {
    const float d = glm::distance(camera, c.centre);
    const int lod = d < kLodDistance[0] ? 0 : d < kLodDistance[1] ? 1 : 2;
    if (textured) {
      shader.set("u_colour", glm::vec4(1));
      shader.set("u_textured", 0);
    }
    c.lod[lod]->draw();
    ++stats.draw_calls;
    stats.triangles += c.lod[lod]->triangles();
  }
  for (const Part& p : parts_) {
    if (textured) {
      shader.set("u_colour", p.colour);
      shader.set("u_textured", p.texture ? 1 : 0);
      if (p.texture) {
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, p.texture);
      }
    }
    p.mesh->draw();
    ++stats.draw_calls;
    stats.triangles += p.mesh->triangles();
  }
}

void TrackScene::draw(Shader& shader, const glm::vec3& camera, DrawStats& stats) const {
  shader.set("u_model", glm::mat4(1));
  draw_parts(shader, camera, stats, true);
}

void TrackScene::draw_depth(Shader& shader, const glm::vec3& camera, DrawStats& stats) const {
  shader.set("u_model", glm::mat4(1));
  draw_parts(shader, camera, stats, false);
}

}  // namespace singletrack::render
