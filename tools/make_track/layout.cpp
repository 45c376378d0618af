#include "layout.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "singletrack/angles.hpp"
#include "singletrack/number_format.hpp"
#include "singletrack/text_format.hpp"

namespace singletrack::tools {

PathPoint point_at(const Path& path, double s) {
  const double total = path.length();
  if (path.closed) s = std::fmod(std::fmod(s, total) + total, total);
  s = std::clamp(s, 0.0, total);
  const auto it = std::lower_bound(path.points.begin(), path.points.end(), s,
                                   [](const PathPoint& p, double v) { return p.s < v; });
  if (it == path.points.begin()) return path.points.front();
  if (it == path.points.end()) return path.points.back();
  const PathPoint& b = *it;
  const PathPoint& a = *(it - 1);
  const double t = (s - a.s) / std::max(1e-12, b.s - a.s);
  PathPoint p = a;
  p.s = s;
  p.x = a.x + (b.x - a.x) * t;
  p.y = a.y + (b.y - a.y) * t;
  p.z = a.z + (b.z - a.z) * t;
  double dh = b.heading - a.heading;
  while (dh > std::numbers::pi) dh -= 2 * std::numbers::pi;
  while (dh < -std::numbers::pi) dh += 2 * std::numbers::pi;
  p.heading = a.heading + dh * t;
  p.curvature = a.curvature + (b.curvature - a.curvature) * t;
  p.bank = a.bank + (b.bank - a.bank) * t;
  p.width = a.width + (b.width - a.width) * t;
  return p;
}

void write_layout(const std::filesystem::path& dir, const Layout& layout) {
  using io::toml_float;
  const Path& path = *layout.centerline;
  {
    std::ofstream csv(dir / "centerline.csv", std::ios::trunc);
    csv << "x,y,z\n";
    const int n = std::max(2, int(std::ceil(path.length() / layout.centerline_step_m)));
    // A closed line's last row is its first point again: the loop is explicit in the file. A
    // lap track's line begins at the start line, so that a lap runs from its first row.
    const double s0 = path.closed ? layout.start_s : 0.0;
    for (int i = 0; i <= n; ++i) {
      const PathPoint p = point_at(path, s0 + path.length() * i / n);
      csv << io::format_double(std::round(p.x * 1e4) / 1e4) << ','
          << io::format_double(std::round(p.y * 1e4) / 1e4) << ','
          << io::format_double(std::round(p.z * 1e4) / 1e4) << '\n';
    }
    if (!csv) throw std::runtime_error((dir / "centerline.csv").string() + ": cannot write");
  }
  std::ofstream t(dir / "layout.toml", std::ios::trunc);
  t << "# Written by make_track: the layout heightmap_bake puts into track.toml.\n"
    << "name = " << io::toml_string(layout.name) << "\n"
    << "centerline = \"centerline.csv\"  # x,y,z rows along the riding line, m\n"
    << "centerline_closed = " << (path.closed ? "true" : "false") << "\n\n";
  const auto pose = [&](const char* table, double s) {
    const PathPoint p = point_at(path, s);
    t << "[" << table << "]\nx = " << toml_float(p.x) << "\ny = " << toml_float(p.y)
      << "\nheading_deg = " << toml_float(std::remainder(p.heading * kDegPerRad, 360.0)) << "\n\n";
  };
  pose("start", layout.start_s);
  for (double s : layout.checkpoint_s) pose("[checkpoint]", s);
  t << "[bake]\ncell_m = " << toml_float(layout.bake_cell_m) << "  # heightmap sample spacing, m\n";
  if (!t) throw std::runtime_error((dir / "layout.toml").string() + ": cannot write");
}

}  // namespace singletrack::tools
