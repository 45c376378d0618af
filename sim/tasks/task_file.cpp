#include "tasks/task_file.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <vector>

#include "io/overrides.hpp"
#include "singletrack/content_paths.hpp"
#include "singletrack/error.hpp"
#include "singletrack/toml_reader.hpp"

namespace singletrack {

namespace {

namespace fs = std::filesystem;

constexpr const char* kOptions = "options";

// Keys of a scenario file's top level an option may name bare (the rest: scenario = {...}).
const std::vector<std::string> kScenarioKeys = {"track",  "vehicle", "step_hz", "environment",
                                                "params", "assist",  "falls"};

std::string toml_text(const toml::table& t) {
  std::ostringstream out;
  out << toml::toml_formatter(t, toml::format_flags::allow_unicode_strings);
  return out.str();
}

// The table (other than [scenario]) holding a key of this bare name; "" when none.
std::string table_of(const toml::table& doc, const std::string& key) {
  std::string found;
  for (const auto& [name, node] : doc) {
    const auto* table = node.as_table();
    if (!table || name.str() == "scenario") continue;
    if (table->contains(key)) {
      if (!found.empty())
        throw InputError(kOptions, key,
                         "ambiguous: in [" + found + "] and [" + std::string(name.str()) +
                             "] of the task file; give it dotted");
      found = std::string(name.str());
    }
  }
  return found;
}

void merge_into(toml::table& base, const toml::table& over) {
  for (const auto& [k, v] : over) {
    auto* existing = base.get(k);
    if (existing && existing->is_table() && v.is_table())
      merge_into(*existing->as_table(), *v.as_table());
    else
      base.insert_or_assign(k, v);
  }
}

}  // namespace

TaskFile load_task_file(const std::string& name, const std::string& options_toml) {
  const fs::path relative = fs::path("tasks") / (name + ".toml");
  const auto path = find_content(relative);
  if (!path) throw InputError(relative.string(), "file", "not found on the content search path");
  TaskFile task;
  task.file = path->string();
  task.doc = io::parse_toml_file(*path);
  const toml::table options = io::parse_toml_text(options_toml, kOptions);

  if (const auto* s = task.doc.get_as<toml::table>("scenario")) task.scenario_table = *s;
  task.doc.erase("scenario");

  // The options' keys flattened to one level: "episode.time_limit_s" = 30 and
  // episode = { time_limit_s = 30 } mean the same.
  toml::table others;
  for (const auto& [k, v] : options) {
    const std::string key(k.str());
    if (key == "scenario") {
      if (const auto* p = v.as_string()) {
        task.scenario_file = fs::path(p->get());
      } else if (const auto* t = v.as_table()) {
        merge_into(task.scenario_table, *t);
      } else {
        throw InputError(kOptions, key, "expected a scenario file's path or a table of its keys");
      }
      continue;
    }
    const auto dot = key.find('.');
    const std::string head = key.substr(0, dot);
    if (head == "scenario") {
      // scenario.start.speed_mps = 5: the nested tables down to the key.
      toml::table* at = &task.scenario_table;
      std::string rest = key.substr(dot + 1);
      for (auto next = rest.find('.'); next != std::string::npos; next = rest.find('.')) {
        const std::string part = rest.substr(0, next);
        if (!at->get_as<toml::table>(part)) at->insert_or_assign(part, toml::table{});
        at = at->get_as<toml::table>(part);
        rest = rest.substr(next + 1);
      }
      at->insert_or_assign(rest, v);
      continue;
    }
    if (dot != std::string::npos) {
      if (!task.doc.get_as<toml::table>(head))
        throw InputError(kOptions, key, "unknown table '" + head + "' of " + name);
      others.insert_or_assign(key, v);
      continue;
    }
    const std::string table = table_of(task.doc, key);
    if (!table.empty()) {
      others.insert_or_assign(table + "." + key, v);
    } else if (std::find(kScenarioKeys.begin(), kScenarioKeys.end(), key) != kScenarioKeys.end()) {
      task.scenario_table.insert_or_assign(key, v);
    } else {
      throw InputError(kOptions, key, "unknown option (not a key of " + relative.string() + ")");
    }
  }
  // A list replaces the file's whole (the task's reader checks its length: a [low, high]
  // range, the lookahead points); the rest keep the file's kinds.
  for (auto it = others.begin(); it != others.end();) {
    const std::string key(it->first.str());
    const auto dot = key.find('.');
    auto* table = task.doc.get_as<toml::table>(key.substr(0, dot));
    const std::string leaf = key.substr(dot + 1);
    const toml::node* old = table->get(leaf);
    if (old && old->is_array() && it->second.is_array()) {
      table->insert_or_assign(leaf, *it->second.as_array());
      task.from_options.insert(key);
      it = others.erase(it);
    } else {
      ++it;
    }
  }
  io::apply_dotted_overrides(task.doc, others, kOptions, "");
  for (const auto& [k, v] : others) task.from_options.insert(std::string(k.str()));

  return task;
}

Scenario task_scenario(const TaskFile& task, double duration_s) {
  Scenario scenario;
  if (task.scenario_file) {
    scenario = load_scenario(*task.scenario_file);
  } else {
    toml::table doc = task.scenario_table;
    doc.insert_or_assign("duration_s", duration_s);
    scenario = parse_scenario_text(toml_text(doc), task.file + " [scenario] and options");
  }
  scenario.duration_s = duration_s;
  scenario.autopilot = false;
  return scenario;
}

}  // namespace singletrack
