// A regular grid of terrain heights: the ground every part of Singletrack agrees on.
//
// Sample (c, r) sits at world (origin_x + c * cell_m, origin_y + r * cell_m); row r runs along
// +x at constant y. Each cell is split into two triangles along its (c+1, r)-(c, r+1) diagonal,
// exactly as Bullet's btHeightfieldTerrainShape splits it, so height() here, Bullet's ray casts,
// Embree's triangles and the rendered mesh all describe the same surface.
#pragma once

#include <cstdint>
#include <vector>

namespace singletrack {

struct Vec3d {
  double x = 0, y = 0, z = 0;
};

class Heightmap {
 public:
  Heightmap() = default;
  // A flat grid at height 0. width, height: samples along x and y (>= 2); cell_m > 0.
  Heightmap(int width, int height, double cell_m, double origin_x, double origin_y);

  int width() const { return width_; }    // samples along x
  int height() const { return height_; }  // samples along y
  double cell_m() const { return cell_m_; }
  double origin_x() const { return origin_x_; }
  double origin_y() const { return origin_y_; }
  double max_x() const { return origin_x_ + (width_ - 1) * cell_m_; }
  double max_y() const { return origin_y_ + (height_ - 1) * cell_m_; }
  bool contains(double x, double y) const;

  float sample(int c, int r) const { return heights_[index(c, r)]; }
  void set_sample(int c, int r, float z) { heights_[index(c, r)] = z; }
  const std::vector<float>& samples() const { return heights_; }
  std::vector<float>& samples() { return heights_; }
  float min_height() const;
  float max_height() const;
  // The highest sample of the cells under the rectangle [x0, x1] x [y0, y1] (world, m),
  // clamped to the grid: no terrain triangle there rises above it.
  float max_height_in(double x0, double y0, double x1, double y1) const;

  // Height of the riding surface at world (x, y), metres: the plane of the triangle under the
  // point (seed 001 sec. 6.2.1 looks heights up by bilinear interpolation of the four
  // surrounding samples; on the triangle split it is linear within each triangle, which agrees
  // with Bullet's collision surface). Outside the grid the nearest edge point is used.
  double height(double x, double y) const;

  // Smooth surface normal at (x, y): bilinear blend of the per-sample normals (central
  // differences), so it turns continuously across cell edges. Contact normals use this rather
  // than the flat facet's normal.
  Vec3d normal(double x, double y) const;

  // Normal of the flat triangle under (x, y): what a ray hitting the mesh there reports.
  Vec3d facet_normal(double x, double y) const;

  // Surface id per sample (ids named in content/surfaces.toml); all 0 unless set.
  std::uint8_t surface(int c, int r) const { return surfaces_[index(c, r)]; }
  void set_surface(int c, int r, std::uint8_t id) { surfaces_[index(c, r)] = id; }
  // Surface id of the sample nearest to world (x, y).
  std::uint8_t surface_at(double x, double y) const;
  const std::vector<std::uint8_t>& surfaces() const { return surfaces_; }
  std::vector<std::uint8_t>& surfaces() { return surfaces_; }

 private:
  std::size_t index(int c, int r) const {
    return static_cast<std::size_t>(r) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c);
  }
  // Grid coordinates of world (x, y), clamped to the grid: cell (c, r) and fractions (u, v).
  void locate(double x, double y, int& c, int& r, double& u, double& v) const;
  Vec3d sample_normal(int c, int r) const;

  int width_ = 0;
  int height_ = 0;
  double cell_m_ = 1.0;
  double origin_x_ = 0.0;
  double origin_y_ = 0.0;
  std::vector<float> heights_;
  std::vector<std::uint8_t> surfaces_;
};

}  // namespace singletrack
