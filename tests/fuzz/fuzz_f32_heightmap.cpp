// Fuzz target: the float32 height file a track names (the first 8 bytes of the input choose the
// grid size in track.toml, the rest is the file).
#include <cstring>

#include "fuzz_support.hpp"
#include "singletrack/error.hpp"
#include "singletrack/png_image.hpp"
#include "singletrack/track.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace singletrack;
  if (size < 2) return 0;
  const int w = 2 + data[0] % 30, h = 2 + data[1] % 30;
  std::filesystem::create_directories(fuzz::work_dir() / "f32");
  // The PNG's size must match the grid: rewrite it for this input's grid.
  GrayImage img;
  img.width = w;
  img.height = h;
  img.bit_depth = 16;
  img.pixels.assign(std::size_t(w) * std::size_t(h), 0);
  write_gray_png(fuzz::work_dir() / "f32" / "heightmap.png", img);
  fuzz::write("f32/track.toml",
              "name = \"f\"\n[heightmap]\npng = \"heightmap.png\"\nf32 = \"h.f32\"\nwidth = " +
                  std::to_string(w) + "\nheight = " + std::to_string(h) +
                  "\ncell_m = 1.0\norigin = [0.0, 0.0]\nz_offset = 0.0\nz_scale = 0.01\n");
  fuzz::write("f32/h.f32", data + 2, size - 2);
  try {
    load_track_folder(fuzz::work_dir() / "f32");
  } catch (const InputError&) {
  }
  return 0;
}
