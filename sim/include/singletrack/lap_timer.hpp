// Lap timing from a track's checkpoints: each is a gate across the track (through its point,
// perpendicular to its heading) that counts when the bike crosses it going forward, in order.
// On a closed track the last checkpoint is the start/finish line: passing it ends a lap; on an
// open one (the mountain road) it is the finish.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "singletrack/track.hpp"

namespace singletrack {

struct LapState {
  int next_checkpoint = 0;  // index of the gate to pass next
  int laps = 0;             // completed
  double lap_start_s = 0;
  double last_lap_s = std::numeric_limits<double>::quiet_NaN();
  double best_lap_s = std::numeric_limits<double>::quiet_NaN();
  double last_split_s = std::numeric_limits<double>::quiet_NaN();  // last gate, since lap start
  bool finished = false;                                           // an open track's end
  std::vector<double> lap_times_s;
};

struct LapEvent {
  std::string type;  // "checkpoint", "lap", "finish"
  double time_s;     // the split (checkpoint) or the lap's / run's time
};

class LapTimer {
 public:
  LapTimer() = default;  // no gates: times nothing
  explicit LapTimer(const Track& track);
  // One step's motion from `from` to `to` ending at time t; appends what it completed.
  void update(double t, const Vec3d& from, const Vec3d& to, std::vector<LapEvent>& events);
  const LapState& state() const { return state_; }
  void restore(const LapState& state) { state_ = state; }
  // The centerline's length (a lap on a closed track, start to finish on an open one), m.
  double lap_length_m() const { return lap_length_m_; }
  bool closed() const { return closed_; }

  // A gate reaches this far either side of its checkpoint: wider than any track's riding
  // surface (the velodrome is 8.3 m wide, its checkpoints on the measurement line 0.2 m in),
  // narrower than the gap to a parallel leg of the mountain road (36 m).
  static constexpr double kGateHalfWidthM = 12.0;
  // A step longer than this is a reset (a teleport), not motion: it crosses no gate.
  static constexpr double kMaxStepM = 5.0;

 private:
  std::vector<StartPose> gates_;
  bool closed_ = false;
  double lap_length_m_ = 0;
  LapState state_;
};

}  // namespace singletrack
