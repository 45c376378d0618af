// controller_example: the controller API (sim/include/singletrack/controller_env.hpp) at work.
// A hand-written rider holds a speed with the throttle and steers by lean towards a heading
// that each episode picks; it runs many episodes headless, each in a fresh world, and reports
// how they went. A learned policy would sit where ride() is.
//
//   controller_example [--episodes 1000] [--scenario S.toml] [--action-repeat 4] [--csv out.csv]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>

#include "program_cli.hpp"
#include "singletrack/controller_env.hpp"
#include "singletrack/error.hpp"
#include "singletrack/number_format.hpp"
#include "singletrack/program.hpp"

namespace {

using namespace singletrack;

// The episode when no scenario file is given: 6 s on a small flat square from 6 m/s.
constexpr const char* kDefaultScenario =
    "track = \"flat:size_m=300\"\nvehicle = \"bicycle\"\nduration_s = 6.0\nstep_hz = 240\n"
    "[start]\nspeed_mps = 6.0\n";

// An episode counts as reached when it ends this close to its heading without a fall, deg.
constexpr double kReachedDeg = 10.0;

// The rider: throttle in proportion to the speed missing; lean in proportion to the heading
// error (a lean turns the bike, seed 001 sec. 2.3), damped by the turn already under way (the
// yaw rate, one of the observation's features), both clamped.
struct Rider {
  double target_speed_mps = 6.0;
  double target_heading_rad = 0.0;
  double throttle_per_mps = 0.5;
  double lean_deg_per_rad = 25.0;
  double lean_deg_per_rad_s = 10.0;
  double max_lean_deg = 30.0;
  std::size_t yaw_rate_feature = 0;

  Controls ride(const Observation& o) const {
    Controls c;
    const double v = std::hypot(o.body.velocity.x, o.body.velocity.y);
    c.throttle = std::clamp(throttle_per_mps * (target_speed_mps - v), 0.0, 1.0);
    const double error =
        std::remainder(target_heading_rad - o.body.heading_rad, 2 * std::numbers::pi);
    const double yaw_rate = o.features[yaw_rate_feature] * std::numbers::pi / 180;
    // A left turn (error > 0) wants a left lean, negative in the controls' convention.
    c.lean_deg = std::clamp(-lean_deg_per_rad * error + lean_deg_per_rad_s * yaw_rate,
                            -max_lean_deg, max_lean_deg);
    return c;
  }
};

int run(int argc, char** argv) {
  CLI::App app{"Runs episodes through the controller API"};
  singletrack::standard_cli(app, "controller_example");
  int episodes = 1000, action_repeat = 4;
  std::string scenario_path, csv_path;
  app.add_option("--episodes", episodes, "episodes to run")->check(CLI::Range(1, 10000000));
  app.add_option("--scenario", scenario_path, "the episode's scenario (default: a flat square)");
  app.add_option("--action-repeat", action_repeat, "physics steps per action")
      ->check(CLI::Range(1, 1000));
  app.add_option("--csv", csv_path, "one row per episode");
  if (const auto stop = singletrack::parse_cli(app, argc, argv)) return *stop;
  const Scenario scenario = scenario_path.empty()
                                ? parse_scenario_text(kDefaultScenario, "controller_example")
                                : load_scenario(scenario_path);
  ControllerEnv env(action_repeat);
  std::ofstream csv;
  if (!csv_path.empty()) {
    csv.open(csv_path, std::ios::trunc);
    csv << "episode,target_heading_deg,final_heading_deg,distance_m,falls,steps\n";
  }
  const auto start = std::chrono::steady_clock::now();
  long long steps = 0;
  int falls_total = 0, reached = 0;
  for (int e = 0; e < episodes; ++e) {
    Rider rider;
    // Headings from -90 to +90 deg across the episodes, deterministically.
    rider.target_heading_rad =
        (episodes > 1 ? -0.5 + double(e) / (episodes - 1) : 0.0) * std::numbers::pi;
    Observation o = env.reset(scenario);
    const auto& names = env.feature_names();
    rider.yaw_rate_feature =
        std::size_t(std::find(names.begin(), names.end(), "yaw_rate_dps") - names.begin());
    if (rider.yaw_rate_feature == names.size())
      throw InputError(scenario.file, "vehicle",
                       "the rider needs a single-track vehicle (yaw_rate_dps)");
    const Vec3d from = o.body.position;
    int falls = 0;
    while (!o.done) {
      o = env.step(rider.ride(o));
      for (const std::string& ev : o.events) falls += ev == "fall_start";
    }
    steps += o.step;
    falls_total += falls;
    const double heading_error = std::fabs(
        std::remainder(rider.target_heading_rad - o.body.heading_rad, 2 * std::numbers::pi));
    reached += heading_error < kReachedDeg * std::numbers::pi / 180 && falls == 0;
    if (csv)
      csv << e << ',' << io::format_double(rider.target_heading_rad * 180 / std::numbers::pi) << ','
          << io::format_double(o.body.heading_rad * 180 / std::numbers::pi) << ','
          << io::format_double(std::hypot(o.body.position.x - from.x, o.body.position.y - from.y))
          << ',' << falls << ',' << o.step << '\n';
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << episodes << " episodes, " << steps << " steps in " << wall << " s ("
            << io::format_double(std::round(steps / wall)) << " steps/s, "
            << io::format_double(std::round(episodes / wall * 10) / 10) << " episodes/s); "
            << reached << " reached their heading within " << kReachedDeg << " deg, " << falls_total
            << " falls\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return singletrack::run_program(run, argc, argv);
}
