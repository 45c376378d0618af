#include "singletrack/content_paths.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <string>

namespace singletrack {

namespace fs = std::filesystem;

namespace {

// The content of an installed tree (cmake --install), found from where the running code lies,
// so that the tree can be moved: from a program in <prefix>/bin, and from the Python module in
// <prefix>/lib/python3/dist-packages/singletrack (the relative paths come from the install
// layout, sim/CMakeLists.txt).
std::optional<fs::path> installed_content_root() {
  std::error_code ec;
  std::vector<fs::path> candidates;
  const fs::path program = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(program.parent_path() / SINGLETRACK_CONTENT_FROM_PROGRAM);
  // The shared object this function was loaded from, when it is not the program (the module).
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&installed_content_root), &info) != 0 && info.dli_fname &&
      std::string(info.dli_fname).ends_with(".so")) {
    const fs::path object = fs::absolute(info.dli_fname, ec);
    if (!ec) candidates.push_back(object.parent_path() / SINGLETRACK_CONTENT_FROM_PYTHON_MODULE);
  }
  for (const fs::path& root : candidates) {
    if (!fs::is_directory(root / "vehicles", ec)) continue;
    const fs::path resolved = fs::weakly_canonical(root, ec);
    return ec ? root : resolved;
  }
  return std::nullopt;
}

}  // namespace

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
  // An installed program reads its own tree's content only: the source tree it was built from
  // may be gone, or newer.
  static const std::optional<fs::path> installed = installed_content_root();
  if (installed) {
    out.push_back(*installed);
  } else {
    out.emplace_back(SINGLETRACK_SOURCE_CONTENT_DIR);
    out.emplace_back(SINGLETRACK_BUILD_CONTENT_DIR);
  }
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
