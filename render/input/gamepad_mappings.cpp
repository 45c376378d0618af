#include "input/gamepad_mappings.hpp"

#include <fstream>
#include <sstream>

#include "singletrack/content_paths.hpp"

namespace singletrack::render {

namespace fs = std::filesystem;

namespace {
constexpr const char* kFileName = "gamecontrollerdb.txt";
constexpr std::uintmax_t kMaxBytes = 4u << 20;
}  // namespace

std::vector<fs::path> gamepad_mapping_files(const fs::path& settings) {
  std::vector<fs::path> out;
  std::vector<fs::path> roots = content_search_path();
  roots.push_back(settings);
  for (const fs::path& root : roots) {
    std::error_code ec;
    const fs::path file = root / kFileName;
    if (fs::is_regular_file(file, ec)) out.push_back(file);
  }
  return out;
}

std::vector<std::string> load_gamepad_mappings(
    const std::vector<fs::path>& files, const std::function<bool(const std::string&)>& apply) {
  std::vector<std::string> messages;
  for (const fs::path& file : files) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(file, ec);
    if (ec) {
      messages.push_back(file.string() + ": cannot read the gamepad mappings (" + ec.message() +
                         ")");
      continue;
    }
    if (size > kMaxBytes) {
      messages.push_back(file.string() + ": " + std::to_string(size) +
                         " bytes is too large for gamepad mappings (at most 4 MiB)");
      continue;
    }
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in && !in.eof()) {
      messages.push_back(file.string() + ": cannot read the gamepad mappings");
      continue;
    }
    if (!apply(text.str()))
      messages.push_back(file.string() +
                         ": gamepad mappings refused (not SDL's gamecontrollerdb format)");
  }
  return messages;
}

}  // namespace singletrack::render
