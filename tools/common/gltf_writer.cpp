#include "gltf_writer.hpp"

#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace singletrack::tools {

using nlohmann::json;

int GltfDocument::add_material(GltfMaterial material) {
  materials_.push_back(std::move(material));
  return int(materials_.size()) - 1;
}
int GltfDocument::add_mesh(GltfMesh mesh) {
  for (GltfPrimitive& p : mesh.primitives)
    if (p.normals.empty()) p.normals = smooth_normals(p.positions, p.indices);
  meshes_.push_back(std::move(mesh));
  return int(meshes_.size()) - 1;
}
int GltfDocument::add_node(GltfNode node) {
  nodes_.push_back(std::move(node));
  return int(nodes_.size()) - 1;
}
int GltfDocument::add_skin(GltfSkin skin) {
  skins_.push_back(std::move(skin));
  return int(skins_.size()) - 1;
}
std::size_t GltfDocument::triangle_count() const {
  std::size_t n = 0;
  for (const GltfNode& node : nodes_)
    if (node.mesh >= 0)
      for (const GltfPrimitive& p : meshes_[std::size_t(node.mesh)].primitives)
        n += p.indices.size() / 3;
  return n;
}

namespace {

// The binary chunk and the accessors into it.
class BinaryBuffer {
 public:
  // Appends raw bytes as a buffer view (4-byte aligned); returns the view's index.
  int view(const void* data, std::size_t bytes, int target, json& views) {
    while (bytes_.size() % 4) bytes_.push_back(0);
    json v = {{"buffer", 0}, {"byteOffset", bytes_.size()}, {"byteLength", bytes}};
    if (target) v["target"] = target;
    views.push_back(v);
    const auto* p = static_cast<const std::uint8_t*>(data);
    bytes_.insert(bytes_.end(), p, p + bytes);
    return int(views.size()) - 1;
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr int kFloat = 5126, kUnsignedInt = 5125, kUnsignedShort = 5123;

int float_accessor(const std::vector<float>& v, int components, const char* type, bool bounds,
                   BinaryBuffer& bin, json& doc) {
  const int view = bin.view(v.data(), v.size() * sizeof(float), kArrayBuffer, doc["bufferViews"]);
  json a = {{"bufferView", view},
            {"componentType", kFloat},
            {"count", v.size() / std::size_t(components)},
            {"type", type}};
  if (bounds) {  // POSITION accessors must state their bounds (glTF 2.0 sec. 3.7.2.1)
    std::vector<float> lo(std::size_t(components), std::numeric_limits<float>::max());
    std::vector<float> hi(std::size_t(components), std::numeric_limits<float>::lowest());
    for (std::size_t i = 0; i < v.size(); ++i) {
      lo[i % std::size_t(components)] = std::min(lo[i % std::size_t(components)], v[i]);
      hi[i % std::size_t(components)] = std::max(hi[i % std::size_t(components)], v[i]);
    }
    a["min"] = lo;
    a["max"] = hi;
  }
  doc["accessors"].push_back(a);
  return int(doc["accessors"].size()) - 1;
}

// Singletrack's z-up (x, y, z) is glTF's y-up (x, z, -y): a proper rotation, exact in floats
// (a swap and a sign), so a bake of the file gets back the very same coordinates.
std::vector<float> to_y_up(const std::vector<float>& v) {
  std::vector<float> out(v.size());
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
    out[i] = v[i];
    out[i + 1] = v[i + 2];
    out[i + 2] = -v[i + 1];
  }
  return out;
}

}  // namespace

void GltfDocument::write_glb(const std::filesystem::path& path) const {
  json doc;
  doc["asset"] = {{"version", "2.0"}, {"generator", "Singletrack content generators"}};
  doc["bufferViews"] = json::array();
  doc["accessors"] = json::array();
  BinaryBuffer bin;

  json materials = json::array(), textures = json::array(), images = json::array();
  for (const GltfMaterial& m : materials_) {
    json pbr = {{"baseColorFactor", m.base_color},
                {"roughnessFactor", m.roughness},
                {"metallicFactor", m.metallic}};
    if (!m.texture_png.empty()) {
      const int view = bin.view(m.texture_png.data(), m.texture_png.size(), 0, doc["bufferViews"]);
      images.push_back({{"bufferView", view}, {"mimeType", "image/png"}});
      textures.push_back({{"source", images.size() - 1}, {"sampler", 0}});
      pbr["baseColorTexture"] = {{"index", textures.size() - 1}};
    }
    materials.push_back({{"name", m.name}, {"pbrMetallicRoughness", pbr}});
  }

  json meshes = json::array();
  for (const GltfMesh& mesh : meshes_) {
    json prims = json::array();
    for (const GltfPrimitive& p : mesh.primitives) {
      json attributes = {
          {"POSITION", float_accessor(to_y_up(p.positions), 3, "VEC3", true, bin, doc)},
          {"NORMAL", float_accessor(to_y_up(p.normals), 3, "VEC3", false, bin, doc)}};
      if (!p.uvs.empty())
        attributes["TEXCOORD_0"] = float_accessor(p.uvs, 2, "VEC2", false, bin, doc);
      if (!p.joints.empty()) {
        const int jview =
            bin.view(p.joints.data(), p.joints.size() * 2, kArrayBuffer, doc["bufferViews"]);
        doc["accessors"].push_back({{"bufferView", jview},
                                    {"componentType", kUnsignedShort},
                                    {"count", p.joints.size() / 4},
                                    {"type", "VEC4"}});
        attributes["JOINTS_0"] = doc["accessors"].size() - 1;
        attributes["WEIGHTS_0"] = float_accessor(p.weights, 4, "VEC4", false, bin, doc);
      }
      const int iview =
          bin.view(p.indices.data(), p.indices.size() * 4, kElementArrayBuffer, doc["bufferViews"]);
      doc["accessors"].push_back({{"bufferView", iview},
                                  {"componentType", kUnsignedInt},
                                  {"count", p.indices.size()},
                                  {"type", "SCALAR"}});
      json prim = {{"attributes", attributes}, {"indices", doc["accessors"].size() - 1}};
      if (p.material >= 0) prim["material"] = p.material;
      prims.push_back(prim);
    }
    meshes.push_back({{"name", mesh.name}, {"primitives", prims}});
  }

  json nodes = json::array();
  json roots = json::array();
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const GltfNode& n = nodes_[i];
    json node = {{"name", n.name}};
    if (n.mesh >= 0) node["mesh"] = n.mesh;
    if (n.skin >= 0) node["skin"] = n.skin;
    const auto& t = n.translation;
    if (t != std::array<double, 3>{0, 0, 0}) node["translation"] = {t[0], t[2], -t[1]};
    // The rotation Rz(yaw) Ry(pitch) as a quaternion in the z-up frame, its vector part then
    // taken to glTF's y-up axes like any vector: (x, y, z) -> (x, z, -y).
    if (n.yaw_rad != 0 || n.pitch_rad != 0) {
      const double sz = std::sin(n.yaw_rad / 2), cz = std::cos(n.yaw_rad / 2);
      const double sy = std::sin(n.pitch_rad / 2), cy = std::cos(n.pitch_rad / 2);
      node["rotation"] = {-sz * sy, cy * sz, -cz * sy, cz * cy};
    }
    if (n.scale != std::array<double, 3>{1, 1, 1})
      node["scale"] = {n.scale[0], n.scale[2], n.scale[1]};
    json children = json::array();
    for (std::size_t c = 0; c < nodes_.size(); ++c)
      if (nodes_[c].parent == int(i)) children.push_back(c);
    if (!children.empty()) node["children"] = children;
    nodes.push_back(node);
    if (n.parent < 0) roots.push_back(i);
  }
  // Skins: each joint's inverse bind matrix undoes its bind position (joints translate only),
  // in glTF's y-up frame, column-major.
  json skins = json::array();
  for (const GltfSkin& sk : skins_) {
    std::vector<float> ibm;
    for (int j : sk.joints) {
      std::array<double, 3> p{0, 0, 0};
      for (int k = j; k >= 0; k = nodes_[std::size_t(k)].parent)
        for (int a = 0; a < 3; ++a)
          p[std::size_t(a)] += nodes_[std::size_t(k)].translation[std::size_t(a)];
      const float y_up[3] = {float(p[0]), float(p[2]), float(-p[1])};
      ibm.insert(ibm.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -y_up[0], -y_up[1], -y_up[2], 1});
    }
    const int view = bin.view(ibm.data(), ibm.size() * sizeof(float), 0, doc["bufferViews"]);
    doc["accessors"].push_back({{"bufferView", view},
                                {"componentType", kFloat},
                                {"count", sk.joints.size()},
                                {"type", "MAT4"}});
    skins.push_back({{"name", sk.name},
                     {"joints", sk.joints},
                     {"inverseBindMatrices", doc["accessors"].size() - 1}});
  }
  if (!skins.empty()) doc["skins"] = skins;
  doc["nodes"] = nodes;
  doc["scenes"] = {{{"nodes", roots}}};
  doc["scene"] = 0;
  doc["meshes"] = meshes;
  if (!materials.empty()) doc["materials"] = materials;
  if (!images.empty()) {
    doc["images"] = images;
    doc["textures"] = textures;
    doc["samplers"] = {
        {{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}}};
  }
  doc["buffers"] = {{{"byteLength", bin.bytes().size()}}};

  std::string text = doc.dump();
  while (text.size() % 4) text.push_back(' ');  // chunks are 4-byte aligned (sec. 4.4.3)
  std::vector<std::uint8_t> payload = bin.bytes();
  while (payload.size() % 4) payload.push_back(0);

  const auto u32 = [](std::ofstream& out, std::uint32_t v) {
    const unsigned char b[4] = {std::uint8_t(v), std::uint8_t(v >> 8), std::uint8_t(v >> 16),
                                std::uint8_t(v >> 24)};
    out.write(reinterpret_cast<const char*>(b), 4);
  };
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  const std::size_t total = 12 + 8 + text.size() + 8 + payload.size();
  if (total > std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error(path.string() + ": over 4 GiB, too large for one .glb");
  u32(out, 0x46546C67);  // "glTF"
  u32(out, 2);
  u32(out, std::uint32_t(total));
  u32(out, std::uint32_t(text.size()));
  u32(out, 0x4E4F534A);  // "JSON"
  out.write(text.data(), std::streamsize(text.size()));
  u32(out, std::uint32_t(payload.size()));
  u32(out, 0x004E4942);  // "BIN"
  out.write(reinterpret_cast<const char*>(payload.data()), std::streamsize(payload.size()));
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

std::vector<float> smooth_normals(const std::vector<float>& pos,
                                  const std::vector<std::uint32_t>& idx) {
  std::vector<double> acc(pos.size(), 0.0);
  for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
    const float* a = &pos[3 * idx[t]];
    const float* b = &pos[3 * idx[t + 1]];
    const float* c = &pos[3 * idx[t + 2]];
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    const double n[3] = {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) acc[3 * idx[t + std::size_t(k)] + std::size_t(j)] += n[j];
  }
  std::vector<float> out(pos.size());
  for (std::size_t v = 0; v + 2 < acc.size(); v += 3) {
    const double len =
        std::sqrt(acc[v] * acc[v] + acc[v + 1] * acc[v + 1] + acc[v + 2] * acc[v + 2]);
    for (int j = 0; j < 3; ++j)
      out[v + std::size_t(j)] =
          len > 0 ? float(acc[v + std::size_t(j)] / len) : (j == 2 ? 1.f : 0.f);
  }
  return out;
}

std::vector<std::uint8_t> encode_png(int width, int height, int channels,
                                     const std::vector<std::uint8_t>& pixels) {
  std::vector<std::uint8_t> out;
  const auto append = [](void* context, void* data, int size) {
    auto* bytes = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* p = static_cast<const std::uint8_t*>(data);
    bytes->insert(bytes->end(), p, p + size);
  };
  if (!stbi_write_png_to_func(append, &out, width, height, channels, pixels.data(),
                              width * channels))
    throw std::runtime_error("PNG encoding failed");
  return out;
}

}  // namespace singletrack::tools
