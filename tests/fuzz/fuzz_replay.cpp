// Fuzz target: replay files, parsed and, when they parse, their header checked against the
// content (a small procedural scenario) and replayed a few steps.
#include <algorithm>

#include "fuzz_support.hpp"
#include "singletrack/error.hpp"
#include "singletrack/replay.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace singletrack;
  try {
    Replay r = parse_replay(std::string(reinterpret_cast<const char*>(data), size), "fuzz.replay");
    const Scenario s = replay_scenario(r, fuzz::work_dir() / "fuzz.replay");
    if (s.track.rfind("flat", 0) != 0) return 0;
    r.steps = std::min<long long>(r.steps, 48);
    run_replay(r, fuzz::work_dir() / "fuzz.replay", nullptr, true);
  } catch (const InputError&) {
  }
  return 0;
}
