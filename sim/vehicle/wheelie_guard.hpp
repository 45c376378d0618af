// The rider keeps the front wheel on the ground. Nothing else does once the pitch assist is off:
// thrust F at height h_t under a centre of mass at height h takes F (h - h_t) / L off the front
// wheel (wheelbase L), and full drive in a low gear takes all of it -- the front floats, the
// bars steer nothing and no lean can be held (seed 000 sec. 3.3, "it keeps on flipping while
// accelerating"). A rider gives no more drive than leaves the front a share of its static load;
// leaning back he lets it rise (a wheelie asked for).
#pragma once

#include "vehicle/vehicle_params.hpp"

namespace singletrack {

// The most drive force, N, the rider gives: the front load on a slope theta (+ uphill) under
// thrust F is [m g (l cos(theta) - h sin(theta)) - F (h - h_t)] / L for the whole vehicle's
// mass m and centre of mass l ahead of the rear contact and h above it (at rest); he keeps
// front_keep_share of the level ground's static load m g l / L, so
//   F <= m g (l cos(theta) - h sin(theta) - keep l) / (h - h_t),
// never below 0. Leaning back (rider_lean < 0) lifts the cap by 1 / (1 + rider_lean), gone at -1;
// a share of 0, or thrust at or above the centre of mass, sets no cap (infinity).
double wheelie_drive_cap_n(const VehicleParams& p, double slope_rad, double rider_lean,
                           double gravity_mps2);

}  // namespace singletrack
