// Where content is found: the folders listed in $SINGLETRACK_CONTENT_PATH (':'-separated), then
// an installed program's own <prefix>/share/singletrack (found from the program's location, so
// an installed tree can be moved), or, in the build tree, the source tree's content/ and then
// the build's generated content/.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

namespace singletrack {

std::vector<std::filesystem::path> content_search_path();
// The first existing content_root/relative on the search path.
std::optional<std::filesystem::path> find_content(const std::filesystem::path& relative);

}  // namespace singletrack
