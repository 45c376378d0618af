#include "app/session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "input/key_help.hpp"
#include "scene/scene_models.hpp"
#include "singletrack/autopilot.hpp"
#include "singletrack/content_paths.hpp"
#include "singletrack/content_tables.hpp"
#include "singletrack/error.hpp"
#include "singletrack/number_format.hpp"
#include "singletrack/scenario.hpp"
#include "singletrack/text_format.hpp"

namespace singletrack::render {

namespace {
namespace fs = std::filesystem;
constexpr double kUnattendedSpeedMps = 8.0;  // the autopilot's speed in --frames runs
constexpr int kPlayStepHz = 240;             // physics rate of play (the scenarios' default)
}  // namespace

Session start_session(const Options& o) {
  Session s;
  Scenario scenario;
  if (!o.replay.empty()) {
    s.player = std::make_unique<ReplayPlayer>(load_replay(o.replay), o.replay);
    scenario = s.player->simulation().scenario();
    s.scripted = true;
  } else if (!o.script.empty()) {
    std::vector<std::string> sets;
    scenario = load_scenario(o.script, sets);
    s.scripted = true;
  } else {
    scenario = parse_scenario_text(
        "track = " + io::toml_string(o.track) + "\nvehicle = " + io::toml_string(o.vehicle) +
            "\nduration_s = 86400.0\nstep_hz = " + std::to_string(kPlayStepHz) + "\n" +
            (o.assist >= 0 ? "[assist]\nroll = " + io::toml_float(o.assist) +
                                 "\npitch = " + io::toml_float(o.assist) + "\n"
                           : std::string()),
        "play");
    // Unattended frames (--frames, --bench-frames) ride with the autopilot where the track has
    // a line to follow.
    if (o.frames > 0 || o.bench_frames > 0) {
      const Track probe = resolve_track(o.track, ".", "play", "--track");
      if (probe.centerline.size() >= 2) {
        scenario.autopilot = true;
        scenario.autopilot_params =
            load_autopilot_params(toml::table{{"speed_mps", kUnattendedSpeedMps}}, "play");
        s.scripted = true;
      }
    }
  }
  if (!s.player) {
    s.own_sim = std::make_unique<Simulation>(scenario);
    s.recorder.begin(*s.own_sim);
  }
  SceneModels models = load_scene_models(s.sim());
  s.scene = std::move(models.track);
  s.rider = std::move(models.rider);
  s.bike = std::move(models.bike);
  s.vehicle = scenario.vehicle;
  std::filesystem::path config;
  bool written = false;
  s.mapper = std::make_unique<ControlsMapper>(InputSettings::user(config, written));
  if (written) std::cerr << "singletrack: wrote your input settings to " << config.string() << "\n";
  // A first ride (not an unattended one) starts with the hint of the keys that matter.
  s.first_ride = written && !s.scripted;
  s.current = s.previous = s.sim().body().pose();
  s.columns = s.sim().columns();
  return s;
}

void advance(Session& s, Controls c, double frame_s) {
  c.gear = s.gear;
  if (!s.scripted) s.sim().set_live_controls(c);
  s.accumulator += frame_s;
  const double step = s.sim().dt();
  while (s.accumulator >= step) {
    s.previous = s.current;
    s.sim().step();
    s.recorder.after_step(s.sim());
    s.ghost.after_step(s.sim());
    s.current = s.sim().body().pose();
    s.accumulator -= step;
  }
}

HudValues session_hud(Session& s, const std::string& camera, bool paused, bool help,
                      const std::string& message) {
  HudValues hud;
  set_columns(hud, s.columns, s.sim().peek_row());
  hud.vehicle = s.vehicle;
  hud.time_s = s.sim().time_s();
  const LapState& lap = s.sim().laps().state();
  hud.laps = !s.sim().track().checkpoints.empty();
  hud.finish_line = !s.sim().laps().closed();
  hud.lap_s = s.sim().time_s() - lap.lap_start_s;
  hud.laps_done = lap.laps;
  hud.finished = lap.finished;
  const auto or_zero = [](double v) { return std::isnan(v) ? 0.0 : v; };
  hud.last_lap_s = or_zero(lap.last_lap_s);
  hud.best_lap_s = or_zero(lap.best_lap_s);
  hud.split_s = or_zero(lap.last_split_s);
  hud.paused = paused;
  hud.help = help;
  if (help) hud.help_lines = key_help_lines(s.mapper->settings());
  if (s.first_ride) hud.first_ride_hint = first_ride_hint_lines(s.mapper->settings());
  hud.camera = camera;
  hud.message = message;
  set_vehicle(hud, s.sim().body());
  if (s.player) {
    char line[160];
    std::snprintf(line, sizeof line,
                  "REPLAY %.1f / %.1f s  x%g%s  (P pause, Left/Right 5 s, [ ] speed, Home)",
                  s.player->time_s(), s.player->duration_s(), s.player->rate,
                  s.player->paused ? "  paused" : "");
    hud.message = line;
  } else if (s.ghost.has_ghost()) {
    char line[64];
    std::snprintf(line, sizeof line, "ghost: best lap %.2f s", s.ghost.ghost_lap_s());
    if (hud.message.empty()) hud.message = line;
  }
  return hud;
}

std::vector<std::string> list_tracks() {
  std::vector<std::string> names = {"velodrome", "mountain_road", "offroad"};
  for (const fs::path& root : content_search_path()) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(root / "tracks", ec))
      if (fs::exists(e.path() / "track.toml") &&
          std::find(names.begin(), names.end(), e.path().filename().string()) == names.end())
        names.push_back(e.path().filename().string());
  }
  return names;
}

std::string keep_run(Session& s) {
  if (s.player || !s.own_sim || s.own_sim->step_index() == 0) return "";
  char stamp[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
  try {
    const fs::path file = store_replay(s.recorder.replay(), replay_folder(), stamp);
    return "replay saved: " + file.string();
  } catch (const std::exception& e) {
    return std::string("replay not saved: ") + e.what();
  }
}

}  // namespace singletrack::render
