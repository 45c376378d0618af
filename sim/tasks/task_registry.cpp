// The tasks there are, by id.
#include <stdexcept>

#include "singletrack/task_env.hpp"
#include "tasks/balance_task.hpp"
#include "tasks/lap_task.hpp"
#include "tasks/task_file.hpp"

namespace singletrack {

std::vector<std::string> task_ids() {
  return {"Singletrack/Balance-v0", "Singletrack/Lap-v0"};
}

std::unique_ptr<TaskEnv> make_task(const std::string& id, const std::string& options_toml) {
  if (id == "Singletrack/Lap-v0")
    return std::make_unique<LapTask>(load_task_file("lap", options_toml));
  if (id == "Singletrack/Balance-v0")
    return std::make_unique<BalanceTask>(load_task_file("balance", options_toml));
  std::string known;
  for (const auto& k : task_ids()) known += (known.empty() ? "" : ", ") + k;
  throw std::invalid_argument("no task '" + id + "' (there are: " + known + ")");
}

}  // namespace singletrack
