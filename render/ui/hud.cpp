#include "ui/hud.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace singletrack::render {

namespace {

// Green at 0, yellow at 0.5, red at 1 and beyond (seed 001 sec. 7.4.2's coloured letters).
ImVec4 danger_colour(double x) {
  const float t = float(std::clamp(x, 0.0, 1.0));
  return t < 0.5f ? ImVec4(2 * t, 1, 0.1f, 1) : ImVec4(1, 2 * (1 - t), 0.1f, 1);
}

double get(const HudValues& h, const char* key) {
  const auto it = h.v.find(key);
  return it == h.v.end() ? 0.0 : it->second;
}

const char* const kHelp[] = {"W / Up        throttle (pedal harder)",
                             "S / Down      both brakes",
                             "Q / E         front / rear brake",
                             "A D / Left Right   lean left / right",
                             "Z / X         rider lean back / forward",
                             "1-5           gear (0: automatic)   PgUp/PgDn shift",
                             "C             camera: chase / first person / orbit",
                             "Mouse drag    orbit (orbit camera)",
                             "R             reset to the last checkpoint",
                             "P             pause",
                             "Shift+D / F3  debug overlay: contacts, forces, probes, graphs",
                             "T             tuning panel: steering gains, stabiliser, rider spring",
                             "F5 / F6       keep this run as a replay / watch the last kept",
                             "Replays: P pause, Left/Right 5 s, [ ] slower/faster, Home restart",
                             "F1            this help",
                             "F12           screenshot (PNG)",
                             "Esc           quit",
                             nullptr};

}  // namespace

const char* const* key_help_lines() {
  return kHelp;
}

void set_columns(HudValues& hud, const std::vector<std::string>& columns, const TelemetryRow& row) {
  for (std::size_t i = 0; i < row.values.size() && i < columns.size(); ++i)
    hud.v[columns[i]] = row.values[i];
}

void draw_hud(const HudValues& h, int width, int height) {
  const float scale = float(height) / 720.0f;
  ImGui::GetIO().FontGlobalScale = 1.6f * scale;
  ImGui::SetNextWindowPos(ImVec2(16 * scale, 16 * scale));
  ImGui::SetNextWindowBgAlpha(0.55f);
  ImGui::Begin("cyclometer", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings);
  const bool motocross = h.vehicle == "motocross";
  ImGui::Text("%5.1f km/h", get(h, "speed_mps") * 3.6);
  ImGui::Text("%4.0f W  of %4.0f W", get(h, "power_w"), get(h, "available_power_w"));
  if (motocross) {
    ImGui::Text("%5.0f rpm  gear %d", get(h, "engine_rpm"), int(get(h, "gear")));
  } else {
    ImGui::Text("%4.0f rpm cadence  gear %d", get(h, "cadence_rpm"), int(get(h, "gear")));
    const double fatigue = get(h, "fatigue");
    ImGui::TextColored(danger_colour(fatigue), "F");
    ImGui::SameLine();
    ImGui::Text("%3.0f %%", fatigue * 100);
    ImGui::SameLine();
  }
  const double danger = get(h, "lean_danger");
  ImGui::TextColored(danger_colour(danger), "L");
  ImGui::SameLine();
  ImGui::Text("%4.2f", danger);
  const auto clock = [](double s) {
    char b[32];
    std::snprintf(b, sizeof b, "%d:%04.1f", int(s / 60), s - 60 * int(s / 60));
    return std::string(b);
  };
  const auto or_dash = [&](double s) { return s > 0 ? clock(s) : std::string("-:--.-"); };
  if (h.laps && !h.finish_line) {
    ImGui::Text("lap %d  %s", h.laps_done + 1, clock(h.lap_s).c_str());
    ImGui::Text("last %s  best %s", or_dash(h.last_lap_s).c_str(), or_dash(h.best_lap_s).c_str());
    ImGui::Text("split %s", or_dash(h.split_s).c_str());
  } else if (h.laps) {
    ImGui::Text("%s %s  split %s", h.finished ? "finished" : "time", clock(h.time_s).c_str(),
                or_dash(h.split_s).c_str());
  } else {
    ImGui::Text("time %s", clock(h.time_s).c_str());
  }
  ImGui::End();

  ImGui::SetNextWindowPos(ImVec2(float(width) - 16 * scale, 16 * scale), 0, ImVec2(1, 0));
  ImGui::SetNextWindowBgAlpha(0.4f);
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings);
  ImGui::Text("%s  |  camera: %s  |  F1 help", h.vehicle.c_str(), h.camera.c_str());
  if (h.paused) ImGui::TextColored(ImVec4(1, 0.8f, 0.2f, 1), "PAUSED (P)");
  if (!h.message.empty()) ImGui::Text("%s", h.message.c_str());
  ImGui::End();

  if (h.help) {
    ImGui::SetNextWindowPos(ImVec2(float(width) / 2, float(height) / 2), 0, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.8f);
    ImGui::Begin("Keys", nullptr,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoCollapse);
    for (const char* const* line = kHelp; *line; ++line) ImGui::TextUnformatted(*line);
    ImGui::End();
  }
}

}  // namespace singletrack::render
