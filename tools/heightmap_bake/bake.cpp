#include "bake.hpp"

#include <embree3/rtcore.h>
#include <xmmintrin.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <numbers>
#include <thread>

#include "singletrack/error.hpp"
#include "singletrack/limits.hpp"
#include "singletrack/surfaces.hpp"

namespace singletrack::bake {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Embree wants denormals flushed in every thread that traces (Embree 3 manual, "Performance
// Recommendations"): set for the scope, restored after.
class FlushDenormals {
 public:
  FlushDenormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040); }  // FTZ | DAZ
  ~FlushDenormals() { _mm_setcsr(saved_); }

 private:
  unsigned saved_;
};

struct EmbreeDevice {
  explicit EmbreeDevice(int threads) {
    const std::string config = "threads=" + std::to_string(std::max(1, threads));
    device = rtcNewDevice(config.c_str());
    if (!device) throw std::runtime_error("Embree: cannot create a device");
  }
  ~EmbreeDevice() { rtcReleaseDevice(device); }
  RTCDevice device;
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string file_safe(const std::string& s) {
  std::string out;
  for (unsigned char c : s) out += std::isalnum(c) || c == '-' || c == '_' ? char(c) : '_';
  return out.empty() ? "mesh" : out.substr(0, 64);
}

// world = T * R * S with R = Rz(yaw) Ry(pitch) Rx(roll): the obstacle's placement from a node
// transform (no shear: glTF node transforms are TRS by the spec; others are assumed so).
void decompose(const Transform& m, Obstacle& o) {
  double col[3][3];
  double s[3];
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) col[c][r] = m[std::size_t(4 * r + c)];
    s[c] = std::sqrt(col[c][0] * col[c][0] + col[c][1] * col[c][1] + col[c][2] * col[c][2]);
  }
  const double det = col[0][0] * (col[1][1] * col[2][2] - col[2][1] * col[1][2]) -
                     col[1][0] * (col[0][1] * col[2][2] - col[2][1] * col[0][2]) +
                     col[2][0] * (col[0][1] * col[1][2] - col[1][1] * col[0][2]);
  if (det < 0) s[0] = -s[0];  // a mirror: carried by the scale
  double r[3][3];             // r[row][col]
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) r[k][c] = s[c] != 0 ? col[c][k] / s[c] : (k == c ? 1 : 0);
  o.position = {m[3], m[7], m[11]};
  o.scale = {s[0], s[1], s[2]};
  o.pitch_rad = std::asin(std::clamp(-r[2][0], -1.0, 1.0));
  o.yaw_rad = std::atan2(r[1][0], r[0][0]);
  o.roll_rad = std::atan2(r[2][1], r[2][2]);
}

// Heights for cells no ray hit: those of the nearest hit cell (breadth first, 4-neighbours), so
// the physics sees no cliff at a hole's edge; the hole mask says where they are.
void fill_holes(Heightmap& hm, const std::vector<std::uint8_t>& holes) {
  const int w = hm.width(), h = hm.height();
  std::vector<std::uint8_t> done(holes.size());
  std::deque<std::pair<int, int>> queue;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      if (!holes[std::size_t(r) * std::size_t(w) + std::size_t(c)]) {
        done[std::size_t(r) * std::size_t(w) + std::size_t(c)] = 1;
        queue.emplace_back(c, r);
      }
  while (!queue.empty()) {
    const auto [c, r] = queue.front();
    queue.pop_front();
    const int dc[4] = {1, -1, 0, 0}, dr[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int nc = c + dc[k], nr = r + dr[k];
      if (nc < 0 || nr < 0 || nc >= w || nr >= h) continue;
      const std::size_t i = std::size_t(nr) * std::size_t(w) + std::size_t(nc);
      if (done[i]) continue;
      done[i] = 1;
      hm.set_sample(nc, nr, hm.sample(c, r));
      hm.set_surface(nc, nr, hm.surface(c, r));
      queue.emplace_back(nc, nr);
    }
  }
}

}  // namespace

bool is_obstacle_node(const std::string& node_name, const std::string& prefix) {
  return !prefix.empty() && lower(node_name).rfind(lower(prefix), 0) == 0;
}

BakeResult bake(const ImportedScene& scene, const BakeOptions& opt, const std::string& source) {
  BakeResult result;
  Track& track = result.track;
  const SurfaceTable& surfaces = SurfaceTable::standard();

  // Materials -> surfaces, warning once per unknown name.
  std::map<std::string, std::uint8_t> material_surface;
  const auto surface_of = [&](const ImportedMesh& mesh) {
    const std::string& name = mesh.material.empty() ? mesh.name : mesh.material;
    if (auto it = material_surface.find(name); it != material_surface.end()) return it->second;
    const MaterialRule* rule = opt.rules.match(name);
    const std::uint8_t id = rule ? rule->surface : opt.rules.default_surface();
    if (!rule)
      result.warnings.push_back("material '" + name + "' matches no rule: surface '" +
                                surfaces.by_id(id).name + "'");
    material_surface.emplace(name, id);
    return id;
  };

  // Obstacles: one per (node, mesh), the mesh written once however often it is placed.
  std::map<std::size_t, std::shared_ptr<const TriangleMesh>> obstacle_meshes;
  std::vector<const MeshInstance*> ground;
  // A node holding several meshes (one per material: a tree's trunk and crown) gives one
  // obstacle per mesh, named node/mesh.
  std::map<std::string, int> meshes_per_node;
  for (const MeshInstance& inst : scene.instances) ++meshes_per_node[inst.node_name];
  for (const MeshInstance& inst : scene.instances) {
    const ImportedMesh& mesh = scene.meshes[inst.mesh];
    if (!is_obstacle_node(inst.node_name, opt.obstacle_prefix)) {
      ground.push_back(&inst);
      result.stats.ground_triangles += mesh.triangle_count();
      continue;
    }
    auto& local = obstacle_meshes[inst.mesh];
    if (!local) local = std::make_shared<TriangleMesh>(TriangleMesh{mesh.vertices, mesh.indices});
    Obstacle o;
    o.name =
        meshes_per_node[inst.node_name] > 1 ? inst.node_name + "/" + mesh.name : inst.node_name;
    o.shape = ObstacleShape::mesh;
    o.mesh = local;
    o.mesh_file = "obstacles/" + std::to_string(inst.mesh) + "_" + file_safe(mesh.name) + ".obj";
    decompose(inst.to_world, o);
    o.surface = surface_of(mesh);
    track.obstacles.push_back(std::move(o));
    result.stats.obstacle_triangles += mesh.triangle_count();
  }
  if (result.stats.ground_triangles == 0)
    throw InputError(source, "", "no ground triangles (every node is an obstacle?)");

  // The grid.
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const MeshInstance* inst : ground) {
    const ImportedMesh& mesh = scene.meshes[inst->mesh];
    for (std::size_t v = 0; v < mesh.vertices.size(); v += 3) {
      const auto p = apply(inst->to_world, &mesh.vertices[v]);
      for (int k = 0; k < 3; ++k)
        lo[k] = std::min(lo[k], p[std::size_t(k)]), hi[k] = std::max(hi[k], p[std::size_t(k)]);
    }
  }
  std::array<double, 4> b = opt.bounds.value_or(std::array<double, 4>{lo[0], lo[1], hi[0], hi[1]});
  for (double v : b)
    if (!std::isfinite(v)) throw InputError(source, "bounds", "not finite");
  if (!(b[2] > b[0]) || !(b[3] > b[1]))
    throw InputError(source, "bounds",
                     "degenerate: x1 must exceed x0 and y1 exceed y0 (the mesh may be flat in "
                     "x or y)");
  double cell = opt.cell_m;
  if (cell <= 0) {
    if (opt.resolution < 2)
      throw InputError(source, "resolution", "give a cell size or a resolution >= 2");
    cell = std::max(b[2] - b[0], b[3] - b[1]) / (opt.resolution - 1);
  }
  if (!std::isfinite(cell) || cell <= 0) throw InputError(source, "cell", "must be positive");
  const double wd = std::floor((b[2] - b[0]) / cell + 1e-6) + 1;
  const double ht = std::floor((b[3] - b[1]) / cell + 1e-6) + 1;
  if (wd > limits::kMaxHeightmapSide || ht > limits::kMaxHeightmapSide ||
      wd * ht > double(limits::kMaxHeightmapSamples))
    throw InputError(source, "cell",
                     "a " + std::to_string(std::int64_t(wd)) + " x " +
                         std::to_string(std::int64_t(ht)) + " grid exceeds the limits (" +
                         std::to_string(limits::kMaxHeightmapSide) + " a side, " +
                         std::to_string(limits::kMaxHeightmapSamples) + " samples)");
  const int width = std::max(2, int(wd)), height = std::max(2, int(ht));
  track.heightmap = Heightmap(width, height, cell, b[0], b[1]);
  track.start = {b[0] + 0.5 * (width - 1) * cell, b[1] + 0.5 * (height - 1) * cell, 0.0};

  // The Embree scene: one geometry per ground instance, in world coordinates.
  const auto t_build = Clock::now();
  EmbreeDevice device(opt.threads);
  RTCScene rtc = rtcNewScene(device.device);
  // Grid rays run exactly along shared triangle edges wherever the mesh is a grid itself: the
  // robust (watertight) intersector leaves no cracks there.
  rtcSetSceneFlags(rtc, RTC_SCENE_FLAG_ROBUST);
  const RTCBuildQuality quality = opt.quality == BakeOptions::Quality::low ? RTC_BUILD_QUALITY_LOW
                                  : opt.quality == BakeOptions::Quality::high
                                      ? RTC_BUILD_QUALITY_HIGH
                                      : RTC_BUILD_QUALITY_MEDIUM;
  rtcSetSceneBuildQuality(rtc, quality);
  std::vector<std::uint8_t> geometry_surface;
  struct Triangles {
    const float* vertices = nullptr;
    const unsigned* indices = nullptr;
  };
  std::vector<Triangles> geometry_triangles;
  for (const MeshInstance* inst : ground) {
    const ImportedMesh& mesh = scene.meshes[inst->mesh];
    if (mesh.triangle_count() == 0) continue;
    RTCGeometry g = rtcNewGeometry(device.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(g, quality);
    const std::size_t nv = mesh.vertices.size() / 3;
    auto* v = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 12, nv));
    for (std::size_t i = 0; i < nv; ++i) {
      const auto p = apply(inst->to_world, &mesh.vertices[3 * i]);
      v[3 * i] = float(p[0]), v[3 * i + 1] = float(p[1]), v[3 * i + 2] = float(p[2]);
    }
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12, mesh.triangle_count()));
    std::copy(mesh.indices.begin(), mesh.indices.end(), idx);
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(rtc, g);
    rtcReleaseGeometry(g);
    if (geometry_surface.size() <= id) {
      geometry_surface.resize(id + 1);
      geometry_triangles.resize(id + 1);
    }
    geometry_surface[id] = surface_of(mesh);
    geometry_triangles[id] = {v, idx};
  }
  rtcCommitScene(rtc);
  result.stats.build_s = seconds_since(t_build);

  // Rays: straight down from above everything (highest hit), or up from below (lowest).
  const bool down = opt.pick == Pick::highest;
  const float z_start = float(down ? hi[2] + 1.0 : lo[2] - 1.0);
  const float span = float(hi[2] - lo[2] + 2.0);
  std::vector<std::uint8_t> hit(std::size_t(width) * std::size_t(height), 0);
  Heightmap& hm = track.heightmap;
  // A sample on the very edge of the mesh (the default bounds put the outermost rows there)
  // would graze the boundary triangle and could miss it: such samples move a hair inside.
  // "A hair": well above float rounding at these coordinates, far below a cell.
  const double extent =
      std::max({std::fabs(lo[0]), std::fabs(lo[1]), std::fabs(hi[0]), std::fabs(hi[1])});
  const double edge = 1e-4 * cell + 1e-6 * extent;
  const auto inward = [edge](double v, double low, double high) {
    if (v >= low - edge && v < low + edge) return low + edge;
    if (v <= high + edge && v > high - edge) return high - edge;
    return v;
  };
  // The height at (x, y) on the plane of the triangle a ray hit, in double: exact for planar
  // meshes, where z_start - t (single precision) would be off by ~1e-7 of the ray's length.
  const auto height_on_triangle = [&](const RTCRayHit& rh, double x, double y) {
    const Triangles& tri = geometry_triangles[rh.hit.geomID];
    const unsigned* i = tri.indices + 3 * std::size_t(rh.hit.primID);
    const float* a = tri.vertices + 3 * std::size_t(i[0]);
    const float* p = tri.vertices + 3 * std::size_t(i[1]);
    const float* q = tri.vertices + 3 * std::size_t(i[2]);
    const double ux = p[0] - a[0], uy = p[1] - a[1], uz = p[2] - a[2];
    const double vx = q[0] - a[0], vy = q[1] - a[1], vz = q[2] - a[2];
    const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const double t = double(rh.ray.tfar);
    if (std::fabs(nz) < 1e-9 * std::sqrt(nx * nx + ny * ny + nz * nz))  // a vertical face
      return down ? double(z_start) - t : double(z_start) + t;
    return a[2] - (nx * (x - a[0]) + ny * (y - a[1])) / nz;
  };
  std::atomic<int> next_row{0}, rows_done{0};
  const auto trace_rows = [&] {
    FlushDenormals ftz;
    std::vector<RTCRayHit> rays(static_cast<std::size_t>(width));
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (int r; (r = next_row.fetch_add(1)) < height;) {
      const float y = float(inward(b[1] + r * cell, lo[1], hi[1]));
      for (int c = 0; c < width; ++c) {
        RTCRayHit& rh = rays[std::size_t(c)];
        rh.ray.org_x = float(inward(b[0] + c * cell, lo[0], hi[0]));
        rh.ray.org_y = y;
        rh.ray.org_z = z_start;
        rh.ray.dir_x = 0, rh.ray.dir_y = 0, rh.ray.dir_z = down ? -1.f : 1.f;
        rh.ray.tnear = 0, rh.ray.tfar = span, rh.ray.time = 0;
        rh.ray.mask = 0xffffffffu, rh.ray.id = unsigned(c), rh.ray.flags = 0;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      }
      if (opt.stream) {
        rtcIntersect1M(rtc, &context, rays.data(), unsigned(width), sizeof(RTCRayHit));
      } else {
        for (RTCRayHit& rh : rays) rtcIntersect1(rtc, &context, &rh);
      }
      for (int c = 0; c < width; ++c) {
        const RTCRayHit& rh = rays[std::size_t(c)];
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
        const std::size_t i = std::size_t(r) * std::size_t(width) + std::size_t(c);
        hit[i] = 1;
        hm.set_sample(c, r, float(height_on_triangle(rh, b[0] + c * cell, b[1] + r * cell)));
        hm.set_surface(c, r, geometry_surface[rh.hit.geomID]);
      }
      rows_done.fetch_add(1);
    }
  };
  const auto t_trace = Clock::now();
  std::vector<std::thread> workers;
  for (int t = 0; t < std::max(1, opt.threads); ++t) workers.emplace_back(trace_rows);
  while (rows_done.load() < height) {
    if (opt.progress) opt.progress(rows_done.load(), height);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (auto& w : workers) w.join();
  if (opt.progress) opt.progress(height, height);
  result.stats.trace_s = seconds_since(t_trace);
  rtcReleaseScene(rtc);

  result.stats.rays = hit.size();
  for (std::uint8_t h : hit) result.stats.hits += h;
  result.stats.holes = result.stats.rays - result.stats.hits;
  if (result.stats.hits == 0)
    throw InputError(source, "bounds", "no ray hit the mesh inside the bounds");
  if (result.stats.holes > 0) {
    track.holes.resize(hit.size());
    for (std::size_t i = 0; i < hit.size(); ++i) track.holes[i] = hit[i] ? 0 : 1;
    fill_holes(hm, track.holes);
  }
  return result;
}

}  // namespace singletrack::bake
