#include "vehicle/vehicle_read.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "singletrack/error.hpp"
#include "vehicle/mass_properties.hpp"
#include "vehicle/vehicle_param_table.hpp"

namespace singletrack {

namespace {

// The reader of a table path ("stabiliser.roll"), opened from the root on first use.
class Sections {
 public:
  explicit Sections(const io::TableReader& root) : root_(root) {}
  const io::TableReader& at(std::string_view path) {
    const std::string key(path);
    if (auto it = open_.find(key); it != open_.end()) return it->second;
    const auto dot = key.rfind('.');
    const io::TableReader& parent = dot == std::string::npos ? root_ : at(key.substr(0, dot));
    return open_.emplace(key, parent.required_table(key.substr(dot + 1))).first->second;
  }

 private:
  const io::TableReader& root_;
  std::map<std::string, io::TableReader> open_;
};

void read_one(const ParamSpec& s, const io::TableReader& t, VehicleParams& p) {
  const std::string name(s.name());
  const ParamField f = s.field(p);
  switch (s.kind) {
    case ParamKind::number:
      *f.numbers[0] = t.number(name, s.range);
      break;
    case ParamKind::flag:
      *f.flag = t.boolean(name);
      break;
    case ParamKind::vector: {
      const std::vector<double> v = t.numbers(name, s.count, s.range);
      for (std::size_t i = 0; i < s.count; ++i) *f.numbers[i] = v[i];
      break;
    }
    case ParamKind::list:
      *f.list = t.number_list(name, s.count, s.max_count, s.range);
      break;
  }
}

// The checks within one table, once it is read.
void check_table(std::string_view path, const io::TableReader& t, const VehicleParams& p) {
  if (path == "front_wheel" || path == "rear_wheel") {
    const WheelParams& w = path == "front_wheel" ? p.front : p.rear;
    if (w.suspension_travel_m >= w.suspension_length_m)
      t.fail("suspension_travel_m", "must be shorter than suspension_length_m");
    // A wheel's own mass stands on its tyre's vertical spring: one that gives nothing, or a rim
    // that meets the ground at once, is no tyre.
    if (w.has_unsprung_mass()) {
      // On a free-steering vehicle the wheel is part of what moves on the suspension.
      if (p.front_assembly && !(w.unsprung_mass_kg >= w.mass_kg))
        t.fail("unsprung_mass_kg", "must be 0 or at least the wheel's own mass_kg (" +
                                       std::to_string(w.mass_kg) +
                                       " kg): the wheel moves with it on the suspension");
      if (!(w.tyre_stiffness_n_per_m > 0))
        t.fail("tyre_stiffness_n_per_m", "must be above 0 under an unsprung mass");
      if (!(w.tyre_deflection_limit_m > 0))
        t.fail("tyre_deflection_limit_m", "must be above 0 under an unsprung mass");
      if (!(w.tyre_deflection_limit_m < w.radius_m))
        t.fail("tyre_deflection_limit_m", "must be less than the wheel's radius");
    }
  } else if (path == "pedalling") {
    const PedallingParams& d = *p.pedalling;
    if (!(d.p_min_w <= d.p_med_w && d.p_med_w <= d.p_max_w))
      t.fail("p_med_w", "need p_min_w <= p_med_w <= p_max_w");
    for (std::size_t i = 1; i < d.hub_ratios.size(); ++i)
      if (!(d.hub_ratios[i] > d.hub_ratios[i - 1]))
        t.fail("hub_ratios", "gears must go from lowest to highest");
  } else if (path == "engine") {
    const EngineParams& e = *p.engine;
    if (e.curve_rpm.size() != e.curve_nm.size())
      t.fail("torque_curve_nm", "must have as many points as torque_curve_rpm");
    for (std::size_t i = 1; i < e.curve_rpm.size(); ++i)
      if (!(e.curve_rpm[i] > e.curve_rpm[i - 1])) t.fail("torque_curve_rpm", "rpm must increase");
    if (!(e.idle_rpm <= e.clutch_rpm && e.clutch_rpm < e.rev_limit_rpm))
      t.fail("clutch_rpm", "need idle_rpm <= clutch_rpm < rev_limit_rpm");
    for (std::size_t i = 1; i < e.gear_ratios.size(); ++i)
      if (!(e.gear_ratios[i] < e.gear_ratios[i - 1]))
        t.fail("gear_ratios", "gear 1 must be the lowest (largest ratio)");
    if (!(e.shift_down_rpm < e.shift_up_rpm))
      t.fail("shift_down_rpm", "must be below shift_up_rpm");
  }
}

bool starts(std::string_view path, std::string_view prefix) {
  return path.size() > prefix.size() && path.substr(0, prefix.size()) == prefix &&
         path[prefix.size()] == '.';
}

}  // namespace

VehicleParams read_vehicle_params(const io::TableReader& root) {
  VehicleParams p;
  p.name = root.string("name");
  if (root.has("pedalling")) p.pedalling.emplace();
  if (root.has("engine")) p.engine.emplace();
  if (root.has("front_assembly")) p.front_assembly.emplace();
  p.has_rider = root.has("rider");
  Sections sections(root);
  // Each table is finished (no unknown keys) and checked as the reading leaves it.
  std::vector<std::string> open;
  const auto leave_until = [&](std::string_view next) {
    while (!open.empty() && next != open.back() && !starts(next, open.back())) {
      const io::TableReader& t = sections.at(open.back());
      t.finish();
      check_table(open.back(), t, p);
      open.pop_back();
    }
  };
  for (const ParamSpec& s : vehicle_param_table()) {
    if (!in_group(s.group, p)) continue;
    const std::string_view table = s.table();
    leave_until(table);
    // Open the table and those it sits in, outermost first.
    for (std::size_t dot = table.find('.');; dot = table.find('.', dot + 1)) {
      const std::string_view path = table.substr(0, dot);
      if (std::find(open.begin(), open.end(), path) == open.end()) open.emplace_back(path);
      if (dot == std::string_view::npos) break;
    }
    read_one(s, sections.at(table), p);
  }
  leave_until("");
  if (bool(p.pedalling) == bool(p.engine))
    root.fail("pedalling", "a vehicle needs exactly one of [pedalling] (a rider) or [engine]");
  return p;
}

namespace {

// A rigid body's inertia is physical when its principal moments are positive and each is at
// most the sum of the other two (the mass lies somewhere, not on a negative-mass shell).
void check_inertia(const BodyPart& b, const std::string& file, const std::string& table) {
  const double ixx = b.inertia_kg_m2.x, iyy = b.inertia_kg_m2.y, izz = b.inertia_kg_m2.z;
  const double ixz = b.inertia_xz_kg_m2;
  // Principal moments of the xz block; y is one already.
  const double mean = 0.5 * (ixx + izz), half = std::hypot(0.5 * (ixx - izz), ixz);
  const double i1 = mean + half, i3 = mean - half;
  const std::string moments = table + ".inertia_kg_m2";
  if (!(i3 > 0))
    throw InputError(file, ixz != 0.0 ? table + ".inertia_xz_kg_m2" : moments,
                     "the inertia tensor is not positive definite");
  const double tol = 1e-9 * (i1 + iyy + i3);
  if (i1 > iyy + i3 + tol || iyy > i1 + i3 + tol || i3 > i1 + iyy + tol)
    throw InputError(file, moments,
                     "principal moments break the triangle inequality (each must be at most the "
                     "sum of the other two)");
}

}  // namespace

void validate_vehicle_params(const VehicleParams& p, double g, const std::string& file) {
  check_inertia(p.frame, file, "frame");
  if (p.has_rider) check_inertia(p.rider.body, file, "rider");
  if (p.front_assembly) {
    check_inertia(p.front_assembly->body, file, "front_assembly");
    for (const auto& [w, table] :
         {std::pair{&p.front, "front_wheel"}, std::pair{&p.rear, "rear_wheel"}})
      // A disc's moment about its axle is at most the sum of those about two diameters.
      if (w->spin_inertia_kg_m2 > 2.0 * w->diametral_inertia_kg_m2 * (1.0 + 1e-9))
        throw InputError(file, std::string(table) + ".spin_inertia_kg_m2",
                         "more than twice diametral_inertia_kg_m2: no wheel has that");
    const double trail = p.trail_m();
    if (!(std::fabs(trail) <= 0.5))
      throw InputError(file, "front_assembly.fork_offset_m",
                       "puts the trail at " + std::to_string(trail) +
                           " m: beyond +-0.5 m no front wheel follows its steering axis");
  }
  // The springs must carry the static load within their travel.
  const Vec2 c = p.com();
  const double L = p.steering.wheelbase_m;
  if (c.x <= 0 || c.x >= L)
    throw InputError(file, "frame.com_m",
                     "the combined centre of mass must lie between the wheels");
  const double weight = p.total_mass_kg() * g;
  const double load_rear = weight * (L - c.x) / L, load_front = weight * c.x / L;
  for (const auto& [w, load, table] : {std::tuple{&p.rear, load_rear, "rear_wheel"},
                                       std::tuple{&p.front, load_front, "front_wheel"}}) {
    const std::string key = table;
    if (!w->has_unsprung_mass()) continue;
    if (!(w->unsprung_mass_kg * g < load))
      throw InputError(file, key + ".unsprung_mass_kg",
                       "must weigh less than the static load on the wheel");
    if (!(load / w->tyre_stiffness_n_per_m < w->tyre_deflection_limit_m))
      throw InputError(file, key + ".tyre_stiffness_n_per_m",
                       "too soft: the static load deflects the tyre to its rim");
  }
  // The wheels' own masses come out of the bodies that carry them (a prescribed-steering frame
  // counts both; a free-steering vehicle's frame the rear, its front assembly the front): what
  // is left of each must still be a body.
  const auto check_carrier = [&](const MassProperties& sprung, const std::string& wheel_key,
                                 const std::string& table) {
    if (!(sprung.mass_kg > 0))
      throw InputError(file, wheel_key + ".unsprung_mass_kg",
                       "the wheel's own mass weighs more than the " + table + " that carries it");
    BodyPart rest;
    rest.inertia_kg_m2 = {sprung.ixx, sprung.iyy, sprung.izz};
    rest.inertia_xz_kg_m2 = sprung.ixz;
    try {
      check_inertia(rest, file, table);
    } catch (const InputError&) {
      throw InputError(file, table + ".inertia_kg_m2",
                       "too small to hold the wheel's own mass at its hub (" + wheel_key +
                           ".unsprung_mass_kg): the " + table +
                           " without it would not be a rigid body");
    }
  };
  if (p.front_assembly) {
    if (p.rear.has_unsprung_mass())
      check_carrier(frame_body_mass_properties(p), "rear_wheel", "frame");
    if (p.front.has_unsprung_mass())
      check_carrier(front_assembly_mass_properties(p), "front_wheel", "front_assembly");
  } else if (p.front.has_unsprung_mass() || p.rear.has_unsprung_mass()) {
    check_carrier(frame_body_mass_properties(p),
                  p.front.has_unsprung_mass() ? "front_wheel" : "rear_wheel", "frame");
  }
  // A wheel's own mass is carried by its tyre, not its spring.
  const double sprung_rear = load_rear - p.rear.unsprung_mass_kg * g;
  const double sprung_front = load_front - p.front.unsprung_mass_kg * g;
  if (p.rear.spring_preload_n >= sprung_rear)
    throw InputError(file, "rear_wheel.spring_preload_n",
                     "must be less than the static load on the wheel");
  if (p.front.spring_preload_n >= sprung_front)
    throw InputError(file, "front_wheel.spring_preload_n",
                     "must be less than the static load on the wheel");
  const double sag_rear = (sprung_rear - p.rear.spring_preload_n) / p.rear.spring_n_per_m;
  const double sag_front = (sprung_front - p.front.spring_preload_n) / p.front.spring_n_per_m;
  if (sag_rear >= p.rear.suspension_travel_m)
    throw InputError(file, "rear_wheel.spring_n_per_m",
                     "too soft: the static load compresses it past its travel");
  if (sag_front >= p.front.suspension_travel_m)
    throw InputError(file, "front_wheel.spring_n_per_m",
                     "too soft: the static load compresses it past its travel");
}

void list_vehicle_params(const VehicleParams& params, ParamList& out) {
  VehicleParams p = params;  // the table's accessors take it mutable
  for (const ParamSpec& s : vehicle_param_table()) {
    if (s.summary.empty() || !in_group(s.group, p)) continue;
    const ParamField f = s.field(p);
    out[std::string(s.summary)] = f.flag ? (*f.flag ? 1.0 : 0.0) : *f.numbers[0];
  }
  // Derived.
  const Vec2 c = p.com();
  out["mass_total_kg"] = p.total_mass_kg();
  out["com_height_m"] = c.z;
  out["com_to_rear_contact_m"] = c.x;
  out["com_to_front_contact_m"] = p.steering.wheelbase_m - c.x;
  out["thrust_point_height_m"] = p.drive.thrust_point.z;
  out["trail_m"] = p.trail_m();
  out["free_steering"] = p.front_assembly ? 1.0 : 0.0;
  if (p.pedalling) {
    out["max_power_w"] = p.pedalling->p_max_w;
    out["gears"] = double(p.pedalling->hub_ratios.size());
    for (std::size_t i = 0; i < p.pedalling->hub_ratios.size(); ++i)
      out["gear_" + std::to_string(i + 1) + "_ratio"] = p.pedalling->overall_ratio(int(i) + 1);
  }
  if (p.engine) {
    out["engine_peak_power_w"] = p.engine->peak_power_w();
    out["max_power_w"] = p.engine->peak_power_w() * p.drive.drivetrain_efficiency;  // at the wheel
    out["gears"] = double(p.engine->gear_ratios.size());
    for (std::size_t i = 0; i < p.engine->gear_ratios.size(); ++i)
      out["gear_" + std::to_string(i + 1) + "_ratio"] = p.engine->overall_ratio(int(i) + 1);
  }
}

}  // namespace singletrack
