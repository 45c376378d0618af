#include "singletrack/heightmap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace singletrack {

namespace {
Vec3d normalised(Vec3d v) {
  const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return {v.x / len, v.y / len, v.z / len};
}
}  // namespace

Heightmap::Heightmap(int width, int height, double cell_m, double origin_x, double origin_y)
    : width_(width), height_(height), cell_m_(cell_m), origin_x_(origin_x), origin_y_(origin_y) {
  if (width < 2 || height < 2) throw std::invalid_argument("Heightmap: needs at least 2x2 samples");
  if (!(cell_m > 0.0) || !std::isfinite(cell_m))
    throw std::invalid_argument("Heightmap: cell_m must be positive");
  const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  heights_.assign(n, 0.0f);
  surfaces_.assign(n, 0);
}

bool Heightmap::contains(double x, double y) const {
  return x >= origin_x_ && x <= max_x() && y >= origin_y_ && y <= max_y();
}

float Heightmap::min_height() const {
  return *std::min_element(heights_.begin(), heights_.end());
}
float Heightmap::max_height() const {
  return *std::max_element(heights_.begin(), heights_.end());
}

float Heightmap::max_height_in(double x0, double y0, double x1, double y1) const {
  // The sample columns and rows whose cells overlap the rectangle: floor of the low edge to
  // ceiling of the high one, clamped to the grid (beyond it the edge's heights stand).
  const auto column = [&](double x, bool up) {
    const double g = (x - origin_x_) / cell_m_;
    return std::clamp(int(up ? std::ceil(g) : std::floor(g)), 0, width_ - 1);
  };
  const auto row = [&](double y, bool up) {
    const double g = (y - origin_y_) / cell_m_;
    return std::clamp(int(up ? std::ceil(g) : std::floor(g)), 0, height_ - 1);
  };
  float top = -std::numeric_limits<float>::infinity();
  for (int r = row(y0, false), r1 = row(y1, true); r <= r1; ++r)
    for (int c = column(x0, false), c1 = column(x1, true); c <= c1; ++c)
      top = std::max(top, sample(c, r));
  return top;
}

void Heightmap::locate(double x, double y, int& c, int& r, double& u, double& v) const {
  const double gx = std::clamp((x - origin_x_) / cell_m_, 0.0, double(width_ - 1));
  const double gy = std::clamp((y - origin_y_) / cell_m_, 0.0, double(height_ - 1));
  c = std::min(static_cast<int>(gx), width_ - 2);
  r = std::min(static_cast<int>(gy), height_ - 2);
  u = gx - c;
  v = gy - r;
}

double Heightmap::height(double x, double y) const {
  int c, r;
  double u, v;
  locate(x, y, c, r, u, v);
  const double h00 = sample(c, r), h10 = sample(c + 1, r);
  const double h01 = sample(c, r + 1), h11 = sample(c + 1, r + 1);
  // The (c+1, r)-(c, r+1) diagonal splits the cell: below it (u + v <= 1) the triangle
  // (00, 10, 01), above it (10, 01, 11) -- the split btHeightfieldTerrainShape uses.
  if (u + v <= 1.0) return h00 + u * (h10 - h00) + v * (h01 - h00);
  return h11 + (1.0 - u) * (h01 - h11) + (1.0 - v) * (h10 - h11);
}

Vec3d Heightmap::facet_normal(double x, double y) const {
  int c, r;
  double u, v;
  locate(x, y, c, r, u, v);
  const double h00 = sample(c, r), h10 = sample(c + 1, r);
  const double h01 = sample(c, r + 1), h11 = sample(c + 1, r + 1);
  double dzdx, dzdy;
  if (u + v <= 1.0) {
    dzdx = (h10 - h00) / cell_m_;
    dzdy = (h01 - h00) / cell_m_;
  } else {
    dzdx = (h11 - h01) / cell_m_;
    dzdy = (h11 - h10) / cell_m_;
  }
  return normalised({-dzdx, -dzdy, 1.0});
}

Vec3d Heightmap::sample_normal(int c, int r) const {
  const int c0 = std::max(c - 1, 0), c1 = std::min(c + 1, width_ - 1);
  const int r0 = std::max(r - 1, 0), r1 = std::min(r + 1, height_ - 1);
  const double dzdx = (sample(c1, r) - sample(c0, r)) / ((c1 - c0) * cell_m_);
  const double dzdy = (sample(c, r1) - sample(c, r0)) / ((r1 - r0) * cell_m_);
  return normalised({-dzdx, -dzdy, 1.0});
}

Vec3d Heightmap::normal(double x, double y) const {
  int c, r;
  double u, v;
  locate(x, y, c, r, u, v);
  const Vec3d n00 = sample_normal(c, r), n10 = sample_normal(c + 1, r);
  const Vec3d n01 = sample_normal(c, r + 1), n11 = sample_normal(c + 1, r + 1);
  const double w00 = (1 - u) * (1 - v), w10 = u * (1 - v), w01 = (1 - u) * v, w11 = u * v;
  return normalised({w00 * n00.x + w10 * n10.x + w01 * n01.x + w11 * n11.x,
                     w00 * n00.y + w10 * n10.y + w01 * n01.y + w11 * n11.y,
                     w00 * n00.z + w10 * n10.z + w01 * n01.z + w11 * n11.z});
}

std::uint8_t Heightmap::surface_at(double x, double y) const {
  const double gx = std::clamp((x - origin_x_) / cell_m_, 0.0, double(width_ - 1));
  const double gy = std::clamp((y - origin_y_) / cell_m_, 0.0, double(height_ - 1));
  return surface(static_cast<int>(std::lround(gx)), static_cast<int>(std::lround(gy)));
}

}  // namespace singletrack
