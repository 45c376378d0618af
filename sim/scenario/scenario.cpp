#include "singletrack/scenario.hpp"

#include <algorithm>
#include <cmath>

#include "singletrack/content_tables.hpp"
#include "singletrack/error.hpp"
#include "singletrack/limits.hpp"
#include "singletrack/toml_reader.hpp"

namespace singletrack {

namespace fs = std::filesystem;

const std::vector<ControlSpec>& control_specs() {
  static const std::vector<ControlSpec> specs = {
      {"throttle", 0.0, 1.0},              // fraction of the power available
      {"power_w", 0.0, 1e6},               // fixed propulsion power, W (overrides throttle)
      {"brake_front", 0.0, 1.0},           // fraction of the front brake's grip-limited force
      {"brake_rear", 0.0, 1.0},            // likewise, rear
      {"lean_deg", -80.0, 80.0},           // target roll, + = lean right
      {"rider_lean", -1.0, 1.0},           // rider's weight back (-1) .. forward (+1)
      {"gear", 0.0, 30.0},                 // 1..n selects a gear, 0 = automatic (whole numbers)
      {"steer_torque_nm", -500.0, 500.0},  // the rider's torque on the bars, + = right
      {"rider_side_m", -0.5, 0.5},         // his weight shifted sideways on the mount, m, + = right
      {"crouch", 0.0, 1.0},  // 0 the riding position .. 1 crouched low (the drag's Cd S)
  };
  return specs;
}

void apply_input(const InputEntry& entry, Controls& c) {
  for (const auto& [name, v] : entry.values) {
    if (name == "throttle")
      c.throttle = v;
    else if (name == "power_w")
      c.power_w = v, c.power_override = true;
    else if (name == "brake_front")
      c.brake_front = v;
    else if (name == "brake_rear")
      c.brake_rear = v;
    else if (name == "lean_deg")
      c.lean_deg = v;
    else if (name == "rider_lean")
      c.rider_lean = v;
    else if (name == "gear")
      c.gear = v;
    else if (name == "steer_torque_nm")
      c.steer_torque_nm = v;
    else if (name == "rider_side_m")
      c.rider_side_m = v;
    else if (name == "crouch")
      c.crouch = v;
  }
}

void apply_assignment(toml::table& doc, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", assignment, "expected KEY=VALUE");
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);

  // The value as TOML if it reads as one, else as a bare string (track=incline:grade_pct=8).
  toml::table parsed;
  bool is_toml = true;
  try {
    parsed = toml::parse("v = " + text);
  } catch (const toml::parse_error&) {
    is_toml = false;
  }
  toml::value<std::string> bare(text);
  const toml::node* node = is_toml ? parsed.get("v") : static_cast<const toml::node*>(&bare);

  const auto dot = key.find('.');
  const std::string head = key.substr(0, dot);
  static const std::vector<std::string> scalars = {"track", "vehicle", "duration_s", "step_hz",
                                                   "output_hz"};
  static const std::vector<std::string> tables = {"start", "environment", "params",
                                                  "falls", "autopilot",   "assist"};
  if (dot == std::string::npos) {
    if (std::find(scalars.begin(), scalars.end(), head) == scalars.end())
      throw InputError("--set", key, "unknown scenario key");
    doc.insert_or_assign(head, *node);
    return;
  }
  if (std::find(tables.begin(), tables.end(), head) == tables.end())
    throw InputError("--set", key, "unknown scenario table '" + head + "'");
  const std::string rest = key.substr(dot + 1);
  if (rest.empty()) throw InputError("--set", key, "empty key");
  auto* table_node = doc.get(head);
  if (!table_node) {
    doc.insert(head, toml::table{});
    table_node = doc.get(head);
  }
  auto* table = table_node->as_table();
  if (!table) throw InputError("--set", key, "'" + head + "' is not a table in the scenario");
  // [params] keys are whole dotted names ("sphere.mass_kg"); the others are plain keys.
  table->insert_or_assign(rest, *node);
}

namespace {

Scenario read_scenario(const toml::table& doc, const std::string& file, const fs::path& dir) {
  io::TableReader r(doc, file);
  Scenario s;
  s.file = file;
  s.dir = dir;
  s.track = r.string("track");
  s.vehicle = r.string("vehicle");
  s.duration_s = r.number("duration_s", {0.0, limits::kMaxDurationS, true});
  s.step_hz = static_cast<int>(r.integer_or("step_hz", 240, 1, limits::kMaxStepHz));
  s.output_hz = static_cast<int>(r.integer_or("output_hz", 100, 1, limits::kMaxStepHz));
  if (s.output_hz > s.step_hz)
    r.fail("output_hz", "cannot exceed step_hz (" + std::to_string(s.step_hz) + ")");

  if (auto start = r.table("start")) {
    if (start->has("x")) s.start_x = start->number("x", io::between(-1e7, 1e7));
    if (start->has("y")) s.start_y = start->number("y", io::between(-1e7, 1e7));
    if (start->has("heading_deg"))
      s.start_heading_deg = start->number("heading_deg", io::between(-360.0, 360.0));
    s.start_speed_mps = start->number_or("speed_mps", 0.0, io::between(0.0, 200.0));
    s.start_roll_deg = start->number_or("roll_deg", 0.0, io::between(-80.0, 80.0));
    s.start_roll_rate_dps = start->number_or("roll_rate_dps", 0.0, io::between(-1000.0, 1000.0));
    s.start_steer_deg = start->number_or("steer_deg", 0.0, io::between(-80.0, 80.0));
    s.start_steer_rate_dps = start->number_or("steer_rate_dps", 0.0, io::between(-2000.0, 2000.0));
    start->finish();
  }
  if (auto ap = r.table("autopilot")) {
    s.autopilot = true;
    s.autopilot_params = load_autopilot_params(ap->raw(), file);
    for (const auto& [k, v] : ap->raw()) ap->accept(std::string(k.str()));
  }
  if (auto falls = r.table("falls")) {
    const std::string reset = falls->string_or("reset", "start");
    if (reset != "start" && reset != "checkpoint")
      falls->fail("reset", "must be \"start\" or \"checkpoint\"");
    s.reset_to_checkpoint = reset == "checkpoint";
    falls->finish();
  }
  if (auto env = r.table("environment")) {
    toml_of(s.environment) = env->raw();
    for (const auto& [k, v] : env->raw()) env->accept(std::string(k.str()));
  }
  if (auto params = r.table("params")) {
    toml_of(s.params) = params->raw();
    for (const auto& [k, v] : params->raw()) params->accept(std::string(k.str()));
  }
  // [assist]: the stabiliser's level per axis, 0 (off) .. 1 -- the vehicle file's
  // stabiliser.<axis>.assist for this run.
  if (auto assist = r.table("assist")) {
    for (const char* axis : {"roll", "pitch"})
      if (assist->has(axis))
        toml_of(s.params).insert_or_assign(std::string("stabiliser.") + axis + ".assist",
                                           assist->number(axis, io::between(0.0, 1.0)));
    assist->finish();
  }

  // A regression case's expectations (sim/scenario/expectations.cpp reads them for --check);
  // a plain run passes them by.
  if (auto expect = r.table("expect")) {
    for (const auto& [k, v] : expect->raw()) expect->accept(std::string(k.str()));
  }
  const auto inputs = r.array_of_tables("input");
  if (inputs.size() > limits::kMaxInputEntries) r.fail("input", "too many entries");
  double last_t = -1.0;
  for (const auto& in : inputs) {
    InputEntry e;
    e.t = in.number("t", io::between(0.0, limits::kMaxDurationS));
    if (!(e.t > last_t)) in.fail("t", "times must increase from one [[input]] to the next");
    last_t = e.t;
    for (const ControlSpec& c : control_specs())
      if (in.has(c.name))
        e.values.emplace_back(c.name, in.number(c.name, io::between(c.min, c.max)));
    for (const auto& [name, value] : e.values)
      if (name == "gear" && value != std::floor(value)) in.fail("gear", "must be a whole number");
    in.finish();  // any other key is not a control
    s.inputs.push_back(std::move(e));
  }
  r.finish();
  return s;
}

Scenario parse_with_sets(toml::table doc, const std::string& file, const fs::path& dir,
                         const std::vector<std::string>& assignments) {
  for (const auto& a : assignments) apply_assignment(doc, a);
  return read_scenario(doc, file, dir);
}

}  // namespace

Scenario load_scenario(const fs::path& file, const std::vector<std::string>& assignments) {
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  return parse_scenario_text(io::read_text_file(file), file.string(), dir, assignments);
}

Scenario parse_scenario_text(const std::string& text, const std::string& name, const fs::path& dir,
                             const std::vector<std::string>& assignments) {
  Scenario s = parse_with_sets(io::parse_toml_text(text, name), name, dir, assignments);
  s.text = text;
  s.assignments = assignments;
  return s;
}

}  // namespace singletrack
