// Shared by the fuzz targets (tests/fuzz/fuzz_*.cpp): a private folder for the files a loader
// reads, and the one rule every target checks -- bad input is an InputError, never anything
// else (a crash, a hang, another exception: libFuzzer and the sanitizers report those).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace singletrack::fuzz {

inline const std::filesystem::path& work_dir() {
  static const std::filesystem::path dir = [] {
    auto d =
        std::filesystem::temp_directory_path() / ("singletrack-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    // Gone when the process ends normally (a crash leaves it, with the input that caused it).
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(std::filesystem::temp_directory_path() /
                                      ("singletrack-fuzz-" + std::to_string(::getpid())),
                                  ec);
    });
    return d;
  }();
  return dir;
}

inline std::filesystem::path write(const std::string& name, const std::uint8_t* data,
                                   std::size_t size) {
  const auto path = work_dir() / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path;
}

inline std::filesystem::path write(const std::string& name, const std::string& text) {
  return write(name, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

}  // namespace singletrack::fuzz
