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

}  // namespace

void set_columns(HudValues& hud, const std::vector<std::string>& columns, const TelemetryRow& row) {
  for (std::size_t i = 0; i < row.values.size() && i < columns.size(); ++i)
    hud.v[columns[i]] = row.values[i];
}

namespace {

std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0) {
  char line[128];
  std::snprintf(line, sizeof line, fmt, a, b, c, d);
  return line;
}

// Watts for a rider's legs, kilowatts for an engine.
std::string power_text(double w, bool engine) {
  return engine ? format("%.1f kW", w / 1000) : format("%.0f W", w);
}

std::string clock(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%d:%04.1f", int(s / 60), s - 60 * int(s / 60));
  return b;
}

std::string clock_or_dash(double s) {
  return s > 0 ? clock(s) : std::string("-:--.-");
}

}  // namespace

void set_vehicle(HudValues& hud, const Body& body) {
  ParamList params;
  body.effective_params(params);
  const auto it = params.find("cadence_peak_rpm");
  hud.cadence_peak_rpm = it != params.end() ? it->second : 0.0;
  for (const Tunable& t : body.tunables()) {
    if (t.key == "stabiliser.roll.assist") hud.assist_roll = t.value;
    if (t.key == "stabiliser.pitch.assist") hud.assist_pitch = t.value;
  }
}

HudReadout hud_readout(const HudValues& h) {
  HudReadout r;
  r.speed = format("%.1f km/h", get(h, "speed_mps") * 3.6);
  // A pedalling rider has a best cadence; an engine has none (its figures are rpm).
  r.pedalling = h.cadence_peak_rpm > 0;
  const bool engine = !r.pedalling;
  const double power = get(h, "power_w"), available = get(h, "available_power_w");
  r.engine_braking = engine && power < 0;
  if (r.engine_braking) {
    r.power = "engine braking " + power_text(-power, true);
  } else {
    r.power = (engine ? "engine " : "rider ") + power_text(power, engine);
    r.power_share = available > 0 ? std::clamp(power / available, 0.0, 1.0) : 0.0;
  }
  if (r.pedalling) {
    // available_power_w is Pm(F) times the cadence factor (seed 001 sec. 2.7): at a standstill
    // half of Pm, all of it at the best cadence.
    r.available = format("can give %.0f W at %.0f rpm, %.0f W at %.0f rpm", available,
                         std::fabs(get(h, "cadence_rpm")), get(h, "max_available_power_w"),
                         h.cadence_peak_rpm);
    r.drive =
        format("%.0f rpm cadence  gear %.0f", std::fabs(get(h, "cadence_rpm")), get(h, "gear"));
    r.fatigue_level = get(h, "fatigue");
    r.fatigue = format("%.0f %%", r.fatigue_level * 100);
  } else {
    r.available = "full throttle " + power_text(available, true) +
                  format(" at %.0f rpm", get(h, "engine_rpm"));
    r.drive = format("%.0f rpm  gear %.0f", get(h, "engine_rpm"), get(h, "gear"));
  }
  r.lean_danger_level = get(h, "lean_danger");
  r.lean_danger = format("%.0f %%", r.lean_danger_level * 100);
  if (h.assist_roll > 0 || h.assist_pitch > 0)
    r.assist =
        format("assist: roll %.0f %%  pitch %.0f %%", h.assist_roll * 100, h.assist_pitch * 100);
  if (h.laps && !h.finish_line) {
    r.timing.push_back("lap " + std::to_string(h.laps_done + 1) + "  " + clock(h.lap_s));
    r.timing.push_back("last " + clock_or_dash(h.last_lap_s) + "  best " +
                       clock_or_dash(h.best_lap_s));
    r.timing.push_back("split " + clock_or_dash(h.split_s));
  } else if (h.laps) {
    r.timing.push_back(std::string(h.finished ? "finished " : "time ") + clock(h.time_s) +
                       "  split " + clock_or_dash(h.split_s));
  } else {
    r.timing.push_back("time " + clock(h.time_s));
  }
  return r;
}

void draw_hud(const HudValues& h, int width, int height) {
  const HudReadout r = hud_readout(h);
  const float scale = float(height) / 720.0f;
  ImGui::GetIO().FontGlobalScale = 1.6f * scale;
  ImGui::SetNextWindowPos(ImVec2(16 * scale, 16 * scale));
  ImGui::SetNextWindowBgAlpha(0.55f);
  ImGui::Begin("cyclometer", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings);
  ImGui::TextUnformatted(r.speed.c_str());
  if (r.engine_braking) {
    ImGui::TextColored(ImVec4(1, 0.55f, 0.1f, 1), "%s", r.power.c_str());
  } else {
    ImGui::TextUnformatted(r.power.c_str());
    ImGui::SameLine();
    ImGui::ProgressBar(float(r.power_share), ImVec2(90 * scale, 0), "");
  }
  ImGui::TextColored(ImVec4(0.8f, 0.8f, 0.8f, 1), "%s", r.available.c_str());
  ImGui::TextUnformatted(r.drive.c_str());
  if (r.pedalling) {
    ImGui::TextColored(danger_colour(r.fatigue_level), "F");
    ImGui::SameLine();
    ImGui::TextUnformatted(r.fatigue.c_str());
    ImGui::SameLine();
  }
  ImGui::TextColored(danger_colour(r.lean_danger_level), "L");
  ImGui::SameLine();
  ImGui::TextUnformatted(r.lean_danger.c_str());
  if (!r.assist.empty()) ImGui::TextColored(ImVec4(0.6f, 0.8f, 1, 1), "%s", r.assist.c_str());
  for (const std::string& line : r.timing) ImGui::TextUnformatted(line.c_str());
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
    for (const std::string& line : h.help_lines) ImGui::TextUnformatted(line.c_str());
    ImGui::End();
  }
  if (!h.first_ride_hint.empty() && !h.help) {
    ImGui::SetNextWindowPos(ImVec2(float(width) / 2, float(height) * 0.62f), 0, ImVec2(0.5f, 0));
    ImGui::SetNextWindowBgAlpha(0.8f);
    ImGui::Begin("first ride", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                     ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings);
    for (const std::string& line : h.first_ride_hint) ImGui::TextUnformatted(line.c_str());
    ImGui::End();
  }
}

}  // namespace singletrack::render
