// A part's collision box on the body that carries it (vehicle/part_shape): where the body is more
// than the part (a wheel's mass on it), the box stays at the part's own centre and axes.
#include "vehicle/part_shape.hpp"

#include <gtest/gtest.h>

#include <string>

#include "vehicle_fixture.hpp"

namespace singletrack {
namespace {

// The box's centre in body coordinates (x forward, z up from the rear contact, at rest).
btVector3 box_centre(const PartShape& s, const MassProperties& body, const PrincipalAxes& axes) {
  return axes.axes * s.box_in_body().getOrigin() + btVector3(btScalar(body.x), 0, btScalar(body.z));
}

// The box's lowest point in body coordinates: its centre less the reach of its half sizes
// along the box's own axes projected on z.
double box_bottom(const PartShape& s, const MassProperties& body, const PrincipalAxes& axes,
                  const Vec3d& half) {
  const btMatrix3x3 r = axes.axes * s.box_in_body().getBasis();
  const double reach = std::fabs(double(r[2][0])) * half.x + std::fabs(double(r[2][1])) * half.y +
                       std::fabs(double(r[2][2])) * half.z;
  return double(box_centre(s, body, axes).z()) - reach;
}

// A vehicle file's frame on its frame body.
struct FrameShape {
  VehicleParams p;
  MassProperties body;
  PrincipalAxes axes;
  PartShape shape;
  explicit FrameShape(const std::string& vehicle)
      : p(test::vehicle_params(vehicle)),
        body(frame_body_mass_properties(p)),
        axes(principal_axes(body)),
        shape(p.frame, body, axes) {}
};

TEST(PartShape, APartThatIsTheWholeBodyIsItsPlainBox) {
  // The prescribed motocross's frame without hubs: the body is the file's frame.
  const FrameShape f("motocross_prescribed");
  EXPECT_EQ(f.shape.shape().getShapeType(), BOX_SHAPE_PROXYTYPE);
  EXPECT_TRUE(f.shape.box_in_body().getOrigin().isZero());
}

TEST(PartShape, TheForksBoxStaysOnTheForkNotOnItsWheel) {
  // The free motocross's front assembly carries the 8 kg wheel at its hub (0.36 m up): the
  // body's centre is 0.16 m below the fork's own. The box is the fork's, about its com_m.
  const VehicleParams p = test::vehicle_params("motocross");
  ASSERT_TRUE(p.front_assembly);
  const BodyPart& fork = p.front_assembly->body;
  const MassProperties body =
      combine(mass_properties(fork),
              wheel_mass_properties(p.front, p.steering.wheelbase_m, p.front.radius_m));
  const PrincipalAxes axes = principal_axes(body);
  ASSERT_LT(body.z, fork.com.z - 0.1);
  const PartShape s(fork, body, axes);
  EXPECT_EQ(s.shape().getShapeType(), COMPOUND_SHAPE_PROXYTYPE);
  const btVector3 c = box_centre(s, body, axes);
  EXPECT_NEAR(double(c.x()), fork.com.x, 1e-6);
  EXPECT_NEAR(double(c.z()), fork.com.z, 1e-6);
  // Its bottom sits at the fork's own (com 0.75 m, half height 0.4 m, turned by the fork's
  // principal axes), not 0.16 m lower where the box centred on the body put it.
  const MassProperties own = mass_properties(fork);
  const double bottom = box_bottom(s, body, axes, fork.half_size_m);
  const PartShape alone(fork, own, principal_axes(own));
  EXPECT_NEAR(bottom, box_bottom(alone, own, principal_axes(own), fork.half_size_m), 1e-6);
  EXPECT_GT(bottom, body.z - fork.half_size_m.z + 0.1);
}

TEST(PartShape, AFreeFramesBoxStaysOnTheFrameNotOnTheRearWheel) {
  // The bicycle's frame carries the rear wheel's mass at its hub: the box stays at the frame's.
  const FrameShape f("bicycle");
  EXPECT_EQ(f.shape.shape().getShapeType(), COMPOUND_SHAPE_PROXYTYPE);
  const btVector3 c = box_centre(f.shape, f.body, f.axes);
  EXPECT_NEAR(double(c.x()), f.p.frame.com.x, 1e-6);
  EXPECT_NEAR(double(c.z()), f.p.frame.com.z, 1e-6);
}

}  // namespace
}  // namespace singletrack
