// Mass properties of the vehicle's bodies (vehicle/mass_properties): the parallel-axis sum of
// rigidly joined parts and the principal axes Bullet is given.
#include "vehicle/mass_properties.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>
#include <vector>

namespace singletrack {
namespace {

// The tensor back from the principal axes: R diag(moments) R^T.
btMatrix3x3 tensor_of(const PrincipalAxes& p) {
  btMatrix3x3 d(p.moments.x(), 0, 0, 0, p.moments.y(), 0, 0, 0, p.moments.z());
  return p.axes * d * p.axes.transpose();
}

TEST(MassProperties, PrincipalAxesRebuildTheTensorAndStayNearTheBodysX) {
  // Both orders of the moments: the axes turn by at most 45 deg, so a part's box keeps lying
  // along the body (a frame's long box standing on end went through the ground).
  for (const auto& [ixx, izz, ixz] :
       std::vector<std::tuple<double, double, double>>{{9.2, 2.8, -2.4},  // the benchmark's B
                                                       {0.5145, 0.972, -0.0568},  // izz > ixx
                                                       {1.0, 1.0, 0.3}}) {        // equal moments
    MassProperties m;
    m.mass_kg = 1;
    m.ixx = ixx, m.iyy = 2.0, m.izz = izz, m.ixz = ixz;
    const PrincipalAxes p = principal_axes(m);
    EXPECT_FALSE(p.identity);
    const btMatrix3x3 t = tensor_of(p);
    EXPECT_NEAR(double(t[0][0]), ixx, 1e-5);
    EXPECT_NEAR(double(t[2][2]), izz, 1e-5);
    EXPECT_NEAR(double(t[0][2]), ixz, 1e-5);
    EXPECT_NEAR(double(t[1][1]), 2.0, 1e-6);
    const btVector3 x_axis = p.axes.getColumn(0);
    EXPECT_GE(double(x_axis.x()), std::cos(std::numbers::pi / 4) - 1e-6) << ixx << " " << izz;
    EXPECT_NEAR(double(x_axis.y()), 0.0, 1e-9);
  }
  MassProperties plain;
  plain.ixx = 1, plain.iyy = 2, plain.izz = 3;
  const PrincipalAxes p = principal_axes(plain);
  EXPECT_TRUE(p.identity);
  EXPECT_EQ(double(p.moments.z()), 3.0);
}

TEST(MassProperties, JoinedPartsSumAboutTheirCommonCentre) {
  // Two 1 kg points at (0, 0) and (1, 1) with no inertia of their own: centre (0.5, 0.5),
  // ixx = izz = 2 x 0.25, iyy = 2 x 0.5, ixz = -sum m dx dz = -0.5.
  MassProperties a, b;
  a.mass_kg = b.mass_kg = 1;
  b.x = b.z = 1;
  const MassProperties c = combine(a, b);
  EXPECT_DOUBLE_EQ(c.mass_kg, 2);
  EXPECT_DOUBLE_EQ(c.x, 0.5);
  EXPECT_DOUBLE_EQ(c.z, 0.5);
  EXPECT_DOUBLE_EQ(c.ixx, 0.5);
  EXPECT_DOUBLE_EQ(c.izz, 0.5);
  EXPECT_DOUBLE_EQ(c.iyy, 1.0);
  EXPECT_DOUBLE_EQ(c.ixz, -0.5);
}

}  // namespace
}  // namespace singletrack
