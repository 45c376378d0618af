// Fuzz target: track.toml, in a folder whose heightmap files are valid.
#include "fuzz_support.hpp"
#include "singletrack/error.hpp"
#include "singletrack/png_image.hpp"
#include "singletrack/track.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace singletrack;
  static const bool ready = [] {
    GrayImage img;
    img.width = img.height = 8;
    img.bit_depth = 16;
    img.pixels.assign(64, 1000);
    std::filesystem::create_directories(fuzz::work_dir() / "track");
    write_gray_png(fuzz::work_dir() / "track" / "heightmap.png", img);
    return true;
  }();
  (void)ready;
  try {
    fuzz::write("track/track.toml", data, size);
    load_track_folder(fuzz::work_dir() / "track");
  } catch (const InputError&) {
  }
  return 0;
}
