// make_models: the rider (a skinned mesh on a named skeleton) and the two bikes (rigid parts as
// named nodes) as glTF, sized from content/generators/models.toml and the vehicle files.
//
//   make_models --config content/generators/models.toml --vehicles content/vehicles --out DIR
#include <filesystem>

#include "bike_writer.hpp"
#include "program_cli.hpp"
#include "rider_writer.hpp"
#include "singletrack/program.hpp"
#include "singletrack/toml_reader.hpp"

namespace {

using namespace singletrack;
using namespace singletrack::tools;

int run(int argc, char** argv) {
  CLI::App app{"Write the rider and bike models as glTF"};
  singletrack::standard_cli(app, "make_models");
  std::string config_path, vehicles, out;
  app.add_option("--config", config_path, "models configuration (TOML)")->required();
  app.add_option("--vehicles", vehicles, "folder of the vehicle files")->required();
  app.add_option("--out", out, "folder to write rider.glb, bicycle.glb, motocross.glb into")
      ->required();
  if (const auto stop = singletrack::parse_cli(app, argc, argv)) return *stop;
  const toml::table doc = io::parse_toml_file(config_path);
  const io::TableReader root(doc, config_path);
  std::filesystem::create_directories(out);
  write_rider(root.required_table("rider"), out);
  // One model per vehicle file of the same name.
  for (const char* bike : {"bicycle", "motocross"})
    write_bike(bike, root.required_table(bike),
               std::filesystem::path(vehicles) / (std::string(bike) + ".toml"), out);
  root.finish();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return singletrack::run_program(run, argc, argv);
}
