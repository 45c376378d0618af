// Fuzz target: the heightmap PNG a track names (16-bit grayscale), and the surface map (8-bit).
#include "fuzz_support.hpp"
#include "singletrack/error.hpp"
#include "singletrack/png_image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace singletrack;
  const auto path = fuzz::write("heightmap.png", data, size);
  for (int depth : {16, 8}) {
    try {
      read_gray_png(path, depth, "track.toml", "heightmap.png");
    } catch (const InputError&) {
    }
  }
  return 0;
}
