#include "vehicle/vehicle_params.hpp"

#include "singletrack/angles.hpp"

namespace singletrack {

Vec2 VehicleParams::com() const {
  const double m = total_mass_kg();
  return {(frame.mass_kg * frame.com.x + rider.body.mass_kg * rider.body.com.x) / m,
          (frame.mass_kg * frame.com.z + rider.body.mass_kg * rider.body.com.z) / m};
}

double VehicleParams::caster_rad() const {
  return (90.0 - steering.head_angle_deg) * kRadPerDeg;
}

}  // namespace singletrack
