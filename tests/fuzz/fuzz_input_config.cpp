// Fuzz target: the player's input mapping (input.toml).
#include "fuzz_support.hpp"
#include "input/controls_mapping.hpp"
#include "singletrack/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace singletrack;
  try {
    render::InputSettings::load(fuzz::write("input.toml", data, size));
  } catch (const InputError&) {
  }
  return 0;
}
