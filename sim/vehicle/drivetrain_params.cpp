#include "vehicle/drivetrain_params.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace singletrack {

PedallingParams PedallingParams::read(const io::TableReader& t) {
  PedallingParams p;
  p.p_max_w = t.number("p_max_w", {0.0, 5000.0, true});
  p.p_med_w = t.number("p_med_w", {0.0, 5000.0, true});
  p.p_min_w = t.number("p_min_w", {0.0, 5000.0, true});
  if (!(p.p_min_w <= p.p_med_w && p.p_med_w <= p.p_max_w))
    t.fail("p_med_w", "need p_min_w <= p_med_w <= p_max_w");
  p.easy_fraction = t.number("easy_fraction", {0.0, 1.0, true});
  p.fatigue_rise_per_s = t.number("fatigue_rise_per_s", {0.0, 100.0, true});
  p.fatigue_recovery_per_s = t.number("fatigue_recovery_per_s", {0.0, 100.0, true});
  p.cadence_peak_rpm = t.number("cadence_peak_rpm", {0.0, 500.0, true});
  p.chainring_teeth = t.number("chainring_teeth", {0.0, 200.0, true});
  p.sprocket_teeth = t.number("sprocket_teeth", {0.0, 200.0, true});
  p.hub_ratios = t.number_list("hub_ratios", 1, 30, {0.0, 10.0, true});
  for (std::size_t i = 1; i < p.hub_ratios.size(); ++i)
    if (!(p.hub_ratios[i] > p.hub_ratios[i - 1]))
      t.fail("hub_ratios", "gears must go from lowest to highest");
  p.auto_shift_band_rpm = t.number("auto_shift_band_rpm", io::between(0.0, 200.0));
  p.min_shift_interval_s = t.number("min_shift_interval_s", io::between(0.0, 60.0));
  t.finish();
  return p;
}

double PedallingParams::overall_ratio(int gear) const {
  const std::size_t g = std::size_t(std::clamp(gear, 1, int(hub_ratios.size()))) - 1;
  return chainring_teeth / sprocket_teeth * hub_ratios[g];
}

void PedallingParams::list(ParamList& out) const {
  out["max_power_w"] = p_max_w;
  out["p_max_w"] = p_max_w;
  out["p_med_w"] = p_med_w;
  out["p_min_w"] = p_min_w;
  out["easy_fraction"] = easy_fraction;
  out["fatigue_rise_per_s"] = fatigue_rise_per_s;
  out["fatigue_recovery_per_s"] = fatigue_recovery_per_s;
  out["cadence_peak_rpm"] = cadence_peak_rpm;
  out["chainring_teeth"] = chainring_teeth;
  out["sprocket_teeth"] = sprocket_teeth;
  out["gears"] = double(hub_ratios.size());
  for (std::size_t i = 0; i < hub_ratios.size(); ++i)
    out["gear_" + std::to_string(i + 1) + "_ratio"] = overall_ratio(int(i) + 1);
}

EngineParams EngineParams::read(const io::TableReader& t) {
  EngineParams p;
  p.curve_rpm = t.number_list("torque_curve_rpm", 2, 100, {0.0, 30000.0, false});
  p.curve_nm = t.number_list("torque_curve_nm", 2, 100, {0.0, 5000.0, false});
  if (p.curve_rpm.size() != p.curve_nm.size())
    t.fail("torque_curve_nm", "must have as many points as torque_curve_rpm");
  for (std::size_t i = 1; i < p.curve_rpm.size(); ++i)
    if (!(p.curve_rpm[i] > p.curve_rpm[i - 1])) t.fail("torque_curve_rpm", "rpm must increase");
  p.idle_rpm = t.number("idle_rpm", {0.0, 30000.0, true});
  p.clutch_rpm = t.number("clutch_rpm", {0.0, 30000.0, true});
  p.rev_limit_rpm = t.number("rev_limit_rpm", {0.0, 30000.0, true});
  if (!(p.idle_rpm <= p.clutch_rpm && p.clutch_rpm < p.rev_limit_rpm))
    t.fail("clutch_rpm", "need idle_rpm <= clutch_rpm < rev_limit_rpm");
  p.engine_brake_nm_per_krpm = t.number("engine_brake_nm_per_krpm", io::between(0.0, 100.0));
  p.primary_ratio = t.number("primary_ratio", {0.0, 20.0, true});
  p.gear_ratios = t.number_list("gear_ratios", 1, 10, {0.0, 20.0, true});
  for (std::size_t i = 1; i < p.gear_ratios.size(); ++i)
    if (!(p.gear_ratios[i] < p.gear_ratios[i - 1]))
      t.fail("gear_ratios", "gear 1 must be the lowest (largest ratio)");
  p.final_drive_ratio = t.number("final_drive_ratio", {0.0, 20.0, true});
  p.shift_up_rpm = t.number("shift_up_rpm", {0.0, 30000.0, true});
  p.shift_down_rpm = t.number("shift_down_rpm", {0.0, 30000.0, true});
  if (!(p.shift_down_rpm < p.shift_up_rpm)) t.fail("shift_down_rpm", "must be below shift_up_rpm");
  p.min_shift_interval_s = t.number("min_shift_interval_s", io::between(0.0, 60.0));
  t.finish();
  return p;
}

double EngineParams::overall_ratio(int gear) const {
  const std::size_t g = std::size_t(std::clamp(gear, 1, int(gear_ratios.size()))) - 1;
  return primary_ratio * gear_ratios[g] * final_drive_ratio;
}

double EngineParams::full_torque_nm(double rpm) const {
  if (rpm <= curve_rpm.front()) return curve_nm.front();
  if (rpm >= curve_rpm.back()) return curve_nm.back();
  const auto hi =
      std::size_t(std::upper_bound(curve_rpm.begin(), curve_rpm.end(), rpm) - curve_rpm.begin());
  const std::size_t lo = hi - 1;
  const double u = (rpm - curve_rpm[lo]) / (curve_rpm[hi] - curve_rpm[lo]);
  return curve_nm[lo] + u * (curve_nm[hi] - curve_nm[lo]);
}

double EngineParams::peak_power_w() const {
  double best = 0;
  for (double rpm = curve_rpm.front(); rpm <= std::min(curve_rpm.back(), rev_limit_rpm);
       rpm += 10.0)
    best = std::max(best, full_torque_nm(rpm) * rpm * 2 * std::numbers::pi / 60);
  return best;
}

void EngineParams::list(ParamList& out) const {
  out["engine_peak_power_w"] = peak_power_w();
  out["idle_rpm"] = idle_rpm;
  out["clutch_rpm"] = clutch_rpm;
  out["rev_limit_rpm"] = rev_limit_rpm;
  out["engine_brake_nm_per_krpm"] = engine_brake_nm_per_krpm;
  out["primary_ratio"] = primary_ratio;
  out["final_drive_ratio"] = final_drive_ratio;
  out["gears"] = double(gear_ratios.size());
  for (std::size_t i = 0; i < gear_ratios.size(); ++i)
    out["gear_" + std::to_string(i + 1) + "_ratio"] = overall_ratio(int(i) + 1);
  out["shift_up_rpm"] = shift_up_rpm;
  out["shift_down_rpm"] = shift_down_rpm;
}

}  // namespace singletrack
