// singletrack: play a track. A start menu (keyboard, gamepad or mouse) chooses the vehicle, the
// track and the input device, or the command line does:
//
//   singletrack [--track NAME] [--vehicle bicycle|motocross] [--input
//   keyboard|gamepad|joystick|wheel]
//               [--frames N --screenshot FILE.png] [--script SCENARIO.toml] [--bench-frames N]
//
// Physics runs at the scenario's fixed step, decoupled from the frame rate by an accumulator;
// the drawn pose is interpolated between steps. --frames runs N frames of 1/60 s each (any
// machine, the same frames), saves the last and exits 0; --bench-frames prints per-frame figures.
// GLFW must not pull in gl.h: GLEW supplies OpenGL.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <stb_image_write.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>

#include "app/pose_blend.hpp"
#include "gl/gl.hpp"
#include "input/controls_mapping.hpp"
#include "input/key_presses.hpp"
#include "play/run_recording.hpp"
#include "scene/renderer.hpp"
#include "scene/rider_model.hpp"
#include "singletrack/content_paths.hpp"
#include "singletrack/error.hpp"
#include "singletrack/program.hpp"
#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"
#include "ui/camera.hpp"
#include "ui/debug_overlay.hpp"
#include "ui/hud.hpp"
#include "ui/tuning_panel.hpp"

namespace {

namespace fs = std::filesystem;
using namespace singletrack;
using namespace singletrack::render;
using Clock = std::chrono::steady_clock;

constexpr double kFixedFrameS = 1.0 / 60;  // frame time of --frames / --bench-frames runs
// --bench-frames first draws this many frames unmeasured: the one-time work (the probe scene's
// BVH, shader compiles, first uploads) is not a frame's cost.
constexpr int kBenchWarmupFrames = 10;
constexpr double kMaxFrameS = 0.25;          // a stalled frame does not make physics run away
constexpr double kUnattendedSpeedMps = 8.0;  // the autopilot's speed in --frames runs
constexpr int kPlayStepHz = 240;             // physics rate of play (the scenarios' default)
constexpr double kScrubS = 5.0;              // a replay's Left/Right jump, s
constexpr double kMinReplayRate = 0.125;     // slowest slow motion
constexpr double kMaxReplayRate = 4.0;       // fastest fast forward

struct Options {
  std::string track = "velodrome", vehicle = "bicycle", input = "keyboard", script, screenshot;
  std::string replay;  // watch this replay instead of riding
  std::string camera = "chase";
  int frames = 0, bench_frames = 0, width = 1280, height = 720;
  bool menu = true, hide_bike = false, hide_hud = false, debug = false, tuning = false;
};

// A run of play: the simulation, its drawing and the input state; or, watching a replay, the
// player that re-simulates it.
struct Session {
  std::unique_ptr<Simulation> own_sim;
  std::unique_ptr<ReplayPlayer> player;
  Simulation& sim() { return player ? player->simulation() : *own_sim; }
  ReplayRecorder recorder;  // every ridden run is recorded
  GhostRecorder ghost;      // the best lap's poses
  std::unique_ptr<TrackScene> scene;
  std::unique_ptr<RiderModel> rider;
  std::unique_ptr<BikeModel> bike;
  std::unique_ptr<ControlsMapper> mapper;
  BodyPose previous, current;
  std::vector<std::string> columns;
  double accumulator = 0;
  int gear = 0;  // the player's choice: 0 automatic, else 1..n (the vehicle caps it)
  bool scripted = false;
  std::string vehicle;
};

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
        "track = \"" + o.track + "\"\nvehicle = \"" + o.vehicle +
            "\"\nduration_s = 86400.0\nstep_hz = " + std::to_string(kPlayStepHz) + "\n",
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
  const Track& t = s.sim().track();
  const fs::path folder = fs::is_directory(t.source) ? fs::path(t.source) : fs::path();
  s.scene = std::make_unique<TrackScene>(t, folder);
  s.vehicle = scenario.vehicle;
  // The rider and bike models from content/models (built by make_models, or an artist's
  // replacements with the same bone and node names); the test sphere is drawn as a ball.
  const bool single_track = s.sim().body().pose().wheels.size() >= 2;
  if (single_track) {
    const auto rider = find_content("models/rider.glb");
    const auto bike = find_bike_model(scenario.vehicle);
    if (!rider || !bike)
      throw InputError(scenario.vehicle, "model",
                       std::string("no ") + (rider ? "bike" : "rider") +
                           " model in content/models (the build writes them: cmake --build "
                           "--preset release)");
    s.rider = std::make_unique<RiderModel>(*rider);
    s.bike = std::make_unique<BikeModel>(std::make_unique<BikeRig>(*bike), s.rider.get());
  } else {
    s.bike = std::make_unique<BikeModel>(nullptr, nullptr);
  }
  std::filesystem::path config;
  bool written = false;
  s.mapper = std::make_unique<ControlsMapper>(InputSettings::user(config, written));
  if (written) std::cerr << "singletrack: wrote your input settings to " << config.string() << "\n";
  s.current = s.previous = s.sim().body().pose();
  s.columns = s.sim().columns();
  return s;
}

int glfw_key(const std::string& name) {
  if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return GLFW_KEY_A + (name[0] - 'a');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  static const std::pair<const char*, int> named[] = {{"up", GLFW_KEY_UP},
                                                      {"down", GLFW_KEY_DOWN},
                                                      {"left", GLFW_KEY_LEFT},
                                                      {"right", GLFW_KEY_RIGHT},
                                                      {"space", GLFW_KEY_SPACE},
                                                      {"enter", GLFW_KEY_ENTER},
                                                      {"left_shift", GLFW_KEY_LEFT_SHIFT},
                                                      {"right_shift", GLFW_KEY_RIGHT_SHIFT},
                                                      {"left_control", GLFW_KEY_LEFT_CONTROL},
                                                      {"right_control", GLFW_KEY_RIGHT_CONTROL},
                                                      {"tab", GLFW_KEY_TAB},
                                                      {"page_up", GLFW_KEY_PAGE_UP},
                                                      {"page_down", GLFW_KEY_PAGE_DOWN}};
  for (const auto& [n, k] : named)
    if (name == n) return k;
  return GLFW_KEY_UNKNOWN;
}

// The keys as bound in the input settings.
KeyState read_keys(GLFWwindow* w, const InputSettings& settings) {
  const auto held = [&](const char* action) {
    const auto it = settings.keys.find(action);
    if (it == settings.keys.end()) return false;
    for (const std::string& name : it->second)
      if (glfwGetKey(w, glfw_key(name)) == GLFW_PRESS) return true;
    return false;
  };
  KeyState k;
  k.throttle = held("throttle");
  k.brake = held("brake");
  k.front_brake = held("front_brake");
  k.rear_brake = held("rear_brake");
  k.lean_left = held("lean_left");
  k.lean_right = held("lean_right");
  k.rider_forward = held("rider_forward");
  k.rider_back = held("rider_back");
  return k;
}

// The first joystick plugged in (one plugged in later is found the next frame), its raw axes.
bool read_joystick(std::vector<double>& axes) {
  for (int j = GLFW_JOYSTICK_1; j <= GLFW_JOYSTICK_LAST; ++j) {
    int n = 0;
    if (!glfwJoystickPresent(j)) continue;
    const float* a = glfwGetJoystickAxes(j, &n);
    if (!a) continue;
    axes.assign(a, a + n);
    return true;
  }
  return false;
}

bool read_gamepad(GamepadState& pad) {
  for (int j = GLFW_JOYSTICK_1; j <= GLFW_JOYSTICK_LAST; ++j) {
    GLFWgamepadstate st;
    if (glfwJoystickIsGamepad(j) && glfwGetGamepadState(j, &st)) {
      pad.lean_axis = st.axes[GLFW_GAMEPAD_AXIS_LEFT_X];
      pad.rider_axis = st.axes[GLFW_GAMEPAD_AXIS_LEFT_Y];
      pad.throttle_axis = st.axes[GLFW_GAMEPAD_AXIS_RIGHT_TRIGGER];
      pad.brake_axis = st.axes[GLFW_GAMEPAD_AXIS_LEFT_TRIGGER];
      return true;
    }
  }
  return false;
}

void save_screenshot(const std::string& path, int width, int height) {
  std::vector<unsigned char> px(std::size_t(width) * std::size_t(height) * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, px.data());
  stbi_flip_vertically_on_write(1);
  if (!stbi_write_png(path.c_str(), width, height, 3, px.data(), width * 3))
    throw std::runtime_error(path + ": cannot write the screenshot");
}

// The start menu: returns true when the player starts a run.
bool draw_menu(Options& o, const std::vector<std::string>& tracks, int width, int height) {
  const float scale = float(height) / 720.0f;
  ImGui::GetIO().FontGlobalScale = 1.6f * scale;
  ImGui::SetNextWindowPos(ImVec2(float(width) / 2, float(height) / 2), 0, ImVec2(0.5f, 0.5f));
  ImGui::Begin("Singletrack", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  ImGui::TextUnformatted("Vehicle");
  for (const char* v : {"bicycle", "motocross"})
    if (ImGui::RadioButton(v, o.vehicle == v)) o.vehicle = v;
  ImGui::Separator();
  ImGui::TextUnformatted("Track");
  for (const std::string& t : tracks)
    if (ImGui::RadioButton(t.c_str(), o.track == t)) o.track = t;
  ImGui::Separator();
  ImGui::TextUnformatted("Input");
  for (const char* i : {"keyboard", "gamepad", "joystick", "wheel"})
    if (ImGui::RadioButton(i, o.input == i)) o.input = i;
  ImGui::Separator();
  const bool go = ImGui::Button("Ride (Enter)") || ImGui::IsKeyPressed(ImGuiKey_Enter);
  ImGui::End();
  return go;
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

// A ridden run goes to the replay folder when it ends (the last kReplaysKept kept). Returns a
// line for the player, or "" when there was nothing to keep.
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

int run(int argc, char** argv) {
  Options o;
  CLI::App app{"Singletrack: ride a bicycle or a motocross bike over real terrain"};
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
  app.add_flag("--hide-bike", o.hide_bike, "draw the track only (for comparing renders)");
  app.add_flag("--hide-hud", o.hide_hud, "no HUD (for comparing renders)");
  app.add_flag("--debug-overlay", o.debug, "start with the debug overlay on (Shift+D / F3)");
  app.add_flag("--tuning-panel", o.tuning, "start with the tuning panel open (T)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  const bool scripted_frames = o.frames > 0 || o.bench_frames > 0;
  o.menu = !(track_opt->count() || vehicle_opt->count() || !o.script.empty() || scripted_frames ||
             !o.replay.empty());
  if (!o.screenshot.empty() && o.frames == 0)
    throw InputError("singletrack", "--screenshot", "needs --frames N");

  if (!glfwInit()) throw std::runtime_error("GLFW cannot start (no display? run under Xvfb)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, scripted_frames ? GLFW_FALSE : GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(o.width, o.height, "Singletrack", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    throw std::runtime_error("cannot open an OpenGL 3.3 core window");
  }
  glfwMakeContextCurrent(window);
  glewExperimental = GL_TRUE;
  if (glewInit() != GLEW_OK) throw std::runtime_error("GLEW cannot load OpenGL");
  glGetError();  // GLEW's init may leave one behind
  glfwSwapInterval(scripted_frames ? 0 : 1);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  // The menu answers the keyboard (arrows, space, Enter) and a gamepad (d-pad, A) as well.
  ImGui::GetIO().ConfigFlags |=
      ImGuiConfigFlags_NavEnableKeyboard | ImGuiConfigFlags_NavEnableGamepad;
  ImGui::StyleColorsDark();
  // Our key callback goes in before ImGui's, which chains to it: presses are queued as they
  // come (input/key_presses.hpp), so a tap between two frames is not lost.
  static_assert(KeyPresses::kPress == GLFW_PRESS && KeyPresses::kRepeat == GLFW_REPEAT &&
                KeyPresses::kRelease == GLFW_RELEASE);
  KeyPresses key_presses;
  glfwSetWindowUserPointer(window, &key_presses);
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
    static_cast<KeyPresses*>(glfwGetWindowUserPointer(w))->on_key(key, action);
  });
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330");

  int result = 0;
  {
    Renderer renderer;
    Camera camera;
    camera.set_mode(o.camera == "orbit"   ? CameraMode::orbit
                    : o.camera == "first" ? CameraMode::first_person
                                          : CameraMode::chase);
    std::optional<Session> session;
    if (!o.menu) session = start_session(o);
    const std::vector<std::string> tracks = list_tracks();
    bool paused = false, help = false, debug = o.debug, tuning = o.tuning;
    TuningPanel tuning_panel;
    DebugOverlay overlay;
    std::string message;
    double message_until = 0;
    int frame = 0;
    const auto measuring = [&] { return o.bench_frames == 0 || frame >= kBenchWarmupFrames; };
    double sim_cpu = 0, draw_cpu = 0;
    DrawStats totals;
    double last = glfwGetTime();
    double drag_x = 0, drag_y = 0;
    bool dragging = false;

    while (!glfwWindowShouldClose(window)) {
      key_presses.end_frame();  // the presses this frame reads come from this poll
      glfwPollEvents();
      const double now = glfwGetTime();
      const double dt = scripted_frames ? kFixedFrameS : std::min(kMaxFrameS, now - last);
      last = now;
      const auto pressed = [&](int key) { return key_presses.pressed(key); };
      int fb_w = 0, fb_h = 0;
      glfwGetFramebufferSize(window, &fb_w, &fb_h);

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();

      if (!session) {
        glViewport(0, 0, fb_w, fb_h);
        glClearColor(0.1f, 0.12f, 0.16f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (draw_menu(o, tracks, fb_w, fb_h)) {
          try {
            session = start_session(o);
          } catch (const InputError& e) {
            message = e.what();  // back to the menu with the reason
          }
        }
        if (!message.empty()) {
          ImGui::SetNextWindowPos(ImVec2(10, float(fb_h) - 10), 0, ImVec2(0, 1));
          ImGui::Begin("error", nullptr,
                       ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize);
          ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", message.c_str());
          ImGui::End();
        }
        if (pressed(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(window, 1);
      } else {
        Session& s = *session;
        if (pressed(GLFW_KEY_ESCAPE)) {
          if (o.menu) {
            message = keep_run(s);
            message_until = now + 5;
            session.reset();
            ImGui::EndFrame();
            continue;
          }
          glfwSetWindowShouldClose(window, 1);
        }
        if (pressed(GLFW_KEY_P)) paused = !paused;
        if (s.player) {
          // Watching: pause, scrub 5 s, slow motion and fast forward, restart.
          s.player->paused = paused;
          if (pressed(GLFW_KEY_LEFT)) s.player->seek(s.player->time_s() - kScrubS);
          if (pressed(GLFW_KEY_RIGHT)) s.player->seek(s.player->time_s() + kScrubS);
          if (pressed(GLFW_KEY_HOME)) s.player->seek(0);
          if (pressed(GLFW_KEY_LEFT_BRACKET))
            s.player->rate = std::max(kMinReplayRate, s.player->rate / 2);
          if (pressed(GLFW_KEY_RIGHT_BRACKET))
            s.player->rate = std::min(kMaxReplayRate, s.player->rate * 2);
        } else {
          if (pressed(GLFW_KEY_F5)) {
            message = keep_run(s);
            message_until = now + 5;
          }
          if (pressed(GLFW_KEY_F6)) {
            // Watch the last run kept (F5 keeps the one in progress first).
            if (const auto newest = latest_replay(replay_folder())) {
              Options watch = o;
              watch.replay = newest->string();
              try {
                session = start_session(watch);
              } catch (const InputError& e) {
                message = e.what();
                message_until = now + 5;
              }
              ImGui::EndFrame();
              continue;
            }
            message = "no replay kept yet (F5 keeps this run)";
            message_until = now + 5;
          }
        }
        if (pressed(GLFW_KEY_T)) tuning = !tuning;
        if (pressed(GLFW_KEY_F1)) help = !help;
        // D leans right in WASD: the overlay is Shift+D (or F3).
        const bool shift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                           glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
        if ((pressed(GLFW_KEY_D) && shift) || pressed(GLFW_KEY_F3)) debug = !debug;
        if (pressed(GLFW_KEY_C)) camera.cycle();
        if (pressed(GLFW_KEY_R) && !s.player) {
          s.sim().reset_to_checkpoint();
          s.recorder.after_reset(s.sim());
          s.ghost.restart_lap();
          s.previous = s.current = s.sim().body().pose();
        }
        int& gear = s.gear;
        for (int g = 0; g <= 5; ++g)
          if (pressed(GLFW_KEY_0 + g)) gear = g;
        if (pressed(GLFW_KEY_PAGE_UP)) gear = std::min(gear + 1, 5);
        if (pressed(GLFW_KEY_PAGE_DOWN)) gear = std::max(gear - 1, 0);
        const bool shot = pressed(GLFW_KEY_F12);
        if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS &&
            !ImGui::GetIO().WantCaptureMouse) {
          double mx, my;
          glfwGetCursorPos(window, &mx, &my);
          if (dragging) camera.orbit_by(float(drag_x - mx) * 0.01f, float(my - drag_y) * 0.01f);
          drag_x = mx, drag_y = my, dragging = true;
        } else {
          dragging = false;
        }

        // Physics at its fixed step; the controls sampled once per frame.
        const auto t_sim = Clock::now();
        if (s.player) {
          if (s.player->advance(dt) > 0 || paused) s.previous = s.current = s.sim().body().pose();
        } else if (!paused) {
          Controls c;
          GamepadState pad;
          std::vector<double> axes;
          if (o.input == "gamepad" && read_gamepad(pad)) {
            c = s.mapper->from_gamepad(pad);
          } else if (o.input == "joystick" && read_joystick(axes)) {
            c = s.mapper->from_joystick(axes);
          } else if (o.input == "wheel" && read_joystick(axes)) {
            c = s.mapper->from_wheel(axes);
          } else if (scripted_frames) {
            c.throttle = 0.35;  // a gentle default ride
          } else {
            c = s.mapper->from_keys(read_keys(window, s.mapper->settings()), dt);
          }
          c.gear = gear;
          if (!s.scripted) s.sim().set_live_controls(c);
          s.accumulator += dt;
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
        const BodyPose pose =
            s.player ? s.current : blend(s.previous, s.current, s.accumulator / s.sim().dt());
        const double lap_time = s.sim().time_s() - s.sim().laps().state().lap_start_s;
        const std::optional<BodyPose> ghost = s.player ? std::nullopt : s.ghost.pose_at(lap_time);
        if (measuring()) sim_cpu += std::chrono::duration<double>(Clock::now() - t_sim).count();

        const auto t_draw = Clock::now();
        View view = camera.view(pose, fb_w, fb_h, dt);
        const DrawStats stats = renderer.draw(view, *s.scene, o.hide_bike ? nullptr : s.bike.get(),
                                              &pose, s.rider.get(), ghost ? &*ghost : nullptr);
        if (measuring()) {
          totals.draw_calls += stats.draw_calls;
          totals.triangles += stats.triangles;
        }
        {
          const BodyState st = s.sim().body().state();
          overlay.record(std::hypot(st.velocity.x, st.velocity.y, st.velocity.z), st.roll_rad,
                         pose);
        }
        if (debug) overlay.draw(pose, view);
        if (tuning) tuning_panel.draw(s.sim(), fb_h);
        if (!o.hide_hud) {
          HudValues hud;
          std::vector<double> numeric;
          std::vector<std::string> text;
          s.sim().body().telemetry_values(numeric, text);
          for (std::size_t i = 0; i < numeric.size() && i + 11 < s.columns.size(); ++i)
            hud.v[s.columns[i + 11]] = numeric[i];
          const BodyState st = s.sim().body().state();
          hud.v["speed_mps"] = std::hypot(st.velocity.x, st.velocity.y, st.velocity.z);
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
          hud.camera = camera.mode() == CameraMode::chase          ? "chase"
                       : camera.mode() == CameraMode::first_person ? "first person"
                                                                   : "orbit";
          if (now < message_until) hud.message = message;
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
          draw_hud(hud, fb_w, fb_h);
        }
        if (measuring()) draw_cpu += std::chrono::duration<double>(Clock::now() - t_draw).count();
        if (shot) {
          ImGui::Render();
          ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
          char name[64];
          const std::time_t t = std::time(nullptr);
          std::strftime(name, sizeof name, "singletrack-%Y%m%d-%H%M%S.png", std::localtime(&t));
          save_screenshot(name, fb_w, fb_h);
          message = std::string("saved ") + name;
          message_until = now + 3;
          glfwSwapBuffers(window);
          continue;
        }
      }
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      ++frame;
      if (o.frames > 0 && frame >= o.frames) {
        if (!o.screenshot.empty()) save_screenshot(o.screenshot, fb_w, fb_h);
        break;
      }
      if (o.bench_frames > 0 && frame >= kBenchWarmupFrames + o.bench_frames) {
        const int n = o.bench_frames;
        std::printf("frames: %d at %dx%d (after %d unmeasured)\n", n, fb_w, fb_h,
                    kBenchWarmupFrames);
        std::printf("cpu per frame: simulation %.3f ms, culling + submission %.3f ms\n",
                    1e3 * sim_cpu / n, 1e3 * draw_cpu / n);
        std::printf("draw calls per frame: %.1f\ntriangles per frame: %.0f\n",
                    double(totals.draw_calls) / n, double(totals.triangles) / n);
        break;
      }
      glfwSwapBuffers(window);
    }
    // The run in progress when the window closes is kept too (not a benchmark's).
    if (session && o.bench_frames == 0) {
      const std::string kept = keep_run(*session);
      if (!kept.empty()) std::cerr << "singletrack: " << kept << "\n";
    }
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  return singletrack::run_program(run, argc, argv);
}
