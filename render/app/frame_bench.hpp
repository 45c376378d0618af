// --bench-frames: the player's per-frame figures -- CPU time in the simulation and in culling
// and submission, draw calls and triangles -- over N frames after a few unmeasured ones (the
// probe scene's BVH, shader compiles, first uploads are not a frame's cost).
#pragma once

#include <chrono>

#include "scene/track_scene.hpp"

namespace singletrack::render {

class FrameBench {
 public:
  // Frames drawn before measuring starts.
  static constexpr int kWarmupFrames = 10;

  explicit FrameBench(int frames) : frames_(frames) {}
  void add_simulation(int frame, std::chrono::steady_clock::duration d);
  void add_drawing(int frame, std::chrono::steady_clock::duration d);
  void add_stats(int frame, const DrawStats& stats);
  // Whether the benchmark has all its frames (never without --bench-frames).
  bool done(int frames_drawn) const {
    return frames_ > 0 && frames_drawn >= kWarmupFrames + frames_;
  }
  // The figures, on standard output.
  void report(int width, int height) const;

 private:
  bool measuring(int frame) const { return frames_ > 0 && frame >= kWarmupFrames; }
  int frames_;
  double simulation_s_ = 0, drawing_s_ = 0;
  DrawStats totals_;
};

}  // namespace singletrack::render
