// Gamepad mappings beyond GLFW's built-in ones: a gamecontrollerdb.txt (SDL's format, one pad a
// line: GUID, name, button and axis assignments; the community's list is SDL_GameControllerDB)
// on each content root and in the user's settings folder, loaded at start in that order (a later
// file's mapping of a pad replaces an earlier one's). No window system here: the app hands
// glfwUpdateGamepadMappings in as `apply`, and the tests a stand-in.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace singletrack::render {

// The gamecontrollerdb.txt files that exist: the content search path's, then `settings`'s.
std::vector<std::filesystem::path> gamepad_mapping_files(const std::filesystem::path& settings);

// Reads each file and hands its text to `apply` (false: refused). Returns a line for each file
// refused or unreadable, naming it; the others load silently. A file over 4 MiB is refused
// unread (SDL's whole list is about 0.5 MiB).
std::vector<std::string> load_gamepad_mappings(
    const std::vector<std::filesystem::path>& files,
    const std::function<bool(const std::string&)>& apply);

}  // namespace singletrack::render
