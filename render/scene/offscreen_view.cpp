#include "scene/offscreen_view.hpp"

#include <stdexcept>
#include <string>

namespace singletrack::render {

namespace {
constexpr int kMinSide = 16, kMaxSide = 4096;  // pixels
}

OffscreenView::OffscreenView(int width, int height) : width_(width), height_(height) {
  if (width < kMinSide || width > kMaxSide || height < kMinSide || height > kMaxSide)
    throw std::invalid_argument("a frame of " + std::to_string(width) + " x " +
                                std::to_string(height) + " pixels (each side " +
                                std::to_string(kMinSide) + ".." + std::to_string(kMaxSide) + ")");
  WindowOptions options;
  options.width = width;
  options.height = height;
  options.visible = false;
  options.resizable = false;
  options.vsync = false;
  window_ = open_gl_window(options);
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glGenRenderbuffers(1, &color_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    release();
    throw std::runtime_error("the offscreen framebuffer is incomplete (status " +
                             std::to_string(status) + ")");
  }
  renderer_ = std::make_unique<Renderer>();
}

OffscreenView::~OffscreenView() {
  release();
}

void OffscreenView::release() {
  if (!window_) return;
  glfwMakeContextCurrent(window_);
  models_ = {};
  renderer_.reset();
  glDeleteRenderbuffers(1, &depth_);
  glDeleteRenderbuffers(1, &color_);
  glDeleteFramebuffers(1, &framebuffer_);
  close_gl_window(window_);
  window_ = nullptr;
}

std::vector<std::uint8_t> OffscreenView::draw(const Simulation& sim, double dt) {
  glfwMakeContextCurrent(window_);
  if (sim.shared_track() != models_track_ || sim.scenario().vehicle != models_vehicle_) {
    models_ = load_scene_models(sim);
    models_track_ = sim.shared_track();
    models_vehicle_ = sim.scenario().vehicle;
  }
  // Another simulation, or this one gone back (a reset, a restore): the camera starts afresh.
  if (&sim != last_sim_ || sim.step_index() < last_step_) camera_ = Camera{};
  last_sim_ = &sim;
  last_step_ = sim.step_index();

  const BodyPose pose = sim.body().pose();
  const View view = camera_.view(pose, width_, height_, dt);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  renderer_->draw(view, *models_.track, models_.bike.get(), &pose, models_.rider.get());
  std::vector<std::uint8_t> rows(std::size_t(width_) * std::size_t(height_) * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  // OpenGL's first row is the bottom one: turn the picture over.
  std::vector<std::uint8_t> out(rows.size());
  const std::size_t row = std::size_t(width_) * 3;
  for (int y = 0; y < height_; ++y)
    std::copy_n(rows.begin() + std::ptrdiff_t(std::size_t(height_ - 1 - y) * row), row,
                out.begin() + std::ptrdiff_t(std::size_t(y) * row));
  return out;
}

}  // namespace singletrack::render
