// The HUD's figures from known states, without a window: the power delivered and what could be
// delivered at this cadence (the rider's Pm(F) at his best cadence, seed 001 sec. 2.7), engine
// braking shown as braking and not as negative power, a unit on every figure, the assist's level
// only when it is on.
#include "ui/hud.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"

namespace singletrack::render {
namespace {

// The HUD's values after `seconds` of the scenario, as play fills them.
HudValues after(const std::string& scenario, double seconds) {
  Simulation sim(parse_scenario_text(scenario, "test"));
  while (sim.time_s() < seconds) sim.step();
  HudValues hud;
  set_columns(hud, sim.columns(), sim.peek_row());
  hud.vehicle = sim.scenario().vehicle;
  set_vehicle(hud, sim.body());
  return hud;
}

std::string flat(const std::string& vehicle, const std::string& extra = "") {
  return "track = \"flat:size_m=800\"\nvehicle = \"" + vehicle + "\"\nduration_s = 20.0\n" + extra;
}

std::string watts(const char* fmt, double v) {
  char b[64];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Hud, AFreshRiderAtRestCanGiveHalfHisPowerAtZeroCadenceAndAllOfItAtHisBest) {
  const HudValues h = after(flat("bicycle"), 0.2);
  ParamList p;
  Simulation(parse_scenario_text(flat("bicycle"), "test")).body().effective_params(p);
  const HudReadout r = hud_readout(h);
  EXPECT_TRUE(r.pedalling);
  EXPECT_EQ(r.power, "rider 0 W");
  EXPECT_DOUBLE_EQ(r.power_share, 0.0);
  // The cadence factor at 0 rpm is 0.5 (seed 001 sec. 2.7), Pm(0) is the fresh p_max.
  EXPECT_NEAR(h.v.at("available_power_w"), 0.5 * p.at("p_max_w"), 1e-9);
  EXPECT_EQ(r.available, watts("can give %.0f W at 0 rpm, ", 0.5 * p.at("p_max_w")) +
                             watts("%.0f W at ", p.at("p_max_w")) +
                             watts("%.0f rpm", p.at("cadence_peak_rpm")))
      << r.available;
  EXPECT_EQ(r.speed, "0.0 km/h");
  EXPECT_EQ(r.fatigue, "0 %");
  EXPECT_TRUE(r.assist.empty()) << r.assist;  // the bicycle rides with the assist off
}

TEST(Hud, ThePedallingRiderShowsWhatHeDeliversAgainstWhatHeCould) {
  const HudValues h =
      after(flat("bicycle", "[start]\nspeed_mps = 6.0\n[[input]]\nt = 0.0\nthrottle = 0.5\n"), 2.0);
  const HudReadout r = hud_readout(h);
  const double power = h.v.at("power_w"), available = h.v.at("available_power_w");
  ASSERT_GT(power, 0);
  EXPECT_EQ(r.power, watts("rider %.0f W", power));
  EXPECT_NEAR(r.power_share, power / available, 1e-12);
  EXPECT_NEAR(r.power_share, 0.5, 1e-9);  // half throttle: half of what he can give now
  EXPECT_TRUE(has(r.available, watts("can give %.0f W at ", available) +
                                   watts("%.0f rpm", std::fabs(h.v.at("cadence_rpm")))))
      << r.available;
  EXPECT_EQ(r.speed, watts("%.1f km/h", h.v.at("speed_mps") * 3.6));
}

TEST(Hud, EngineBrakingIsShownAsBrakingNotAsNegativePower) {
  const HudValues h = after(flat("motocross", "[start]\nspeed_mps = 15.0\n"), 1.0);
  const double power = h.v.at("power_w");
  ASSERT_LT(power, -100);  // a closed throttle at speed: the engine brakes
  const HudReadout r = hud_readout(h);
  EXPECT_FALSE(r.pedalling);
  EXPECT_TRUE(r.engine_braking);
  EXPECT_EQ(r.power, watts("engine braking %.1f kW", -power / 1000));
  EXPECT_FALSE(has(r.power, "-"));
  EXPECT_DOUBLE_EQ(r.power_share, 0.0);
  EXPECT_EQ(r.available, watts("full throttle %.1f kW at ", h.v.at("available_power_w") / 1000) +
                             watts("%.0f rpm", h.v.at("engine_rpm")));
}

TEST(Hud, TheEngineUnderThrottleAndTheAssistWhenItIsOn) {
  const HudValues h = after(
      flat("motocross", "[start]\nspeed_mps = 8.0\n[[input]]\nt = 0.0\nthrottle = 1.0\n"), 1.0);
  const HudReadout r = hud_readout(h);
  const double power = h.v.at("power_w"), available = h.v.at("available_power_w");
  ASSERT_GT(power, 1000);
  EXPECT_FALSE(r.engine_braking);
  EXPECT_EQ(r.power, watts("engine %.1f kW", power / 1000));
  EXPECT_NEAR(r.power_share, std::clamp(power / available, 0.0, 1.0), 1e-12);
  EXPECT_EQ(r.drive,
            watts("%.0f rpm  gear ", h.v.at("engine_rpm")) + watts("%.0f", h.v.at("gear")));
  // The motocross file's assist is on for play; a scenario's [assist] sets each axis.
  EXPECT_EQ(r.assist, "assist: roll 100 %  pitch 100 %");
  const HudReadout partial =
      hud_readout(after(flat("bicycle", "[assist]\nroll = 0.3\npitch = 0.0\n"), 0.1));
  EXPECT_EQ(partial.assist, "assist: roll 30 %  pitch 0 %");
}

TEST(Hud, EveryFigureHasItsUnit) {
  for (const char* vehicle : {"bicycle", "motocross"}) {
    const HudReadout r = hud_readout(after(flat(vehicle, "[start]\nspeed_mps = 5.0\n"), 0.5));
    EXPECT_TRUE(has(r.speed, " km/h")) << vehicle;
    EXPECT_TRUE(has(r.power, " W") || has(r.power, " kW")) << vehicle << ": " << r.power;
    EXPECT_TRUE(has(r.available, " rpm")) << vehicle;
    EXPECT_TRUE(has(r.drive, " rpm")) << vehicle;
    EXPECT_TRUE(has(r.lean_danger, " %")) << vehicle;
    if (r.pedalling) {
      EXPECT_TRUE(has(r.fatigue, " %"));
    }
    ASSERT_FALSE(r.timing.empty());
    EXPECT_TRUE(has(r.timing[0], "0:00.")) << r.timing[0];
  }
}

}  // namespace
}  // namespace singletrack::render
