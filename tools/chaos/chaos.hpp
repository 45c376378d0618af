// Physics chaos: seeded random-input episodes that try to break the simulation -- piecewise
// random throttle, brakes, lean and rider lean, extremes and rapid switching, drops from
// 20 m, 40 m/s into walls -- and the rules every one must keep: the process never crashes, no
// state is ever NaN/Inf, no rigid body's centre ever goes more than 5 cm below the terrain,
// crashes end in a fall and a reset, and coasting (no drive, no brakes) never gains energy.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace singletrack {
class Simulation;
}

namespace singletrack::chaos {

enum class EpisodeKind { random_inputs, drop, wall };

struct EpisodeSpec {
  std::string track;    // a content track or procedural spec
  std::string vehicle;  // bicycle, motocross
  EpisodeKind kind = EpisodeKind::random_inputs;
  double duration_s = 60;
  std::uint64_t seed = 1;
};

struct EpisodeResult {
  long long steps = 0;
  int falls = 0, resets = 0, invalid_states = 0;
  double deepest_below_terrain_m = 0;  // the most any body's centre went under the ground
  double deepest_at_s = 0;             // when
  double largest_coasting_gain_j = 0;  // energy gained over a coasting stretch (should be <= 0)
  std::vector<std::string> violations;
};

// The rules' limits.
inline constexpr double kMaxBelowTerrainM = 0.05;
// Energy a coasting stretch may gain, J: the integration's own error at 240 Hz (a fraction of
// a joule per second on a 250 kg system); a real gain (a force doing work it should not) is
// orders of magnitude more.
inline constexpr double kCoastingToleranceJ = 5.0;

EpisodeResult run_episode(const EpisodeSpec& spec);

// Everything the run's bodies hold, J: the kinetic (linear and rotational) and potential
// energy of every moving rigid body, and what the body holds besides (Body::stored_energy_j:
// wheel spin, suspension and rider-mount springs). Coasting may not increase it by more than
// the stabiliser's work (Body::stabiliser_work_j), the one actuator that acts while coasting.
double total_energy_j(Simulation& sim);

// The episodes of a campaign: `per_pair` of each kind mix per vehicle per track.
std::vector<EpisodeSpec> campaign(const std::vector<std::string>& tracks,
                                  const std::vector<std::string>& vehicles, int per_pair,
                                  double duration_s, std::uint64_t seed);

}  // namespace singletrack::chaos
