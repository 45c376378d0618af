// make_track: builds one of the generated tracks' meshes and layouts from its configuration.
//
//   make_track velodrome|mountain_road|offroad --config content/generators/NAME.toml --out DIR
//
// then heightmap_bake DIR/track.glb --out DIR --layout DIR/layout.toml bakes it (the build does
// both: cmake --build build --target content). Exit status: 0, 2 bad input, 1 failure.
#include <iostream>

#include "generators.hpp"
#include "program_cli.hpp"
#include "singletrack/error.hpp"
#include "singletrack/program.hpp"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"Generate a Singletrack track's mesh, centerline and layout"};
  singletrack::standard_cli(app, "make_track");
  std::string kind, config_path, out;
  app.add_option("kind", kind, "velodrome, mountain_road or offroad")
      ->required()
      ->check(CLI::IsMember({"velodrome", "mountain_road", "offroad"}));
  app.add_option("--config", config_path, "generator configuration (TOML)")->required();
  app.add_option("--out", out, "folder to write track.glb, centerline.csv, layout.toml into")
      ->required();
  if (const auto stop = singletrack::parse_cli(app, argc, argv)) return *stop;
  const toml::table doc = singletrack::io::parse_toml_file(config_path);
  const singletrack::io::TableReader config(doc, config_path);
  if (kind == "velodrome") singletrack::tools::generate_velodrome(config, out);
  if (kind == "mountain_road") singletrack::tools::generate_mountain_road(config, out);
  if (kind == "offroad") singletrack::tools::generate_offroad(config, out);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return singletrack::run_program(run, argc, argv);
}
