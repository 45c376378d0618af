// The Whipple-Carvallo benchmark bicycle of Meijaard et al. (2007) reproduced: the uncontrolled
// bicycle (content/vehicles/meijaard_benchmark.toml, assist 0, arms off) is kicked at several
// speeds, its lateral eigenvalues are identified from the roll and steer it answers with, and
// they are held against the eigenvalues of the paper's linearised equations
//   M q'' + v C1 q' + (g K0 + v^2 K2) q = 0,   q = (roll, steer),
// computed here from the paper's matrices (../shared/references/meijaard2007.md).
//
// Identification: in the linear range the sampled response obeys x[k+1] = F x[k] for the state
// x = (phi, delta, phi(t - h), delta(t - h)) (two angles and their values a lag h before: the
// same information as the angles and their rates). F comes from a least-squares fit over the
// first seconds; its eigenvalues mu give the continuous ones, lambda = ln(mu) / h.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "singletrack/angles.hpp"
#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"
#include "singletrack/world.hpp"
#include "vehicle/single_track.hpp"
#include "vehicle_fixture.hpp"

namespace singletrack {
namespace {

using Complex = std::complex<double>;

constexpr double kG = 9.81;
// The benchmark's matrices (Meijaard et al. 2007, eq. (A 20)-(A 25) and section 4).
const Eigen::Matrix2d kM =
    (Eigen::Matrix2d() << 80.81722, 2.31941332208709, 2.31941332208709, 0.29784188199686)
        .finished();
const Eigen::Matrix2d kC1 =
    (Eigen::Matrix2d() << 0.0, 33.86641391492494, -0.85035641456978, 1.68540397397560).finished();
const Eigen::Matrix2d kK0 =
    (Eigen::Matrix2d() << -80.95, -2.59951685249872, -2.59951685249872, -0.80329488458618)
        .finished();
const Eigen::Matrix2d kK2 =
    (Eigen::Matrix2d() << 0.0, 76.59734589573222, 0.0, 2.65431523794604).finished();

// The lateral modes at one speed: the weave pair (one of them: imag > 0) and the capsize root
// (the real one nearest zero); a speed below about 0.8 m/s has no weave pair.
struct Modes {
  Complex weave{0, 0};
  double capsize = 0;
};

Modes modes_of(const std::vector<Complex>& eig) {
  Modes m;
  double best_capsize = 1e9;
  for (const Complex& e : eig) {
    if (e.imag() > 1e-6 && e.imag() > m.weave.imag()) m.weave = e;
    if (std::fabs(e.imag()) < 1e-6 && std::fabs(e.real()) < best_capsize) {
      best_capsize = std::fabs(e.real());
      m.capsize = e.real();
    }
  }
  return m;
}

std::vector<Complex> benchmark_eigenvalues(double v) {
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  const Eigen::Matrix2d m_inv = kM.inverse();
  a.block<2, 2>(0, 2) = Eigen::Matrix2d::Identity();
  a.block<2, 2>(2, 0) = -m_inv * (kG * kK0 + v * v * kK2);
  a.block<2, 2>(2, 2) = -m_inv * (v * kC1);
  const Eigen::Vector4cd e = a.eigenvalues();
  return {e[0], e[1], e[2], e[3]};
}

// The speed in [lo, hi] where f changes sign (f continuous, one crossing), by bisection.
template <class F>
double crossing(F f, double lo, double hi) {
  const bool lo_sign = f(lo) > 0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((f(mid) > 0) == lo_sign ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Response {
  std::vector<double> t, roll, steer, speed;
};

// The linear range the fit keeps to: the run ends once the roll grows past this.
constexpr double kLinearRollRad = 3.0 * kRadPerDeg;

// The uncontrolled benchmark bicycle at speed v on ideal level ground, kicked by a small roll
// rate, for `seconds` or until it leaves the linear range.
Response kicked_run(double v, double seconds) {
  const std::string text =
      "track = \"flat:surface=ideal,size_m=400\"\n"
      "vehicle = \"meijaard_benchmark\"\n"
      "duration_s = " +
      std::to_string(seconds) +
      "\n"
      "step_hz = 4000\n"
      "output_hz = 4000\n"
      "[start]\nx = -150.0\ny = 0.0\nheading_deg = 0.0\n"
      "speed_mps = " +
      std::to_string(v) +
      "\n"
      "roll_rate_dps = 0.5\n";
  Simulation sim(parse_scenario_text(text, "benchmark_kick.toml"));
  const auto& bike = dynamic_cast<const SingleTrackBody&>(sim.body());
  Response r;
  while (!sim.done()) {
    sim.step();
    const BodyState s = bike.state();
    r.t.push_back(sim.time_s());
    r.roll.push_back(s.roll_rad);
    r.steer.push_back(bike.vehicle_state().steer_rad);
    r.speed.push_back(std::hypot(s.velocity.x, s.velocity.y));
    if (std::fabs(s.roll_rad) > kLinearRollRad) break;
  }
  return r;
}

// The identified eigenvalues over [t0, t1].
std::vector<Complex> identified_eigenvalues(const Response& r, double t0, double t1, int lag) {
  const double dt = r.t[1] - r.t[0];
  std::vector<std::size_t> rows;
  for (std::size_t i = std::size_t(lag); i + std::size_t(lag) < r.t.size(); ++i) {
    if (r.t[i] < t0) continue;
    if (r.t[i] > t1) break;
    rows.push_back(i);
  }
  Eigen::MatrixXd x(rows.size(), 4), y(rows.size(), 4);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::size_t i = rows[k], b = i - std::size_t(lag), a = i + std::size_t(lag);
    x.row(Eigen::Index(k)) << r.roll[i], r.steer[i], r.roll[b], r.steer[b];
    y.row(Eigen::Index(k)) << r.roll[a], r.steer[a], r.roll[i], r.steer[i];
  }
  // y = x F^T in the least-squares sense.
  const Eigen::Matrix4d ft = x.colPivHouseholderQr().solve(y);
  const Eigen::Vector4cd mu = ft.transpose().eigenvalues();
  std::vector<Complex> out;
  for (int i = 0; i < 4; ++i) out.push_back(std::log(mu[i]) / (lag * dt));
  return out;
}

struct Measured {
  double v;
  Modes sim, paper;
};

const std::vector<Measured>& measured() {
  static const std::vector<Measured> all = [] {
    std::vector<Measured> out;
    for (double v : {3.0, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5, 7.0, 9.0}) {
      const Response r = kicked_run(v, 3.5);
      // Speed holds: no drag, no rolling resistance, wheels that do not slip.
      for (double s : r.speed) EXPECT_NEAR(s, v, 0.02 * v) << "at " << v << " m/s";
      out.push_back({v, modes_of(identified_eigenvalues(r, 0.1, 3.5, 20)),
                     modes_of(benchmark_eigenvalues(v))});
    }
    // docs/PHYSICS.md's table and plot: SINGLETRACK_BENCHMARK_CSV=file writes them out.
    if (const char* path = std::getenv("SINGLETRACK_BENCHMARK_CSV")) {
      std::ofstream csv(path);
      csv << "v_mps,weave_re_sim,weave_im_sim,capsize_sim,weave_re_paper,weave_im_paper,"
             "capsize_paper\n";
      for (const Measured& m : out)
        csv << m.v << ',' << m.sim.weave.real() << ',' << m.sim.weave.imag() << ',' << m.sim.capsize
            << ',' << m.paper.weave.real() << ',' << m.paper.weave.imag() << ',' << m.paper.capsize
            << '\n';
      // And the paper's curves, finely, for the plot's lines.
      std::ofstream paper(std::string(path) + ".paper.csv");
      paper << "v_mps,weave_re,weave_im,capsize\n";
      for (int i = 0; i <= 140; ++i) {
        const double v = 2.5 + 0.05 * i;
        const Modes m = modes_of(benchmark_eigenvalues(v));
        paper << v << ',' << m.weave.real() << ',' << m.weave.imag() << ',' << m.capsize << '\n';
      }
    }
    return out;
  }();
  return all;
}

TEST(BenchmarkBicycle, TheVehicleFileIsTable1InOurAxes) {
  const VehicleParams p = test::vehicle_params("meijaard_benchmark");
  EXPECT_DOUBLE_EQ(p.steering.wheelbase_m, 1.02);
  EXPECT_NEAR(p.trail_m(), 0.08, 1e-12);
  EXPECT_NEAR(p.caster_rad(), std::numbers::pi / 10, 1e-12);
  // Rear frame B: (x, z) = (0.3, -0.9) down-positive -> height 0.9; I_xz 2.4 -> -2.4.
  EXPECT_DOUBLE_EQ(p.frame.mass_kg, 85.0);
  EXPECT_DOUBLE_EQ(p.frame.com.x, 0.3);
  EXPECT_DOUBLE_EQ(p.frame.com.z, 0.9);
  EXPECT_DOUBLE_EQ(p.frame.inertia_xz_kg_m2, -2.4);
  EXPECT_FALSE(p.has_rider);  // rigidly part of B
  ASSERT_TRUE(p.front_assembly);
  EXPECT_DOUBLE_EQ(p.front_assembly->body.com.z, 0.7);
  EXPECT_DOUBLE_EQ(p.front_assembly->body.inertia_xz_kg_m2, 0.00756);
  EXPECT_DOUBLE_EQ(
      p.rear.mass_kg + p.front.mass_kg + p.frame.mass_kg + p.front_assembly->body.mass_kg,
      p.total_mass_kg());
  // The product's sign: in the paper's axes (z down) B's mass lies forward where it is high,
  // x z < 0 there, so I_xz = -sum m x z > 0; in ours (z up) the same mass has x z > 0.
  EXPECT_LT(p.frame.inertia_xz_kg_m2, 0.0);
}

TEST(BenchmarkBicycle, WeaveFrequencyAndGrowthMatchTheLinearisedEquations) {
  for (const Measured& m : measured()) {
    SCOPED_TRACE("v = " + std::to_string(m.v) + " m/s");
    EXPECT_NEAR(m.sim.weave.imag(), m.paper.weave.imag(), 0.05 * m.paper.weave.imag());
    EXPECT_NEAR(m.sim.weave.real(), m.paper.weave.real(), 0.15);
  }
}

TEST(BenchmarkBicycle, CapsizeGrowthMatchesTheLinearisedEquations) {
  for (const Measured& m : measured()) {
    // Below the weave speed the weave's growth drowns the slow capsize root in a fit over
    // the first seconds; it is measured where the bicycle is nearly or fully self-stable.
    if (m.v < 5.0) continue;
    SCOPED_TRACE("v = " + std::to_string(m.v) + " m/s");
    EXPECT_NEAR(m.sim.capsize, m.paper.capsize, 0.1);
  }
}

TEST(BenchmarkBicycle, SelfStableBetweenTheWeaveAndCapsizeSpeeds) {
  // The paper's: v_w = 4.292382, v_c = 6.024262 m/s (and our matrices give them).
  const double v_w_paper =
      crossing([](double v) { return modes_of(benchmark_eigenvalues(v)).weave.real(); }, 3.0, 5.0);
  const double v_c_paper =
      crossing([](double v) { return modes_of(benchmark_eigenvalues(v)).capsize; }, 5.5, 7.0);
  EXPECT_NEAR(v_w_paper, 4.292382, 1e-4);
  EXPECT_NEAR(v_c_paper, 6.024262, 1e-4);
  // Ours: where the measured growth rates change sign, between the measured speeds.
  const auto& all = measured();
  const auto between = [&](auto rate) {
    for (std::size_t i = 1; i < all.size(); ++i) {
      const double a = rate(all[i - 1]), b = rate(all[i]);
      if ((a > 0) != (b > 0)) return all[i - 1].v + (all[i].v - all[i - 1].v) * a / (a - b);
    }
    return -1.0;
  };
  const double v_w = between([](const Measured& m) { return m.sim.weave.real(); });
  const double v_c = between([](const Measured& m) { return m.v < 5.0 ? -1.0 : m.sim.capsize; });
  EXPECT_NEAR(v_w, 4.292382, 0.03 * 4.292382);
  EXPECT_NEAR(v_c, 6.024262, 0.05 * 6.024262);
}

// The rigid bodies' kinetic and potential energy and the wheels' spin energy, J.
double mechanical_energy(Simulation& sim, const SingleTrackBody& bike) {
  double e = 0;
  const btDiscreteDynamicsWorld& world = sim.world().dynamics();
  for (int i = 0; i < world.getNumCollisionObjects(); ++i) {
    const btRigidBody* b = btRigidBody::upcast(world.getCollisionObjectArray()[i]);
    if (!b || b->getInvMass() == 0) continue;
    const double m = 1.0 / double(b->getInvMass());
    const btVector3 w = b->getAngularVelocity();
    const btVector3 iw = b->getInvInertiaTensorWorld().inverse() * w;
    e += 0.5 * m * double(b->getLinearVelocity().length2()) + 0.5 * double(w.dot(iw)) +
         m * sim.environment().gravity_mps2 * double(b->getCenterOfMassPosition().z());
  }
  return e + bike.stored_energy_j();
}

// Steps `sim` to its end, calling `each` after every step; the steering joint's largest drift
// on the way (its pivot's separation, m, and its axis's error, rad).
template <class Each>
std::pair<double, double> ride_to_end(Simulation& sim, const SingleTrackBody& bike, Each each) {
  double separation = 0, axis_error = 0;
  while (!sim.done()) {
    sim.step();
    const auto drift = bike.steering_joint_drift();
    if (!drift) {
      ADD_FAILURE() << "no steering joint";
      break;
    }
    separation = std::max(separation, drift->separation_m);
    axis_error = std::max(axis_error, drift->axis_error_rad);
    each();
  }
  return {separation, axis_error};
}

TEST(BenchmarkBicycle, TheSteeringJointHoldsTogetherAndTheSelfStableRideKeepsItsEnergy) {
  // Ten seconds of the self-stable bicycle at 5 m/s after a kick: the hinge's pivot and axis
  // as the two bodies carry them stay together, and with nothing driving or braking it the
  // bicycle neither gains nor loses energy beyond the solver's and the stiff tyres' share.
  Simulation sim(
      parse_scenario_text("track = \"flat:surface=ideal,size_m=400\"\n"
                          "vehicle = \"meijaard_benchmark\"\n"
                          "duration_s = 10.0\nstep_hz = 4000\noutput_hz = 10\n"
                          "[start]\nx = -150.0\nspeed_mps = 5.0\n"
                          "roll_rate_dps = 5.0\nsteer_rate_dps = 10.0\n",
                          "benchmark_joint.toml"));
  const auto& bike = dynamic_cast<const SingleTrackBody&>(sim.body());
  sim.step();
  const double e0 = mechanical_energy(sim, bike);
  double energy_change = 0;
  const auto [separation, axis_error] = ride_to_end(sim, bike, [&] {
    energy_change = std::max(energy_change, std::fabs(mechanical_energy(sim, bike) - e0));
  });
  std::printf("joint drift: %.3g m, %.3g rad; energy change %.3g J of %.4g J\n", separation,
              axis_error, energy_change, e0);
  EXPECT_LT(separation, 2e-4);
  EXPECT_LT(axis_error, 1e-4);
  EXPECT_LT(energy_change, 1.0);
  // And the kick died away: self-stable at 5 m/s.
  EXPECT_LT(std::fabs(bike.state().roll_rad), 0.1 * kRadPerDeg);
}

// At the player's 240 steps/s the joint is held by the solver's iterations, which stop once a
// sweep changes the joints' velocities by less than the world's residual (world.cpp): on the
// bicycle preset leaning from +25 to -25 deg at 12 m/s (the rider's arms and the tyres working
// the bars hard) the pivot and the axis as frame and fork carry them stay together.
TEST(FreeSteeringJoint, HoldsTogetherAtThePlayersStepRate) {
  Simulation sim(
      parse_scenario_text("track = \"flat:size_m=400\"\nvehicle = \"bicycle\"\n"
                          "duration_s = 6.0\noutput_hz = 10\n"
                          "[start]\nx = -150.0\nspeed_mps = 12.0\n"
                          "[[input]]\nt = 0.5\nlean_deg = 25.0\n"
                          "[[input]]\nt = 3.0\nlean_deg = -25.0\n",
                          "joint_240hz.toml"));
  const auto& bike = dynamic_cast<const SingleTrackBody&>(sim.body());
  double most_roll = 0;
  const auto [separation, axis_error] = ride_to_end(
      sim, bike, [&] { most_roll = std::max(most_roll, std::fabs(bike.state().roll_rad)); });
  std::printf("joint drift at 240 Hz: %.3g m, %.3g rad\n", separation, axis_error);
  EXPECT_GT(most_roll, 20.0 * kRadPerDeg);  // it did lean
  EXPECT_LT(separation, 6e-5);  // 4.7e-5 m with every iteration run; 8.7e-5 stopped at 1e-4
  EXPECT_LT(axis_error, 5e-5);  // 1.5e-5 rad; 1.5e-4 stopped at 1e-4
}

TEST(BenchmarkBicycle, TheRidersSteeringWorkIsTheOnlyEnergyPutIn) {
  // The bicycle's only actuator here is the rider's own torque on the bars (arms off, no drive,
  // no drag, no rolling resistance). The mechanical energy never gains more than the work that
  // torque did (the chaos campaign's coasting rule, with his steering work counted), and while
  // he pulls it takes up most of it; what it loses is the stiff tyres' slip (the Whipple
  // bicycle's own weave damping loses nothing: it hands the energy to the forward motion).
  Simulation sim(
      parse_scenario_text("track = \"flat:surface=ideal,size_m=400\"\n"
                          "vehicle = \"meijaard_benchmark\"\n"
                          "duration_s = 3.0\nstep_hz = 4000\noutput_hz = 10\n"
                          "[start]\nx = -150.0\nspeed_mps = 5.0\n"
                          "[[input]]\nt = 0.5\nsteer_torque_nm = 2.0\n"
                          "[[input]]\nt = 0.8\nsteer_torque_nm = -2.0\n"
                          "[[input]]\nt = 1.1\nsteer_torque_nm = 0.0\n",
                          "benchmark_pull.toml"));
  const auto& bike = dynamic_cast<const SingleTrackBody&>(sim.body());
  sim.step();
  const double e0 = mechanical_energy(sim, bike), w0 = bike.rider_steer_work_j();
  double largest_gain = -1e9, work_at_release = 0, stored_at_release = 0;
  while (!sim.done()) {
    sim.step();
    const double work = bike.rider_steer_work_j() - w0, stored = mechanical_energy(sim, bike) - e0;
    largest_gain = std::max(largest_gain, stored - work);
    if (sim.time_s() <= 1.1) work_at_release = work, stored_at_release = stored;
  }
  std::printf("steering work %.3g J, stored %.3g J at the release; largest gain beyond it %.3g J\n",
              work_at_release, stored_at_release, largest_gain);
  EXPECT_GT(work_at_release, 0.5);                      // the pull did measurable work
  EXPECT_LT(largest_gain, 0.01);                        // nothing gained beyond it
  EXPECT_GT(stored_at_release, 0.6 * work_at_release);  // most of it went into the bicycle
}

// The benchmark bicycle with a rider's hands on the bars: his arms pull them towards eq. 3's
// angle (gains for a torque-steered bicycle, not the prescribed bike's), at speed v.
Simulation ridden_benchmark(double v, double seconds, const std::string& inputs) {
  return Simulation(parse_scenario_text(
      "track = \"flat:surface=ideal,size_m=1200\"\nvehicle = \"meijaard_benchmark\"\n"
      "duration_s = " +
          std::to_string(seconds) +
          "\nstep_hz = 2000\noutput_hz = 20\n"
          "[start]\nx = -550.0\nspeed_mps = " +
          std::to_string(v) +
          "\nroll_rate_dps = 2.0\n"
          "[params]\n\"front_assembly.arm_stiffness_nm_per_rad\" = 60.0\n"
          "\"front_assembly.arm_damping_nm_s_per_rad\" = 4.0\n"
          "\"front_assembly.arm_max_torque_nm\" = 40.0\n"
          "\"steering.cs\" = 8.0\n\"steering.cn\" = 0.0\n\"steering.cy\" = 0.0\n" +
          inputs,
      "ridden_benchmark.toml"));
}

TEST(RiderArms, HoldTheBicycleUprightWithNoInputAtSpeed) {
  // Assist 0: only the arms' torque on the bars holds it (above 6 m/s the uncontrolled bicycle
  // capsizes slowly). A kick, then 40 s with no input: upright, heading within 10 deg.
  for (double v : {7.5, 12.0}) {
    SCOPED_TRACE("v = " + std::to_string(v) + " m/s");
    Simulation sim = ridden_benchmark(v, 40.0, "");
    double worst_roll = 0;
    while (!sim.done()) {
      sim.step();
      if (sim.time_s() > 2.0)
        worst_roll = std::max(worst_roll, std::fabs(sim.body().state().roll_rad));
    }
    EXPECT_LT(worst_roll, 1.0 * kRadPerDeg);
    EXPECT_LT(std::fabs(sim.body().state().heading_rad), 10.0 * kRadPerDeg);
  }
}

TEST(RiderArms, ALeanToTheRightStartsWithTheBarsToTheLeft) {
  // Countersteer from the dynamics: asked to lean right, the rider's arms first turn the bars
  // left (the joint's angle and his torque), which rolls the bicycle right; then the bars follow
  // into the turn.
  Simulation sim = ridden_benchmark(7.5, 6.0, "[[input]]\nt = 2.0\nlean_deg = 15.0\n");
  const auto& bike = dynamic_cast<const SingleTrackBody&>(sim.body());
  double first_steer = 0, first_torque = 0, min_roll_after = 0;
  while (!sim.done()) {
    sim.step();
    const double t = sim.time_s();
    const VehicleState& s = bike.vehicle_state();
    if (t > 2.0 && first_steer == 0 && std::fabs(s.steer_rad) > 0.5 * kRadPerDeg)
      first_steer = s.steer_rad;
    if (t > 2.0 && first_torque == 0 && std::fabs(s.steer_torque_nm) > 0.5)
      first_torque = s.steer_torque_nm;
    if (t > 2.0) min_roll_after = std::min(min_roll_after, bike.state().roll_rad);
  }
  EXPECT_LT(first_steer, 0.0);                   // bars left first
  EXPECT_LT(first_torque, 0.0);                  // pulled left first
  EXPECT_GT(min_roll_after, -0.5 * kRadPerDeg);  // and it never leans left on the way
  EXPECT_NEAR(bike.state().roll_rad, 15.0 * kRadPerDeg, 5.0 * kRadPerDeg);  // leaning right
}

}  // namespace
}  // namespace singletrack
