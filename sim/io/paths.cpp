#include "io/paths.hpp"

#include <fstream>
#include <sstream>

#include "singletrack/error.hpp"

namespace singletrack::io {

namespace fs = std::filesystem;

fs::path resolve_inside(const fs::path& folder, const std::string& relative,
                        const std::string& file, const std::string& key) {
  if (relative.empty()) throw InputError(file, key, "empty path");
  const fs::path rel(relative);
  if (rel.is_absolute())
    throw InputError(file, key, "absolute paths are not allowed: '" + relative + "'");
  for (const auto& part : rel)
    if (part == "..")
      throw InputError(file, key, "'..' is not allowed in content paths: '" + relative + "'");
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(folder, ec);
  if (ec) throw InputError(file, key, "cannot resolve folder " + folder.string());
  const fs::path full = fs::weakly_canonical(base / rel, ec);
  if (ec) throw InputError(file, key, "cannot resolve '" + relative + "'");
  // After following links the file must still lie inside the folder.
  auto b = base.begin();
  auto f = full.begin();
  for (; b != base.end(); ++b, ++f)
    if (f == full.end() || *b != *f)
      throw InputError(file, key, "'" + relative + "' leads outside its folder " + base.string());
  return full;
}

std::string read_file_bytes(const fs::path& path, std::uintmax_t max_bytes,
                            const std::string& what_file, const std::string& key) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(what_file, key, "file not found: " + path.string());
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError(what_file, key, "cannot read " + path.string());
  if (size > max_bytes)
    throw InputError(what_file, key,
                     path.string() + " is larger than " + std::to_string(max_bytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(what_file, key, "cannot open " + path.string());
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (!in) throw InputError(what_file, key, "cannot read " + path.string());
  return bytes;
}

}  // namespace singletrack::io
