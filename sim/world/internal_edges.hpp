// Internal edges of the heightfield.
//
// A convex body rolling over a triangulated surface can touch the edge of the neighbouring
// triangle and get a contact normal that points along the edge-to-body direction instead of
// the surface normal: a bump at every cell edge, even on a perfect plane. Bullet's remedy is
// btGenerateInternalEdgeInfo + btAdjustInternalEdgeContacts; on a heightfield it does not fit
// ours: it precomputes a hash-map entry for every triangle (tens of millions on a 2 km track),
// keys triangles by (partId << 21 | index) with partId = 2 * column, which aliases once a grid
// is wider than 512 cells, and expects the mesh to be body B of the contact.
//
// So we handle them ourselves from the grid, in the contact-added callback. A contact whose
// terrain point lies on an edge of its triangle:
//  - at a convex edge (a ridge) keeps Bullet's edge normal: that is the physical contact;
//  - at a coplanar or concave edge, with a normal tilted off the face, is the bump: the body lies
//    over the neighbouring triangle. It becomes the body's contact with this triangle's plane
//    (the body's deepest point along the face normal, from its convex shape), the same contact
//    the neighbour reports. Straightening only the normal, as btAdjustInternalEdgeContacts
//    does, leaves the body's contact point off-centre, and the impulse there spins a rolling
//    body sideways; dropping the contact instead lets Bullet's manifold cache evict the true
//    one, and the body sinks for a few steps at every edge.
// Contacts inside a triangle take its face normal. The neighbour across each edge is known from
// the grid, so nothing is precomputed.
#pragma once

class btCollisionObjectWrapper;
class btManifoldPoint;

namespace singletrack {

class Heightmap;

// terrain: the wrapper whose shape is the heightfield triangle of this contact.
// terrain_is_b: whether the terrain is body B of the manifold point (Bullet's normal points
// from B towards A).
void straighten_terrain_contact(btManifoldPoint& cp, const btCollisionObjectWrapper* terrain,
                                const btCollisionObjectWrapper* body, bool terrain_is_b,
                                const Heightmap& heightmap);

}  // namespace singletrack
