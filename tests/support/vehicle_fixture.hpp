// A vehicle file's parameters and a Bullet world on a procedural track, for the tests of the
// single-track vehicle's parts (wheel, rider mount, drivetrain, stabiliser, crash monitor).
#pragma once

#include <memory>
#include <string>

#include "singletrack/content_paths.hpp"
#include "singletrack/procedural.hpp"
#include "singletrack/toml_reader.hpp"
#include "singletrack/world.hpp"
#include "vehicle/vehicle_params.hpp"
#include "vehicle/vehicle_read.hpp"

namespace singletrack::test {

inline VehicleParams vehicle_params(const std::string& name) {
  const toml::table doc = io::parse_toml_file(*find_content("vehicles/" + name + ".toml"));
  io::TableReader root(doc, name + ".toml");
  root.accept("kind");
  VehicleParams p = read_vehicle_params(root);
  root.finish();
  return p;
}

inline std::unique_ptr<World> world_on(const std::string& track_spec) {
  return std::make_unique<World>(std::make_shared<const Track>(make_procedural_track(track_spec)),
                                 WorldSettings{});
}

// A free rigid body (a box of the given mass, unit inertia) at `at`, added to the world; the
// world removes nothing: the owner removes it before the world goes.
struct LooseBody {
  LooseBody(World& w, double mass_kg, const btVector3& at) : world(w) {
    btRigidBody::btRigidBodyConstructionInfo info(btScalar(mass_kg), nullptr, &shape,
                                                  btVector3(1, 1, 1));
    info.m_startWorldTransform.setOrigin(at);
    body = std::make_unique<btRigidBody>(info);
    body->setActivationState(DISABLE_DEACTIVATION);
    world.dynamics().addRigidBody(body.get());
  }
  ~LooseBody() { world.dynamics().removeRigidBody(body.get()); }
  World& world;
  btBoxShape shape{btVector3(0.1f, 0.1f, 0.1f)};
  std::unique_ptr<btRigidBody> body;
};

}  // namespace singletrack::test
