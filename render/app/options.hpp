// The player's command line: what to ride or watch, unattended frames, the window.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace singletrack::render {

struct Options {
  std::string track = "velodrome", vehicle = "bicycle", input = "keyboard", script, screenshot;
  std::string replay;  // watch this replay instead of riding
  std::string camera = "chase";
  // A fixed camera instead of one following the bike: eye x, y, z and target x, y, z (m, world);
  // empty: the camera follows.
  std::vector<double> view;
  int frames = 0, bench_frames = 0, width = 1280, height = 720;
  // The stabiliser's assist for both axes, 0 (off) .. 1; below 0: the vehicle file's level.
  double assist = -1;
  bool menu = true, hide_bike = false, hide_hud = false, debug = false, tuning = false;
};

// Reads the command line into `o`. Returns an exit status when the program should stop now
// (--help: 0; a misuse: 2, CLI11's message printed); throws InputError for options that do not
// go together.
std::optional<int> parse_options(int argc, char** argv, Options& o);

}  // namespace singletrack::render
