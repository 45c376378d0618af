#include "app/frame_bench.hpp"

#include <cstdio>

namespace singletrack::render {

void FrameBench::add_simulation(int frame, std::chrono::steady_clock::duration d) {
  if (measuring(frame)) simulation_s_ += std::chrono::duration<double>(d).count();
}

void FrameBench::add_drawing(int frame, std::chrono::steady_clock::duration d) {
  if (measuring(frame)) drawing_s_ += std::chrono::duration<double>(d).count();
}

void FrameBench::add_stats(int frame, const DrawStats& stats) {
  if (!measuring(frame)) return;
  totals_.draw_calls += stats.draw_calls;
  totals_.triangles += stats.triangles;
}

void FrameBench::report(int width, int height) const {
  const int n = frames_;
  std::printf("frames: %d at %dx%d (after %d unmeasured)\n", n, width, height, kWarmupFrames);
  std::printf("cpu per frame: simulation %.3f ms, culling + submission %.3f ms\n",
              1e3 * simulation_s_ / n, 1e3 * drawing_s_ / n);
  std::printf("draw calls per frame: %.1f\ntriangles per frame: %.0f\n",
              double(totals_.draw_calls) / n, double(totals_.triangles) / n);
}

}  // namespace singletrack::render
