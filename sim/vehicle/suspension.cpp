#include "vehicle/suspension.hpp"

#include <algorithm>

namespace singletrack {

namespace {
// Past full compression the bump stop takes over, this many times stiffer than the spring.
constexpr double kBumpStopStiffnessFactor = 20.0;
// Compression over which a spring's preload builds up from zero, m: touching down is not a step
// in force.
constexpr double kPreloadRampM = 0.001;
}  // namespace

double suspension_force_n(const WheelParams& p, double c, double rate_mps) {
  // A damper has a coefficient for each way (bump and rebound): rate_mps > 0 is compressing.
  const double damping = rate_mps > 0 ? p.damping_n_s_per_m : p.rebound_damping_n_s_per_m;
  // Past full extension (a hub the slider lets by a little, vehicle/unsprung_hub) the spring
  // has let go of its preload: the top-out stop holds it there.
  double force = p.spring_preload_n * std::clamp(c / kPreloadRampM, 0.0, 1.0) +
                 p.spring_n_per_m * c + damping * rate_mps;
  if (c > p.suspension_travel_m)
    force += kBumpStopStiffnessFactor * p.spring_n_per_m * (c - p.suspension_travel_m);
  return force;
}

double suspension_load_n(const WheelParams& p, const SuspensionMotion& m) {
  const double load = suspension_force_n(p, m.compression_m, m.rate_mps);
  const double rigid_stop = p.spring_preload_n + p.spring_n_per_m * p.suspension_travel_m +
                            m.end_mass_kg * std::max(m.approach_mps, 0.0) / m.dt;
  return std::clamp(load, 0.0, std::max(rigid_stop, 0.0));
}

WheelParams tyre_vertical_spring(const WheelParams& wheel) {
  WheelParams tyre;
  tyre.spring_n_per_m = wheel.tyre_stiffness_n_per_m;
  tyre.damping_n_s_per_m = wheel.tyre_damping_n_s_per_m;
  tyre.rebound_damping_n_s_per_m = wheel.tyre_damping_n_s_per_m;  // a tyre damps alike both ways
  tyre.suspension_travel_m = wheel.tyre_deflection_limit_m;
  return tyre;
}

double suspension_spring_energy_j(const WheelParams& p, double compression_m) {
  // Past the travel the stop gives back no more than the spring's force at full travel (the
  // rigid stop's cap when not coming in): what it took beyond that going in is lost.
  const double travel = std::max(p.suspension_travel_m, 0.0);
  const double c = std::max(compression_m, 0.0), within = std::min(c, travel);
  const double ramp = std::min(within, kPreloadRampM);
  double e = p.spring_preload_n * (ramp * ramp / (2 * kPreloadRampM) + (within - ramp)) +
             0.5 * p.spring_n_per_m * within * within;
  if (c > travel) e += (p.spring_preload_n + p.spring_n_per_m * travel) * (c - travel);
  return e;
}

}  // namespace singletrack
