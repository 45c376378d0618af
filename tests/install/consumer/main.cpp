// Runs a scenario through an installed Singletrack: the summary of a short ride and a few
// controller steps. Arguments: the scenario file. The content comes from the installed tree
// (Singletrack_CONTENT_DIR), put on the search path as a user of the library would.
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "every_public_header.hpp"
#include "singletrack/content_paths.hpp"
#include "singletrack/controller_env.hpp"
#include "singletrack/error.hpp"
#include "singletrack/simulation.hpp"
#include "singletrack/version.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer SCENARIO\n";
    return 2;
  }
  setenv("SINGLETRACK_CONTENT_PATH", SINGLETRACK_INSTALLED_CONTENT, 1);
  try {
    const singletrack::Scenario scenario = singletrack::load_scenario(argv[1]);
    const singletrack::RunSummary summary = singletrack::run_scenario(scenario, nullptr);
    std::cout << "version " << singletrack::kVersion << "\n";
    std::cout << "steps " << summary.steps << "\n";
    std::cout << "distance_m " << summary.distance_m << "\n";

    singletrack::ControllerEnv env;
    singletrack::Observation obs = env.reset(scenario);
    singletrack::Controls action;
    action.throttle = 1.0;
    for (int i = 0; i < 10 && !obs.done; ++i) obs = env.step(action);
    std::cout << "controller_step " << obs.step << "\n";
  } catch (const singletrack::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
