#include "generator_config.hpp"

namespace singletrack::tools {

CorridorSettings read_corridor(const io::TableReader& t) {
  CorridorSettings s;
  s.width_m = t.number("width_m", io::between(0.5, 30));
  s.corridor.shoulder = t.number("shoulder_m", io::between(0.2, 20));
  s.corridor.blend = t.number("blend_m", io::between(0.5, 200));
  s.corridor.sink = t.number("sink_m", io::between(0.001, 1));
  s.station_step_m = t.number("station_step_m", io::between(0.05, 5));
  s.smoothing_m = t.number("smoothing_m", io::between(0, 500));
  return s;
}

LayoutSettings read_layout_settings(const io::TableReader& config) {
  LayoutSettings s;
  const auto layout = config.required_table("layout");
  s.checkpoints = int(layout.integer("checkpoints", 1, 1000));
  layout.finish();
  const auto bake = config.required_table("bake");
  s.cell_m = bake.number("cell_m", io::between(0.01, 10));
  bake.finish();
  return s;
}

}  // namespace singletrack::tools
