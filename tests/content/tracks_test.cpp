// The generated tracks as the build made them (<build>/content/tracks/, found by name on the
// content search path), measured from their baked heightmaps, centerlines and meshes against
// seed 001 sec. 4.3 and the content issue's figures.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "bake.hpp"
#include "singletrack/angles.hpp"
#include "singletrack/content_paths.hpp"
#include "singletrack/mesh_import.hpp"
#include "singletrack/track.hpp"

namespace singletrack {
namespace {

Track load(const std::string& name) {
  return resolve_track(name, ".", "test", "track");
}

std::filesystem::path folder(const std::string& name) {
  const auto p = find_content("tracks/" + name);
  EXPECT_TRUE(p) << name;
  return p.value_or("");
}

// Position along a centerline polyline: the nearest segment, the arc length there and the
// signed lateral offset (positive on the left of travel).
struct Station {
  std::size_t segment = 0;
  double s = 0;
  double lateral = 0;
};
class Polyline {
 public:
  explicit Polyline(const std::vector<Vec3d>& points) : p_(points) {
    cum_.push_back(0);
    for (std::size_t i = 1; i < p_.size(); ++i)
      cum_.push_back(cum_.back() + std::hypot(p_[i].x - p_[i - 1].x, p_[i].y - p_[i - 1].y));
  }
  double length() const { return cum_.back(); }
  Station locate(double x, double y) const {
    Station best;
    double best_d = 1e300;
    for (std::size_t i = 0; i + 1 < p_.size(); ++i) {
      const double ex = p_[i + 1].x - p_[i].x, ey = p_[i + 1].y - p_[i].y;
      const double len2 = ex * ex + ey * ey;
      const double t = std::clamp(((x - p_[i].x) * ex + (y - p_[i].y) * ey) / len2, 0.0, 1.0);
      const double dx = x - (p_[i].x + t * ex), dy = y - (p_[i].y + t * ey);
      const double d = std::hypot(dx, dy);
      if (d < best_d) {
        best_d = d;
        best.segment = i;
        best.s = cum_[i] + t * std::sqrt(len2);
        best.lateral = (ex * dy - ey * dx) >= 0 ? d : -d;
      }
    }
    return best;
  }
  // Unit tangent at point i (central difference, wrapping for closed lines).
  std::array<double, 2> tangent(std::size_t i) const {
    const std::size_t n = p_.size();
    const Vec3d& a = p_[i == 0 ? n - 2 : i - 1];
    const Vec3d& b = p_[i + 1 >= n ? 1 : i + 1];
    const double l = std::hypot(b.x - a.x, b.y - a.y);
    return {(b.x - a.x) / l, (b.y - a.y) / l};
  }
  // Signed curvature at each point from the heading change over +-span points.
  std::vector<double> curvature(int span, bool closed) const {
    const long n = long(p_.size()) - (closed ? 1 : 0);
    std::vector<double> k(p_.size(), 0.0);
    for (long i = 0; i < long(p_.size()); ++i) {
      long a = i - span, b = i + span;
      if (closed) {
        a = ((a % n) + n) % n, b = b % n;
      } else if (a < 0 || b + 1 >= long(p_.size())) {
        continue;
      }
      const auto heading = [&](long j) {
        const long j1 = closed ? (j + 1) % n : j + 1;
        return std::atan2(p_[std::size_t(j1)].y - p_[std::size_t(j)].y,
                          p_[std::size_t(j1)].x - p_[std::size_t(j)].x);
      };
      double dh = heading(b) - heading(a);
      while (dh > std::numbers::pi) dh -= 2 * std::numbers::pi;
      while (dh < -std::numbers::pi) dh += 2 * std::numbers::pi;
      k[std::size_t(i)] = dh / (length() / double(p_.size() - 1) * 2 * span);
    }
    return k;
  }
  const std::vector<Vec3d>& points() const { return p_; }
  double s_at(std::size_t i) const { return cum_[i]; }

 private:
  const std::vector<Vec3d>& p_;
  std::vector<double> cum_;
};

// Every track is found by name, carries its layout, and its centerline lies on the riding
// surface of its baked heightmap.
TEST(GeneratedTracks, LoadByNameWithLayoutAndTheCenterlineOnTheGround) {
  for (const std::string name : {"velodrome", "mountain_road", "offroad"}) {
    const Track t = load(name);
    EXPECT_EQ(t.name, name);
    EXPECT_FALSE(t.mesh_file.empty()) << name;
    EXPECT_TRUE(std::filesystem::exists(folder(name) / t.mesh_file)) << name;
    EXPECT_GE(t.checkpoints.size(), 8u) << name;
    EXPECT_TRUE(t.holes.empty()) << name << ": the mesh covers the whole grid";
    ASSERT_GE(t.centerline.size(), 100u) << name;
    EXPECT_EQ(t.centerline_closed, name != "mountain_road") << name;
    // Within 5 cm, plus what the grid's interpolation loses on a steep face (a jump's lip):
    // the line's own slope there times a cell.
    for (std::size_t i = 1; i + 1 < t.centerline.size(); ++i) {
      const Vec3d &a = t.centerline[i - 1], &p = t.centerline[i], &b = t.centerline[i + 1];
      const double slope = std::max(std::fabs(p.z - a.z) / std::hypot(p.x - a.x, p.y - a.y),
                                    std::fabs(b.z - p.z) / std::hypot(b.x - p.x, b.y - p.y));
      EXPECT_LT(std::fabs(t.heightmap.height(p.x, p.y) - p.z), 0.05 + slope * t.heightmap.cell_m())
          << name << " at " << p.x << ", " << p.y;
    }
  }
}

TEST(Velodrome, LapLengthBankingTransitionsAndLines) {
  const Track t = load("velodrome");
  const Polyline line(t.centerline);
  // Seed 001 sec. 4.3.1: 400 m on the measurement line.
  EXPECT_NEAR(line.length(), 400.0, 4.0);

  // Banking from the heightmap, across the track at 1 m and 6 m outside the measurement line.
  const auto bank_at = [&](std::size_t i) {
    const Vec3d& p = t.centerline[i];
    const auto tg = line.tangent(i);
    const double ox = tg[1], oy = -tg[0];  // outwards: right of travel (counter-clockwise lap)
    const double z1 = t.heightmap.height(p.x + ox * 1.0, p.y + oy * 1.0);
    const double z6 = t.heightmap.height(p.x + ox * 6.0, p.y + oy * 6.0);
    return std::atan((z6 - z1) / 5.0) / kRadPerDeg;
  };
  // The middle of the home straight is the start; the turn apex is the line's extreme in x.
  std::size_t straight = 0, apex = 0;
  for (std::size_t i = 0; i < t.centerline.size(); ++i) {
    if (std::hypot(t.centerline[i].x - t.start.x, t.centerline[i].y - t.start.y) <
        std::hypot(t.centerline[straight].x - t.start.x, t.centerline[straight].y - t.start.y))
      straight = i;
    if (t.centerline[i].x > t.centerline[apex].x) apex = i;
  }
  std::printf("measured: velodrome lap %.2f m, bank straight %.2f deg, apex %.2f deg\n",
              line.length(), bank_at(straight), bank_at(apex));
  EXPECT_NEAR(bank_at(straight), 7.0, 0.5);
  EXPECT_NEAR(bank_at(apex), 33.0 + 20.0 / 60.0, 0.5);

  // Transitions: wherever the curvature is between 5 % and 95 % of the turn's, it is linear
  // in arc length (a Cornu spiral) within 5 % of the turn's curvature, over about 34 m.
  const std::vector<double> k = line.curvature(2, true);
  const double k_turn = *std::max_element(k.begin(), k.end());
  EXPECT_NEAR(1.0 / k_turn, 30.0, 1.0);
  std::vector<std::vector<std::size_t>> runs;
  for (std::size_t i = 0; i + 1 < k.size(); ++i) {
    const bool in = k[i] > 0.05 * k_turn && k[i] < 0.95 * k_turn;
    if (in && (runs.empty() || runs.back().back() != i - 1)) runs.emplace_back();
    if (in) runs.back().push_back(i);
  }
  ASSERT_EQ(runs.size(), 4u);
  for (const auto& run : runs) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i : run) {
      const double s = line.s_at(i);
      sx += s, sy += k[i], sxx += s * s, sxy += s * k[i];
    }
    const double n = double(run.size());
    const double b = (n * sxy - sx * sy) / (n * sxx - sx * sx), a = (sy - b * sx) / n;
    double worst = 0;
    for (std::size_t i : run) worst = std::max(worst, std::fabs(a + b * line.s_at(i) - k[i]));
    std::printf("measured: transition %.1f m, curvature off linear by %.1f %% of the turn's\n",
                line.s_at(run.back()) - line.s_at(run.front()), 100 * worst / k_turn);
    EXPECT_LT(worst, 0.05 * k_turn);
    EXPECT_NEAR(line.s_at(run.back()) - line.s_at(run.front()), 0.9 * 34.0, 2.5);
  }

  // The lines, from the render mesh's materials: lateral offsets of their vertices from the
  // measurement line, station by station.
  const ImportedScene scene =
      import_mesh_file(folder("velodrome") / t.mesh_file, UpAxis::file, "test", "mesh");
  struct Lat {
    double lo = 1e9, hi = -1e9;
    void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
    double mid() const { return 0.5 * (lo + hi); }
  };
  std::map<std::size_t, std::map<std::string, Lat>> per_segment;
  for (const MeshInstance& inst : scene.instances) {
    if (inst.node_name != "track") continue;
    const ImportedMesh& m = scene.meshes[inst.mesh];
    for (std::size_t v = 0; v < m.vertices.size(); v += 3) {
      const auto w = apply(inst.to_world, &m.vertices[v]);
      const Station st = line.locate(w[0], w[1]);
      per_segment[st.segment][m.material].add(st.lateral);
    }
  }
  int stations = 0;
  for (auto& [segment, lat] : per_segment) {
    if (!lat.count("concrete_cote_dazur") || !lat.count("concrete_line_blue") ||
        !lat.count("concrete_line_red") || !lat.count("concrete_line_black") ||
        !lat.count("concrete_track"))
      continue;
    ++stations;
    const double inner = lat["concrete_cote_dazur"].lo;  // the track's inner edge
    const double width = inner - lat["concrete_track"].lo;
    EXPECT_NEAR(lat["concrete_cote_dazur"].hi - inner, 0.25, 0.02);
    EXPECT_NEAR(inner - lat["concrete_line_black"].mid(), 0.2, 0.02);
    EXPECT_NEAR(inner - lat["concrete_line_red"].mid(), 1.0, 0.02);
    EXPECT_NEAR(inner - lat["concrete_line_blue"].mid(), std::max(width / 3, 2.5), 0.02);
    EXPECT_NEAR(lat["concrete_line_red"].hi - lat["concrete_line_red"].lo, 0.05, 0.01);
    EXPECT_GT(width, 7.8 - 0.05);
    EXPECT_LT(width, 8.3 + 0.05);
  }
  EXPECT_GT(stations, 300);
}

TEST(MountainRoad, ElevenBendsFourMetresWideAndNothingFloats) {
  const Track t = load("mountain_road");
  const Polyline line(t.centerline);
  // Bends: runs of curvature above 1/100 m^-1 at least 5 m long.
  const std::vector<double> k = line.curvature(3, false);
  int bends = 0;
  double run = 0;
  const double spacing = line.length() / double(k.size() - 1);
  for (std::size_t i = 0; i < k.size(); ++i) {
    if (std::fabs(k[i]) > 0.01) {
      run += spacing;
    } else {
      bends += run >= 5.0;
      run = 0;
    }
  }
  std::printf("measured: mountain road %d bends\n", bends);
  EXPECT_EQ(bends, 11);
  double climb = 0;
  for (std::size_t i = 1; i < t.centerline.size(); ++i)
    climb += std::max(0.0, t.centerline[i].z - t.centerline[i - 1].z);
  std::printf("measured: mountain road %.1f m long, %.1f m of climb\n", line.length(), climb);
  // docs/TRACKS.md states 1.48 km and 99 m of climb.
  EXPECT_NEAR(line.length(), 1480.0, 15.0);
  EXPECT_NEAR(climb, 99.0, 3.0);

  // The road alone, baked on the track's own grid: where it is, the track's heights are the
  // road's (within 5 cm); just beside it, the terrain meets its edge.
  const ImportedScene scene =
      import_mesh_file(folder("mountain_road") / t.mesh_file, UpAxis::file, "test", "mesh");
  ImportedScene road_only = scene;
  road_only.instances.clear();
  for (const MeshInstance& inst : scene.instances)
    if (inst.node_name == "road") road_only.instances.push_back(inst);
  ASSERT_FALSE(road_only.instances.empty());
  // The road's width from its mesh: lateral extent of its vertices per station.
  std::map<std::size_t, std::pair<double, double>> extent;
  for (const MeshInstance& inst : road_only.instances) {
    const ImportedMesh& m = road_only.meshes[inst.mesh];
    for (std::size_t v = 0; v < m.vertices.size(); v += 3 * 40) {  // a sample of the stations
      const auto w = apply(inst.to_world, &m.vertices[v]);
      const Station st = line.locate(w[0], w[1]);
      auto& e = extent.try_emplace(st.segment, 1e9, -1e9).first->second;
      e.first = std::min(e.first, st.lateral), e.second = std::max(e.second, st.lateral);
    }
  }
  for (const auto& [segment, e] : extent)
    if (e.second > e.first) {
      EXPECT_NEAR(e.second - e.first, 4.0, 0.5);
    }

  const Heightmap& hm = t.heightmap;
  bake::BakeOptions opt;
  opt.cell_m = hm.cell_m();
  opt.bounds = std::array<double, 4>{hm.origin_x(), hm.origin_y(), hm.max_x(), hm.max_y()};
  opt.threads = 2;
  opt.rules = MaterialRules::standard();
  const bake::BakeResult road = bake::bake(road_only, opt, "road");
  ASSERT_EQ(road.track.heightmap.width(), hm.width());
  const auto is_road = [&](int c, int r) {
    return road.track.holes.empty() ||
           !road.track.holes[std::size_t(r) * std::size_t(hm.width()) + std::size_t(c)];
  };
  double worst_on = 0, worst_beside = 0;
  std::size_t road_cells = 0, beside_cells = 0;
  // Beside the road the ground carries the edge's height: it may differ from the nearest road
  // cell's only by the road's cross slope and grade over one cell.
  const double beside_tolerance = 0.05 + hm.cell_m() * (std::tan(6 * kRadPerDeg) + 0.10);
  for (int r = 1; r + 1 < hm.height(); ++r)
    for (int c = 1; c + 1 < hm.width(); ++c) {
      if (is_road(c, r)) {
        ++road_cells;
        const double d = hm.sample(c, r) - road.track.heightmap.sample(c, r);
        worst_on = std::max(worst_on, std::fabs(d));
        continue;
      }
      const int dc[4] = {1, -1, 0, 0}, dr[4] = {0, 0, 1, -1};
      for (int k4 = 0; k4 < 4; ++k4)
        if (is_road(c + dc[k4], r + dr[k4])) {
          ++beside_cells;
          worst_beside = std::max(
              worst_beside, double(std::fabs(hm.sample(c, r) -
                                             road.track.heightmap.sample(c + dc[k4], r + dr[k4]))));
        }
    }
  std::printf(
      "measured: road cells %zu off the road mesh by at most %.4f m; %zu cells beside it "
      "within %.4f m of its edge\n",
      road_cells, worst_on, beside_cells, worst_beside);
  EXPECT_GT(road_cells, 80000u);  // 1.48 km x 4 m at 0.25 m cells: ~95 000
  EXPECT_LE(worst_on, 0.05);
  EXPECT_GT(beside_cells, 10000u);
  EXPECT_LE(worst_beside, beside_tolerance);
}

TEST(Offroad, EveryObstacleListedInsideTheBoundsAndOnTheGround) {
  const Track t = load("offroad");
  const ImportedScene scene =
      import_mesh_file(folder("offroad") / t.mesh_file, UpAxis::file, "test", "mesh");
  std::set<std::string> nodes, listed;
  for (const MeshInstance& inst : scene.instances)
    if (bake::is_obstacle_node(inst.node_name, "obstacle")) nodes.insert(inst.node_name);
  for (const Obstacle& o : t.obstacles) listed.insert(o.name.substr(0, o.name.find('/')));
  EXPECT_EQ(listed, nodes);
  int trees = 0, stones = 0;
  for (const std::string& n : nodes)
    trees += n.rfind("obstacle_tree_", 0) == 0, stones += n.rfind("obstacle_stone_", 0) == 0;
  EXPECT_EQ(trees, 40);
  EXPECT_EQ(stones, 30);
  const Heightmap& hm = t.heightmap;
  for (const Obstacle& o : t.obstacles) {
    const TriangleMesh m = obstacle_world_triangles(o);
    double lowest_gap = 1e9, highest = -1e9;
    for (std::size_t v = 0; v < m.vertices.size(); v += 3) {
      const double x = m.vertices[v], y = m.vertices[v + 1], z = m.vertices[v + 2];
      EXPECT_TRUE(hm.contains(x, y)) << o.name;
      lowest_gap = std::min(lowest_gap, z - hm.height(x, y));
      highest = std::max(highest, z - hm.height(x, y));
    }
    // Resting on the ground: some of it at or below the ground (none floats), most above it.
    if (o.name.find("tree-1") != std::string::npos) continue;  // a crown stands on its trunk
    EXPECT_LE(lowest_gap, 0.0) << o.name;
    EXPECT_GT(highest, 0.1) << o.name;
  }
}

}  // namespace
}  // namespace singletrack
