// A vehicle part's collision box on the rigid body that carries it. The box is the part's own
// extent (the vehicle file's half_size_m about the part's com_m, in the part's own principal
// axes); the body may carry more than the part -- a free-steering front assembly carries the
// front wheel's mass, a free-steering frame the rear's, a prescribed frame is its file's less
// the wheels' own masses on their hubs -- and its centre of mass and axes move with that. The
// box stays where the part is: centred on the body instead, the 12 kg motocross fork's box
// carried with its 8 kg wheel reached 0.16 m below the fork's own bottom, and with the fork
// compressed it struck the face of a ramp and threw the bars across (docs/PHYSICS.md).
#pragma once

#include <btBulletDynamicsCommon.h>

#include <memory>

#include "vehicle/mass_properties.hpp"

namespace singletrack {

class PartShape {
 public:
  // body: the mass properties of the whole body (body coordinates), axes: its principal axes.
  PartShape(const BodyPart& part, const MassProperties& body, const PrincipalAxes& axes);

  // What the rigid body collides with: the box itself where it sits at the body's centre of
  // mass in the body's axes (bit for bit as a plain box), else a compound holding it there.
  btCollisionShape& shape() const;
  // The box's centre and orientation in the body's principal frame (identity: at its centre).
  const btTransform& box_in_body() const { return box_in_body_; }

 private:
  std::unique_ptr<btBoxShape> box_;
  std::unique_ptr<btCompoundShape> compound_;
  btTransform box_in_body_;
};

}  // namespace singletrack
