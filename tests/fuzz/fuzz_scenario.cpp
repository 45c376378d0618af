// Fuzz target: scenario files (TOML), through the loader and, when they load, a fresh world
// and a few steps -- the values a scenario may hold must not break the simulation either.
#include "fuzz_support.hpp"
#include "singletrack/error.hpp"
#include "singletrack/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace singletrack;
  try {
    const Scenario s = parse_scenario_text(std::string(reinterpret_cast<const char*>(data), size),
                                           "fuzz.toml", fuzz::work_dir());
    // Only small procedural tracks are built: a content track's load would make every run slow.
    if (s.track.rfind("flat", 0) != 0 && s.track.rfind("incline", 0) != 0) return 0;
    Scenario small = s;
    small.track = "flat:size_m=40";
    Simulation sim(small);
    for (int i = 0; i < 24 && !sim.done(); ++i) sim.step();
  } catch (const InputError&) {
  }
  return 0;
}
