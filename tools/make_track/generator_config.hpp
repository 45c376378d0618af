// Configuration tables the generators share: a corridor's ([road] of the mountain road, [path]
// of the offroad track) and [layout] + [bake].
#pragma once

#include "mesh_builders.hpp"
#include "singletrack/toml_reader.hpp"

namespace singletrack::tools {

struct CorridorSettings {
  double width_m = 0;  // riding surface, edge to edge
  Corridor corridor;   // shoulder, blend, sink
  double station_step_m = 0;
  double smoothing_m = 0;  // grade, banking or profile eased over this length
};
// Reads width_m, shoulder_m, blend_m, sink_m, station_step_m, smoothing_m (does not finish `t`:
// the table may hold more).
CorridorSettings read_corridor(const io::TableReader& t);

struct LayoutSettings {
  int checkpoints = 0;  // [layout] checkpoints, evenly along the line
  double cell_m = 0;    // [bake] cell_m
};
LayoutSettings read_layout_settings(const io::TableReader& config);

}  // namespace singletrack::tools
