#include "vehicle/tunables.hpp"

#include "vehicle/vehicle_param_table.hpp"

namespace singletrack {

std::vector<Tunable> vehicle_tunables(const VehicleParams& params) {
  std::vector<Tunable> out;
  VehicleParams copy = params;  // the table's accessors take it mutable
  for (const ParamSpec& s : vehicle_param_table()) {
    if (!s.live || !in_group(s.group, params)) continue;
    const ParamField f = s.field(copy);
    const std::size_t n = s.kind == ParamKind::vector ? s.count : 1;
    for (std::size_t i = 0; i < n; ++i) {
      std::string key(s.key);
      if (s.kind == ParamKind::vector) key.append(1, '[').append(std::to_string(i)).append(1, ']');
      out.push_back({key, *f.numbers[i], s.range.min, s.range.max, std::string(s.unit)});
    }
  }
  return out;
}

bool set_vehicle_tunable(VehicleParams& params, const std::string& key, double value) {
  const std::optional<ParamKey> k = find_param(key);
  if (!k || !k->spec->live || !in_group(k->spec->group, params) || !param_in_range(*k->spec, value))
    return false;
  *k->spec->field(params).numbers[std::size_t(k->index)] = value;
  return true;
}

}  // namespace singletrack
