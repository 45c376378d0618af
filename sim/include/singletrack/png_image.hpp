// Grayscale PNG files: 16-bit heightmaps and 8-bit surface maps (through libspng).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace singletrack {

struct GrayImage {
  int width = 0;
  int height = 0;
  int bit_depth = 16;                 // 8 or 16
  std::vector<std::uint16_t> pixels;  // row-major, row 0 first as stored in the file
};

// Reads a grayscale PNG of the given bit depth. Errors name `owner_file` and `key` (the
// content file and key that named this image) and the reason. Dimensions are checked against
// singletrack::limits before any pixel memory is allocated.
GrayImage read_gray_png(const std::filesystem::path& path, int bit_depth,
                        const std::string& owner_file, const std::string& key);

// Writes a grayscale PNG (bit_depth 8 or 16). Throws std::runtime_error on I/O failure.
void write_gray_png(const std::filesystem::path& path, const GrayImage& image);

}  // namespace singletrack
