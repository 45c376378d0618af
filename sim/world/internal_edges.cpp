#include "world/internal_edges.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <BulletCollision/NarrowPhaseCollision/btManifoldPoint.h>

#include <cmath>

#include "singletrack/heightmap.hpp"

namespace singletrack {

namespace {

struct GridVertex {
  int c, r;
};

// World position of grid sample (c, r), or false if it lies outside the grid.
bool sample_point(const Heightmap& hm, int c, int r, btVector3& out) {
  if (c < 0 || r < 0 || c >= hm.width() || r >= hm.height()) return false;
  out.setValue(btScalar(hm.origin_x() + c * hm.cell_m()), btScalar(hm.origin_y() + r * hm.cell_m()),
               btScalar(hm.sample(c, r)));
  return true;
}

// Distance from p to segment ab.
btScalar segment_distance(const btVector3& p, const btVector3& a, const btVector3& b) {
  const btVector3 ab = b - a;
  const btScalar len2 = ab.length2();
  btScalar t = len2 > 0 ? (p - a).dot(ab) / len2 : 0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  return (p - (a + ab * t)).length();
}

}  // namespace

void straighten_terrain_contact(btManifoldPoint& cp, const btCollisionObjectWrapper* terrain,
                                const btCollisionObjectWrapper* body, bool terrain_is_b,
                                const Heightmap& hm) {
  const auto* tri = static_cast<const btTriangleShape*>(terrain->getCollisionShape());
  const btTransform& xf = terrain->getWorldTransform();
  const double cell = hm.cell_m();

  // The triangle's samples on the grid. Heightfield-local x = (c - (W-1)/2) * cell.
  GridVertex g[3];
  btVector3 v[3];
  for (int i = 0; i < 3; ++i) {
    const btVector3 local = tri->m_vertices1[i];
    g[i].c = static_cast<int>(std::lround(local.x() / cell + (hm.width() - 1) / 2.0));
    g[i].r = static_cast<int>(std::lround(local.y() / cell + (hm.height() - 1) / 2.0));
    if (!sample_point(hm, g[i].c, g[i].r, v[i])) return;
  }
  btVector3 face = (v[1] - v[0]).cross(v[2] - v[0]);
  if (face.length2() <= 0) return;
  face.normalize();
  if (face.z() < 0) face = -face;  // a heightfield's surface faces up

  const btVector3 on_terrain = terrain_is_b ? cp.m_positionWorldOnB : cp.m_positionWorldOnA;
  const btScalar on_edge = btScalar(std::max(1e-4, 1e-3 * cell));
  const btScalar flat = btScalar(1e-6 * cell);
  bool on_smooth_edge = false;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    if (segment_distance(on_terrain, v[i], v[j]) > on_edge) continue;
    // Grid triangles pair into parallelograms: the neighbour across edge (i, j) has its far
    // sample at g[i] + g[j] - g[k].
    btVector3 far;
    if (sample_point(hm, g[i].c + g[j].c - g[k].c, g[i].r + g[j].r - g[k].r, far) &&
        face.dot(far - v[i]) < -flat)
      return;  // a ridge: the edge normal Bullet found is the physical one
    on_smooth_edge = true;
  }

  const btVector3 normal_on_b = terrain_is_b ? face : -face;
  if (on_smooth_edge && cp.m_normalWorldOnB.dot(normal_on_b) < btScalar(1.0 - 1e-6) &&
      body->getCollisionShape()->isConvex()) {
    // The body is closest to this triangle's edge only because it lies over the coplanar or
    // concave neighbour: the edge normal is the bump. Replace the contact by the body's contact
    // with this triangle's plane -- its deepest point along the face normal -- which is what
    // the neighbour reports too, so Bullet's manifold merges them into one steady contact.
    const auto* convex = static_cast<const btConvexShape*>(body->getCollisionShape());
    const btTransform& bx = body->getWorldTransform();
    const btVector3 into_ground = -face;
    const btVector3 deepest =
        bx * convex->localGetSupportingVertex(bx.getBasis().transpose() * into_ground);
    const btScalar gap = (deepest - v[0]).dot(face);
    const btVector3 on_plane = deepest - face * gap;
    cp.m_normalWorldOnB = normal_on_b;
    cp.m_distance1 = gap;
    if (terrain_is_b) {
      cp.m_positionWorldOnA = deepest;
      cp.m_positionWorldOnB = on_plane;
      cp.m_localPointA = bx.invXform(deepest);
      cp.m_localPointB = xf.invXform(on_plane);
    } else {
      cp.m_positionWorldOnA = on_plane;
      cp.m_positionWorldOnB = deepest;
      cp.m_localPointA = xf.invXform(on_plane);
      cp.m_localPointB = bx.invXform(deepest);
    }
    return;
  }
  // Interior of the triangle (or exactly over a shared edge): the face normal, as found.
  if (cp.m_normalWorldOnB.dot(normal_on_b) > 0) cp.m_normalWorldOnB = normal_on_b;
}

}  // namespace singletrack
