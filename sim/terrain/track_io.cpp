// track.toml: loading a track folder (heightmap, surfaces, obstacles as boxes or meshes,
// centerline, holes) and saving one. Over 400 lines because every key is validated with its own
// message and the saver writes the same keys back; splitting load from save would separate the
// two halves of one format.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <numbers>
#include <set>

#include "io/paths.hpp"
#include "singletrack/angles.hpp"
#include "singletrack/error.hpp"
#include "singletrack/limits.hpp"
#include "singletrack/mesh_export.hpp"
#include "singletrack/mesh_import.hpp"
#include "singletrack/number_format.hpp"
#include "singletrack/png_image.hpp"
#include "singletrack/surfaces.hpp"
#include "singletrack/text_format.hpp"
#include "singletrack/toml_reader.hpp"
#include "singletrack/track.hpp"

namespace singletrack {

namespace fs = std::filesystem;

namespace {

constexpr std::uint16_t kHolePixel = 255;  // holes.png: 255 where there is no surface, else 0

// A distance for a message, to the millimetre.
std::string metres(double v) {
  return io::format_double(std::round(v * 1000) / 1000);
}

std::string vec3(const Vec3d& v) {
  std::string s = "[";  // appended, not "[" + ...: GCC 12 warns falsely (-Wrestrict) on that
  s.append(io::toml_float(v.x)).append(", ").append(io::toml_float(v.y)).append(", ");
  return s.append(io::toml_float(v.z)).append("]");
}

void load_f32_heights(const fs::path& path, Heightmap& hm, const std::string& file,
                      const std::string& key) {
  const std::uintmax_t expected = std::uintmax_t(hm.width()) * std::uintmax_t(hm.height()) * 4u;
  const std::string bytes = io::read_file_bytes(path, limits::kMaxFloatFileBytes, file, key);
  if (bytes.size() != expected)
    throw InputError(file, key,
                     path.filename().string() + " has " + std::to_string(bytes.size()) +
                         " bytes, expected width*height*4 = " + std::to_string(expected));
  auto& heights = hm.samples();
  for (std::size_t i = 0; i < heights.size(); ++i) {
    // Little-endian float32, assembled byte by byte so the host's byte order does not matter.
    std::uint32_t bits = 0;
    for (int b = 3; b >= 0; --b)
      bits = (bits << 8) | static_cast<unsigned char>(bytes[i * 4 + std::size_t(b)]);
    float z;
    std::memcpy(&z, &bits, 4);
    if (!std::isfinite(z) || std::fabs(z) > limits::kMaxAbsHeightM)
      throw InputError(file, key,
                       path.filename().string() + ": sample " + std::to_string(i) +
                           " (byte offset " + std::to_string(i * 4) +
                           ") is not a sane height: " + std::to_string(z));
    heights[i] = z;
  }
}

// Obstacle meshes already loaded while reading one track.toml: forty trees share one file.
using MeshCache = std::map<std::string, std::shared_ptr<const TriangleMesh>>;

std::shared_ptr<const TriangleMesh> load_obstacle_mesh(const fs::path& path, MeshCache& cache,
                                                       const std::string& file,
                                                       const std::string& key) {
  const std::string id = path.lexically_normal().string();
  if (auto it = cache.find(id); it != cache.end()) return it->second;
  const ImportedScene scene = import_mesh_file(path, UpAxis::file, file, key);
  // One obstacle is one rigid thing: every node of the file, in the file's own frame.
  auto mesh = std::make_shared<TriangleMesh>();
  for (const MeshInstance& inst : scene.instances) {
    const ImportedMesh& m = scene.meshes[inst.mesh];
    const auto base = static_cast<std::uint32_t>(mesh->vertices.size() / 3);
    for (std::size_t v = 0; v < m.vertices.size(); v += 3) {
      const auto p = apply(inst.to_world, &m.vertices[v]);
      mesh->vertices.insert(mesh->vertices.end(), {float(p[0]), float(p[1]), float(p[2])});
    }
    for (std::uint32_t i : m.indices) mesh->indices.push_back(base + i);
  }
  cache.emplace(id, mesh);
  return mesh;
}

Obstacle read_obstacle(const io::TableReader& t, const SurfaceTable& surfaces,
                       const fs::path& folder, MeshCache& cache) {
  constexpr double kMaxPosition = limits::kMaxAbsHeightM * 10;
  Obstacle o;
  o.name = t.string_or("name", "");
  const std::string shape = t.string_or("shape", "box");
  if (shape == "box") {
    const auto c = t.numbers("center", 3, io::between(-kMaxPosition, kMaxPosition));
    const auto s = t.numbers("size", 3, {0.0, 10000.0, true});
    o.position = {c[0], c[1], c[2]};
    o.half_extents = {s[0] / 2, s[1] / 2, s[2] / 2};
  } else if (shape == "mesh") {
    o.shape = ObstacleShape::mesh;
    o.mesh_file = t.string("mesh");
    const fs::path path = io::resolve_inside(folder, o.mesh_file, t.file(), t.key_path("mesh"));
    o.mesh = load_obstacle_mesh(path, cache, t.file(), t.key_path("mesh"));
    const auto p = t.numbers("position", 3, io::between(-kMaxPosition, kMaxPosition));
    o.position = {p[0], p[1], p[2]};
    if (t.has("scale")) {
      const auto sc = t.numbers("scale", 3, io::between(-1000.0, 1000.0));
      for (double v : sc)
        if (std::fabs(v) < 1e-6) t.fail("scale", "a scale of zero flattens the obstacle");
      o.scale = {sc[0], sc[1], sc[2]};
    }
  } else {
    t.fail("shape", "unknown obstacle shape '" + shape + "' (known: box, mesh)");
  }
  o.yaw_rad = t.number_or("yaw_deg", 0.0, io::between(-360.0, 360.0)) * kRadPerDeg;
  o.pitch_rad = t.number_or("pitch_deg", 0.0, io::between(-360.0, 360.0)) * kRadPerDeg;
  o.roll_rad = t.number_or("roll_deg", 0.0, io::between(-360.0, 360.0)) * kRadPerDeg;
  const std::string surface = t.string_or("surface", "concrete");
  const Surface* sp = surfaces.find(surface);
  if (!sp) t.fail("surface", "unknown surface '" + surface + "'");
  o.surface = sp->id;
  t.finish();
  return o;
}

// centerline.csv: one `x,y,z` row per point (metres), an optional header line, '#' comments.
std::vector<Vec3d> load_centerline(const fs::path& path, bool closed, const std::string& file,
                                   const std::string& key) {
  const std::string text = io::read_file_bytes(path, limits::kMaxTextFileBytes * 16, file, key);
  const std::string name = path.filename().string();
  std::vector<Vec3d> points;
  std::size_t line_no = 0, pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (points.empty() && line_no == 1 && line.find_first_of("0123456789") == std::string::npos)
      continue;  // a header such as "x,y,z"
    const std::string where = name + " line " + std::to_string(line_no);
    double v[3];
    std::size_t at = 0;
    for (int k = 0; k < 3; ++k) {
      const std::size_t comma = k < 2 ? line.find(',', at) : line.size();
      if (comma == std::string::npos)
        throw InputError(file, key, where + ": expected three numbers x,y,z");
      const std::string field = line.substr(at, comma - at);
      char* stop = nullptr;
      v[k] = std::strtod(field.c_str(), &stop);
      if (field.empty() || stop == field.c_str() || *stop != '\0' || !std::isfinite(v[k]) ||
          std::fabs(v[k]) > 1e7)
        throw InputError(file, key, where + ": '" + field + "' is not a finite number");
      at = comma + 1;
    }
    if (points.size() >= limits::kMaxCenterlinePoints)
      throw InputError(
          file, key,
          name + ": more than " + std::to_string(limits::kMaxCenterlinePoints) + " points");
    const Vec3d p{v[0], v[1], v[2]};
    if (!points.empty()) {
      const Vec3d& q = points.back();
      const double gap = std::hypot(p.x - q.x, p.y - q.y, p.z - q.z);
      if (gap > limits::kMaxCenterlineSpacingM)
        throw InputError(file, key,
                         where + ": " + metres(gap) + " m from the previous point (at most " +
                             metres(limits::kMaxCenterlineSpacingM) + " m)");
    }
    points.push_back(p);
  }
  if (points.size() < 2) throw InputError(file, key, name + ": fewer than two points");
  if (closed) {
    const Vec3d &a = points.front(), &b = points.back();
    if (std::hypot(a.x - b.x, a.y - b.y, a.z - b.z) > limits::kMaxCenterlineSpacingM)
      throw InputError(file, key,
                       name + ": a closed centerline must end within " +
                           metres(limits::kMaxCenterlineSpacingM) + " m of its start");
  }
  return points;
}

// The keys that place things on a track (start, checkpoints, obstacles, centerline, render
// mesh): shared by track.toml and the layout files the content generators hand to
// heightmap_bake.
void read_layout(const io::TableReader& root, const fs::path& folder, Track& track) {
  const std::string& file = root.file();
  const SurfaceTable& surfaces = SurfaceTable::standard();
  const auto pose = [](const io::TableReader& t) {
    StartPose p;
    p.x = t.number("x", io::between(-1e7, 1e7));
    p.y = t.number("y", io::between(-1e7, 1e7));
    p.heading_rad = t.number("heading_deg", io::between(-360.0, 360.0)) * kRadPerDeg;
    t.finish();
    return p;
  };
  track.start = pose(root.required_table("start"));
  for (const auto& c : root.array_of_tables("checkpoint")) track.checkpoints.push_back(pose(c));
  MeshCache meshes;
  const auto obstacles = root.array_of_tables("obstacle");
  if (obstacles.size() > limits::kMaxObstacles)
    root.fail("obstacle", "more than " + std::to_string(limits::kMaxObstacles) + " obstacles");
  for (const auto& o : obstacles)
    track.obstacles.push_back(read_obstacle(o, surfaces, folder, meshes));
  if (root.has("mesh")) {
    track.mesh_file = root.string("mesh");
    const fs::path mesh = io::resolve_inside(folder, track.mesh_file, file, "mesh");
    if (!fs::is_regular_file(mesh)) root.fail("mesh", "no such file: " + mesh.string());
  }
  if (root.has("centerline")) {
    track.centerline_file = root.string("centerline");
    track.centerline_closed = root.boolean_or("centerline_closed", false);
    track.centerline =
        load_centerline(io::resolve_inside(folder, track.centerline_file, file, "centerline"),
                        track.centerline_closed, file, "centerline");
  }
}

void write_centerline(const fs::path& path, const std::vector<Vec3d>& points) {
  std::ofstream out(path, std::ios::trunc);
  out << "x,y,z\n";
  for (const Vec3d& p : points)
    out << io::toml_float(p.x) << ',' << io::toml_float(p.y) << ',' << io::toml_float(p.z) << '\n';
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

}  // namespace

Track load_track_folder(const fs::path& folder) {
  const fs::path toml_path = folder / "track.toml";
  const std::string file = toml_path.string();
  const toml::table doc = io::parse_toml_file(toml_path);
  io::TableReader root(doc, file);
  const SurfaceTable& surfaces = SurfaceTable::standard();

  Track track;
  track.source = folder.string();
  track.name = root.string("name");

  const auto hm = root.required_table("heightmap");
  const int width = static_cast<int>(hm.integer("width", 2, limits::kMaxHeightmapSide));
  const int height = static_cast<int>(hm.integer("height", 2, limits::kMaxHeightmapSide));
  if (std::int64_t{width} * height > limits::kMaxHeightmapSamples)
    hm.fail("width",
            "width*height exceeds " + std::to_string(limits::kMaxHeightmapSamples) + " samples");
  const double cell = hm.number("cell_m", {0.0, 1000.0, true});
  const auto origin = hm.numbers("origin", 2, io::between(-1e7, 1e7));
  track.quantisation.z_offset =
      hm.number("z_offset", io::between(-limits::kMaxAbsHeightM, limits::kMaxAbsHeightM));
  track.quantisation.z_scale = hm.number("z_scale", {0.0, 1.0, true});
  track.heightmap = Heightmap(width, height, cell, origin[0], origin[1]);

  const fs::path png_path = io::resolve_inside(folder, hm.string("png"), file, hm.key_path("png"));
  const GrayImage png = read_gray_png(png_path, 16, file, hm.key_path("png"));
  if (png.width != width || png.height != height)
    hm.fail("png", png_path.filename().string() + " is " + std::to_string(png.width) + "x" +
                       std::to_string(png.height) + ", track.toml says " + std::to_string(width) +
                       "x" + std::to_string(height));
  if (hm.has("f32")) {
    load_f32_heights(io::resolve_inside(folder, hm.string("f32"), file, hm.key_path("f32")),
                     track.heightmap, file, hm.key_path("f32"));
  } else {
    const double top = track.quantisation.z_offset + track.quantisation.z_scale * 65535.0;
    if (std::fabs(top) > limits::kMaxAbsHeightM)
      hm.fail("z_scale", "heights would exceed the height limit");
    auto& heights = track.heightmap.samples();
    for (std::size_t i = 0; i < heights.size(); ++i)
      heights[i] = static_cast<float>(track.quantisation.z_offset +
                                      track.quantisation.z_scale * png.pixels[i]);
  }
  if (hm.has("holes")) {
    const fs::path hp = io::resolve_inside(folder, hm.string("holes"), file, hm.key_path("holes"));
    const GrayImage mask = read_gray_png(hp, 8, file, hm.key_path("holes"));
    if (mask.width != width || mask.height != height)
      hm.fail("holes", hp.filename().string() + " is " + std::to_string(mask.width) + "x" +
                           std::to_string(mask.height) + ", the heightmap is " +
                           std::to_string(width) + "x" + std::to_string(height));
    track.holes.resize(mask.pixels.size());
    for (std::size_t i = 0; i < mask.pixels.size(); ++i) {
      if (mask.pixels[i] != 0 && mask.pixels[i] != kHolePixel)
        hm.fail("holes", hp.filename().string() + ": pixel (" +
                             std::to_string(i % std::size_t(width)) + ", " +
                             std::to_string(i / std::size_t(width)) + ") is " +
                             std::to_string(mask.pixels[i]) + ", expected 0 or 255");
      track.holes[i] = mask.pixels[i] ? 1 : 0;
    }
  }
  hm.finish();

  std::uint8_t default_surface = surfaces.find("asphalt_dry")->id;
  if (auto st = root.table("surfaces")) {
    if (st->has("default")) {
      const std::string name = st->string("default");
      const Surface* s = surfaces.find(name);
      if (!s) st->fail("default", "unknown surface '" + name + "'");
      default_surface = s->id;
    }
    std::fill(track.heightmap.surfaces().begin(), track.heightmap.surfaces().end(),
              default_surface);
    if (st->has("png")) {
      const fs::path sp = io::resolve_inside(folder, st->string("png"), file, st->key_path("png"));
      const GrayImage ids = read_gray_png(sp, 8, file, st->key_path("png"));
      if (ids.width != width || ids.height != height)
        st->fail("png", sp.filename().string() + " is " + std::to_string(ids.width) + "x" +
                            std::to_string(ids.height) + ", the heightmap is " +
                            std::to_string(width) + "x" + std::to_string(height));
      for (std::size_t i = 0; i < ids.pixels.size(); ++i) {
        const auto id = static_cast<std::uint8_t>(ids.pixels[i]);
        if (!surfaces.has(id))
          st->fail("png", sp.filename().string() + ": pixel (" +
                              std::to_string(i % std::size_t(width)) + ", " +
                              std::to_string(i / std::size_t(width)) + ") has unknown surface id " +
                              std::to_string(id));
        track.heightmap.surfaces()[i] = id;
      }
    }
    st->finish();
  } else {
    std::fill(track.heightmap.surfaces().begin(), track.heightmap.surfaces().end(),
              default_surface);
  }

  read_layout(root, folder, track);
  const auto inside = [&](const StartPose& p) { return track.heightmap.contains(p.x, p.y); };
  if (!inside(track.start)) root.fail("start.x", "start point lies outside the heightmap");
  for (std::size_t i = 0; i < track.checkpoints.size(); ++i)
    if (!inside(track.checkpoints[i]))
      root.fail("checkpoint[" + std::to_string(i) + "].x", "checkpoint lies outside the heightmap");
  root.finish();
  return track;
}

Track load_track_layout(const fs::path& path) {
  const std::string file = path.string();
  const toml::table doc = io::parse_toml_file(path);
  io::TableReader root(doc, file);
  Track track;
  track.source = file;
  track.name = root.string("name");
  read_layout(root, path.parent_path(), track);
  root.accept("bake");  // heightmap_bake's own settings, read by it
  root.finish();
  return track;
}

HeightQuantisation save_track_folder(const Track& track, const fs::path& folder,
                                     const SaveOptions& options) {
  fs::create_directories(folder);
  const Heightmap& hm = track.heightmap;
  HeightQuantisation q = track.quantisation;
  if (options.fit_quantisation) {
    const double lo = hm.min_height(), hi = hm.max_height();
    q.z_offset = lo;
    q.z_scale = hi > lo ? (hi - lo) / 65535.0 : 0.001;
  }
  GrayImage png;
  png.width = hm.width();
  png.height = hm.height();
  png.bit_depth = 16;
  png.pixels.resize(hm.samples().size());
  for (std::size_t i = 0; i < png.pixels.size(); ++i) {
    const double v = std::round((hm.samples()[i] - q.z_offset) / q.z_scale);
    png.pixels[i] = static_cast<std::uint16_t>(std::clamp(v, 0.0, 65535.0));
  }
  write_gray_png(folder / "heightmap.png", png);

  if (options.write_f32) {
    std::string bytes(hm.samples().size() * 4, '\0');
    for (std::size_t i = 0; i < hm.samples().size(); ++i) {
      std::uint32_t bits;
      std::memcpy(&bits, &hm.samples()[i], 4);
      for (int b = 0; b < 4; ++b)
        bytes[i * 4 + std::size_t(b)] = static_cast<char>((bits >> (8 * b)) & 0xffu);
    }
    std::ofstream out(folder / "heightmap.f32", std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error((folder / "heightmap.f32").string() + ": cannot write");
  }
  if (options.write_surfaces) {
    GrayImage ids;
    ids.width = hm.width();
    ids.height = hm.height();
    ids.bit_depth = 8;
    ids.pixels.assign(hm.surfaces().begin(), hm.surfaces().end());
    write_gray_png(folder / "surfaces.png", ids);
  }

  std::ofstream t(folder / "track.toml", std::ios::trunc);
  t << "# Track written by Singletrack. Heights: z = z_offset + z_scale * png_value (metres);\n"
    << "# the 16-bit quantisation step is z_scale.\n"
    << "name = " << io::toml_string(track.name) << "\n";
  if (!track.mesh_file.empty())
    t << "mesh = " << io::toml_string(track.mesh_file) << "  # render mesh\n";
  if (!track.centerline.empty()) {
    const std::string cl = track.centerline_file.empty() ? "centerline.csv" : track.centerline_file;
    write_centerline(io::resolve_inside(folder, cl, (folder / "track.toml").string(), "centerline"),
                     track.centerline);
    t << "centerline = " << io::toml_string(cl) << "  # x,y,z rows along the riding line, m\n"
      << "centerline_closed = " << (track.centerline_closed ? "true" : "false")
      << "  # true: a loop (laps)\n";
  }
  t << "\n"
    << "[heightmap]\n"
    << "png = \"heightmap.png\"      # 16-bit grayscale; row r holds y = origin[1] + r*cell_m\n";
  if (options.write_f32)
    t << "f32 = \"heightmap.f32\"      # exact heights, little-endian float32, row-major by y\n";
  t << "width = " << hm.width() << "               # samples along x\n"
    << "height = " << hm.height() << "              # samples along y\n"
    << "cell_m = " << io::toml_float(hm.cell_m()) << "          # sample spacing, m\n"
    << "origin = [" << io::toml_float(hm.origin_x()) << ", " << io::toml_float(hm.origin_y())
    << "]  # world x, y of sample (0, 0), m\n"
    << "z_offset = " << io::toml_float(q.z_offset) << "    # m\n"
    << "z_scale = " << io::toml_float(q.z_scale) << "     # m per PNG step\n";
  if (!track.holes.empty()) {
    if (track.holes.size() != hm.samples().size())
      throw std::runtime_error("track '" + track.name + "': hole mask does not match the grid");
    GrayImage mask;
    mask.width = hm.width();
    mask.height = hm.height();
    mask.bit_depth = 8;
    mask.pixels.resize(track.holes.size());
    for (std::size_t i = 0; i < mask.pixels.size(); ++i)
      mask.pixels[i] = track.holes[i] ? kHolePixel : 0;
    write_gray_png(folder / "holes.png", mask);
    t << "holes = \"holes.png\"         # 255 where the baked mesh had no surface\n";
  }
  t << "\n";
  if (options.write_surfaces)
    t << "[surfaces]\npng = \"surfaces.png\"       # 8-bit surface ids, content/surfaces.toml\n\n";
  t << "[start]\n"
    << "x = " << io::toml_float(track.start.x) << "\n"
    << "y = " << io::toml_float(track.start.y) << "\n"
    << "heading_deg = " << io::toml_float(track.start.heading_rad / kRadPerDeg) << "\n";
  for (const auto& c : track.checkpoints)
    t << "\n[[checkpoint]]\nx = " << io::toml_float(c.x) << "\ny = " << io::toml_float(c.y)
      << "\nheading_deg = " << io::toml_float(c.heading_rad / kRadPerDeg) << "\n";
  std::set<std::string> written_meshes;
  for (const auto& o : track.obstacles) {
    t << "\n[[obstacle]]\nname = " << io::toml_string(o.name) << "\n";
    if (o.shape == ObstacleShape::box) {
      t << "shape = \"box\"\n"
        << "center = " << vec3(o.position) << "  # m\n"
        << "size = " << vec3({2 * o.half_extents.x, 2 * o.half_extents.y, 2 * o.half_extents.z})
        << "  # m\n";
    } else {
      // The mesh goes along as OBJ (z up, metres) so the folder stands on its own.
      fs::path rel = fs::path(o.mesh_file.empty() ? "obstacles/" + o.name + ".obj" : o.mesh_file);
      rel.replace_extension(".obj");
      if (written_meshes.insert(rel.string()).second && o.mesh) {
        const fs::path out = io::resolve_inside(folder, rel.string(),
                                                (folder / "track.toml").string(), "obstacle.mesh");
        fs::create_directories(out.parent_path());
        write_obj(out, *o.mesh);
      }
      t << "shape = \"mesh\"\nmesh = " << io::toml_string(rel.generic_string()) << "\n"
        << "position = " << vec3(o.position) << "  # m\n"
        << "scale = " << vec3(o.scale) << "\n";
    }
    t << "yaw_deg = " << io::toml_float(o.yaw_rad / kRadPerDeg) << "\n";
    if (o.pitch_rad != 0.0) t << "pitch_deg = " << io::toml_float(o.pitch_rad / kRadPerDeg) << "\n";
    if (o.roll_rad != 0.0) t << "roll_deg = " << io::toml_float(o.roll_rad / kRadPerDeg) << "\n";
    t << "surface = " << io::toml_string(SurfaceTable::standard().by_id(o.surface).name) << "\n";
  }
  if (!t) throw std::runtime_error((folder / "track.toml").string() + ": cannot write");
  return q;
}

}  // namespace singletrack
