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

double suspension_load_n(const WheelParams& p, const SuspensionMotion& m) {
  const double c = m.compression_m;
  double load = p.spring_preload_n * std::min(1.0, c / kPreloadRampM) + p.spring_n_per_m * c +
                p.damping_n_s_per_m * m.rate_mps;
  if (c > p.suspension_travel_m)
    load += kBumpStopStiffnessFactor * p.spring_n_per_m * (c - p.suspension_travel_m);
  const double rigid_stop = p.spring_preload_n + p.spring_n_per_m * p.suspension_travel_m +
                            m.end_mass_kg * std::max(m.approach_mps, 0.0) / m.dt;
  return std::clamp(load, 0.0, std::max(rigid_stop, 0.0));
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
