// Obstacle geometry in world coordinates, shared by Bullet's collision meshes and the Embree
// probe scene so that both see exactly the same triangles.
#include <cmath>

#include "singletrack/track.hpp"

namespace singletrack {

namespace {

// Corners of the unit box (-1..1)^3, bit 0: x, bit 1: y, bit 2: z; faces wound outward.
constexpr unsigned kBoxFaces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},
                                       {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},
                                       {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};

// Rz(yaw) * Ry(pitch) * Rx(roll), row-major.
void rotation(const Obstacle& o, double r[9]) {
  const double cy = std::cos(o.yaw_rad), sy = std::sin(o.yaw_rad);
  const double cp = std::cos(o.pitch_rad), sp = std::sin(o.pitch_rad);
  const double cr = std::cos(o.roll_rad), sr = std::sin(o.roll_rad);
  r[0] = cy * cp, r[1] = cy * sp * sr - sy * cr, r[2] = cy * sp * cr + sy * sr;
  r[3] = sy * cp, r[4] = sy * sp * sr + cy * cr, r[5] = sy * sp * cr - cy * sr;
  r[6] = -sp, r[7] = cp * sr, r[8] = cp * cr;
}

}  // namespace

TriangleMesh obstacle_world_triangles(const Obstacle& o) {
  TriangleMesh local;
  Vec3d scale = o.scale;
  if (o.shape == ObstacleShape::box) {
    for (int i = 0; i < 8; ++i)
      local.vertices.insert(local.vertices.end(),
                            {i & 1 ? 1.f : -1.f, i & 2 ? 1.f : -1.f, i & 4 ? 1.f : -1.f});
    for (const auto& f : kBoxFaces) local.indices.insert(local.indices.end(), {f[0], f[1], f[2]});
    scale = o.half_extents;
  } else if (o.mesh) {
    local = *o.mesh;
  }
  double r[9];
  rotation(o, r);
  TriangleMesh world;
  world.indices = std::move(local.indices);
  world.vertices.resize(local.vertices.size());
  for (std::size_t i = 0; i + 2 < local.vertices.size(); i += 3) {
    const double x = local.vertices[i] * scale.x, y = local.vertices[i + 1] * scale.y,
                 z = local.vertices[i + 2] * scale.z;
    world.vertices[i] = float(o.position.x + r[0] * x + r[1] * y + r[2] * z);
    world.vertices[i + 1] = float(o.position.y + r[3] * x + r[4] * y + r[5] * z);
    world.vertices[i + 2] = float(o.position.z + r[6] * x + r[7] * y + r[8] * z);
  }
  // A negative scale mirrors the mesh: flip the winding so faces still point outward.
  if (scale.x * scale.y * scale.z < 0)
    for (std::size_t t = 0; t + 2 < world.indices.size(); t += 3)
      std::swap(world.indices[t + 1], world.indices[t + 2]);
  return world;
}

}  // namespace singletrack
