#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>

#include "io/number_format.hpp"
#include "io/paths.hpp"
#include "io/toml_reader.hpp"
#include "singletrack/error.hpp"
#include "singletrack/limits.hpp"
#include "singletrack/png_image.hpp"
#include "singletrack/surfaces.hpp"
#include "singletrack/track.hpp"

namespace singletrack {

namespace fs = std::filesystem;

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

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

BoxObstacle read_obstacle(const io::TableReader& t, const SurfaceTable& surfaces) {
  BoxObstacle o;
  o.name = t.string_or("name", "");
  const std::string shape = t.string_or("shape", "box");
  if (shape != "box") t.fail("shape", "unknown obstacle shape '" + shape + "' (known: box)");
  const auto c = t.numbers("center", 3,
                           io::between(-limits::kMaxAbsHeightM * 10, limits::kMaxAbsHeightM * 10));
  const auto s = t.numbers("size", 3, {0.0, 10000.0, true});
  o.center = {c[0], c[1], c[2]};
  o.half_extents = {s[0] / 2, s[1] / 2, s[2] / 2};
  o.yaw_rad = t.number_or("yaw_deg", 0.0, io::between(-360.0, 360.0)) * kDegToRad;
  const std::string surface = t.string_or("surface", "concrete");
  const Surface* sp = surfaces.find(surface);
  if (!sp) t.fail("surface", "unknown surface '" + surface + "'");
  o.surface = sp->id;
  t.finish();
  return o;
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

  const auto start = root.required_table("start");
  track.start.x = start.number("x", io::between(-1e7, 1e7));
  track.start.y = start.number("y", io::between(-1e7, 1e7));
  track.start.heading_rad = start.number("heading_deg", io::between(-360.0, 360.0)) * kDegToRad;
  start.finish();
  if (!track.heightmap.contains(track.start.x, track.start.y))
    start.fail("x", "start point lies outside the heightmap");

  for (const auto& o : root.array_of_tables("obstacle"))
    track.obstacles.push_back(read_obstacle(o, surfaces));
  for (const auto& c : root.array_of_tables("checkpoint")) {
    StartPose pose;
    pose.x = c.number("x", io::between(-1e7, 1e7));
    pose.y = c.number("y", io::between(-1e7, 1e7));
    pose.heading_rad = c.number("heading_deg", io::between(-360.0, 360.0)) * kDegToRad;
    c.finish();
    if (!track.heightmap.contains(pose.x, pose.y))
      c.fail("x", "checkpoint lies outside the heightmap");
    track.checkpoints.push_back(pose);
  }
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
    << "name = \"" << track.name << "\"\n\n"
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
    << "z_scale = " << io::toml_float(q.z_scale) << "     # m per PNG step\n\n";
  if (options.write_surfaces)
    t << "[surfaces]\npng = \"surfaces.png\"       # 8-bit surface ids, content/surfaces.toml\n\n";
  t << "[start]\n"
    << "x = " << io::toml_float(track.start.x) << "\n"
    << "y = " << io::toml_float(track.start.y) << "\n"
    << "heading_deg = " << io::toml_float(track.start.heading_rad / kDegToRad) << "\n";
  for (const auto& c : track.checkpoints)
    t << "\n[[checkpoint]]\nx = " << io::toml_float(c.x) << "\ny = " << io::toml_float(c.y)
      << "\nheading_deg = " << io::toml_float(c.heading_rad / kDegToRad) << "\n";
  for (const auto& o : track.obstacles) {
    t << "\n[[obstacle]]\nname = \"" << o.name << "\"\nshape = \"box\"\n"
      << "center = [" << io::toml_float(o.center.x) << ", " << io::toml_float(o.center.y) << ", "
      << io::toml_float(o.center.z) << "]\n"
      << "size = [" << io::toml_float(2 * o.half_extents.x) << ", "
      << io::toml_float(2 * o.half_extents.y) << ", " << io::toml_float(2 * o.half_extents.z)
      << "]\n"
      << "yaw_deg = " << io::toml_float(o.yaw_rad / kDegToRad) << "\n"
      << "surface = \"" << SurfaceTable::standard().by_id(o.surface).name << "\"\n";
  }
  if (!t) throw std::runtime_error((folder / "track.toml").string() + ": cannot write");
  return q;
}

}  // namespace singletrack
