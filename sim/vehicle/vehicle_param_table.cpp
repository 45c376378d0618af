// The vehicle parameter table itself: one entry per parameter, so it is as long as the vehicle
// file has keys (about 90); the functions after it are short.
#include "vehicle/vehicle_param_table.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace singletrack {

namespace {

using io::between;
using io::Range;
using Field = ParamField (*)(VehicleParams&);

// (lo, hi]: the value must be above lo.
constexpr Range above(double lo, double hi) {
  return {lo, hi, true};
}

ParamField one(double& v) {
  ParamField f;
  f.numbers[0] = &v;
  return f;
}
ParamField two(Vec2& v) {
  ParamField f;
  f.numbers = {&v.x, &v.z, nullptr};
  return f;
}
ParamField three(Vec3d& v) {
  ParamField f;
  f.numbers = {&v.x, &v.y, &v.z};
  return f;
}
ParamField flag_of(bool& v) {
  ParamField f;
  f.flag = &v;
  return f;
}
ParamField list_of(std::vector<double>& v) {
  ParamField f;
  f.list = &v;
  return f;
}

ParamSpec number(std::string_view key, Range range, std::string_view unit,
                 std::string_view description, Field field, std::string_view summary = "",
                 bool live = false) {
  ParamSpec s;
  s.key = key;
  s.range = range;
  s.unit = unit;
  s.description = description;
  s.field = field;
  s.summary = summary;
  s.live = live;
  return s;
}
ParamSpec vector(std::string_view key, std::size_t count, Range range, std::string_view unit,
                 std::string_view description, Field field, bool live = false) {
  ParamSpec s = number(key, range, unit, description, field, "", live);
  s.kind = ParamKind::vector;
  s.count = s.max_count = count;
  return s;
}
ParamSpec flag(std::string_view key, std::string_view description, Field field,
               std::string_view summary = "") {
  ParamSpec s = number(key, {}, "", description, field, summary);
  s.kind = ParamKind::flag;
  return s;
}
ParamSpec list(std::string_view key, std::size_t min_count, std::size_t max_count, Range range,
               std::string_view unit, std::string_view description, Field field) {
  ParamSpec s = number(key, range, unit, description, field);
  s.kind = ParamKind::list;
  s.count = min_count;
  s.max_count = max_count;
  return s;
}
ParamSpec in(ParamGroup group, ParamSpec s) {
  s.group = group;
  return s;
}

std::vector<ParamSpec> make_table() {
  constexpr ParamGroup pedalling = ParamGroup::pedalling, engine = ParamGroup::engine,
                       rider = ParamGroup::rider, free = ParamGroup::free_steer,
                       prescribed = ParamGroup::prescribed_steer;
  return {
      // [frame]: frame, fork and wheels as one rigid body (seed 000 sec. 3.2).
      number(
          "frame.mass_kg", above(0, 1e4), "kg",
          "the frame (with the fork and wheels when they are not free-steering bodies)",
          [](VehicleParams& p) { return one(p.frame.mass_kg); }, "frame_mass_kg"),
      vector("frame.com_m", 2, between(-5, 5), "m",
             "centre of mass at rest: forward of the rear contact, height",
             [](VehicleParams& p) { return two(p.frame.com); }),
      vector("frame.inertia_kg_m2", 3, above(0, 1e5), "kg m^2",
             "moments about its centre of mass (roll, pitch, yaw axes)",
             [](VehicleParams& p) { return three(p.frame.inertia_kg_m2); }),
      in(free, number("frame.inertia_xz_kg_m2", between(-1e5, 1e5), "kg m^2",
                      "the inertia tensor's xz element (x forward, z up)",
                      [](VehicleParams& p) { return one(p.frame.inertia_xz_kg_m2); })),
      vector("frame.half_size_m", 3, above(0, 5), "m", "collision box half sizes (falls only)",
             [](VehicleParams& p) { return three(p.frame.half_size_m); }),
      // [rider]: his body on the mount (seed 000 sec. 4.4).
      in(rider, number(
                    "rider.mass_kg", above(0, 1e4), "kg", "the rider",
                    [](VehicleParams& p) { return one(p.rider.body.mass_kg); }, "rider_mass_kg")),
      in(rider, vector("rider.com_m", 2, between(-5, 5), "m",
                       "his centre of mass at rest: forward of the rear contact, height",
                       [](VehicleParams& p) { return two(p.rider.body.com); })),
      in(rider, vector("rider.inertia_kg_m2", 3, above(0, 1e5), "kg m^2",
                       "principal moments about his centre of mass",
                       [](VehicleParams& p) { return three(p.rider.body.inertia_kg_m2); })),
      in(rider, vector("rider.half_size_m", 3, above(0, 5), "m", "collision box half sizes",
                       [](VehicleParams& p) { return three(p.rider.body.half_size_m); })),
      in(rider, vector(
                    "rider.spring_n_per_m", 3, above(0, 1e6), "N/m",
                    "the mount's spring along each frame axis (seed 000's linear motor)",
                    [](VehicleParams& p) { return three(p.rider.spring_n_per_m); }, true)),
      in(rider, vector(
                    "rider.damping_n_s_per_m", 3, between(0, 1e5), "N s/m",
                    "the mount's damper along each frame axis",
                    [](VehicleParams& p) { return three(p.rider.damping_n_s_per_m); }, true)),
      in(rider,
         vector("rider.travel_m", 3, above(0, 2), "m", "the mount's travel, +- along each axis",
                [](VehicleParams& p) { return three(p.rider.travel_m); })),
      in(rider, number("rider.lean_shift_m", between(0, 1), "m",
                       "rider_lean +1 moves his rest point this far forward",
                       [](VehicleParams& p) { return one(p.rider.lean_shift_m); })),
      in(rider, number(
                    "rider.front_keep_share", between(0, 1), "",
                    "of the front's static load he keeps on it under drive (0: lets it lift)",
                    [](VehicleParams& p) { return one(p.rider.front_keep_share); },
                    "front_keep_share", true)),
      in(rider, number("rider.air_bar_max_deg", between(0, 30), "deg",
                       "with a wheel up he points the front along the travel, at most this far",
                       [](VehicleParams& p) { return one(p.rider.air_bar_max_deg); })),
      in(rider, number("rider.air_feel_s", between(0, 1), "s",
                       "a wheel off the ground this long is in the air: his lean target then "
                       "follows the bike's roll",
                       [](VehicleParams& p) { return one(p.rider.air_feel_s); })),
      // [front_wheel], [rear_wheel]: the raycast wheels and their suspension.
      number(
          "front_wheel.radius_m", between(0.05, 2), "m", "rolling radius",
          [](VehicleParams& p) { return one(p.front.radius_m); }, "front_radius_m"),
      number("front_wheel.spin_inertia_kg_m2", above(0, 100), "kg m^2", "about the axle",
             [](VehicleParams& p) { return one(p.front.spin_inertia_kg_m2); }),
      number("front_wheel.suspension_length_m", above(0, 2), "m",
             "spring length at full extension, mount to hub",
             [](VehicleParams& p) { return one(p.front.suspension_length_m); }),
      number(
          "front_wheel.suspension_travel_m", above(0, 1), "m",
          "compression from full extension to the bump stop (under the length)",
          [](VehicleParams& p) { return one(p.front.suspension_travel_m); }, "front_travel_m"),
      number("front_wheel.spring_n_per_m", above(0, 1e8), "N/m", "spring rate at the wheel",
             [](VehicleParams& p) { return one(p.front.spring_n_per_m); }),
      number("front_wheel.spring_preload_n", between(0, 1e6), "N",
             "spring force already at full extension (under the static load)",
             [](VehicleParams& p) { return one(p.front.spring_preload_n); }),
      number("front_wheel.damping_n_s_per_m", between(0, 1e7), "N s/m", "on the compression rate",
             [](VehicleParams& p) { return one(p.front.damping_n_s_per_m); }),
      number("front_wheel.rebound_damping_n_s_per_m", between(0, 1e7), "N s/m",
             "on the extension rate",
             [](VehicleParams& p) { return one(p.front.rebound_damping_n_s_per_m); }),
      number(
          "front_wheel.max_brake_torque_nm", between(0, 1e5), "N m", "at brake input 1",
          [](VehicleParams& p) { return one(p.front.max_brake_torque_nm); },
          "front_max_brake_torque_nm"),
      in(free, number("front_wheel.mass_kg", above(0, 1e3), "kg",
                      "the wheel (on the body that carries it)",
                      [](VehicleParams& p) { return one(p.front.mass_kg); })),
      in(free, number("front_wheel.diametral_inertia_kg_m2", above(0, 100), "kg m^2",
                      "about a diameter (the disc's roll and yaw)",
                      [](VehicleParams& p) { return one(p.front.diametral_inertia_kg_m2); })),
      number("front_wheel.unsprung_mass_kg", between(0, 1e3), "kg",
             "moving with the wheel on its suspension, of the mass of the body that carries it "
             "(0: none)",
             [](VehicleParams& p) { return one(p.front.unsprung_mass_kg); }),
      number("front_wheel.tyre_stiffness_n_per_m", between(0, 1e8), "N/m",
             "the tyre's radial stiffness under its own mass",
             [](VehicleParams& p) { return one(p.front.tyre_stiffness_n_per_m); }),
      number("front_wheel.tyre_damping_n_s_per_m", between(0, 1e6), "N s/m",
             "the tyre's radial damping",
             [](VehicleParams& p) { return one(p.front.tyre_damping_n_s_per_m); }),
      number("front_wheel.tyre_deflection_limit_m", between(0, 1), "m",
             "the tyre's deflection where the rim meets the ground (a rigid stop past it)",
             [](VehicleParams& p) { return one(p.front.tyre_deflection_limit_m); }),
      number(
          "rear_wheel.radius_m", between(0.05, 2), "m", "rolling radius",
          [](VehicleParams& p) { return one(p.rear.radius_m); }, "rear_radius_m"),
      number("rear_wheel.spin_inertia_kg_m2", above(0, 100), "kg m^2", "about the axle",
             [](VehicleParams& p) { return one(p.rear.spin_inertia_kg_m2); }),
      number("rear_wheel.suspension_length_m", above(0, 2), "m",
             "spring length at full extension, mount to hub",
             [](VehicleParams& p) { return one(p.rear.suspension_length_m); }),
      number(
          "rear_wheel.suspension_travel_m", above(0, 1), "m",
          "compression from full extension to the bump stop (under the length)",
          [](VehicleParams& p) { return one(p.rear.suspension_travel_m); }, "rear_travel_m"),
      number("rear_wheel.spring_n_per_m", above(0, 1e8), "N/m", "spring rate at the wheel",
             [](VehicleParams& p) { return one(p.rear.spring_n_per_m); }),
      number("rear_wheel.spring_preload_n", between(0, 1e6), "N",
             "spring force already at full extension (under the static load)",
             [](VehicleParams& p) { return one(p.rear.spring_preload_n); }),
      number("rear_wheel.damping_n_s_per_m", between(0, 1e7), "N s/m", "on the compression rate",
             [](VehicleParams& p) { return one(p.rear.damping_n_s_per_m); }),
      number("rear_wheel.rebound_damping_n_s_per_m", between(0, 1e7), "N s/m",
             "on the extension rate",
             [](VehicleParams& p) { return one(p.rear.rebound_damping_n_s_per_m); }),
      number(
          "rear_wheel.max_brake_torque_nm", between(0, 1e5), "N m", "at brake input 1",
          [](VehicleParams& p) { return one(p.rear.max_brake_torque_nm); },
          "rear_max_brake_torque_nm"),
      in(free, number("rear_wheel.mass_kg", above(0, 1e3), "kg",
                      "the wheel (on the body that carries it)",
                      [](VehicleParams& p) { return one(p.rear.mass_kg); })),
      in(free, number("rear_wheel.diametral_inertia_kg_m2", above(0, 100), "kg m^2",
                      "about a diameter (the disc's roll and yaw)",
                      [](VehicleParams& p) { return one(p.rear.diametral_inertia_kg_m2); })),
      number("rear_wheel.unsprung_mass_kg", between(0, 1e3), "kg",
             "moving with the wheel on its suspension, of the mass of the body that carries it "
             "(0: none)",
             [](VehicleParams& p) { return one(p.rear.unsprung_mass_kg); }),
      number("rear_wheel.tyre_stiffness_n_per_m", between(0, 1e8), "N/m",
             "the tyre's radial stiffness under its own mass",
             [](VehicleParams& p) { return one(p.rear.tyre_stiffness_n_per_m); }),
      number("rear_wheel.tyre_damping_n_s_per_m", between(0, 1e6), "N s/m",
             "the tyre's radial damping",
             [](VehicleParams& p) { return one(p.rear.tyre_damping_n_s_per_m); }),
      number("rear_wheel.tyre_deflection_limit_m", between(0, 1), "m",
             "the tyre's deflection where the rim meets the ground (a rigid stop past it)",
             [](VehicleParams& p) { return one(p.rear.tyre_deflection_limit_m); }),
      // [tyre]: the slip forces (vehicle/tyre.hpp), both wheels.
      number(
          "tyre.cornering_stiffness_per_rad", above(0, 1000), "1/rad",
          "side force per unit load per radian of slip angle",
          [](VehicleParams& p) { return one(p.tyre.cornering_stiffness_per_rad); },
          "cornering_stiffness_per_rad"),
      number(
          "tyre.longitudinal_stiffness", above(0, 1000), "",
          "longitudinal force per unit load per unit slip ratio",
          [](VehicleParams& p) { return one(p.tyre.longitudinal_stiffness); },
          "longitudinal_stiffness"),
      number(
          "tyre.camber_stiffness_per_rad", between(0, 10), "1/rad",
          "side force per unit load per radian of camber (camber thrust)",
          [](VehicleParams& p) { return one(p.tyre.camber_stiffness_per_rad); },
          "camber_stiffness_per_rad"),
      number("tyre.slip_min_speed_mps", above(0, 20), "m/s", "slip denominators are floored here",
             [](VehicleParams& p) { return one(p.tyre.slip_min_speed_mps); }),
      number(
          "tyre.relaxation_length_m", between(0, 5), "m",
          "rolled while the side force builds to 63 % of a new slip angle's",
          [](VehicleParams& p) { return one(p.tyre.relaxation_length_m); }, "relaxation_length_m"),
      number("tyre.longitudinal_relaxation_length_m", between(0, 5), "m",
             "rolled while the drive or brake force builds to 63 % of a new slip ratio's",
             [](VehicleParams& p) { return one(p.tyre.longitudinal_relaxation_length_m); }),
      number("tyre.lateral_friction_ratio", between(0.2, 2), "",
             "the friction ellipse's side axis over its drive and brake axis",
             [](VehicleParams& p) { return one(p.tyre.lateral_friction_ratio); }),
      // The Magic Formula's C: at 1 the force rises to the ellipse's edge and never peaks; below
      // 1 it never reaches it; at 2 a sliding tyre would make no force at all.
      number("tyre.shape_factor", between(1, 1.99), "",
             "Magic Formula shape factor C (sliding share sin(C pi / 2))",
             [](VehicleParams& p) { return one(p.tyre.shape_factor); }),
      // E above 1 turns the formula back on itself (the force falls, then rises, with slip).
      number("tyre.curvature_factor", between(-10, 1), "", "Magic Formula curvature factor E",
             [](VehicleParams& p) { return one(p.tyre.curvature_factor); }),
      // At q = 1 a heavier load would give no more grip; the measured range is well below.
      number("tyre.load_sensitivity", between(0, 0.5), "",
             "q: grip and stiffnesses per unit load scale as (N / N0)^-q, N0 the load at rest",
             [](VehicleParams& p) { return one(p.tyre.load_sensitivity); }),
      number("tyre.pneumatic_trail_m", between(0, 0.2), "m",
             "the side force's lever behind the contact at small slip (the aligning moment)",
             [](VehicleParams& p) { return one(p.tyre.pneumatic_trail_m); }),
      // [steering]: geometry and seed 000 eq. 3.
      number(
          "steering.wheelbase_m", between(0.2, 5), "m", "rear to front contact at rest",
          [](VehicleParams& p) { return one(p.steering.wheelbase_m); }, "wheelbase_m"),
      number(
          "steering.head_angle_deg", between(45, 90), "deg",
          "steering axis from the horizontal (seed 001 table 2.1)",
          [](VehicleParams& p) { return one(p.steering.head_angle_deg); }, "head_angle_deg"),
      in(prescribed, number(
                         "steering.trail_m", between(-0.5, 0.5), "m",
                         "ground trail (a front assembly's follows from its fork offset)",
                         [](VehicleParams& p) { return one(p.steering.trail_m); }, "trail_m")),
      number(
          "steering.steer_lock_deg", above(0, 90), "deg", "the bars against the frame",
          [](VehicleParams& p) { return one(p.steering.steer_lock_deg); }, "steer_lock_deg"),
      number(
          "steering.cs", between(0, 400), "m/s", "eq. 3's gain on roll less the target roll",
          [](VehicleParams& p) { return one(p.steering.cs); }, "cs", true),
      number(
          "steering.cn", between(-50, 50), "m/s", "eq. 3's gain on roll",
          [](VehicleParams& p) { return one(p.steering.cn); }, "cn", true),
      number(
          "steering.cy", between(-50, 50), "m/s",
          "eq. 3's gain on the angle from the bike's velocity to the frame's heading",
          [](VehicleParams& p) { return one(p.steering.cy); }, "cy", true),
      number("steering.min_speed_mps", above(0, 50), "m/s", "floor of v in eq. 3",
             [](VehicleParams& p) { return one(p.steering.min_speed_mps); }),
      // [front_assembly]: fork, bars and hub on the head axis, and the rider's arms on the bars.
      in(free, number("front_assembly.mass_kg", above(0, 1e3), "kg", "fork, bars and front hub",
                      [](VehicleParams& p) { return one(p.front_assembly->body.mass_kg); })),
      in(free, vector("front_assembly.com_m", 2, between(-5, 5), "m",
                      "its centre of mass at rest: forward of the rear contact, height",
                      [](VehicleParams& p) { return two(p.front_assembly->body.com); })),
      in(free,
         vector("front_assembly.inertia_kg_m2", 3, above(0, 1e4), "kg m^2",
                "moments about its centre of mass (roll, pitch, yaw axes)",
                [](VehicleParams& p) { return three(p.front_assembly->body.inertia_kg_m2); })),
      in(free,
         number("front_assembly.inertia_xz_kg_m2", between(-1e4, 1e4), "kg m^2",
                "the inertia tensor's xz element (x forward, z up)",
                [](VehicleParams& p) { return one(p.front_assembly->body.inertia_xz_kg_m2); })),
      in(free, vector("front_assembly.half_size_m", 3, above(0, 5), "m",
                      "collision box half sizes (falls only)",
                      [](VehicleParams& p) { return three(p.front_assembly->body.half_size_m); })),
      in(free, number(
                   "front_assembly.fork_offset_m", between(-0.5, 0.5), "m",
                   "the front hub ahead of the steering axis, square to it (sets the trail)",
                   [](VehicleParams& p) { return one(p.front_assembly->fork_offset_m); },
                   "fork_offset_m")),
      in(free, number(
                   "front_assembly.arm_stiffness_nm_per_rad", between(0, 1e5), "N m/rad",
                   "the rider's arms towards eq. 3's bar angle (0: hands off)",
                   [](VehicleParams& p) { return one(p.front_assembly->arm_stiffness_nm_per_rad); },
                   "arm_stiffness_nm_per_rad", true)),
      in(free, number(
                   "front_assembly.arm_damping_nm_s_per_rad", between(0, 1e4), "N m s/rad",
                   "the arms against the steer rate",
                   [](VehicleParams& p) { return one(p.front_assembly->arm_damping_nm_s_per_rad); },
                   "arm_damping_nm_s_per_rad", true)),
      in(free, number(
                   "front_assembly.arm_max_torque_nm", between(0, 1e4), "N m",
                   "the most steer torque the arms give",
                   [](VehicleParams& p) { return one(p.front_assembly->arm_max_torque_nm); },
                   "arm_max_torque_nm", true)),
      // [lean_filter]: gradual leaning (seed 001 sec. 3.4).
      number("lean_filter.max_accel_dps2", above(0, 1e5), "deg/s^2", "lean acceleration limit",
             [](VehicleParams& p) { return one(p.lean_filter.max_accel_dps2); }),
      number("lean_filter.max_rate_dps", above(0, 1e4), "deg/s", "lean rate limit",
             [](VehicleParams& p) { return one(p.lean_filter.max_rate_dps); }),
      number("lean_filter.stop_window_deg", above(0, 90), "deg",
             "the lean stops over this much before the input",
             [](VehicleParams& p) { return one(p.lean_filter.stop_window_deg); }),
      // [stabiliser]: seed 000 sec. 4.3.
      flag(
          "stabiliser.roll.enabled", "roll axis on (off: seed 000 sec. 3.3, it falls over)",
          [](VehicleParams& p) { return flag_of(p.stabiliser.roll.enabled); },
          "stabiliser_roll_enabled"),
      number(
          "stabiliser.roll.assist", between(0, 1), "",
          "the assist's level: the share of the torque applied (0: off)",
          [](VehicleParams& p) { return one(p.stabiliser.roll.assist); }, "assist_roll", true),
      number(
          "stabiliser.roll.spring_nm_per_rad", between(0, 1e6), "N m/rad",
          "pulls the roll towards the target",
          [](VehicleParams& p) { return one(p.stabiliser.roll.spring_nm_per_rad); }, "", true),
      number(
          "stabiliser.roll.damping_nm_s_per_rad", between(0, 1e5), "N m s/rad",
          "against the roll rate",
          [](VehicleParams& p) { return one(p.stabiliser.roll.damping_nm_s_per_rad); }, "", true),
      number("stabiliser.roll.max_torque_nm", between(0, 1e7), "N m", "the roll torque's bound",
             [](VehicleParams& p) { return one(p.stabiliser.roll.max_torque_nm); }),
      flag(
          "stabiliser.pitch.enabled", "pitch axis on (off: it flips under thrust)",
          [](VehicleParams& p) { return flag_of(p.stabiliser.pitch.enabled); },
          "stabiliser_pitch_enabled"),
      number(
          "stabiliser.pitch.assist", between(0, 1), "",
          "the assist's level: the share of the torque applied (0: off)",
          [](VehicleParams& p) { return one(p.stabiliser.pitch.assist); }, "assist_pitch", true),
      number(
          "stabiliser.pitch.spring_nm_per_rad", between(0, 1e6), "N m/rad",
          "pulls the pitch towards the ground's",
          [](VehicleParams& p) { return one(p.stabiliser.pitch.spring_nm_per_rad); }, "", true),
      number(
          "stabiliser.pitch.damping_nm_s_per_rad", between(0, 1e5), "N m s/rad",
          "against the pitch rate",
          [](VehicleParams& p) { return one(p.stabiliser.pitch.damping_nm_s_per_rad); }, "", true),
      number("stabiliser.pitch.max_torque_nm", between(0, 1e7), "N m",
             "the pitch torque's bound (hard braking can still pitch over)",
             [](VehicleParams& p) { return one(p.stabiliser.pitch.max_torque_nm); }),
      number("stabiliser.rider_lean_pitch_deg", between(0, 90), "deg",
             "pitch target's offset at rider_lean +1 (nose down)",
             [](VehicleParams& p) { return one(p.stabiliser.rider_lean_pitch_deg); }),
      number("stabiliser.roll_washout_m", above(0, 1e6), "m",
             "a standing roll error is forgotten over this much travel",
             [](VehicleParams& p) { return one(p.stabiliser.roll_washout_m); }),
      number("stabiliser.landing_blend_m", above(0, 100), "m",
             "in the air, below this height the pitch turns from the flight path to the ground",
             [](VehicleParams& p) { return one(p.stabiliser.landing_blend_m); }),
      number(
          "stabiliser.foot_down_speed_mps", between(0, 20), "m/s",
          "a foot holds the roll below this speed, fading out towards it (0: never)",
          [](VehicleParams& p) { return one(p.stabiliser.foot_down_speed_mps); },
          "foot_down_speed_mps"),
      // [drive]: the thrust law (seed 000 sec. 4.2, seed 001 sec. 2.6.1).
      number(
          "drive.drivetrain_efficiency", above(0, 1), "", "CB, seed 001 sec. 2.5.1",
          [](VehicleParams& p) { return one(p.drive.drivetrain_efficiency); },
          "drivetrain_efficiency"),
      vector(
          "drive.thrust_point_m", 2, between(-5, 5), "m",
          "the thrust's line (seed 000 sec. 4.2): forward of and above the rear contact",
          [](VehicleParams& p) { return two(p.drive.thrust_point); }, true),
      number("drive.min_speed_mps", above(0, 50), "m/s", "floor of v in F = P CB / v",
             [](VehicleParams& p) { return one(p.drive.min_speed_mps); }),
      number(
          "drive.anti_squat", between(0, 2), "",
          "share of the rear load transfer under thrust the swingarm carries (1: no squat)",
          [](VehicleParams& p) { return one(p.drive.anti_squat); }, "anti_squat"),
      // [aero]: drag (seed 001 sec. 2.5.4, table 2.4).
      number(
          "aero.cd", between(0, 5), "", "drag coefficient",
          [](VehicleParams& p) { return one(p.aero.cd); }, "cd"),
      number(
          "aero.frontal_area_m2", between(0, 10), "m^2", "frontal area",
          [](VehicleParams& p) { return one(p.aero.frontal_area_m2); }, "frontal_area_m2"),
      number(
          "aero.crouched_cd", between(0, 5), "", "drag coefficient with the rider crouched low",
          [](VehicleParams& p) { return one(p.aero.crouched_cd); }, "crouched_cd"),
      number(
          "aero.crouched_frontal_area_m2", between(0, 10), "m^2", "frontal area crouched",
          [](VehicleParams& p) { return one(p.aero.crouched_frontal_area_m2); },
          "crouched_frontal_area_m2"),
      // [crash]: seed 001 sec. 6.2.
      number(
          "crash.pitch_over_deg", above(0, 180), "deg",
          "nose down with the rear wheel up: over the bars",
          [](VehicleParams& p) { return one(p.crash.pitch_over_deg); }, "pitch_over_deg"),
      number(
          "crash.loop_out_deg", above(0, 180), "deg",
          "nose up on the rear wheel alone: off the back",
          [](VehicleParams& p) { return one(p.crash.loop_out_deg); }, "loop_out_deg"),
      number(
          "crash.fall_over_deg", above(0, 180), "deg",
          "leant this far from the ground's normal it lies on its side: fallen over",
          [](VehicleParams& p) { return one(p.crash.fall_over_deg); }, "fall_over_deg"),
      number(
          "crash.step_height_m", above(0, 10), "m",
          "the front tip meets ground this much above the contact: an obstacle",
          [](VehicleParams& p) { return one(p.crash.step_height_m); }, "step_height_m"),
      flag(
          "crash.drop_rule", "a drop deeper than drop_height_m throws the rider over the bars",
          [](VehicleParams& p) { return flag_of(p.crash.drop_rule); }, "drop_rule"),
      number(
          "crash.drop_height_m", above(0, 100), "m", "the drop rule's depth",
          [](VehicleParams& p) { return one(p.crash.drop_height_m); }, "drop_height_m"),
      number(
          "crash.glancing_angle_deg", between(0, 90), "deg",
          "an obstacle met at less than this only slows the bike",
          [](VehicleParams& p) { return one(p.crash.glancing_angle_deg); }, "glancing_angle_deg"),
      number(
          "crash.bounce_max_speed_mps", between(0, 100), "m/s",
          "head on slower than this bounces back, faster goes over the bars",
          [](VehicleParams& p) { return one(p.crash.bounce_max_speed_mps); },
          "bounce_max_speed_mps"),
      number("crash.probe_ahead_m", above(0, 5), "m", "the side probes, this far ahead of the tip",
             [](VehicleParams& p) { return one(p.crash.probe_ahead_m); }),
      number("crash.probe_side_angle_deg", above(0, 90), "deg", "the side probes' angle, +-",
             [](VehicleParams& p) { return one(p.crash.probe_side_angle_deg); }),
      number("crash.bank_probe_offset_m", above(0, 1), "m",
             "banking from heights this far either side of the rear wheel",
             [](VehicleParams& p) { return one(p.crash.bank_probe_offset_m); }),
      number("crash.slowdown_speed_factor", between(0, 1), "",
             "a glancing encounter keeps this share of the speed along the obstacle",
             [](VehicleParams& p) { return one(p.crash.slowdown_speed_factor); }),
      number("crash.slowdown_shift_mps", between(0, 20), "m/s",
             "and pushes the bike away from it this fast",
             [](VehicleParams& p) { return one(p.crash.slowdown_shift_mps); }),
      number("crash.bounce_restitution", between(0, 1), "",
             "a bounce gives back this share of the speed into the obstacle",
             [](VehicleParams& p) { return one(p.crash.bounce_restitution); }),
      number(
          "crash.fall_bounce_min_speed_mps", between(0, 100), "m/s",
          "a bounce at least this fast also knocks the rider off",
          [](VehicleParams& p) { return one(p.crash.fall_bounce_min_speed_mps); },
          "fall_bounce_min_speed_mps"),
      number("crash.sideslip_grace_s", between(0, 10), "s",
             "outside the safe speed range this long slides out",
             [](VehicleParams& p) { return one(p.crash.sideslip_grace_s); }),
      number(
          "crash.fall_duration_s", above(0, 60), "s", "the fall before the reset",
          [](VehicleParams& p) { return one(p.crash.fall_duration_s); }, "fall_duration_s"),
      number("crash.checkpoint_radius_m", above(0, 1000), "m",
             "a checkpoint is passed within this distance",
             [](VehicleParams& p) { return one(p.crash.checkpoint_radius_m); }),
      // [pedalling]: the rider's legs (seed 001 sec. 2.7).
      in(pedalling, number(
                        "pedalling.p_max_w", above(0, 5000), "W", "Pm fresh",
                        [](VehicleParams& p) { return one(p.pedalling->p_max_w); }, "p_max_w")),
      in(pedalling, number(
                        "pedalling.p_med_w", above(0, 5000), "W", "Pm at fatigue 0.5",
                        [](VehicleParams& p) { return one(p.pedalling->p_med_w); }, "p_med_w")),
      in(pedalling, number(
                        "pedalling.p_min_w", above(0, 5000), "W", "Pm exhausted",
                        [](VehicleParams& p) { return one(p.pedalling->p_min_w); }, "p_min_w")),
      in(pedalling,
         number(
             "pedalling.easy_fraction", above(0, 1), "",
             "fatigue rises while more than this share of the available power is used",
             [](VehicleParams& p) { return one(p.pedalling->easy_fraction); }, "easy_fraction")),
      in(pedalling,
         number(
             "pedalling.fatigue_rise_per_s", above(0, 100), "1/s", "fatigue's rise at full effort",
             [](VehicleParams& p) { return one(p.pedalling->fatigue_rise_per_s); },
             "fatigue_rise_per_s")),
      in(pedalling, number(
                        "pedalling.fatigue_recovery_per_s", above(0, 100), "1/s",
                        "fatigue's fall while riding easy",
                        [](VehicleParams& p) { return one(p.pedalling->fatigue_recovery_per_s); },
                        "fatigue_recovery_per_s")),
      in(pedalling, number(
                        "pedalling.cadence_peak_rpm", above(0, 500), "rpm",
                        "the best cadence (seed 001 fig. 2.9)",
                        [](VehicleParams& p) { return one(p.pedalling->cadence_peak_rpm); },
                        "cadence_peak_rpm")),
      in(pedalling, number(
                        "pedalling.chainring_teeth", above(0, 200), "", "chainring",
                        [](VehicleParams& p) { return one(p.pedalling->chainring_teeth); },
                        "chainring_teeth")),
      in(pedalling,
         number(
             "pedalling.sprocket_teeth", above(0, 200), "", "rear sprocket",
             [](VehicleParams& p) { return one(p.pedalling->sprocket_teeth); }, "sprocket_teeth")),
      in(pedalling, list("pedalling.hub_ratios", 1, 30, above(0, 10), "",
                         "hub gears: wheel turns per sprocket turn, lowest first",
                         [](VehicleParams& p) { return list_of(p.pedalling->hub_ratios); })),
      in(pedalling,
         number("pedalling.auto_shift_band_rpm", between(0, 200), "rpm",
                "automatic shifting waits until another gear is this much nearer the best cadence",
                [](VehicleParams& p) { return one(p.pedalling->auto_shift_band_rpm); })),
      in(pedalling,
         number("pedalling.min_shift_interval_s", between(0, 60), "s", "between automatic shifts",
                [](VehicleParams& p) { return one(p.pedalling->min_shift_interval_s); })),
      // [engine]: the motocross engine and gearbox.
      in(engine, list("engine.torque_curve_rpm", 2, 100, between(0, 30000), "rpm",
                      "the full-throttle torque curve's speeds, rising",
                      [](VehicleParams& p) { return list_of(p.engine->curve_rpm); })),
      in(engine,
         list("engine.torque_curve_nm", 2, 100, between(0, 5000), "N m", "its torques at the crank",
              [](VehicleParams& p) { return list_of(p.engine->curve_nm); })),
      in(engine, number(
                     "engine.idle_rpm", above(0, 30000), "rpm", "closed throttle, clutch slipping",
                     [](VehicleParams& p) { return one(p.engine->idle_rpm); }, "idle_rpm")),
      in(engine, number(
                     "engine.clutch_rpm", above(0, 30000), "rpm",
                     "below it the clutch slips (pulling away)",
                     [](VehicleParams& p) { return one(p.engine->clutch_rpm); }, "clutch_rpm")),
      in(engine,
         number(
             "engine.rev_limit_rpm", above(0, 30000), "rpm", "the limiter",
             [](VehicleParams& p) { return one(p.engine->rev_limit_rpm); }, "rev_limit_rpm")),
      in(engine, number(
                     "engine.engine_brake_nm_per_krpm", between(0, 100), "N m per 1000 rpm",
                     "closed-throttle drag torque",
                     [](VehicleParams& p) { return one(p.engine->engine_brake_nm_per_krpm); },
                     "engine_brake_nm_per_krpm")),
      in(engine, number("engine.rotating_inertia_kg_m2", between(0, 10), "kg m^2",
                        "crank, flywheel and clutch at the crank (the wheel carries it engaged)",
                        [](VehicleParams& p) { return one(p.engine->rotating_inertia_kg_m2); })),
      in(engine,
         number(
             "engine.primary_ratio", above(0, 20), "", "crank to gearbox",
             [](VehicleParams& p) { return one(p.engine->primary_ratio); }, "primary_ratio")),
      in(engine, list("engine.gear_ratios", 1, 10, above(0, 20), "",
                      "gearbox ratios, gear 1 (the largest) first",
                      [](VehicleParams& p) { return list_of(p.engine->gear_ratios); })),
      in(engine, number(
                     "engine.final_drive_ratio", above(0, 20), "", "gearbox to rear wheel",
                     [](VehicleParams& p) { return one(p.engine->final_drive_ratio); },
                     "final_drive_ratio")),
      in(engine, number(
                     "engine.shift_up_rpm", above(0, 30000), "rpm", "automatic shifting: up",
                     [](VehicleParams& p) { return one(p.engine->shift_up_rpm); }, "shift_up_rpm")),
      in(engine,
         number(
             "engine.shift_down_rpm", above(0, 30000), "rpm", "and down",
             [](VehicleParams& p) { return one(p.engine->shift_down_rpm); }, "shift_down_rpm")),
      in(engine,
         number("engine.min_shift_interval_s", between(0, 60), "s", "between automatic shifts",
                [](VehicleParams& p) { return one(p.engine->min_shift_interval_s); })),
  };
}

}  // namespace

bool in_group(ParamGroup group, const VehicleParams& p) {
  switch (group) {
    case ParamGroup::always:
      return true;
    case ParamGroup::pedalling:
      return bool(p.pedalling);
    case ParamGroup::engine:
      return bool(p.engine);
    case ParamGroup::rider:
      return p.has_rider;
    case ParamGroup::free_steer:
      return bool(p.front_assembly);
    case ParamGroup::prescribed_steer:
      return !p.front_assembly;
  }
  return false;
}

const std::vector<ParamSpec>& vehicle_param_table() {
  static const std::vector<ParamSpec> table = make_table();
  return table;
}

std::optional<ParamKey> find_param(std::string_view key) {
  int index = 0;
  std::string_view name = key;
  if (const auto open = key.find('['); open != std::string_view::npos) {
    if (key.back() != ']') return std::nullopt;
    const std::string_view digits = key.substr(open + 1, key.size() - open - 2);
    const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), index);
    if (digits.empty() || r.ec != std::errc() || r.ptr != digits.data() + digits.size())
      return std::nullopt;
    name = key.substr(0, open);
  }
  for (const ParamSpec& s : vehicle_param_table()) {
    if (s.key != name) continue;
    const bool indexed = name.size() != key.size();
    if (s.kind == ParamKind::vector ? !indexed || index < 0 || std::size_t(index) >= s.count
                                    : indexed)
      return std::nullopt;
    return ParamKey{&s, index};
  }
  return std::nullopt;
}

double param_value(const ParamKey& key, const VehicleParams& params) {
  // The accessors take a mutable VehicleParams; reading through a copy keeps `params` const.
  VehicleParams copy = params;
  const ParamField f = key.spec->field(copy);
  if (f.flag) return *f.flag ? 1.0 : 0.0;
  if (f.list) return f.list->empty() ? 0.0 : (*f.list)[0];
  return *f.numbers[std::size_t(key.index)];
}

bool param_in_range(const ParamSpec& s, double v) {
  if (!std::isfinite(v)) return false;
  if (s.kind == ParamKind::flag) return v == 0.0 || v == 1.0;
  return (s.range.min_exclusive ? v > s.range.min : v >= s.range.min) && v <= s.range.max;
}

namespace {
// A range's end as a reader writes it: 0.05, 400, -50, 1e6.
std::string range_end(double v) {
  const double a = std::fabs(v);
  if (a >= 1e5) {
    const double e = std::round(std::log10(a));
    if (std::pow(10.0, e) == a) return (v < 0 ? "-1e" : "1e") + std::to_string(int(e));
  }
  std::ostringstream out;
  out << v;
  return out.str();
}
}  // namespace

static const char* group_note(ParamGroup g) {
  switch (g) {
    case ParamGroup::pedalling:
      return " (pedalled bikes)";
    case ParamGroup::engine:
      return " (engined bikes)";
    case ParamGroup::rider:
      return " (a separate rider)";
    case ParamGroup::free_steer:
      return " (free-steering bikes)";
    case ParamGroup::prescribed_steer:
      return " (prescribed steering)";
    case ParamGroup::always:
      break;
  }
  return "";
}

std::string vehicle_param_table_markdown() {
  std::ostringstream out;
  out << "| key | unit | range | live | summary | what it is |\n";
  out << "| --- | --- | --- | --- | --- | --- |\n";
  for (const ParamSpec& s : vehicle_param_table()) {
    std::string range;
    switch (s.kind) {
      case ParamKind::flag:
        range = "true / false";
        break;
      case ParamKind::number:
      case ParamKind::vector:
      case ParamKind::list:
        range.append(s.range.min_exclusive ? "(" : "[")
            .append(range_end(s.range.min))
            .append(", ")
            .append(range_end(s.range.max))
            .append("]");
        if (s.kind == ParamKind::vector) range.append(" x ").append(std::to_string(s.count));
        if (s.kind == ParamKind::list)
          range.append(", ")
              .append(std::to_string(s.count))
              .append("-")
              .append(std::to_string(s.max_count))
              .append(" values");
        break;
    }
    out << "| `" << s.key << "` | " << (s.unit.empty() ? "-" : s.unit) << " | " << range << " | "
        << (s.live ? "yes" : "") << " | ";
    if (!s.summary.empty()) out << '`' << s.summary << '`';
    out << " | " << s.description << group_note(s.group) << " |\n";
  }
  return out.str();
}

}  // namespace singletrack
