// The tuning panel (key T): the steering gains Cs, Cn, Cy (seed 000 eq. 3), the stabiliser's
// spring and damping per axis, the rider's mount spring and the thrust point, changed live and
// saved back to the vehicle file -- seed 000's authors tuned these by trial; this makes a trial
// a slider's drag.
#pragma once

#include <string>

#include "singletrack/simulation.hpp"

namespace singletrack::render {

class TuningPanel {
 public:
  // Inside an ImGui frame.
  void draw(Simulation& sim, int height);

 private:
  std::string status_;
};

}  // namespace singletrack::render
