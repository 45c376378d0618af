// The drawn pose between two physics steps (the accumulator's remainder): positions lerped,
// rotations slerped, wheel and crank angles by their shortest way round.
#pragma once

#include "singletrack/body.hpp"

namespace singletrack::render {

BodyPose blend(const BodyPose& a, const BodyPose& b, double t);

}  // namespace singletrack::render
