#include "vehicle/vehicle_params.hpp"

#include <cmath>

#include "singletrack/angles.hpp"

namespace singletrack {

namespace {
// The masses at rest and where they sit: frame, rider, and a front assembly with the wheels.
template <class Fn>
void for_each_mass(const VehicleParams& p, Fn fn) {
  fn(p.frame.mass_kg, p.frame.com);
  if (p.has_rider) fn(p.rider.body.mass_kg, p.rider.body.com);
  if (p.front_assembly) {
    fn(p.front_assembly->body.mass_kg, p.front_assembly->body.com);
    fn(p.rear.mass_kg, Vec2{0.0, p.rear.radius_m});
    fn(p.front.mass_kg, Vec2{p.steering.wheelbase_m, p.front.radius_m});
  }
}
}  // namespace

double VehicleParams::total_mass_kg() const {
  double m = 0;
  for_each_mass(*this, [&](double mass, const Vec2&) { m += mass; });
  return m;
}

Vec2 VehicleParams::com() const {
  const double m = total_mass_kg();
  Vec2 moment;
  for_each_mass(*this, [&](double mass, const Vec2& at) {
    moment.x += mass * at.x;
    moment.z += mass * at.z;
  });
  return {moment.x / m, moment.z / m};
}

double VehicleParams::caster_rad() const {
  return (90.0 - steering.head_angle_deg) * kRadPerDeg;
}

double VehicleParams::trail_m() const {
  if (!front_assembly) return steering.trail_m;
  const double lambda = caster_rad();
  return (front.radius_m * std::sin(lambda) - front_assembly->fork_offset_m) / std::cos(lambda);
}

}  // namespace singletrack
