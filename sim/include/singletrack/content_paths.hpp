// Where content is found: the folders listed in $SINGLETRACK_CONTENT_PATH (':'-separated), then
// the source tree's content/, then the build's generated content/.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

namespace singletrack {

std::vector<std::filesystem::path> content_search_path();
// The first existing content_root/relative on the search path.
std::optional<std::filesystem::path> find_content(const std::filesystem::path& relative);

}  // namespace singletrack
