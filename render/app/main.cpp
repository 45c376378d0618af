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

#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>

#include "app/devices.hpp"
#include "app/frame_bench.hpp"
#include "app/hotkeys.hpp"
#include "app/options.hpp"
#include "app/pose_blend.hpp"
#include "app/session.hpp"
#include "app/window.hpp"
#include "gl/gl.hpp"
#include "input/controls_mapping.hpp"
#include "input/gamepad_mappings.hpp"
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
constexpr double kMaxFrameS = 0.25;        // a stalled frame does not make physics run away
constexpr double kScrubS = 5.0;            // a replay's Left/Right jump, s
constexpr double kMinReplayRate = 0.125;   // slowest slow motion
constexpr double kMaxReplayRate = 4.0;     // fastest fast forward

int run(int argc, char** argv) {
  Options o;
  if (const std::optional<int> done = parse_options(argc, argv, o)) return *done;
  const bool scripted_frames = o.frames > 0 || o.bench_frames > 0;

  GLFWwindow* window = open_window(o.width, o.height, scripted_frames);
  KeyPresses key_presses;
  ButtonPresses button_presses;  // the gamepad's, found from its state each frame
  // The bindings of play's one-shot actions: the user's copy of the input settings.
  std::filesystem::path input_config;
  bool input_written = false;
  const InputSettings play_keys = InputSettings::user(input_config, input_written);
  if (input_written)
    std::cerr << "singletrack: wrote your input settings to " << input_config.string() << "\n";
  start_ui(window, key_presses);
  // Pads GLFW does not know: the gamecontrollerdb.txt files on the content path and in the
  // settings folder.
  for (const std::string& message :
       load_gamepad_mappings(gamepad_mapping_files(settings_folder()), [](const std::string& text) {
         return glfwUpdateGamepadMappings(text.c_str()) == GLFW_TRUE;
       }))
    std::cerr << "singletrack: " << message << "\n";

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
    PlayFlags flags;
    flags.debug = o.debug;
    flags.tuning = o.tuning;
    TuningPanel tuning_panel;
    DebugOverlay overlay;
    int frame = 0;
    FrameBench bench(o.bench_frames);
    double last = glfwGetTime();
    double drag_x = 0, drag_y = 0;
    bool dragging = false;

    while (!glfwWindowShouldClose(window)) {
      key_presses.end_frame();  // the presses this frame reads come from this poll
      glfwPollEvents();
      const double now = glfwGetTime();
      const double dt = scripted_frames ? kFixedFrameS : std::min(kMaxFrameS, now - last);
      last = now;
      GamepadButtonState pad_buttons{};
      if (read_gamepad_buttons(pad_buttons))
        button_presses.update(pad_buttons);
      else
        button_presses.lost();
      const Hotkeys keys(key_presses, button_presses, play_keys);
      int fb_w = 0, fb_h = 0;
      glfwGetFramebufferSize(window, &fb_w, &fb_h);

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();

      if (!session) {
        glViewport(0, 0, fb_w, fb_h);
        glClearColor(0.1f, 0.12f, 0.16f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        std::filesystem::path chosen;
        const MenuChoice choice =
            draw_menu(o, tracks, recent_replays(replay_folder()), chosen, fb_w, fb_h);
        if (choice == MenuChoice::quit) glfwSetWindowShouldClose(window, 1);
        if (choice == MenuChoice::ride || choice == MenuChoice::watch) {
          Options start = o;
          if (choice == MenuChoice::watch) start.replay = chosen.string();
          try {
            session = start_session(start);
            flags.message.clear();
          } catch (const InputError& e) {
            flags.message = e.what();  // back to the menu with the reason
          }
        }
        if (!flags.message.empty()) {
          ImGui::SetNextWindowPos(ImVec2(10, float(fb_h) - 10), 0, ImVec2(0, 1));
          ImGui::Begin("error", nullptr,
                       ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize);
          ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", flags.message.c_str());
          ImGui::End();
        }
        if (keys.action("menu")) glfwSetWindowShouldClose(window, 1);
      } else {
        if (session->first_ride && (key_presses.any() || button_presses.any()))
          session->first_ride = false;
        bool shot = false;
        if (ride_hotkeys(keys, window, o, session, camera, flags, now, shot) ==
            AfterHotkeys::new_frame) {
          ImGui::EndFrame();
          continue;
        }
        Session& s = *session;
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
          if (s.player->advance(dt) > 0 || flags.paused)
            s.previous = s.current = s.sim().body().pose();
        } else if (!flags.paused) {
          advance(s, sample_controls(window, *s.mapper, o.input, scripted_frames, dt), dt);
        }
        const BodyPose pose =
            s.player ? s.current : blend(s.previous, s.current, s.accumulator / s.sim().dt());
        const double lap_time = s.sim().time_s() - s.sim().laps().state().lap_start_s;
        const std::optional<BodyPose> ghost = s.player ? std::nullopt : s.ghost.pose_at(lap_time);
        bench.add_simulation(frame, Clock::now() - t_sim);

        const auto t_draw = Clock::now();
        View view = o.view.size() == 6 ? fixed_view({o.view[0], o.view[1], o.view[2]},
                                                    {o.view[3], o.view[4], o.view[5]}, fb_w, fb_h)
                                       : camera.view(pose, fb_w, fb_h, dt);
        const DrawStats stats = renderer.draw(view, *s.scene, o.hide_bike ? nullptr : s.bike.get(),
                                              &pose, s.rider.get(), ghost ? &*ghost : nullptr);
        bench.add_stats(frame, stats);
        {
          const BodyState st = s.sim().body().state();
          overlay.record(std::hypot(st.velocity.x, st.velocity.y, st.velocity.z), st.roll_rad,
                         pose);
        }
        if (flags.debug) overlay.draw(pose, view);
        if (flags.tuning) tuning_panel.draw(s.sim(), fb_h);
        if (!o.hide_hud) {
          const HudValues hud =
              session_hud(s,
                          camera.mode() == CameraMode::chase          ? "chase"
                          : camera.mode() == CameraMode::first_person ? "first person"
                                                                      : "orbit",
                          flags.paused, flags.help, now < flags.message_until ? flags.message : "");
          draw_hud(hud, fb_w, fb_h);
        }
        bench.add_drawing(frame, Clock::now() - t_draw);
        if (shot) {
          ImGui::Render();
          ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
          char name[64];
          const std::time_t t = std::time(nullptr);
          std::strftime(name, sizeof name, "singletrack-%Y%m%d-%H%M%S.png", std::localtime(&t));
          save_screenshot(name, fb_w, fb_h);
          flags.message = std::string("saved ") + name;
          flags.message_until = now + 3;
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
      if (bench.done(frame)) {
        bench.report(fb_w, fb_h);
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
  close_window(window);
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  return singletrack::run_program(run, argc, argv);
}
