#include "vehicle/vehicle_params.hpp"

#include <cmath>
#include <numbers>

namespace singletrack {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Vec3d vec3(const io::TableReader& t, const std::string& key, io::Range range) {
  const auto v = t.numbers(key, 3, range);
  return {v[0], v[1], v[2]};
}

Vec2 vec2(const io::TableReader& t, const std::string& key, io::Range range) {
  const auto v = t.numbers(key, 2, range);
  return {v[0], v[1]};
}

BodyPart read_part(const io::TableReader& t) {
  BodyPart p;
  p.mass_kg = t.number("mass_kg", {0.0, 10000.0, true});
  p.com = vec2(t, "com_m", io::between(-5.0, 5.0));
  p.inertia_kg_m2 = vec3(t, "inertia_kg_m2", {0.0, 1e5, true});
  p.half_size_m = vec3(t, "half_size_m", {0.0, 5.0, true});
  return p;
}

WheelParams read_wheel(const io::TableReader& t) {
  WheelParams w;
  w.radius_m = t.number("radius_m", {0.05, 2.0, false});
  w.spin_inertia_kg_m2 = t.number("spin_inertia_kg_m2", {0.0, 100.0, true});
  w.suspension_length_m = t.number("suspension_length_m", {0.0, 2.0, true});
  w.suspension_travel_m = t.number("suspension_travel_m", {0.0, 1.0, true});
  w.spring_n_per_m = t.number("spring_n_per_m", {0.0, 1e8, true});
  w.spring_preload_n = t.number("spring_preload_n", io::between(0.0, 1e6));
  w.damping_n_s_per_m = t.number("damping_n_s_per_m", io::between(0.0, 1e7));
  w.max_brake_torque_nm = t.number("max_brake_torque_nm", io::between(0.0, 1e5));
  t.finish();
  if (w.suspension_travel_m >= w.suspension_length_m)
    t.fail("suspension_travel_m", "must be shorter than suspension_length_m");
  return w;
}

StabiliserAxis read_axis(const io::TableReader& t) {
  StabiliserAxis a;
  a.enabled = t.boolean("enabled");
  a.spring_nm_per_rad = t.number("spring_nm_per_rad", io::between(0.0, 1e7));
  a.damping_nm_s_per_rad = t.number("damping_nm_s_per_rad", io::between(0.0, 1e7));
  a.max_torque_nm = t.number("max_torque_nm", io::between(0.0, 1e7));
  t.finish();
  return a;
}

}  // namespace

VehicleParams VehicleParams::read(const io::TableReader& root) {
  VehicleParams p;
  p.name = root.string("name");
  {
    const auto t = root.required_table("frame");
    p.frame = read_part(t);
    t.finish();
  }
  {
    const auto t = root.required_table("rider");
    p.rider.body = read_part(t);
    p.rider.spring_n_per_m = vec3(t, "spring_n_per_m", {0.0, 1e8, true});
    p.rider.damping_n_s_per_m = vec3(t, "damping_n_s_per_m", io::between(0.0, 1e7));
    p.rider.travel_m = vec3(t, "travel_m", {0.0, 2.0, true});
    p.rider.lean_shift_m = t.number("lean_shift_m", io::between(0.0, 1.0));
    t.finish();
  }
  p.front = read_wheel(root.required_table("front_wheel"));
  p.rear = read_wheel(root.required_table("rear_wheel"));
  {
    const auto t = root.required_table("tyre");
    p.tyre.cornering_stiffness_per_rad =
        t.number("cornering_stiffness_per_rad", {0.0, 1000.0, true});
    p.tyre.longitudinal_stiffness = t.number("longitudinal_stiffness", {0.0, 1000.0, true});
    p.tyre.slip_min_speed_mps = t.number("slip_min_speed_mps", {0.0, 20.0, true});
    p.tyre.relaxation_length_m = t.number("relaxation_length_m", io::between(0.0, 5.0));
    t.finish();
  }
  {
    const auto t = root.required_table("steering");
    p.steering.wheelbase_m = t.number("wheelbase_m", {0.2, 5.0, false});
    p.steering.head_angle_deg = t.number("head_angle_deg", io::between(45.0, 90.0));
    p.steering.trail_m = t.number("trail_m", io::between(-0.5, 0.5));
    p.steering.steer_lock_deg = t.number("steer_lock_deg", {0.0, 90.0, true});
    p.steering.cs = t.number("cs", io::between(0.0, 1e4));
    p.steering.cn = t.number("cn", io::between(-1e4, 1e4));
    p.steering.cy = t.number("cy", io::between(-1e4, 1e4));
    p.steering.min_speed_mps = t.number("min_speed_mps", {0.0, 50.0, true});
    t.finish();
  }
  {
    const auto t = root.required_table("lean_filter");
    p.lean_filter.max_accel_dps2 = t.number("max_accel_dps2", {0.0, 1e5, true});
    p.lean_filter.max_rate_dps = t.number("max_rate_dps", {0.0, 1e4, true});
    p.lean_filter.stop_window_deg = t.number("stop_window_deg", {0.0, 90.0, true});
    t.finish();
  }
  {
    const auto t = root.required_table("stabiliser");
    p.stabiliser.roll = read_axis(t.required_table("roll"));
    p.stabiliser.pitch = read_axis(t.required_table("pitch"));
    p.stabiliser.rider_lean_pitch_deg = t.number("rider_lean_pitch_deg", io::between(0.0, 90.0));
    p.stabiliser.roll_washout_m = t.number("roll_washout_m", {0.0, 1e6, true});
    p.stabiliser.landing_blend_m = t.number("landing_blend_m", {0.0, 100.0, true});
    t.finish();
  }
  {
    const auto t = root.required_table("drive");
    p.drive.drivetrain_efficiency = t.number("drivetrain_efficiency", {0.0, 1.0, true});
    p.drive.thrust_point = vec2(t, "thrust_point_m", io::between(-5.0, 5.0));
    p.drive.min_speed_mps = t.number("min_speed_mps", {0.0, 50.0, true});
    p.drive.anti_squat = t.number("anti_squat", io::between(0.0, 2.0));
    t.finish();
  }
  {
    const auto t = root.required_table("aero");
    p.aero.cd = t.number("cd", io::between(0.0, 5.0));
    p.aero.frontal_area_m2 = t.number("frontal_area_m2", io::between(0.0, 10.0));
    t.finish();
  }
  {
    const auto t = root.required_table("crash");
    p.crash.pitch_over_deg = t.number("pitch_over_deg", {0.0, 180.0, true});
    p.crash.loop_out_deg = t.number("loop_out_deg", {0.0, 180.0, true});
    p.crash.step_height_m = t.number("step_height_m", {0.0, 10.0, true});
    p.crash.drop_rule = t.boolean("drop_rule");
    p.crash.drop_height_m = t.number("drop_height_m", {0.0, 100.0, true});
    p.crash.glancing_angle_deg = t.number("glancing_angle_deg", io::between(0.0, 90.0));
    p.crash.bounce_max_speed_mps = t.number("bounce_max_speed_mps", io::between(0.0, 100.0));
    p.crash.probe_ahead_m = t.number("probe_ahead_m", {0.0, 5.0, true});
    p.crash.probe_side_angle_deg = t.number("probe_side_angle_deg", {0.0, 90.0, true});
    p.crash.bank_probe_offset_m = t.number("bank_probe_offset_m", {0.0, 1.0, true});
    p.crash.slowdown_speed_factor = t.number("slowdown_speed_factor", io::between(0.0, 1.0));
    p.crash.slowdown_shift_mps = t.number("slowdown_shift_mps", io::between(0.0, 20.0));
    p.crash.bounce_restitution = t.number("bounce_restitution", io::between(0.0, 1.0));
    p.crash.fall_bounce_min_speed_mps =
        t.number("fall_bounce_min_speed_mps", io::between(0.0, 100.0));
    p.crash.sideslip_grace_s = t.number("sideslip_grace_s", io::between(0.0, 10.0));
    p.crash.fall_duration_s = t.number("fall_duration_s", {0.0, 60.0, true});
    p.crash.checkpoint_radius_m = t.number("checkpoint_radius_m", {0.0, 1000.0, true});
    t.finish();
  }
  if (auto t = root.table("pedalling")) p.pedalling = PedallingParams::read(*t);
  if (auto t = root.table("engine")) p.engine = EngineParams::read(*t);
  if (bool(p.pedalling) == bool(p.engine))
    root.fail("pedalling", "a vehicle needs exactly one of [pedalling] (a rider) or [engine]");
  // The springs must carry the static load within their travel.
  const Vec2 c = p.com();
  const double L = p.steering.wheelbase_m;
  if (c.x <= 0 || c.x >= L)
    root.fail("frame.com_m", "the combined centre of mass must lie between the wheels");
  const double weight = p.total_mass_kg() * 9.80665;
  const double load_rear = weight * (L - c.x) / L, load_front = weight * c.x / L;
  if (p.rear.spring_preload_n >= load_rear)
    root.fail("rear_wheel.spring_preload_n", "must be less than the static load on the wheel");
  if (p.front.spring_preload_n >= load_front)
    root.fail("front_wheel.spring_preload_n", "must be less than the static load on the wheel");
  const double sag_rear = (load_rear - p.rear.spring_preload_n) / p.rear.spring_n_per_m;
  const double sag_front = (load_front - p.front.spring_preload_n) / p.front.spring_n_per_m;
  if (sag_rear >= p.rear.suspension_travel_m)
    root.fail("rear_wheel.spring_n_per_m",
              "too soft: the static load compresses it past its travel");
  if (sag_front >= p.front.suspension_travel_m)
    root.fail("front_wheel.spring_n_per_m",
              "too soft: the static load compresses it past its travel");
  return p;
}

Vec2 VehicleParams::com() const {
  const double m = total_mass_kg();
  return {(frame.mass_kg * frame.com.x + rider.body.mass_kg * rider.body.com.x) / m,
          (frame.mass_kg * frame.com.z + rider.body.mass_kg * rider.body.com.z) / m};
}

double VehicleParams::caster_rad() const {
  return (90.0 - steering.head_angle_deg) * kDeg;
}

void VehicleParams::list(ParamList& out) const {
  const Vec2 c = com();
  out["mass_total_kg"] = total_mass_kg();
  out["frame_mass_kg"] = frame.mass_kg;
  out["rider_mass_kg"] = rider.body.mass_kg;
  out["wheelbase_m"] = steering.wheelbase_m;
  out["head_angle_deg"] = steering.head_angle_deg;
  out["trail_m"] = steering.trail_m;
  out["steer_lock_deg"] = steering.steer_lock_deg;
  out["com_height_m"] = c.z;
  out["com_to_rear_contact_m"] = c.x;
  out["com_to_front_contact_m"] = steering.wheelbase_m - c.x;
  out["thrust_point_height_m"] = drive.thrust_point.z;
  out["anti_squat"] = drive.anti_squat;
  if (pedalling) pedalling->list(out);
  if (engine) {
    engine->list(out);
    out["max_power_w"] = engine->peak_power_w() * drive.drivetrain_efficiency;  // at the rear wheel
  }
  out["drivetrain_efficiency"] = drive.drivetrain_efficiency;
  out["cd"] = aero.cd;
  out["frontal_area_m2"] = aero.frontal_area_m2;
  out["cs"] = steering.cs;
  out["cn"] = steering.cn;
  out["cy"] = steering.cy;
  out["front_radius_m"] = front.radius_m;
  out["front_travel_m"] = front.suspension_travel_m;
  out["rear_travel_m"] = rear.suspension_travel_m;
  out["rear_radius_m"] = rear.radius_m;
  out["cornering_stiffness_per_rad"] = tyre.cornering_stiffness_per_rad;
  out["longitudinal_stiffness"] = tyre.longitudinal_stiffness;
  out["relaxation_length_m"] = tyre.relaxation_length_m;
  out["front_max_brake_torque_nm"] = front.max_brake_torque_nm;
  out["rear_max_brake_torque_nm"] = rear.max_brake_torque_nm;
  out["stabiliser_roll_enabled"] = stabiliser.roll.enabled;
  out["stabiliser_pitch_enabled"] = stabiliser.pitch.enabled;
  out["pitch_over_deg"] = crash.pitch_over_deg;
  out["loop_out_deg"] = crash.loop_out_deg;
  out["step_height_m"] = crash.step_height_m;
  out["drop_rule"] = crash.drop_rule;
  out["drop_height_m"] = crash.drop_height_m;
  out["glancing_angle_deg"] = crash.glancing_angle_deg;
  out["bounce_max_speed_mps"] = crash.bounce_max_speed_mps;
  out["fall_bounce_min_speed_mps"] = crash.fall_bounce_min_speed_mps;
  out["fall_duration_s"] = crash.fall_duration_s;
}

}  // namespace singletrack
