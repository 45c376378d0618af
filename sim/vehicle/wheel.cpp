#include "vehicle/wheel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "singletrack/surfaces.hpp"
#include "vehicle/suspension.hpp"
#include "vehicle/tyre.hpp"
#include "vehicle/wheel_contact.hpp"
#include "world/contacts.hpp"

namespace singletrack {

namespace {
// The wheel ray starts this many wheel radii above the suspension mount, so a hard landing that
// drives the hub below the surface still finds the ground above it.
constexpr double kRayStartRadii = 1.0;
// How far below its hub, in wheel radii along the suspension's line, a wheel on its own mass
// looks for the ground: two reach a level ground one radius under a hub pitched or leaned 60 deg.
constexpr double kHubRayReachRadii = 2.0;
// Rolling resistance fades in over this contact speed, m/s, so a bike at rest is not pushed to
// and fro by it.
constexpr double kRollingFadeMps = 0.1;

}  // namespace

Wheel::Wheel(const WheelParams& params, const TyreParams& tyre, const btVector3& mount,
             double end_mass_kg, double gravity_mps2)
    : params_(params),
      tyre_(tyre),
      mount_(mount),
      end_mass_kg_(end_mass_kg),
      nominal_load_n_(end_mass_kg * gravity_mps2) {}

btVector3 rolling_direction(const btVector3& axle, const btVector3& normal) {
  btVector3 along = axle.cross(normal);
  along.safeNormalize();
  return along;
}

btVector3 wheel_plane_down(const btVector3& axle) {
  const btVector3 up(0, 0, 1);
  btVector3 down = axle * axle.dot(up) - up;
  down.safeNormalize();
  return down;
}

btVector3 Wheel::hub(const WheelState& state, const BodyFrame& body, const btVector3& down) const {
  return body.point(mount_.x(), 0, mount_.z()) + down * btScalar(state.suspension_m);
}

void Wheel::update(WheelState& st, World& world, const WheelCarrier& carrier,
                   const WheelTorques& torques, double extra_load_n, double dt) const {
  const WheelParams& p = params_;
  const double brake_torque = torques.brake_nm, drive_torque = torques.drive_nm;
  const double driveline = std::max(torques.driveline_inertia_kg_m2, 0.0);
  if (torques.driveline_takes_up && driveline > 0)
    st.spin_rad_s =
        (p.spin_inertia_kg_m2 * st.spin_rad_s + driveline * torques.driveline_spin_rad_s) /
        (p.spin_inertia_kg_m2 + driveline);
  st.driveline_inertia_kg_m2 = driveline;
  const double spin_inertia = p.spin_inertia_kg_m2 + driveline;
  // The drive and the brake turn the wheel against the body that carries it (the engine and
  // the caliper sit on it), so that body takes their torque back about the axle. It already
  // has the tyre's force at the contact, R F_x of that torque; the rest is the wheel's own
  // spin-up, I dOmega/dt, applied once the step's spin is known: the wheel's and the bike's
  // angular momentum are one total, so a throttle blipped in the air lifts the nose and the
  // rear brake drops it, and a wheel spun up by its tyre alone (no drive, no brake) puts no
  // torque on its carrier (the bearing has no friction). (The engine's own turning parts inside
  // the frame, geared down by the overall ratio, add a tenth or less of the inertia they
  // reflect to the wheel: left out.)
  const double spin_before = st.spin_rad_s;
  const auto take_spin_back = [&] {
    carrier.body.applyTorque(carrier.axle *
                             btScalar(-p.spin_inertia_kg_m2 * (st.spin_rad_s - spin_before) / dt));
  };
  UnsprungHub* const hub = carrier.hub;
  // The body the contact pushes: the wheel's own mass where it has one, else its carrier.
  btRigidBody& frame = hub ? hub->body() : carrier.body;
  const btVector3 up = -carrier.down;
  const btVector3 mount = carrier.frame.point(mount_);
  // On a hub the spring and damper act between frame and wheel, whether or not it touches the
  // ground (the anti-squat share with them: the swingarm's pull); the tyre carries the hub.
  double hub_length = 0;
  if (hub) {
    hub_length = hub->suspension_m(carrier.frame);
    const double compression = p.suspension_length_m - hub_length;
    hub->apply_suspension_force(
        carrier.frame,
        suspension_force_n(p, compression, -hub->extension_rate_mps(carrier.frame)) + extra_load_n);
  }
  const double above = kRayStartRadii * p.radius_m;
  const btVector3 from = mount + up * btScalar(above);
  // Under a hub the tyre is measured in the wheel's plane, so the ray reaches further: to a level
  // ground under a hub pitched or leaned to 60 deg (one wheel radius below the hub is two along
  // the suspension's line there).
  const double reach = (hub ? kHubRayReachRadii : 1.0) * p.radius_m;
  const btVector3 to = mount - up * btScalar(p.suspension_length_m + reach);
  const auto hit = world.ray_cast(from, to);
  const double ray_length = above + p.suspension_length_m + reach;
  const double spring_length =
      hit ? hit->fraction * ray_length - above - p.radius_m : p.suspension_length_m;

  // Contact normal: the heightmap's smooth gradient on terrain, the shape's normal elsewhere.
  btVector3 normal(0, 0, 1);
  std::uint8_t surface_id = 0;
  if (hit) {
    normal = hit->normal;
    const auto* tag = static_cast<const GroundTag*>(hit->object->getUserPointer());
    surface_id = tag ? tag->surface : 0;
    if (tag && tag->is_terrain) {
      const Heightmap& hm = world.track().heightmap;
      normal = to_bt(hm.normal(hit->point.x(), hit->point.y()));
      surface_id = hm.surface_at(hit->point.x(), hit->point.y());
    }
  }
  // Walls' faces and barriers' tops are not ground the tyre rolls on (vehicle/wheel_contact.hpp).
  // Under a hub the tyre is deflected by how much nearer the ground is than its radius, measured
  // in the wheel's plane from the hub to the line where that plane meets the ground: the ray's
  // distance along the suspension's line (in the plane) times the normal's share along it over
  // the normal's share in the plane. Upright on a slope rising ahead at theta that is the disc's
  // d cos(theta), not the ray's d (which let the tyre into the face of a bump until its rim hit);
  // leaned on the level it is the ray's distance, the knife-edge wheel's.
  // Its rate is the hub's approach to the ground's plane over the same in-plane share: the
  // ground passing under a rolling wheel is in it, and no step's difference lags it.
  double deflection = 0, deflection_rate = 0;
  if (hub && hit) {
    const btVector3 in_plane = normal - carrier.axle * carrier.axle.dot(normal);
    const double in_plane_length = double(in_plane.length());
    const double along = std::max(double(up.dot(normal)), 0.0);
    const double share = in_plane_length > 0 ? along / in_plane_length : 1.0;
    deflection = p.radius_m - (spring_length + p.radius_m - hub_length) * share;
    deflection_rate = in_plane_length > 0
                          ? -double(hub->body().getLinearVelocity().dot(normal)) / in_plane_length
                          : 0.0;
  }
  const bool touches = !hub || deflection > 0;
  // What it met is ground by the rigid wheel's rule (vehicle/wheel_contact.hpp); under a hub its
  // reach is the tyre's (touches), the rule only tells walls and barriers' tops from ground.
  const double ruled_length =
      hub ? std::min(spring_length, std::nextafter(p.suspension_length_m, 0.0)) : spring_length;
  if (!hit || !touches ||
      wheel_ground(p, double(normal.dot(up)), ruled_length) != WheelGround::rolling) {
    st.contact = false;
    st.suspension_m = hub ? hub_length : p.suspension_length_m;
    st.compression_m = hub ? p.suspension_length_m - hub_length : 0;
    st.tyre_deflection_m = 0;
    st.load_n = st.f_long_n = st.f_lat_n = st.aligning_nm = st.rolling_n = 0;
    st.force = Vec3d{};
    // Off the ground the carcass unwinds.
    st.slip_angle_rad = st.carcass_slip_rad = st.carcass_slip_ratio = st.slip_ratio = 0;
    st.combined_slip = 0;
    st.camber_rad = 0;
    // The drive spins it up (a throttle blipped in the air), the brake stops it and holds it.
    const double sign = st.spin_rad_s > 0   ? 1.0
                        : st.spin_rad_s < 0 ? -1.0
                        : drive_torque >= 0 ? 1.0
                                            : -1.0;
    const double spun = st.spin_rad_s + (drive_torque - sign * brake_torque) * dt / spin_inertia;
    st.spin_rad_s = (brake_torque > 0 && spun * sign < 0) ? 0.0 : spun;
    st.spin_angle_rad = std::fmod(st.spin_angle_rad + st.spin_rad_s * dt, 2 * std::numbers::pi);
    take_spin_back();
    return;
  }

  // The load on the ground (vehicle/suspension.hpp): the suspension's spring, damper and bump
  // stop on a rigid wheel; under a hub the tyre's own vertical spring on its deflection, with the
  // rim's strike as its stop.
  const btVector3 rel = hit->point - frame.getCenterOfMassPosition();
  const btVector3 v_point = frame.getLinearVelocity() + frame.getAngularVelocity().cross(rel);
  SuspensionMotion motion;
  motion.approach_mps = std::max(-double(v_point.dot(hit->normal)), 0.0);
  motion.end_mass_kg = end_mass_kg_;
  motion.dt = dt;
  double compression = 0, load = 0;
  if (hub) {
    compression = p.suspension_length_m - hub_length;
    motion.compression_m = deflection;
    motion.rate_mps = deflection_rate;
    // Past the rim's strike the tyre stops the hub within the step, not the frame behind it:
    // the rim's own collision and the slider's stop pass the rest on (sized by the wheel's
    // end of the whole bike, one step's stop flung the light hub off at tens of m/s).
    motion.end_mass_kg = hub->mass_kg();
    load = suspension_load_n(tyre_vertical_spring(p), motion);
  } else {
    motion.compression_m = compression = p.suspension_length_m - spring_length;
    motion.rate_mps = st.contact ? (motion.compression_m - st.compression_m) / dt : 0.0;
    load = suspension_load_n(p, motion) + extra_load_n;
  }

  const btVector3 point = hit->point;
  const Surface& surface = SurfaceTable::standard().by_id(surface_id);

  // Tyre frame on the ground: along the line the wheel's plane meets it, and across (+ = left).
  const btVector3 along = rolling_direction(carrier.axle, normal);
  const btVector3 across = normal.cross(along);

  TyreInput in;
  in.load_n = load;
  in.nominal_load_n = nominal_load_n_;
  in.mu = surface.mu;
  in.v_long_mps = v_point.dot(along);
  in.v_lat_mps = v_point.dot(across);
  // The wheel's camber: its axle tilted up on the left is its top leaned to the right.
  in.camber_rad = std::asin(std::clamp(double(carrier.axle.dot(normal)), -1.0, 1.0));
  in.spin_rad_s = st.spin_rad_s;
  in.brake_torque_nm = brake_torque;
  in.drive_torque_nm = drive_torque;
  in.carcass_slip_rad = st.carcass_slip_rad;
  in.carcass_slip_ratio = st.carcass_slip_ratio;
  in.radius_m = p.radius_m;
  in.spin_inertia = spin_inertia;
  // A hub moves with its frame along the ground (the slider holds it): the contact's inertia
  // there is the frame's.
  in.contact_inverse_mass = double(carrier.body.computeImpulseDenominator(point, along));
  in.dt = dt;
  const TyreOutput out = tyre_forces(tyre_, in);

  // Rolling resistance (seed 001 sec. 2.5.2): crr times the normal load, against the rolling.
  const double rolling =
      surface.crr * load * std::clamp(in.v_long_mps / kRollingFadeMps, -1.0, 1.0);
  const btVector3 force = normal * btScalar(load) + along * btScalar(out.f_long_n - rolling) +
                          across * btScalar(out.f_lat_n);
  frame.applyForce(force, rel);
  // The aligning moment turns the body that carries the wheel (on a free front, the bars).
  frame.applyTorque(normal * btScalar(out.aligning_nm));

  st.contact = true;
  st.suspension_m = hub ? hub_length : spring_length;
  st.compression_m = compression;
  st.tyre_deflection_m = deflection;
  st.load_n = load;
  st.spin_rad_s = out.spin_rad_s;
  st.spin_angle_rad = std::fmod(st.spin_angle_rad + st.spin_rad_s * dt, 2 * std::numbers::pi);
  take_spin_back();
  st.slip_angle_rad = out.slip_angle_rad;
  st.carcass_slip_rad = out.carcass_slip_rad;
  st.carcass_slip_ratio = out.carcass_slip_ratio;
  st.combined_slip = out.combined_slip;
  st.slip_ratio = out.slip_ratio;
  st.camber_rad = in.camber_rad;
  st.f_long_n = out.f_long_n;
  st.f_lat_n = out.f_lat_n;
  st.aligning_nm = out.aligning_nm;
  st.rolling_n = std::fabs(rolling);
  st.surface = surface_id;
  st.contact_point = to_vec(point);
  st.force = to_vec(force);
  st.contact_normal = to_vec(normal);
}

double Wheel::stored_energy_j(const WheelState& st) const {
  // The wheel's spin with the driveline that turns with it.
  double e = 0.5 * (params_.spin_inertia_kg_m2 + st.driveline_inertia_kg_m2) * st.spin_rad_s *
             st.spin_rad_s;
  // On its hub the spring is loaded in the air too; on a rigid wheel only on the ground.
  const bool hub = params_.has_unsprung_mass();
  if (hub) e += suspension_spring_energy_j(params_, st.compression_m);
  if (!st.contact) return e;
  e += hub ? suspension_spring_energy_j(tyre_vertical_spring(params_), st.tyre_deflection_m)
           : suspension_spring_energy_j(params_, st.compression_m);
  e += tyre_carcass_energy_j(tyre_, st.load_n, nominal_load_n_, st.carcass_slip_rad,
                             st.carcass_slip_ratio, st.combined_slip);
  return e;
}

}  // namespace singletrack
