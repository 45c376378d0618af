// What draws one simulation: its track's scene and, for a single-track vehicle, the rider and
// bike models from content/models (built by make_models, or an artist's replacements with the
// same bone and node names); the test sphere is drawn as a ball. Needs a current GL context.
#pragma once

#include <memory>

#include "scene/bike_model.hpp"
#include "scene/rider_model.hpp"
#include "scene/track_scene.hpp"
#include "singletrack/simulation.hpp"

namespace singletrack::render {

struct SceneModels {
  std::unique_ptr<TrackScene> track;
  std::unique_ptr<RiderModel> rider;  // null for a body without one
  std::unique_ptr<BikeModel> bike;
};

// Throws InputError naming the vehicle when its models are missing.
SceneModels load_scene_models(const Simulation& sim);

}  // namespace singletrack::render
