#include "vehicle/wheel_contact.hpp"

#include <cmath>
#include <numbers>

namespace singletrack {

WheelGround wheel_ground(const WheelParams& p, double cos_to_up, double spring_length_m) {
  if (!(spring_length_m < p.suspension_length_m)) return WheelGround::out_of_reach;
  if (cos_to_up < std::cos(kMaxContactAngleDeg * std::numbers::pi / 180.0))
    return WheelGround::too_steep;
  if (spring_length_m < p.suspension_length_m - p.suspension_travel_m - p.radius_m)
    return WheelGround::beside_wheel;
  return WheelGround::rolling;
}

}  // namespace singletrack
