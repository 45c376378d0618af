#include "singletrack/png_image.hpp"

#include <spng.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "io/paths.hpp"
#include "singletrack/error.hpp"
#include "singletrack/limits.hpp"

namespace singletrack {

namespace {
struct CtxDeleter {
  void operator()(spng_ctx* c) const { spng_ctx_free(c); }
};
using Ctx = std::unique_ptr<spng_ctx, CtxDeleter>;
}  // namespace

GrayImage read_gray_png(const std::filesystem::path& path, int bit_depth,
                        const std::string& owner_file, const std::string& key) {
  const std::string bytes = io::read_file_bytes(path, limits::kMaxImageFileBytes, owner_file, key);
  const std::string where = path.filename().string();
  auto fail = [&](const std::string& why) -> InputError {
    return InputError(owner_file, key, where + ": " + why);
  };

  Ctx ctx(spng_ctx_new(0));
  if (!ctx) throw std::runtime_error("spng_ctx_new failed");
  spng_set_image_limits(ctx.get(), limits::kMaxHeightmapSide, limits::kMaxHeightmapSide);
  spng_set_chunk_limits(ctx.get(), 1u << 24, 1u << 26);
  if (int e = spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size()))
    throw fail(spng_strerror(e));
  spng_ihdr ihdr{};
  if (int e = spng_get_ihdr(ctx.get(), &ihdr))
    throw fail(std::string("not a readable PNG: ") + spng_strerror(e));
  if (ihdr.color_type != SPNG_COLOR_TYPE_GRAYSCALE)
    throw fail("must be a grayscale PNG (colour type " + std::to_string(ihdr.color_type) + ")");
  if (ihdr.bit_depth != bit_depth)
    throw fail("must be " + std::to_string(bit_depth) + "-bit (is " +
               std::to_string(ihdr.bit_depth) + "-bit)");
  if (std::int64_t{ihdr.width} * ihdr.height > limits::kMaxHeightmapSamples)
    throw fail("image too large (" + std::to_string(ihdr.width) + "x" +
               std::to_string(ihdr.height) + ")");

  std::size_t size = 0;
  if (int e = spng_decoded_image_size(ctx.get(), SPNG_FMT_PNG, &size)) throw fail(spng_strerror(e));
  GrayImage img;
  img.width = static_cast<int>(ihdr.width);
  img.height = static_cast<int>(ihdr.height);
  img.bit_depth = bit_depth;
  img.pixels.resize(std::size_t{ihdr.width} * ihdr.height);
  if (bit_depth == 16) {
    // SPNG_FMT_PNG decodes 16-bit samples in host byte order.
    if (size != img.pixels.size() * 2) throw fail("unexpected decoded size");
    if (int e = spng_decode_image(ctx.get(), img.pixels.data(), size, SPNG_FMT_PNG, 0))
      throw fail(std::string("corrupt image data: ") + spng_strerror(e));
  } else {
    std::vector<std::uint8_t> raw(size);
    if (size != img.pixels.size()) throw fail("unexpected decoded size");
    if (int e = spng_decode_image(ctx.get(), raw.data(), size, SPNG_FMT_PNG, 0))
      throw fail(std::string("corrupt image data: ") + spng_strerror(e));
    for (std::size_t i = 0; i < raw.size(); ++i) img.pixels[i] = raw[i];
  }
  return img;
}

constexpr int kPngCompressionLevel = 2;  // zlib 0..9

void write_gray_png(const std::filesystem::path& path, const GrayImage& image) {
  if (image.bit_depth != 8 && image.bit_depth != 16)
    throw std::invalid_argument("bit depth must be 8 or 16");
  Ctx ctx(spng_ctx_new(SPNG_CTX_ENCODER));
  if (!ctx) throw std::runtime_error("spng_ctx_new failed");
  spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
  // Heightmaps are smooth: the "up" filter alone leaves small residuals, and a fast deflate
  // level keeps a 4096^2 bake's write under a second (zlib level 6 with every filter tried took
  // 3.5 s for 1.3x smaller files).
  spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, kPngCompressionLevel);
  spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_UP);
  spng_ihdr ihdr{};
  ihdr.width = static_cast<std::uint32_t>(image.width);
  ihdr.height = static_cast<std::uint32_t>(image.height);
  ihdr.bit_depth = static_cast<std::uint8_t>(image.bit_depth);
  ihdr.color_type = SPNG_COLOR_TYPE_GRAYSCALE;
  spng_set_ihdr(ctx.get(), &ihdr);
  int e = 0;
  if (image.bit_depth == 16) {
    e = spng_encode_image(ctx.get(), image.pixels.data(), image.pixels.size() * 2, SPNG_FMT_PNG,
                          SPNG_ENCODE_FINALIZE);
  } else {
    std::vector<std::uint8_t> raw(image.pixels.begin(), image.pixels.end());
    e = spng_encode_image(ctx.get(), raw.data(), raw.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE);
  }
  if (e) throw std::runtime_error(path.string() + ": PNG encoding failed: " + spng_strerror(e));
  std::size_t len = 0;
  void* buf = spng_get_png_buffer(ctx.get(), &len, &e);
  if (!buf || e)
    throw std::runtime_error(path.string() + ": PNG encoding failed: " + spng_strerror(e));
  std::unique_ptr<void, decltype(&std::free)> owned(buf, &std::free);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(buf), static_cast<std::streamsize>(len));
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

}  // namespace singletrack
