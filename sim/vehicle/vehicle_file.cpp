#include "io/overrides.hpp"
#include "singletrack/angles.hpp"
#include "singletrack/content_paths.hpp"
#include "singletrack/error.hpp"
#include "singletrack/toml_reader.hpp"
#include "singletrack/vehicle.hpp"
#include "vehicle/single_track.hpp"
#include "vehicle/sphere.hpp"
#include "vehicle/vehicle_param_table.hpp"
#include "vehicle/vehicle_read.hpp"

namespace singletrack {

namespace fs = std::filesystem;

VehicleDescription load_vehicle(const std::string& value, const fs::path& base_dir,
                                const std::string& file, const std::string& key,
                                const toml::table* overrides) {
  if (value.empty()) throw InputError(file, key, "empty vehicle name");
  const fs::path p(value);
  std::optional<fs::path> found;
  const bool looks_like_path =
      p.is_absolute() || value.find('/') != std::string::npos || p.extension() == ".toml";
  std::error_code ec;
  if (looks_like_path) {
    for (const fs::path& c :
         p.is_absolute() ? std::vector<fs::path>{p} : std::vector<fs::path>{base_dir / p, p})
      if (fs::is_regular_file(c, ec)) {
        found = c;
        break;
      }
    if (!found) throw InputError(file, key, "no vehicle file at '" + value + "'");
  } else {
    found = find_content(fs::path("vehicles") / (value + ".toml"));
    if (!found)
      throw InputError(file, key,
                       "no such vehicle '" + value + "' (content/vehicles/" + value + ".toml)");
  }

  VehicleDescription v;
  v.name = value;
  v.file = found->string();
  v.table = io::parse_toml_file(*found);
  if (overrides) io::apply_dotted_overrides(v.table, *overrides, file, "params");
  io::TableReader root(v.table, v.file);
  v.kind = root.string("kind");
  if (v.kind != "sphere" && v.kind != "single_track")
    root.fail("kind", "unknown vehicle kind '" + v.kind + "' (known: sphere, single_track)");
  return v;
}

std::string vehicle_parameter_table_markdown() {
  return vehicle_param_table_markdown();
}

SteeringGeometry steering_geometry(const VehicleDescription& vehicle) {
  io::TableReader root(vehicle.table, vehicle.file);
  root.accept("kind");
  if (vehicle.kind != "single_track")
    root.fail("kind", "a '" + vehicle.kind + "' has no steering (single_track has)");
  const VehicleParams p = read_vehicle_params(root);
  root.finish();
  return {p.steering.wheelbase_m,
          p.steering.head_angle_deg * kRadPerDeg,
          p.trail_m(),
          p.front.radius_m,
          p.rear.radius_m,
          bool(p.front_assembly)};
}

std::unique_ptr<Body> make_body(const VehicleDescription& vehicle, World& world,
                                const Environment& environment, const StartState& start) {
  io::TableReader root(vehicle.table, vehicle.file);
  root.accept("kind");
  if (vehicle.kind == "sphere") {
    const SphereParams params = SphereParams::read(root.required_table("sphere"));
    root.finish();
    return std::make_unique<SphereBody>(params, world, start);
  }
  if (vehicle.kind == "single_track") {
    const VehicleParams params = read_vehicle_params(root);
    root.finish();
    validate_vehicle_params(params, environment.gravity_mps2, vehicle.file);
    return std::make_unique<SingleTrackBody>(params, world, environment, start);
  }
  root.fail("kind", "unknown vehicle kind '" + vehicle.kind + "'");
}

}  // namespace singletrack
