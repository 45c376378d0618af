#include "scene/track_scene.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <stb_image.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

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

// Each splat slot's texture, resampled to this many texels a side (the generated tracks' grain
// textures are this size).
constexpr int kSlotTextureSize = 256;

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

TrackScene::TrackScene(const Track& track, const std::filesystem::path& folder,
                       const GroundBlend& blend) {
  const Heightmap& hm = track.heightmap;
  centre_ = {0.5 * (hm.origin_x() + hm.max_x()), 0.5 * (hm.origin_y() + hm.max_y()),
             0.5 * (hm.min_height() + hm.max_height())};
  radius_ = float(0.5 * std::hypot(hm.max_x() - hm.origin_x(), hm.max_y() - hm.origin_y()));
  splat_ = std::make_unique<SplatMap>(hm, blend.blend_width_m);
  // Each slot looks like its surface's colour until a ground material of the mesh stands for it.
  const auto& surfaces = SurfaceTable::standard();
  std::vector<Look> surface_looks;
  for (const int id : splat_->slot_surfaces())
    surface_looks.push_back({surface_colour(surfaces.by_id(id)), {}, 0, 0});
  std::vector<Look> material_looks;
  std::vector<const Look*> slot_looks;
  for (const Look& l : surface_looks) slot_looks.push_back(&l);
  if (!track.mesh_file.empty() && !folder.empty()) {
    material_looks = load_mesh(folder / track.mesh_file, hm, blend.ground_tolerance_m);
    for (std::size_t s = 0; s < slot_looks.size(); ++s)
      if (slot_material_[s] >= 0) slot_looks[s] = &material_looks[std::size_t(slot_material_[s])];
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
  upload_splat(slot_looks);
}

TrackScene::~TrackScene() {
  if (!textures_.empty()) glDeleteTextures(GLsizei(textures_.size()), textures_.data());
  glDeleteTextures(2, splat_textures_);
  glDeleteTextures(1, &slot_textures_);
}

void TrackScene::upload_splat(const std::vector<const Look*>& slot_looks) {
  const SplatMap& m = *splat_;
  glGenTextures(2, splat_textures_);
  for (int l = 0; l < 2; ++l) {
    glBindTexture(GL_TEXTURE_2D, splat_textures_[l]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, m.width(), m.height(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 m.layer(l).data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  // The slots' textures as one array (a sampler array cannot be indexed in GLSL 3.30), each
  // resampled to kSlotTextureSize (nearest texel; the mipmaps smooth it); white where a look
  // has no texture.
  glGenTextures(1, &slot_textures_);
  glBindTexture(GL_TEXTURE_2D_ARRAY, slot_textures_);
  const int n = kSlotTextureSize, layers = SplatMap::kSlots;
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_SRGB8_ALPHA8, n, n, layers, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               nullptr);
  std::vector<std::uint8_t> texels(std::size_t(n) * std::size_t(n) * 4);
  slot_colours_.assign(std::size_t(layers), glm::vec3(1));
  for (int s = 0; s < layers; ++s) {
    const Look* look = std::size_t(s) < slot_looks.size() ? slot_looks[std::size_t(s)] : nullptr;
    if (look) slot_colours_[std::size_t(s)] = look->colour;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        std::uint8_t* t = &texels[(std::size_t(y) * std::size_t(n) + std::size_t(x)) * 4];
        if (look && !look->rgba.empty()) {
          const std::size_t sx = std::size_t(x * look->w / n), sy = std::size_t(y * look->h / n);
          std::copy_n(&look->rgba[(sy * std::size_t(look->w) + sx) * 4], 4, t);
        } else {
          std::fill_n(t, 4, std::uint8_t(255));
        }
      }
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, s, n, n, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                    texels.data());
  }
  glGenerateMipmap(GL_TEXTURE_2D_ARRAY);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

std::vector<TrackScene::Look> TrackScene::load_mesh(const std::filesystem::path& file,
                                                    const Heightmap& hm, double tolerance_m) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_ValidateDataStructure |
                                           aiProcess_GenSmoothNormals);
  if (!scene || !scene->mRootNode)
    throw std::runtime_error(file.string() + ": " + importer.GetErrorString());
  // Materials: base colour and an embedded (or beside-the-file) texture.
  std::vector<glm::vec4> colours(scene->mNumMaterials, glm::vec4(1));
  std::vector<GLuint> material_texture(scene->mNumMaterials, 0);
  std::vector<Look> looks(scene->mNumMaterials);
  for (unsigned i = 0; i < scene->mNumMaterials; ++i) {
    const aiMaterial* m = scene->mMaterials[i];
    aiColor4D c;
    if (m->Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS ||
        m->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
      colours[i] = {c.r, c.g, c.b, c.a};
    looks[i].colour = glm::vec3(colours[i]);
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
        looks[i].rgba.assign(px, px + std::size_t(w) * std::size_t(h) * 4);
        looks[i].w = w, looks[i].h = h;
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
  // Each material's triangles on the ground (all three corners within the tolerance of the
  // heightmap baked from this mesh) are blended by the splat map; the rest keep the material.
  // Which surface a ground material stands for: the surface map's under most of its triangles.
  const SplatMap& splat = *splat_;
  std::vector<long> slot_best(splat.slot_surfaces().size(), 0);
  slot_material_.assign(splat.slot_surfaces().size(), -1);
  for (auto& [material, d] : by_material) {
    const auto on_ground = [&](const Vertex& v) {
      return hm.contains(v.position.x, v.position.y) &&
             std::fabs(v.position.z - hm.height(v.position.x, v.position.y)) <= tolerance_m;
    };
    MeshData split[2];  // off the ground, on it
    std::vector<std::uint32_t> remap[2];
    for (auto& r : remap) r.assign(d.vertices.size(), UINT32_MAX);
    std::map<int, long> under;  // surface id -> ground triangles of this material on it
    for (std::size_t i = 0; i + 2 < d.indices.size(); i += 3) {
      const Vertex* v[3] = {&d.vertices[d.indices[i]], &d.vertices[d.indices[i + 1]],
                            &d.vertices[d.indices[i + 2]]};
      const int ground = on_ground(*v[0]) && on_ground(*v[1]) && on_ground(*v[2]) ? 1 : 0;
      if (ground) {
        const glm::vec3 c = (v[0]->position + v[1]->position + v[2]->position) / 3.0f;
        ++under[hm.surface_at(c.x, c.y)];
      }
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t src = d.indices[i + std::size_t(k)];
        std::uint32_t& dst = remap[ground][src];
        if (dst == UINT32_MAX) {
          dst = std::uint32_t(split[ground].vertices.size());
          split[ground].vertices.push_back(d.vertices[src]);
        }
        split[ground].indices.push_back(dst);
      }
    }
    int own_surface = -1;
    long most = 0;
    for (const auto& [id, n] : under)
      if (n > most) own_surface = id, most = n;
    for (int ground = 0; ground < 2; ++ground) {
      if (split[ground].indices.empty()) continue;
      Part part;
      part.lo = glm::vec3(1e9f), part.hi = glm::vec3(-1e9f);
      for (const Vertex& v : split[ground].vertices)
        part.lo = glm::min(part.lo, v.position), part.hi = glm::max(part.hi, v.position);
      part.mesh = std::make_unique<GpuMesh>(split[ground]);
      part.colour = material < colours.size() ? colours[material] : glm::vec4(1);
      part.texture = material < material_texture.size() ? material_texture[material] : 0;
      part.ground = ground == 1;
      part.slot = ground ? splat.slot_of(own_surface) : -1;
      parts_.push_back(std::move(part));
    }
    // The slot's look: the material with the most ground on that surface.
    for (const auto& [id, n] : under)
      if (const int slot = splat.slot_of(id);
          slot >= 0 && material < looks.size() && n > slot_best[std::size_t(slot)])
        slot_best[std::size_t(slot)] = n, slot_material_[std::size_t(slot)] = int(material);
  }
  return looks;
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
  if (textured && !chunks_.empty()) {
    // The heightmap's chunks are all ground, of no material of their own.
    shader.set("u_splat", 1);
    shader.set("u_self_slot", -1);
  }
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
      shader.set("u_splat", p.ground ? 1 : 0);
      shader.set("u_self_slot", p.slot);
      if (p.texture) {
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, p.texture);
      }
    }
    p.mesh->draw();
    ++stats.draw_calls;
    stats.triangles += p.mesh->triangles();
  }
  if (textured) shader.set("u_splat", 0);  // what is drawn next (the bikes) is not ground
}

void TrackScene::draw(Shader& shader, const glm::vec3& camera, DrawStats& stats) const {
  shader.set("u_model", glm::mat4(1));
  // The splat map: texel (i, j)'s centre at origin + (i, j) texel_m, so the texture's corner is
  // half a texel before the first.
  const SplatMap& m = *splat_;
  const double t = m.texel_m();
  shader.set("u_splat_rect",
             glm::vec4(float(m.origin_x() - 0.5 * t), float(m.origin_y() - 0.5 * t),
                       float(1.0 / (m.width() * t)), float(1.0 / (m.height() * t))));
  shader.set("u_slots", int(m.slot_surfaces().size()));
  for (std::size_t s = 0; s < slot_colours_.size(); ++s) {
    const std::string name = "u_slot_colour[" + std::to_string(s) + "]";
    shader.set(name.c_str(), slot_colours_[s]);
  }
  glActiveTexture(GL_TEXTURE0 + kSplatUnit);
  glBindTexture(GL_TEXTURE_2D, splat_textures_[0]);
  glActiveTexture(GL_TEXTURE0 + kSplatUnit + 1);
  glBindTexture(GL_TEXTURE_2D, splat_textures_[1]);
  glActiveTexture(GL_TEXTURE0 + kSlotTextureUnit);
  glBindTexture(GL_TEXTURE_2D_ARRAY, slot_textures_);
  glActiveTexture(GL_TEXTURE0);
  draw_parts(shader, camera, stats, true);
}

void TrackScene::draw_depth(Shader& shader, const glm::vec3& camera, DrawStats& stats) const {
  shader.set("u_model", glm::mat4(1));
  draw_parts(shader, camera, stats, false);
}

}  // namespace singletrack::render
