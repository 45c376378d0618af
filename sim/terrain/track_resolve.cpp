#include <sstream>
#include <system_error>

#include "singletrack/content_paths.hpp"
#include "singletrack/error.hpp"
#include "singletrack/procedural.hpp"
#include "singletrack/track.hpp"

namespace singletrack {

namespace fs = std::filesystem;

namespace {
// A track folder from a path that names the folder or its track.toml, if it exists.
std::optional<fs::path> as_track_folder(const fs::path& p) {
  std::error_code ec;
  if (fs::is_directory(p, ec) && fs::exists(p / "track.toml", ec)) return p;
  if (p.filename() == "track.toml" && fs::is_regular_file(p, ec))
    return p.parent_path().empty() ? "." : p.parent_path();
  return std::nullopt;
}
}  // namespace

Track resolve_track(const std::string& value, const fs::path& base_dir, const std::string& file,
                    const std::string& key) {
  if (value.empty()) throw InputError(file, key, "empty track name");
  if (is_procedural_spec(value)) return make_procedural_track(value, file, key);

  const fs::path p(value);
  const bool looks_like_path =
      p.is_absolute() || value.find('/') != std::string::npos || value == "." || value == "..";
  if (looks_like_path) {
    std::vector<fs::path> candidates = {p};
    if (!p.is_absolute()) candidates = {base_dir / p, fs::current_path() / p};
    for (const auto& c : candidates)
      if (auto folder = as_track_folder(c)) return load_track_folder(*folder);
    throw InputError(file, key, "no track folder (with a track.toml) at '" + value + "'");
  }
  if (auto folder = find_content(fs::path("tracks") / value); folder && as_track_folder(*folder))
    return load_track_folder(*folder);
  if (auto folder = as_track_folder(base_dir / p)) return load_track_folder(*folder);
  std::ostringstream why;
  why << "no such track '" << value
      << "': not a procedural kind (flat, incline, bank, wall, ledge, ramp), "
      << "nor a folder under";
  for (const auto& root : content_search_path()) why << ' ' << (root / "tracks").string();
  throw InputError(file, key, why.str());
}

}  // namespace singletrack
