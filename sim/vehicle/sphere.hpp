// The test body "sphere": a solid, uniform sphere that rolls on the terrain. It has no controls;
// it exists to hold the world's contact, friction and terrain against exact laws (a sphere
// rolling without slipping accelerates at (5/7) g sin(alpha) down a slope).
#pragma once

#include <memory>

#include "singletrack/body.hpp"
#include "singletrack/toml_reader.hpp"
#include "singletrack/world.hpp"

namespace singletrack {

struct SphereParams {
  double mass_kg = 0.0;
  double radius_m = 0.0;
  // Multiplies the surface's friction coefficient mu at each contact, dimensionless.
  double friction_factor = 1.0;
  // When true the surface's rolling-resistance coefficient crr resists rolling; when false the
  // sphere is ideal (rigid on rigid ground: no rolling resistance).
  bool surface_rolling_resistance = false;

  static SphereParams read(const io::TableReader& table);
  // Solid uniform sphere: I = 2/5 m r^2.
  double inertia_kg_m2() const { return 0.4 * mass_kg * radius_m * radius_m; }
};

class SphereBody : public Body {
 public:
  SphereBody(const SphereParams& params, World& world, const StartState& start);
  ~SphereBody() override;

  std::string kind() const override { return "sphere"; }
  void before_step(const Controls&, double) override {}
  void after_step(double dt) override;
  BodyState state() const override;
  BodyPose pose() const override;
  void effective_params(ParamList& out) const override;
  void reset_to_checkpoint() override;

  const btRigidBody& rigid_body() const { return *body_; }

 private:
  void place();  // at the start, touching the ground, rolling at the start speed

  SphereParams params_;
  World& world_;
  std::unique_ptr<btSphereShape> shape_;
  std::unique_ptr<btDefaultMotionState> motion_;
  std::unique_ptr<btRigidBody> body_;
  StartState start_;          // where it was placed (a reset puts it back there)
  double heading_rad_ = 0.0;  // direction of travel, kept while at rest
  bool contact_ = false;
  std::uint8_t start_surface_ = 0;
};

}  // namespace singletrack
