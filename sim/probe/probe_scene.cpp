#include "singletrack/probe_scene.hpp"

#include <embree3/rtcore.h>
#include <xmmintrin.h>

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

namespace singletrack {

namespace {
// Embree's vector code computes on lanes it then masks off, where an invalid operation or a
// division by zero is expected: with floating-point traps on (the physics tests turn them on),
// they are held off while Embree runs and restored after (glibc's fegetexcept/feenableexcept).
class EmbreeFpGuard {
 public:
  EmbreeFpGuard() : traps_(fegetexcept()) {
    if (traps_) fedisableexcept(traps_);
  }
  ~EmbreeFpGuard() {
    if (!traps_) return;
    feclearexcept(FE_ALL_EXCEPT);  // what Embree raised stays Embree's
    feenableexcept(traps_);
  }
  EmbreeFpGuard(const EmbreeFpGuard&) = delete;
  EmbreeFpGuard& operator=(const EmbreeFpGuard&) = delete;

 private:
  int traps_;
};
}  // namespace

namespace {

// One Embree device for the process (Embree's thread count is process-wide anyway). One build
// thread: scenes here are small, and runs in parallel processes should not fight over cores.
RTCDevice device() {
  static RTCDevice d = [] {
    RTCDevice dev = rtcNewDevice("threads=1");
    if (!dev) throw std::runtime_error("Embree: cannot create a device");
    return dev;
  }();
  return d;
}

// Flush-to-zero and denormals-are-zero while Embree traces (its documented requirement for
// speed), restored afterwards so Bullet's arithmetic is untouched.
class FastFloats {
 public:
  FastFloats() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040u); }
  ~FastFloats() { _mm_setcsr(saved_); }

 private:
  unsigned saved_;
};

// Cells of margin: when a query comes within this of the window's edge the window moves.
constexpr int kWindowMargin = 64;
// Height-at queries start this far above the highest surface, m.
constexpr double kAboveEverything = 10.0;
// Obstacle rays of a height query end this far below the terrain: an obstacle face flush with
// the ground still counts.
constexpr double kBelowTerrainM = 1e-4;

}  // namespace

struct ProbeScene::Impl {
  const Track& track;
  RTCScene scene = nullptr;
  RTCGeometry terrain = nullptr;
  unsigned terrain_id = RTC_INVALID_GEOMETRY_ID;
  std::vector<unsigned> obstacle_ids;
  std::vector<std::uint8_t> obstacle_surfaces;
  // The obstacles alone, for height queries: the terrain's height there is the grid's own
  // (exact and O(1)); only what stands on it needs rays.
  RTCScene obstacles_only = nullptr;
  std::vector<std::uint8_t> obstacles_only_surfaces;  // by geometry id in that scene
  int c0 = -1, r0 = -1, c1 = -1, r1 = -1;             // window cells [c0, c1) x [r0, r1)
  double top = 0;                                     // highest point of terrain and obstacles
  double bottom = 0;                                  // lowest
  std::vector<RTCRayHit> scratch;  // reused between calls: no allocation per step
  std::vector<ProbeRay> scratch_rays;

  explicit Impl(const Track& t) : track(t) {}
};

ProbeScene::ProbeScene(const Track& track) : impl_(std::make_unique<Impl>(track)) {
  const EmbreeFpGuard fp;
  Impl& m = *impl_;
  m.scene = rtcNewScene(device());
  rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_LOW);
  m.top = track.heightmap.max_height();
  m.bottom = track.heightmap.min_height();
  for (const Obstacle& o : track.obstacles) {
    const TriangleMesh tris = obstacle_world_triangles(o);
    if (tris.triangle_count() == 0) continue;
    for (std::size_t i = 2; i < tris.vertices.size(); i += 3) {
      m.top = std::max(m.top, double(tris.vertices[i]));
      m.bottom = std::min(m.bottom, double(tris.vertices[i]));
    }
    if (!m.obstacles_only) {
      m.obstacles_only = rtcNewScene(device());
      rtcSetSceneBuildQuality(m.obstacles_only, RTC_BUILD_QUALITY_LOW);
    }
    for (RTCScene target : {m.scene, m.obstacles_only}) {
      RTCGeometry g = rtcNewGeometry(device(), RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                            RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                            tris.vertices.size() / 3));
      std::copy(tris.vertices.begin(), tris.vertices.end(), v);
      auto* idx = static_cast<unsigned*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                  3 * sizeof(unsigned), tris.triangle_count()));
      std::copy(tris.indices.begin(), tris.indices.end(), idx);
      rtcCommitGeometry(g);
      const unsigned id = rtcAttachGeometry(target, g);
      rtcReleaseGeometry(g);
      if (target == m.scene) {
        m.obstacle_ids.push_back(id);
        m.obstacle_surfaces.push_back(o.surface);
      } else {
        if (m.obstacles_only_surfaces.size() <= id) m.obstacles_only_surfaces.resize(id + 1);
        m.obstacles_only_surfaces[id] = o.surface;
      }
    }
  }
  if (m.obstacles_only) rtcCommitScene(m.obstacles_only);
  const Heightmap& hm = track.heightmap;
  cover(hm.origin_x(), hm.origin_y(), hm.origin_x(), hm.origin_y());
}

ProbeScene::~ProbeScene() {
  const EmbreeFpGuard fp;
  if (impl_->scene) rtcReleaseScene(impl_->scene);
  if (impl_->obstacles_only) rtcReleaseScene(impl_->obstacles_only);
}

void ProbeScene::cover(double x0, double y0, double x1, double y1) {
  const EmbreeFpGuard fp;
  Impl& m = *impl_;
  const Heightmap& hm = m.track.heightmap;
  auto col = [&](double x) { return int(std::floor((x - hm.origin_x()) / hm.cell_m())); };
  auto row = [&](double y) { return int(std::floor((y - hm.origin_y()) / hm.cell_m())); };
  const int cells_x = hm.width() - 1, cells_y = hm.height() - 1;
  const int ca = std::clamp(std::min(col(x0), col(x1)), 0, cells_x - 1),
            cb = std::clamp(std::max(col(x0), col(x1)), 0, cells_x - 1);
  const int ra = std::clamp(std::min(row(y0), row(y1)), 0, cells_y - 1),
            rb = std::clamp(std::max(row(y0), row(y1)), 0, cells_y - 1);
  auto inside = [&](int c, int r) {
    return (c >= m.c0 + kWindowMargin || m.c0 == 0) &&
           (c < m.c1 - kWindowMargin || m.c1 == cells_x) &&
           (r >= m.r0 + kWindowMargin || m.r0 == 0) &&
           (r < m.r1 - kWindowMargin || m.r1 == cells_y);
  };
  if (m.terrain && inside(ca, ra) && inside(cb, rb)) return;

  // A new window centred on the queries, clamped to the grid.
  const bool whole = cells_x <= kWholeGridCells && cells_y <= kWholeGridCells;
  const int w = whole ? cells_x : std::min(kWindowCells, cells_x),
            h = whole ? cells_y : std::min(kWindowCells, cells_y);
  const int cc = (ca + cb) / 2, rc = (ra + rb) / 2;
  m.c0 = std::clamp(cc - w / 2, 0, cells_x - w);
  m.r0 = std::clamp(rc - h / 2, 0, cells_y - h);
  m.c1 = m.c0 + w;
  m.r1 = m.r0 + h;
  if (m.terrain) rtcDetachGeometry(m.scene, m.terrain_id);

  RTCGeometry g = rtcNewGeometry(device(), RTC_GEOMETRY_TYPE_TRIANGLE);
  const int vw = w + 1, vh = h + 1;
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), std::size_t(vw) * vh));
  for (int r = 0; r < vh; ++r)
    for (int c = 0; c < vw; ++c) {
      float* p = v + 3 * (std::size_t(r) * vw + c);
      p[0] = float(hm.origin_x() + (m.c0 + c) * hm.cell_m());
      p[1] = float(hm.origin_y() + (m.r0 + r) * hm.cell_m());
      p[2] = hm.sample(m.c0 + c, m.r0 + r);
    }
  auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), std::size_t(w) * h * 2));
  // Bullet's split: along the (c+1, r)-(c, r+1) diagonal, triangles (00, 10, 01) and (10, 11, 01).
  std::size_t k = 0;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const unsigned i00 = unsigned(r * vw + c), i10 = i00 + 1, i01 = i00 + unsigned(vw),
                     i11 = i01 + 1;
      idx[k++] = i00, idx[k++] = i10, idx[k++] = i01;
      idx[k++] = i10, idx[k++] = i11, idx[k++] = i01;
    }
  rtcCommitGeometry(g);
  m.terrain_id = rtcAttachGeometry(m.scene, g);
  m.terrain = g;
  rtcReleaseGeometry(g);
  rtcCommitScene(m.scene);
  ++window_builds_;
}

namespace {

void to_embree(const ProbeRay& r, RTCRayHit& rh) {
  rh.ray.org_x = float(r.origin.x);
  rh.ray.org_y = float(r.origin.y);
  rh.ray.org_z = float(r.origin.z);
  rh.ray.dir_x = float(r.direction.x);
  rh.ray.dir_y = float(r.direction.y);
  rh.ray.dir_z = float(r.direction.z);
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = float(r.max_distance);
  rh.ray.mask = 0xffffffffu;
  rh.ray.flags = 0;
  rh.ray.time = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

}  // namespace

void ProbeScene::intersect(void* scene_handle, const std::vector<ProbeRay>& rays) {
  const EmbreeFpGuard fp;
  Impl& m = *impl_;
  const auto scene = static_cast<RTCScene>(scene_handle);
  std::vector<RTCRayHit>& rh = m.scratch;
  rh.resize(rays.size());
  {
    FastFloats ftz;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    if (rays.size() <= 4) {
      // A per-step probe set: one SIMD packet of four, filled straight from the rays.
      alignas(16) RTCRayHit4 packet;
      alignas(16) int valid[4];
      for (std::size_t k = 0; k < 4; ++k) {
        const bool on = k < rays.size();
        valid[k] = on ? -1 : 0;
        const ProbeRay& r = rays[on ? k : 0];
        packet.ray.org_x[k] = float(r.origin.x);
        packet.ray.org_y[k] = float(r.origin.y);
        packet.ray.org_z[k] = float(r.origin.z);
        packet.ray.dir_x[k] = float(r.direction.x);
        packet.ray.dir_y[k] = float(r.direction.y);
        packet.ray.dir_z[k] = float(r.direction.z);
        packet.ray.tnear[k] = 0.0f;
        packet.ray.tfar[k] = float(r.max_distance);
        packet.ray.mask[k] = 0xffffffffu;
        packet.ray.flags[k] = 0;
        packet.ray.time[k] = 0;
        packet.ray.id[k] = unsigned(k);
        packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        packet.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect4(valid, scene, &ctx, &packet);
      for (std::size_t k = 0; k < rays.size(); ++k) {
        rh[k].ray.tfar = packet.ray.tfar[k];
        rh[k].hit.geomID = packet.hit.geomID[k];
        rh[k].hit.Ng_x = packet.hit.Ng_x[k];
        rh[k].hit.Ng_y = packet.hit.Ng_y[k];
        rh[k].hit.Ng_z = packet.hit.Ng_z[k];
      }
    } else {
      for (std::size_t i = 0; i < rays.size(); ++i) to_embree(rays[i], rh[i]);
      rtcIntersect1M(scene, &ctx, rh.data(), unsigned(rh.size()), sizeof(RTCRayHit));
    }
  }
}

std::optional<ProbeHit> ProbeScene::cast(const ProbeRay& ray) {
  std::vector<std::optional<ProbeHit>> hits;
  cast_many({ray}, hits);
  return hits[0];
}

void ProbeScene::cast_many(const std::vector<ProbeRay>& rays,
                           std::vector<std::optional<ProbeHit>>& hits) {
  Impl& m = *impl_;
  hits.resize(rays.size());
  for (auto& h : hits) h.reset();
  if (rays.empty()) return;
  // The terrain window must hold every ray's start and end.
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const ProbeRay& r : rays) {
    for (double t : {0.0, r.max_distance}) {
      x0 = std::min(x0, r.origin.x + r.direction.x * t);
      x1 = std::max(x1, r.origin.x + r.direction.x * t);
      y0 = std::min(y0, r.origin.y + r.direction.y * t);
      y1 = std::max(y1, r.origin.y + r.direction.y * t);
    }
  }
  cover(x0, y0, x1, y1);

  intersect(m.scene, rays);
  const std::vector<RTCRayHit>& rh = m.scratch;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RTCRayHit& h = rh[i];
    if (h.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
    ProbeHit p;
    p.distance = h.ray.tfar;
    p.point = {rays[i].origin.x + rays[i].direction.x * p.distance,
               rays[i].origin.y + rays[i].direction.y * p.distance,
               rays[i].origin.z + rays[i].direction.z * p.distance};
    Vec3d n{h.hit.Ng_x, h.hit.Ng_y, h.hit.Ng_z};
    const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    n = {n.x / len, n.y / len, n.z / len};
    if (n.x * rays[i].direction.x + n.y * rays[i].direction.y + n.z * rays[i].direction.z > 0)
      n = {-n.x, -n.y, -n.z};
    p.normal = n;
    if (h.hit.geomID == m.terrain_id) {
      p.kind = ProbeKind::terrain;
      p.surface = m.track.heightmap.surface_at(p.point.x, p.point.y);
    } else {
      p.kind = ProbeKind::obstacle;
      const auto it = std::find(m.obstacle_ids.begin(), m.obstacle_ids.end(), h.hit.geomID);
      p.surface = it == m.obstacle_ids.end()
                      ? 0
                      : m.obstacle_surfaces[std::size_t(it - m.obstacle_ids.begin())];
    }
    hits[i] = p;
  }
}

std::optional<ProbeHit> ProbeScene::height_at(double x, double y) {
  std::vector<std::optional<ProbeHit>> hits;
  heights_at({{x, y}}, hits);
  return hits[0];
}

void ProbeScene::heights_at(const std::vector<std::pair<double, double>>& points,
                            std::vector<std::optional<ProbeHit>>& hits) {
  // The terrain from the grid itself: Heightmap::height is the plane of the same triangle a
  // ray would hit (the probe scene's terrain is built on that split), at the cost of a lookup
  // rather than a BVH descent. Obstacles standing on it through their own small scene.
  Impl& m = *impl_;
  const Heightmap& hm = m.track.heightmap;
  const double from = m.top + kAboveEverything;
  hits.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto [x, y] = points[i];
    hits[i].reset();
    if (!hm.contains(x, y)) continue;
    ProbeHit p;
    p.point = {x, y, hm.height(x, y)};
    p.normal = hm.facet_normal(x, y);
    p.distance = from - p.point.z;
    p.kind = ProbeKind::terrain;
    p.surface = hm.surface_at(x, y);
    hits[i] = p;
  }
  if (!m.obstacles_only) return;
  std::vector<ProbeRay>& rays = m.scratch_rays;
  rays.clear();
  const double depth = from - m.bottom + kAboveEverything;
  for (std::size_t i = 0; i < points.size(); ++i)  // down to the terrain, not through it
    rays.push_back({{points[i].first, points[i].second, from},
                    {0, 0, -1},
                    hits[i] ? hits[i]->distance + kBelowTerrainM : depth});
  intersect(m.obstacles_only, rays);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const RTCRayHit& h = m.scratch[i];
    if (h.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
    ProbeHit p;
    p.distance = h.ray.tfar;
    p.point = {points[i].first, points[i].second, from - p.distance};
    Vec3d n{h.hit.Ng_x, h.hit.Ng_y, h.hit.Ng_z};
    const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    n = {n.x / len, n.y / len, n.z / len};
    if (n.z < 0) n = {-n.x, -n.y, -n.z};  // facing the ray's origin, above
    p.normal = n;
    p.kind = ProbeKind::obstacle;
    p.surface = m.obstacles_only_surfaces[h.hit.geomID];
    if (!hits[i] || p.point.z >= hits[i]->point.z) hits[i] = p;
  }
}

}  // namespace singletrack
