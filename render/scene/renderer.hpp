// One frame: the sun's shadow map, a sky gradient, the track and the bike lit by the sun with
// distance fog. The renderer only reads what it is given.
#pragma once

#include <glm/glm.hpp>
#include <memory>

#include "gl/shader.hpp"
#include "scene/bike_model.hpp"
#include "scene/track_scene.hpp"

namespace singletrack::render {

struct View {
  glm::vec3 eye, target, up{0, 0, 1};
  float fov_deg = 60;
  int width = 1280, height = 720;
};

// The camera's projection times view, as the renderer draws with it.
glm::mat4 view_projection(const View& view);

class RiderModel;

class Renderer {
 public:
  Renderer();
  ~Renderer();
  // Draws the scene; bike may be null (nothing to draw on the track).
  // `ghost`: a second pose of the bike drawn translucent (the best lap's ghost), or null.
  DrawStats draw(const View& view, const TrackScene& track, const BikeModel* bike,
                 const BodyPose* pose, const RiderModel* rider = nullptr,
                 const BodyPose* ghost = nullptr);

 private:
  std::unique_ptr<Shader> lit_, depth_, sky_, skinned_lit_, skinned_depth_;
  GLuint shadow_fbo_ = 0, shadow_map_ = 0, sky_vao_ = 0;
};

}  // namespace singletrack::render
