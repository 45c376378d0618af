#include "singletrack/content_paths.hpp"

#include <cstdlib>
#include <string>

namespace singletrack {

namespace fs = std::filesystem;

std::vector<fs::path> content_search_path() {
  std::vector<fs::path> out;
  if (const char* env = std::getenv("SINGLETRACK_CONTENT_PATH")) {
    std::string list(env);
    std::size_t start = 0;
    while (start <= list.size()) {
      const auto end = list.find(':', start);
      const auto part =
          list.substr(start, end == std::string::npos ? std::string::npos : end - start);
      if (!part.empty()) out.emplace_back(part);
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  out.emplace_back(SINGLETRACK_SOURCE_CONTENT_DIR);
  out.emplace_back(SINGLETRACK_BUILD_CONTENT_DIR);
  return out;
}

std::optional<fs::path> find_content(const fs::path& relative) {
  for (const auto& root : content_search_path()) {
    std::error_code ec;
    const fs::path p = root / relative;
    if (fs::exists(p, ec)) return p;
  }
  return std::nullopt;
}

}  // namespace singletrack
