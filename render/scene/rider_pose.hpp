// The rider's bones posed from the simulation every frame: the torso on the rider body (leant
// towards the bars, further with his weight forward, swaying slightly with pedalling), the pelvis
// on the bike's seat moved by his weight shift on the mount, the legs by
// two-bone IK onto the pedals or footpegs, the hands on the grips (seed 001 sec. 5.2, 7.4.1).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "scene/bike_rig.hpp"
#include "singletrack/body.hpp"

namespace singletrack::render {

class RiderSkeleton;

// Two-bone IK in a plane: the knee (or elbow) for a hip at `root` reaching `target` with bone
// lengths a and b, bending towards `bend` (a direction). Unreachable targets stretch the limb
// straight towards them.
glm::vec3 two_bone_joint(glm::vec3 root, glm::vec3 target, float a, float b, glm::vec3 bend);

// Each bone's world transform (its bind orientation turned onto the posed segment) for `pose`,
// with the bike's points from BikeRig::rider_targets; the limbs keep the skeleton's own lengths.
std::vector<glm::mat4> rider_bones(const RiderSkeleton& skeleton, const BikeRig::RiderTargets& bike,
                                   const BodyPose& pose);

}  // namespace singletrack::render
