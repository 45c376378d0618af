#include "vehicle/mass_properties.hpp"

#include <cmath>

namespace singletrack {

MassProperties mass_properties(const BodyPart& part) {
  MassProperties m;
  m.mass_kg = part.mass_kg;
  m.x = part.com.x;
  m.z = part.com.z;
  m.ixx = part.inertia_kg_m2.x;
  m.iyy = part.inertia_kg_m2.y;
  m.izz = part.inertia_kg_m2.z;
  m.ixz = part.inertia_xz_kg_m2;
  return m;
}

MassProperties wheel_mass_properties(const WheelParams& w, double hub_x, double hub_z) {
  MassProperties m;
  m.mass_kg = w.mass_kg;
  m.x = hub_x;
  m.z = hub_z;
  m.ixx = m.izz = w.diametral_inertia_kg_m2;
  m.iyy = w.spin_inertia_kg_m2;
  return m;
}

MassProperties unsprung_mass_properties(const WheelParams& w, double hub_x, double hub_z) {
  MassProperties m;
  if (w.mass_kg > 0) {
    // The wheel with its own moments, the rest at the axle.
    m = wheel_mass_properties(w, hub_x, hub_z);
    m.mass_kg = w.unsprung_mass_kg;
    return m;
  }
  m.mass_kg = w.unsprung_mass_kg;
  m.x = hub_x;
  m.z = hub_z;
  const double disc = w.unsprung_mass_kg * w.radius_m * w.radius_m;
  m.ixx = m.izz = disc / 4;
  m.iyy = disc / 2;
  return m;
}

MassProperties combine(const MassProperties& a, const MassProperties& b) {
  MassProperties c;
  c.mass_kg = a.mass_kg + b.mass_kg;
  c.x = (a.mass_kg * a.x + b.mass_kg * b.x) / c.mass_kg;
  c.z = (a.mass_kg * a.z + b.mass_kg * b.z) / c.mass_kg;
  // Each part's tensor moved to the common centre: I + m (|d|^2 E - d d^T), d = (dx, 0, dz).
  for (const MassProperties* p : {&a, &b}) {
    const double dx = p->x - c.x, dz = p->z - c.z, m = p->mass_kg;
    c.ixx += p->ixx + m * dz * dz;
    c.iyy += p->iyy + m * (dx * dx + dz * dz);
    c.izz += p->izz + m * dx * dx;
    c.ixz += p->ixz - m * dx * dz;
  }
  return c;
}

MassProperties separate(const MassProperties& whole, const MassProperties& part) {
  MassProperties a;
  a.mass_kg = whole.mass_kg - part.mass_kg;
  a.x = (whole.mass_kg * whole.x - part.mass_kg * part.x) / a.mass_kg;
  a.z = (whole.mass_kg * whole.z - part.mass_kg * part.z) / a.mass_kg;
  // whole = a + part, each moved to the common centre (combine): take the part and both
  // parallel-axis terms off.
  a.ixx = whole.ixx - part.ixx;
  a.iyy = whole.iyy - part.iyy;
  a.izz = whole.izz - part.izz;
  a.ixz = whole.ixz - part.ixz;
  for (const MassProperties* p : {static_cast<const MassProperties*>(&a), &part}) {
    const double dx = p->x - whole.x, dz = p->z - whole.z, m = p->mass_kg;
    a.ixx -= m * dz * dz;
    a.iyy -= m * (dx * dx + dz * dz);
    a.izz -= m * dx * dx;
    a.ixz += m * dx * dz;
  }
  return a;
}

MassProperties frame_body_mass_properties(const VehicleParams& p) {
  MassProperties frame = mass_properties(p.frame);
  if (p.front_assembly) {
    frame = combine(frame, wheel_mass_properties(p.rear, 0.0, p.rear.radius_m));
    if (p.rear.has_unsprung_mass())
      frame = separate(frame, unsprung_mass_properties(p.rear, 0.0, p.rear.radius_m));
    return frame;
  }
  if (p.front.has_unsprung_mass())
    frame = separate(frame,
                     unsprung_mass_properties(p.front, p.steering.wheelbase_m, p.front.radius_m));
  if (p.rear.has_unsprung_mass())
    frame = separate(frame, unsprung_mass_properties(p.rear, 0.0, p.rear.radius_m));
  return frame;
}

MassProperties front_assembly_mass_properties(const VehicleParams& p) {
  const double L = p.steering.wheelbase_m;
  MassProperties front = combine(mass_properties(p.front_assembly->body),
                                 wheel_mass_properties(p.front, L, p.front.radius_m));
  if (p.front.has_unsprung_mass())
    front = separate(front, unsprung_mass_properties(p.front, L, p.front.radius_m));
  return front;
}

PrincipalAxes principal_axes(const MassProperties& m) {
  PrincipalAxes p;
  if (m.ixz == 0.0) {
    p.moments = btVector3(btScalar(m.ixx), btScalar(m.iyy), btScalar(m.izz));
    return p;
  }
  // The xz block [[ixx, ixz], [ixz, izz]]: an eigenvector (cos t, sin t) at
  // tan(2 t) = 2 ixz / (ixx - izz), taken within 45 deg of the body's x axis (atan, not atan2:
  // the axis nearer x whichever moment is larger), so that a part's collision box, which sits
  // in these axes, stays near the body's orientation.
  const double t = 0.5 * std::atan(2.0 * m.ixz / (m.ixx - m.izz));
  const double c = std::cos(t), s = std::sin(t);
  const double i1 = c * c * m.ixx + 2.0 * c * s * m.ixz + s * s * m.izz;
  const double i3 = s * s * m.ixx - 2.0 * c * s * m.ixz + c * c * m.izz;
  // Columns: e1 = (c, 0, s), y, e3 = e1 x y = (-s, 0, c).
  p.axes = btMatrix3x3(btScalar(c), 0, btScalar(-s), 0, 1, 0, btScalar(s), 0, btScalar(c));
  p.moments = btVector3(btScalar(i1), btScalar(m.iyy), btScalar(i3));
  p.identity = false;
  return p;
}

}  // namespace singletrack
