// Mass properties of the vehicle's rigid bodies, in body coordinates (x forward, y left, z up;
// vehicle_params.hpp). A single-track vehicle is symmetric about its xz plane, so a body's
// inertia tensor has one product, I_xz; Bullet wants principal moments, so a body with a
// product gets principal axes turned about y (PrincipalAxes), and everything that speaks of
// body coordinates maps through them (vehicle/body_frame.hpp).
#pragma once

#include <btBulletDynamicsCommon.h>

#include "vehicle/vehicle_params.hpp"

namespace singletrack {

struct MassProperties {
  double mass_kg = 0;
  double x = 0, z = 0;               // centre of mass, body coordinates, m
  double ixx = 0, iyy = 0, izz = 0;  // about the centre of mass, body axes, kg m^2
  double ixz = 0;                    // the tensor's xz element, kg m^2
};

MassProperties mass_properties(const BodyPart& part);
// A wheel as a disc at its hub: spin moment about y, diametral about x and z.
MassProperties wheel_mass_properties(const WheelParams& wheel, double hub_x, double hub_z);
// A wheel's unsprung mass (vehicle/unsprung_hub) at its hub: wheel, tyre, brake and the moving
// part of the fork or swingarm. Where the file gives the wheel's own mass and moments (a
// free-steering vehicle), the wheel with them and the rest a point at the axle (the brake, the
// sliding legs and the swingarm's end lie near it); else a uniform disc of the wheel's radius,
// m R^2 / 4 about a diameter and m R^2 / 2 about the axle (a spoked wheel's rim holds more, the
// axle's parts less).
MassProperties unsprung_mass_properties(const WheelParams& wheel, double hub_x, double hub_z);
// Two rigidly joined parts as one: the parallel-axis theorem about their common centre.
MassProperties combine(const MassProperties& a, const MassProperties& b);
// What is left of `whole` without `part` (combine's inverse: combine(separate(w, p), p) == w):
// a frame whose file counts its wheels, less the wheels that move on their own.
MassProperties separate(const MassProperties& whole, const MassProperties& part);

// The frame's rigid body: on a free-steering vehicle the file's frame with the rear wheel's mass
// on it; on a prescribed-steering one the file's frame, wheels included. Either less the
// wheels' own masses on their suspensions (vehicle/unsprung_hub) that it carries, at their hubs
// as the file describes them (one radius up).
MassProperties frame_body_mass_properties(const VehicleParams& p);
// A free-steering vehicle's front body: the file's front assembly with the front wheel's mass,
// less the wheel's own mass on its suspension where it has one (a fork's sliding legs and the
// wheel move on the fork; the crown, bars and stanchions turn with the bars only).
MassProperties front_assembly_mass_properties(const VehicleParams& p);

// The inertia's principal axes: their directions in body coordinates (the matrix's columns,
// a rotation about y of at most 45 deg) and the moments about them. Without a product the axes
// are the body's own (identity), bit for bit.
struct PrincipalAxes {
  btMatrix3x3 axes = btMatrix3x3::getIdentity();
  btVector3 moments;
  bool identity = true;
};
PrincipalAxes principal_axes(const MassProperties& m);

}  // namespace singletrack
