// The code's structure: no file-level include circle anywhere under sim/, render/ or tools/,
// and render/ and tools/ use sim/ through its public headers (sim/include/singletrack/) only.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kRoot = fs::path(SINGLETRACK_SOURCE_CONTENT_DIR).parent_path();

// Every "quoted" include of a source file.
std::vector<std::string> includes_of(const fs::path& file) {
  std::vector<std::string> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    const auto hash = line.find_first_not_of(" \t");
    if (hash == std::string::npos || line[hash] != '#') continue;
    const auto word = line.find_first_not_of(" \t", hash + 1);
    if (word == std::string::npos || line.compare(word, 7, "include") != 0) continue;
    const auto open = line.find('"', word + 7);
    const auto close = open == std::string::npos ? open : line.find('"', open + 1);
    if (close != std::string::npos) out.push_back(line.substr(open + 1, close - open - 1));
  }
  return out;
}

std::vector<fs::path> sources_under(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && (e.path().extension() == ".hpp" || e.path().extension() == ".cpp"))
      out.push_back(fs::canonical(e.path()));
  return out;
}

// Where an include resolves: beside the file, then the include roots the build gives.
std::optional<fs::path> resolve(const fs::path& from, const std::string& name,
                                const std::vector<fs::path>& roots) {
  std::vector<fs::path> candidates = {from.parent_path() / name};
  for (const fs::path& r : roots) candidates.push_back(r / name);
  for (const fs::path& c : candidates)
    if (fs::exists(c)) return fs::canonical(c);
  return std::nullopt;
}

TEST(Structure, NoFileIncludesItselfThroughACircle) {
  const std::vector<fs::path> roots = {
      kRoot / "sim",   kRoot / "sim" / "include",  kRoot / "render",
      kRoot / "tools", kRoot / "tools" / "common", kRoot / "tools" / "make_track"};
  std::map<fs::path, std::vector<fs::path>> graph;
  for (const char* top : {"sim", "render", "tools"})
    for (const fs::path& f : sources_under(kRoot / top))
      for (const std::string& inc : includes_of(f))
        if (const auto to = resolve(f, inc, roots)) graph[f].push_back(*to);
  ASSERT_GT(graph.size(), 100u);
  // Depth-first search; a header met again while still on the path closes a circle.
  std::map<fs::path, int> mark;  // 0 new, 1 on the path, 2 done
  std::vector<fs::path> path;
  std::string circle;
  std::function<void(const fs::path&)> visit = [&](const fs::path& f) {
    mark[f] = 1;
    path.push_back(f);
    for (const fs::path& to : graph[f]) {
      if (!circle.empty()) return;
      if (mark[to] == 1) {
        for (auto it = std::find(path.begin(), path.end(), to); it != path.end(); ++it)
          circle += fs::relative(*it, kRoot).string() + " -> ";
        circle += fs::relative(to, kRoot).string();
        return;
      }
      if (mark[to] == 0) visit(to);
    }
    path.pop_back();
    mark[f] = 2;
  };
  for (const auto& [f, _] : graph)
    if (mark[f] == 0 && circle.empty()) visit(f);
  EXPECT_TRUE(circle.empty()) << "an include circle: " << circle;
}

TEST(Structure, RenderAndToolsUseSimThroughItsPublicHeadersOnly) {
  const fs::path sim = fs::canonical(kRoot / "sim");
  const fs::path pub = fs::canonical(kRoot / "sim" / "include");
  const std::vector<fs::path> roots = {kRoot / "sim" / "include", kRoot / "render", kRoot / "tools",
                                       kRoot / "tools" / "common", kRoot / "tools" / "make_track"};
  std::vector<std::string> private_uses;
  for (const char* top : {"render", "tools"})
    for (const fs::path& f : sources_under(kRoot / top))
      for (const std::string& inc : includes_of(f)) {
        // Resolved as the project's own include roots would, with sim/ added: whatever lands
        // in sim/ outside its public folder is a private header.
        std::vector<fs::path> with_sim = roots;
        with_sim.push_back(kRoot / "sim");
        const auto to = resolve(f, inc, with_sim);
        if (!to) continue;
        const std::string s = to->string();
        if (s.rfind(sim.string() + "/", 0) == 0 && s.rfind(pub.string() + "/", 0) != 0)
          private_uses.push_back(fs::relative(f, kRoot).string() + ": " + inc);
      }
  EXPECT_TRUE(private_uses.empty()) << private_uses.front();
}

}  // namespace
