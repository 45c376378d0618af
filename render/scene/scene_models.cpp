#include "scene/scene_models.hpp"

#include <filesystem>

#include "singletrack/content_paths.hpp"
#include "singletrack/error.hpp"

namespace singletrack::render {

SceneModels load_scene_models(const Simulation& sim) {
  namespace fs = std::filesystem;
  SceneModels m;
  const Track& t = sim.track();
  const fs::path folder = fs::is_directory(t.source) ? fs::path(t.source) : fs::path();
  m.track = std::make_unique<TrackScene>(t, folder);
  const std::string& vehicle = sim.scenario().vehicle;
  const bool single_track = sim.body().pose().wheels.size() >= 2;
  if (single_track) {
    const auto rider = find_content("models/rider.glb");
    const auto bike = find_bike_model(vehicle);
    if (!rider || !bike)
      throw InputError(vehicle, "model",
                       std::string("no ") + (rider ? "bike" : "rider") +
                           " model in content/models (the build writes them: cmake --build "
                           "--preset release)");
    m.rider = std::make_unique<RiderModel>(*rider);
    m.bike = std::make_unique<BikeModel>(std::make_unique<BikeRig>(*bike), m.rider.get());
  } else {
    m.bike = std::make_unique<BikeModel>(nullptr, nullptr);
  }
  return m;
}

}  // namespace singletrack::render
