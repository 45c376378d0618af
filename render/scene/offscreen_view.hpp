// Frames of a simulation drawn off screen, as RGB pixels: the player's renderer and chase
// camera, in a hidden window's OpenGL context, into a framebuffer of its own (what a window
// system does with a hidden window's own buffer is its business). For the Python environments'
// render() and any program that wants pictures without showing a window.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gl/context.hpp"
#include "gl/gl.hpp"
#include "scene/renderer.hpp"
#include "scene/scene_models.hpp"
#include "singletrack/simulation.hpp"
#include "ui/camera.hpp"

namespace singletrack::render {

class OffscreenView {
 public:
  // Sizes from 16 to 4096 pixels a side (std::invalid_argument otherwise); throws
  // std::runtime_error without a display or OpenGL 3.3.
  OffscreenView(int width, int height);
  ~OffscreenView();
  OffscreenView(const OffscreenView&) = delete;
  OffscreenView& operator=(const OffscreenView&) = delete;

  // The simulation's state now, seen by the chase camera (eased over `dt` seconds since the
  // previous frame; a new episode places it afresh): width x height x 3 bytes, RGB, the top
  // row first. The track's scene and the models are loaded at the first frame of a track or
  // vehicle and kept while they stay the same.
  std::vector<std::uint8_t> draw(const Simulation& sim, double dt);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void release();  // the GL objects and the window, once

  int width_, height_;
  GLFWwindow* window_ = nullptr;
  GLuint framebuffer_ = 0, color_ = 0, depth_ = 0;
  std::unique_ptr<Renderer> renderer_;
  Camera camera_;
  SceneModels models_;
  std::shared_ptr<const Track> models_track_;
  std::string models_vehicle_;
  const Simulation* last_sim_ = nullptr;
  long long last_step_ = -1;
};

}  // namespace singletrack::render
