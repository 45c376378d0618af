// Fuzz target: vehicle files, loaded and built into a body on a small flat track, a few steps.
#include "fuzz_support.hpp"
#include "singletrack/error.hpp"
#include "singletrack/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace singletrack;
  fuzz::write("vehicle.toml", data, size);
  try {
    Simulation sim(parse_scenario_text(
        "track = \"flat:size_m=40\"\nvehicle = \"vehicle.toml\"\nduration_s = 0.1\n", "fuzz",
        fuzz::work_dir()));
    for (int i = 0; i < 24 && !sim.done(); ++i) sim.step();
  } catch (const InputError&) {
  }
  return 0;
}
