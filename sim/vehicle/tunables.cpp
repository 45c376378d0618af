#include "vehicle/tunables.hpp"

#include <cmath>

namespace singletrack {

namespace {
double* tunable_field(VehicleParams& p, const std::string& key) {
  if (key == "steering.cs") return &p.steering.cs;
  if (key == "steering.cn") return &p.steering.cn;
  if (key == "steering.cy") return &p.steering.cy;
  if (key == "stabiliser.roll.spring_nm_per_rad") return &p.stabiliser.roll.spring_nm_per_rad;
  if (key == "stabiliser.roll.damping_nm_s_per_rad") return &p.stabiliser.roll.damping_nm_s_per_rad;
  if (key == "stabiliser.pitch.spring_nm_per_rad") return &p.stabiliser.pitch.spring_nm_per_rad;
  if (key == "stabiliser.pitch.damping_nm_s_per_rad")
    return &p.stabiliser.pitch.damping_nm_s_per_rad;
  if (key == "rider.spring_n_per_m[0]") return &p.rider.spring_n_per_m.x;
  if (key == "rider.spring_n_per_m[1]") return &p.rider.spring_n_per_m.y;
  if (key == "rider.spring_n_per_m[2]") return &p.rider.spring_n_per_m.z;
  if (key == "rider.damping_n_s_per_m[0]") return &p.rider.damping_n_s_per_m.x;
  if (key == "rider.damping_n_s_per_m[1]") return &p.rider.damping_n_s_per_m.y;
  if (key == "rider.damping_n_s_per_m[2]") return &p.rider.damping_n_s_per_m.z;
  if (key == "drive.thrust_point_m[0]") return &p.drive.thrust_point.x;
  if (key == "drive.thrust_point_m[1]") return &p.drive.thrust_point.z;
  return nullptr;
}
struct TunableRange {
  const char* key;
  double min, max;
  const char* unit;
};
constexpr TunableRange kTunables[] = {
    {"steering.cs", 0, 400, "m/s"},
    {"steering.cn", -50, 50, "m/s"},
    {"steering.cy", -50, 50, "m/s"},
    {"stabiliser.roll.spring_nm_per_rad", 0, 50000, "N m/rad"},
    {"stabiliser.roll.damping_nm_s_per_rad", 0, 5000, "N m s/rad"},
    {"stabiliser.pitch.spring_nm_per_rad", 0, 50000, "N m/rad"},
    {"stabiliser.pitch.damping_nm_s_per_rad", 0, 5000, "N m s/rad"},
    {"rider.spring_n_per_m[0]", 1000, 200000, "N/m"},
    {"rider.spring_n_per_m[1]", 1000, 200000, "N/m"},
    {"rider.spring_n_per_m[2]", 1000, 200000, "N/m"},
    {"rider.damping_n_s_per_m[0]", 10, 20000, "N s/m"},
    {"rider.damping_n_s_per_m[1]", 10, 20000, "N s/m"},
    {"rider.damping_n_s_per_m[2]", 10, 20000, "N s/m"},
    {"drive.thrust_point_m[0]", -1, 2, "m"},
    {"drive.thrust_point_m[1]", -0.5, 1.5, "m"},
};
}  // namespace

std::vector<Tunable> vehicle_tunables(const VehicleParams& params) {
  std::vector<Tunable> out;
  VehicleParams copy = params;
  for (const TunableRange& t : kTunables)
    out.push_back({t.key, *tunable_field(copy, t.key), t.min, t.max, t.unit});
  return out;
}

bool set_vehicle_tunable(VehicleParams& params, const std::string& key, double value) {
  for (const TunableRange& t : kTunables) {
    if (key != t.key) continue;
    if (!std::isfinite(value) || value < t.min || value > t.max) return false;
    *tunable_field(params, key) = value;
    return true;
  }
  return false;
}

}  // namespace singletrack
