#include "shapes.hpp"

#include <cmath>
#include <numbers>

namespace singletrack::tools {

V3 sub(V3 a, V3 b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
V3 add(V3 a, V3 b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
V3 scale(V3 a, double s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}
double length(V3 a) {
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

namespace {
void push(std::vector<float>& to, V3 v) {
  to.insert(to.end(), {float(v[0]), float(v[1]), float(v[2])});
}
V3 cross(V3 a, V3 b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
}  // namespace

void cylinder(GltfPrimitive& p, V3 a, V3 b, double r, int sides, const WeighFn& weigh) {
  const V3 d = sub(b, a);
  const V3 u = scale(d, 1 / length(d));
  const V3 helper = std::fabs(u[2]) < 0.9 ? V3{0, 0, 1} : V3{1, 0, 0};
  V3 s1 = cross(u, helper);
  s1 = scale(s1, 1 / length(s1));
  const V3 s2 = cross(u, s1);
  constexpr int kRings = 5;  // along the segment, so that a skin's blend has vertices to act on
  const auto base = std::uint32_t(p.positions.size() / 3);
  for (int k = 0; k <= kRings; ++k) {
    const double t = double(k) / kRings;
    for (int i = 0; i < sides; ++i) {
      const double ang = 2 * std::numbers::pi * i / sides;
      const V3 radial = add(scale(s1, std::cos(ang)), scale(s2, std::sin(ang)));
      push(p.positions, add(add(a, scale(d, t)), scale(radial, r)));
      push(p.normals, radial);
      p.uvs.insert(p.uvs.end(), {float(i) / float(sides), float(t)});
      if (weigh) {
        std::uint16_t j[4] = {0, 0, 0, 0};
        float w[4] = {0, 0, 0, 0};
        weigh(t, j, w);
        p.joints.insert(p.joints.end(), j, j + 4);
        p.weights.insert(p.weights.end(), w, w + 4);
      }
    }
  }
  for (int k = 0; k < kRings; ++k)
    for (int i = 0; i < sides; ++i) {
      const auto a0 = base + std::uint32_t(k * sides + i),
                 a1 = base + std::uint32_t(k * sides + (i + 1) % sides);
      const auto b0 = a0 + std::uint32_t(sides), b1 = a1 + std::uint32_t(sides);
      p.indices.insert(p.indices.end(), {a0, a1, b1, a0, b1, b0});
    }
  for (int i = 1; i + 1 < sides; ++i) {  // caps
    p.indices.insert(p.indices.end(), {base, base + std::uint32_t(i + 1), base + std::uint32_t(i)});
    const auto top = base + std::uint32_t(kRings * sides);
    p.indices.insert(p.indices.end(), {top, top + std::uint32_t(i), top + std::uint32_t(i + 1)});
  }
}

void torus(GltfPrimitive& p, V3 centre, double major, double minor, int ring, int section) {
  const auto base = std::uint32_t(p.positions.size() / 3);
  for (int i = 0; i < ring; ++i) {
    const double a = 2 * std::numbers::pi * i / ring;
    const V3 out{std::cos(a), 0, std::sin(a)};  // from the axle towards the tread
    for (int j = 0; j < section; ++j) {
      const double b = 2 * std::numbers::pi * j / section;
      const V3 n = add(scale(out, std::cos(b)), V3{0, std::sin(b), 0});
      push(p.positions, add(centre, add(scale(out, major), scale(n, minor))));
      push(p.normals, n);
      p.uvs.insert(p.uvs.end(), {float(i) / float(ring), float(j) / float(section)});
    }
  }
  for (int i = 0; i < ring; ++i)
    for (int j = 0; j < section; ++j) {
      const auto at = [&](int ii, int jj) {
        return base + std::uint32_t((ii % ring) * section + jj % section);
      };
      // Wound so that the faces look outwards (the ring's tangent crossed with the section's).
      p.indices.insert(p.indices.end(), {at(i, j), at(i + 1, j + 1), at(i + 1, j), at(i, j),
                                         at(i, j + 1), at(i + 1, j + 1)});
    }
}

void box(GltfPrimitive& p, V3 c, V3 h) {
  // Six faces, four corners each (flat normals).
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      const auto base = std::uint32_t(p.positions.size() / 3);
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      V3 n{0, 0, 0};
      n[std::size_t(axis)] = sign;
      for (auto [su, sv] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
        V3 q = c;
        q[std::size_t(axis)] += sign * h[std::size_t(axis)];
        q[std::size_t(u)] += su * h[std::size_t(u)];
        q[std::size_t(v)] += sv * h[std::size_t(v)];
        push(p.positions, q);
        push(p.normals, n);
        p.uvs.insert(p.uvs.end(), {float(su + 1) / 2, float(sv + 1) / 2});
      }
      if (sign > 0)
        p.indices.insert(p.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      else
        p.indices.insert(p.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
    }
}

}  // namespace singletrack::tools
