// Edge-triggered keys (screenshot, help, camera, reset, tuning, ...) from the window system's
// key events, not from sampling the key state once a frame: at a few frames per second (Xvfb,
// a slow machine) a tap pressed and released between two frames is never seen down by
// sampling. Each press is queued as it arrives and taken once by the next frame; a key held
// down (the window system's repeats) fires once. No window system here: the app forwards its
// key callback (GLFW's key, action) and the queue is tested without a display.
#pragma once

#include <vector>

namespace singletrack::render {

class KeyPresses {
 public:
  // The window system's action codes (GLFW_RELEASE, GLFW_PRESS, GLFW_REPEAT).
  static constexpr int kRelease = 0, kPress = 1, kRepeat = 2;

  // From the key callback: a press is queued; repeats and releases are not presses.
  void on_key(int key, int action);
  // In the frame: whether `key` was pressed since the last end_frame() (once per press).
  bool pressed(int key) const;
  // Whether any key was pressed since the last end_frame() (a hint dismissed by any key).
  bool any() const { return !queued_.empty(); }
  // After the frame has read its presses.
  void end_frame() { queued_.clear(); }

 private:
  std::vector<int> queued_;
};

}  // namespace singletrack::render
