#include "app/options.hpp"

#include <cmath>

#include "program_cli.hpp"
#include "singletrack/error.hpp"

namespace singletrack::render {

std::optional<int> parse_options(int argc, char** argv, Options& o) {
  CLI::App app{"Singletrack: ride a bicycle or a motocross bike over real terrain"};
  standard_cli(app, "singletrack");
  auto* track_opt = app.add_option("--track", o.track, "track name or folder (skips the menu)");
  auto* vehicle_opt =
      app.add_option("--vehicle", o.vehicle, "bicycle or motocross (skips the menu)");
  app.add_option("--input", o.input, "keyboard, gamepad, joystick or wheel")
      ->check(CLI::IsMember({"keyboard", "gamepad", "joystick", "wheel"}));
  app.add_option("--replay", o.replay,
                 "watch a replay (P pause, Left/Right 5 s, [ ] slower/faster, Home restart)");
  app.add_option("--frames", o.frames, "run N frames of 1/60 s, then exit")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--screenshot", o.screenshot, "with --frames: save the last frame here (PNG)");
  app.add_option("--script", o.script,
                 "drive the bike by this scenario's inputs (its track and vehicle)");
  app.add_option("--bench-frames", o.bench_frames,
                 "print per-frame CPU time, draw calls, triangles")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--width", o.width, "window width")->check(CLI::Range(320, 7680));
  app.add_option("--height", o.height, "window height")->check(CLI::Range(240, 4320));
  app.add_option("--camera", o.camera, "the first camera: chase, first or orbit")
      ->check(CLI::IsMember({"chase", "first", "orbit"}));
  app.add_option("--view", o.view,
                 "a fixed camera: eye x y z, target x y z (m), e.g. for comparing screenshots")
      ->expected(6)
      ->delimiter(',');
  app.add_flag("--hide-bike", o.hide_bike, "draw the track only (for comparing renders)");
  app.add_flag("--hide-hud", o.hide_hud, "no HUD (for comparing renders)");
  app.add_flag("--debug-overlay", o.debug, "start with the debug overlay on (Shift+D / F3)");
  app.add_flag("--tuning-panel", o.tuning, "start with the tuning panel open (T)");
  bool force_menu = false;
  app.add_flag("--menu", force_menu,
               "open the start menu even with other options (with --frames: a picture of it)");
  app.add_option("--assist", o.assist,
                 "the stabiliser's level, 0 (off) to 1 (default: the vehicle file's)")
      ->check(CLI::Range(0.0, 1.0));
  if (const auto stop = parse_cli(app, argc, argv)) return *stop;
  const bool scripted_frames = o.frames > 0 || o.bench_frames > 0;
  o.menu = force_menu || !(track_opt->count() || vehicle_opt->count() || !o.script.empty() ||
                           scripted_frames || !o.replay.empty());
  if (force_menu && (!o.script.empty() || !o.replay.empty() || o.bench_frames > 0))
    throw InputError("command line", "--menu", "goes with --track, --vehicle and --frames only");
  for (const double v : o.view)
    if (!std::isfinite(v))
      throw InputError("command line", "--view", "every number must be finite");
  if (o.view.size() == 6 && o.view[0] == o.view[3] && o.view[1] == o.view[4] &&
      o.view[2] == o.view[5])
    throw InputError("command line", "--view", "the eye and the target are the same point");
  if (!o.screenshot.empty() && o.frames == 0)
    throw InputError("command line", "--screenshot", "needs --frames N");
  return std::nullopt;
}

}  // namespace singletrack::render
