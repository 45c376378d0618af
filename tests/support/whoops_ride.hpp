// A bike with its wheels' own masses ridden over a stretch of ground (tests of
// vehicle/unsprung_hub): the vertical acceleration RMS of the frame and of each wheel's own mass
// there, and how often each wheel left the ground and landed.
#pragma once

#include <array>
#include <cmath>

#include "singletrack/simulation.hpp"
#include "vehicle/single_track.hpp"

namespace singletrack::test {

struct WhoopsRide {
  double frame_rms_mps2 = 0;
  std::array<double, 2> hub_rms_mps2{};  // front, rear
  std::array<int, 2> lifts{}, landings{};
  int samples = 0;
  bool fell = false;  // the ride ended in a fall, at fell_at_s
  double fell_at_s = 0;
};

// Steps `sim` to its end (or a fall), sampling while the frame's centre is between from_x and
// to_x, m. The bike must have both hubs.
inline WhoopsRide ride_over(Simulation& sim, const SingleTrackBody& bike, double from_x,
                            double to_x) {
  const btRigidBody& frame = bike.frame();
  const btRigidBody* hubs[2] = {&bike.hub(true)->body(), &bike.hub(false)->body()};
  WhoopsRide r;
  double frame_sq = 0, hub_sq[2] = {0, 0}, last_v[3] = {0, 0, 0};
  bool was_down[2] = {true, true}, first = true;
  while (!sim.done()) {
    sim.step();
    const VehicleState& s = bike.vehicle_state();
    if (s.crash.falling) {
      r.fell = true;
      r.fell_at_s = sim.time_s();
      return r;
    }
    const double v[3] = {double(frame.getLinearVelocity().z()),
                         double(hubs[0]->getLinearVelocity().z()),
                         double(hubs[1]->getLinearVelocity().z())};
    const double x = double(frame.getCenterOfMassPosition().x());
    if (!first && x > from_x && x < to_x) {
      frame_sq += std::pow((v[0] - last_v[0]) / sim.dt(), 2);
      for (int w = 0; w < 2; ++w) hub_sq[w] += std::pow((v[w + 1] - last_v[w + 1]) / sim.dt(), 2);
      ++r.samples;
      for (int w = 0; w < 2; ++w) {
        const bool down = (w == 0 ? s.front : s.rear).contact;
        if (was_down[w] && !down) ++r.lifts[std::size_t(w)];
        if (!was_down[w] && down) ++r.landings[std::size_t(w)];
        was_down[w] = down;
      }
    }
    for (int i = 0; i < 3; ++i) last_v[i] = v[i];
    first = false;
  }
  if (r.samples > 0) {
    r.frame_rms_mps2 = std::sqrt(frame_sq / r.samples);
    for (int w = 0; w < 2; ++w) r.hub_rms_mps2[std::size_t(w)] = std::sqrt(hub_sq[w] / r.samples);
  }
  return r;
}

}  // namespace singletrack::test
