// Paths named inside content files resolve inside the content's own folder: absolute paths,
// "..", and links that lead out of it are refused.
#pragma once

#include <filesystem>
#include <string>

namespace singletrack::io {

// Resolves `relative` (a value read from `file` under `key`) inside `folder`. Throws InputError.
std::filesystem::path resolve_inside(const std::filesystem::path& folder,
                                     const std::string& relative, const std::string& file,
                                     const std::string& key);

// Reads a whole binary file, refusing files larger than max_bytes.
std::string read_file_bytes(const std::filesystem::path& path, std::uintmax_t max_bytes,
                            const std::string& what_file, const std::string& key);

}  // namespace singletrack::io
