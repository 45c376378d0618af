// Helpers shared by the tests: temporary folders, running scenarios in memory, running the
// command-line tools.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"
#include "singletrack/telemetry.hpp"

namespace singletrack::test {

// A fresh, empty folder under the system temp dir, removed when the object goes.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

struct Run {
  RunSummary summary;
  MemoryTelemetry telemetry;
};

// Runs scenario TOML text in memory.
Run run_text(const std::string& scenario_toml, const std::vector<std::string>& sets = {});

struct ProcessResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs a command line (arguments are shell-quoted here), capturing stdout and stderr.
ProcessResult run_process(const std::vector<std::string>& argv);

void write_file(const std::filesystem::path& path, const std::string& text);
std::string read_file(const std::filesystem::path& path);

// Least-squares slope of y over x.
double slope(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace singletrack::test
