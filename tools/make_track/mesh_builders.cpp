#include "mesh_builders.hpp"

#include <algorithm>
#include <cmath>

namespace singletrack::tools {

std::vector<GltfPrimitive> grid_terrain(double x0, double y0, double x1, double y1, double spacing,
                                        const HeightFn& height,
                                        const std::function<int(double, double, double)>& material,
                                        int materials, double uv_scale) {
  const int nx = int(std::round((x1 - x0) / spacing)), ny = int(std::round((y1 - y0) / spacing));
  std::vector<float> pos, uv;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double x = x0 + (x1 - x0) * i / nx, y = y0 + (y1 - y0) * j / ny;
      pos.insert(pos.end(), {float(x), float(y), float(height(x, y))});
      uv.insert(uv.end(), {float(x / uv_scale), float(y / uv_scale)});
    }
  std::vector<GltfPrimitive> prims(static_cast<std::size_t>(materials));
  std::vector<std::vector<std::uint32_t>> remap(static_cast<std::size_t>(materials));
  const auto vertex = [&](int m, std::uint32_t v) {
    auto& r = remap[std::size_t(m)];
    if (r.empty()) r.assign(pos.size() / 3, UINT32_MAX);
    GltfPrimitive& p = prims[std::size_t(m)];
    if (r[v] == UINT32_MAX) {
      r[v] = std::uint32_t(p.positions.size() / 3);
      p.positions.insert(p.positions.end(), {pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]});
      p.uvs.insert(p.uvs.end(), {uv[2 * v], uv[2 * v + 1]});
    }
    p.indices.push_back(r[v]);
  };
  const auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const float* A = &pos[3 * a];
    const float* B = &pos[3 * b];
    const float* C = &pos[3 * c];
    const double ux = B[0] - A[0], uy = B[1] - A[1], uz = B[2] - A[2];
    const double vx = C[0] - A[0], vy = C[1] - A[1], vz = C[2] - A[2];
    const double nx_ = uy * vz - uz * vy, ny_ = uz * vx - ux * vz, nz_ = ux * vy - uy * vx;
    const double nz = nz_ / std::sqrt(nx_ * nx_ + ny_ * ny_ + nz_ * nz_);
    const int m = std::clamp(material((A[0] + B[0] + C[0]) / 3, (A[1] + B[1] + C[1]) / 3, nz), 0,
                             materials - 1);
    vertex(m, a), vertex(m, b), vertex(m, c);
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const auto v00 = std::uint32_t(j * (nx + 1) + i), v10 = v00 + 1,
                 v01 = v00 + std::uint32_t(nx + 1), v11 = v01 + 1;
      // The (c+1, r)-(c, r+1) diagonal, as Heightmap and Bullet split a cell.
      triangle(v00, v10, v01);
      triangle(v10, v11, v01);
    }
  for (int m = 0; m < materials; ++m) prims[std::size_t(m)].material = m;
  prims.erase(std::remove_if(prims.begin(), prims.end(),
                             [](const GltfPrimitive& p) { return p.indices.empty(); }),
              prims.end());
  return prims;
}

std::vector<GltfPrimitive> ribbon(
    const Path& path, const std::function<std::vector<double>(const PathPoint&)>& columns,
    const std::function<double(const PathPoint&, double)>& height,
    const std::vector<int>& materials, double uv_scale) {
  // Bands of the same material share a primitive; each band gets its own vertices so that
  // colours do not bleed across a line's edge.
  std::vector<GltfPrimitive> prims;
  std::vector<int> prim_of_material;
  for (std::size_t band = 0; band < materials.size(); ++band) {
    const int m = materials[band];
    auto it = std::find(prim_of_material.begin(), prim_of_material.end(), m);
    if (it == prim_of_material.end()) {
      prim_of_material.push_back(m);
      prims.emplace_back();
      prims.back().material = m;
      it = prim_of_material.end() - 1;
    }
    GltfPrimitive& p = prims[std::size_t(it - prim_of_material.begin())];
    const auto base_row = std::uint32_t(p.positions.size() / 3);
    for (const PathPoint& pt : path.points) {
      const std::vector<double> cols = columns(pt);
      const double nx = -std::sin(pt.heading), ny = std::cos(pt.heading);  // left normal
      for (std::size_t k = band; k <= band + 1; ++k) {
        const double d = cols[k];
        p.positions.insert(p.positions.end(),
                           {float(pt.x + nx * d), float(pt.y + ny * d), float(height(pt, d))});
        p.uvs.insert(p.uvs.end(), {float(d / uv_scale), float(pt.s / uv_scale)});
      }
    }
    for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
      const auto a = base_row + std::uint32_t(2 * i);  // (band, i), (band+1, i) = a, a + 1
      const auto b = a + 2;                            // the next station
      // Columns increase to the left: (a+1) is left of a; wind counter-clockwise seen from above.
      p.indices.insert(p.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
  return prims;
}

double corridor_height(const PathIndex& index, const Corridor& c, double half_width,
                       const HeightFn& natural, double x, double y) {
  const double reach = half_width + c.shoulder + c.blend;
  const PathIndex::Nearest n = index.nearest(x, y, reach);
  const double ground = natural(x, y);
  if (!n.found) return ground;
  const PathPoint p = index.at(n);
  const double edge = std::clamp(n.lateral, -half_width, half_width);
  const double carried = cross_section_height(p, edge);
  const double beyond = n.distance - half_width - c.shoulder;
  if (n.distance < half_width) return cross_section_height(p, n.lateral) - c.sink;
  if (beyond <= 0) return carried;
  const double u = std::clamp(beyond / c.blend, 0.0, 1.0);
  const double w = u * u * (3 - 2 * u);  // smoothstep: no kink where the blend ends
  return carried + (ground - carried) * w;
}

namespace {
std::uint32_t hash(std::uint32_t seed, std::int32_t i, std::int32_t j) {
  std::uint32_t h =
      seed * 0x9E3779B1u ^ std::uint32_t(i) * 0x85EBCA77u ^ std::uint32_t(j) * 0xC2B2AE3Du;
  h ^= h >> 15;
  h *= 0x2C1B3C6Du;
  h ^= h >> 12;
  h *= 0x297A2D39u;
  h ^= h >> 15;
  return h;
}
double lattice(std::uint32_t seed, std::int32_t i, std::int32_t j) {
  return hash(seed, i, j) / double(UINT32_MAX) * 2.0 - 1.0;
}
}  // namespace

double value_noise(std::uint32_t seed, double x, double y) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto i = std::int32_t(fx), j = std::int32_t(fy);
  const double u = x - fx, v = y - fy;
  const auto fade = [](double t) { return t * t * t * (t * (t * 6 - 15) + 10); };
  const double a = lattice(seed, i, j), b = lattice(seed, i + 1, j);
  const double c = lattice(seed, i, j + 1), d = lattice(seed, i + 1, j + 1);
  const double su = fade(u), sv = fade(v);
  return (a + (b - a) * su) + ((c + (d - c) * su) - (a + (b - a) * su)) * sv;
}

double fractal_noise(std::uint32_t seed, double x, double y, int octaves, double gain) {
  double sum = 0, amplitude = 1, norm = 0, f = 1;
  for (int o = 0; o < octaves; ++o) {
    sum += amplitude * value_noise(seed + std::uint32_t(o) * 1013u, x * f, y * f);
    norm += amplitude;
    amplitude *= gain;
    f *= 2;
  }
  return sum / norm;
}

}  // namespace singletrack::tools

namespace singletrack::tools {
std::vector<std::uint8_t> grain_texture(std::uint32_t seed, int size, std::array<int, 3> base,
                                        double variation) {
  std::vector<std::uint8_t> px(std::size_t(size) * std::size_t(size) * 3);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      // Two scales of grain: blotches and speckle. Periodic in the texture so it tiles.
      const double u = double(i) / size, v = double(j) / size;
      double n = 0;
      for (int o = 0; o < 4; ++o) {
        const int period = 4 << o;
        const double x = u * period, y = v * period;
        const auto lat = [&](int a, int b) {
          return value_noise(seed + std::uint32_t(o), double((a % period + period) % period),
                             double((b % period + period) % period));
        };
        const int xi = int(std::floor(x)), yi = int(std::floor(y));
        const double fx = x - xi, fy = y - yi;
        const double a = lat(xi, yi), b = lat(xi + 1, yi), c = lat(xi, yi + 1),
                     d = lat(xi + 1, yi + 1);
        n += std::pow(0.6, o) * ((a + (b - a) * fx) * (1 - fy) + (c + (d - c) * fx) * fy);
      }
      const double k = 1.0 + variation * n / 2.2;
      for (int ch = 0; ch < 3; ++ch)
        px[(std::size_t(j) * std::size_t(size) + std::size_t(i)) * 3 + std::size_t(ch)] =
            std::uint8_t(std::clamp(base[std::size_t(ch)] * k, 0.0, 255.0));
    }
  return encode_png(size, size, 3, px);
}
}  // namespace singletrack::tools
