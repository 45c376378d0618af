# CLI11 is header-only and heavy (some 20 s of each tool's main to compile): one precompiled
# header, made once with the tools' flags, used by every program that parses a command line.
add_library(singletrack_cli_pch OBJECT common/cli_pch.cpp)
target_link_libraries(singletrack_cli_pch PRIVATE singletrack::sim PkgConfig::CLI11)
target_precompile_headers(singletrack_cli_pch PRIVATE <CLI/CLI.hpp>)
singletrack_warnings(singletrack_cli_pch)
target_include_directories(singletrack_cli_pch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
# A program with the shared command-line manners (common/program_cli.hpp: defaults in --help,
# --version, one-line misuse) and the precompiled CLI11 header.
function(singletrack_cli_program name)
  target_precompile_headers(${name} REUSE_FROM singletrack_cli_pch)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tools/common)
endfunction()

add_executable(singletrack-run singletrack_run/main.cpp)
target_link_libraries(singletrack-run PRIVATE singletrack::sim PkgConfig::CLI11)
singletrack_warnings(singletrack-run)
singletrack_cli_program(singletrack-run)

# Generates content/tracks/hills (a small real track) deterministically from a seed.
add_executable(make_hills make_hills/main.cpp)
target_link_libraries(make_hills PRIVATE singletrack::sim PkgConfig::CLI11)
singletrack_warnings(make_hills)
singletrack_cli_program(make_hills)

# Shared by the content tools: the glTF writer.
# (The tools read their configurations with sim's strict TOML reader: sim/ is on their path.)
add_library(singletrack_tools STATIC
  common/gltf_writer.cpp
  make_track/generator_config.cpp
  make_track/layout.cpp
  make_track/mesh_builders.cpp
  make_track/path.cpp)
target_include_directories(singletrack_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common
                                                    ${CMAKE_CURRENT_SOURCE_DIR}/make_track)
target_link_libraries(singletrack_tools PUBLIC singletrack::sim PRIVATE nlohmann_json::nlohmann_json PkgConfig::STB)
singletrack_warnings(singletrack_tools)

# heightmap_bake: meshes to track folders with Embree. The core is a library for the tests.
add_library(singletrack_bake STATIC heightmap_bake/bake.cpp)
target_include_directories(singletrack_bake PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/heightmap_bake)
target_link_libraries(singletrack_bake PUBLIC singletrack::sim PRIVATE embree Threads::Threads)
singletrack_warnings(singletrack_bake)

add_executable(heightmap_bake heightmap_bake/main.cpp)
target_link_libraries(heightmap_bake PRIVATE singletrack_bake singletrack_tools PkgConfig::CLI11)
singletrack_warnings(heightmap_bake)
singletrack_cli_program(heightmap_bake)

# make_track: the generated tracks' meshes, centerlines and layouts.
add_library(singletrack_generators STATIC
  make_track/mountain_road.cpp
  make_track/offroad.cpp
  make_track/velodrome.cpp)
target_link_libraries(singletrack_generators PUBLIC singletrack_tools)
singletrack_warnings(singletrack_generators)
add_executable(make_track make_track/main.cpp)
target_link_libraries(make_track PRIVATE singletrack_generators PkgConfig::CLI11)
singletrack_warnings(make_track)
singletrack_cli_program(make_track)

# track_preview: a top-view PNG of a track folder.
add_executable(track_preview track_preview/main.cpp)
target_link_libraries(track_preview PRIVATE singletrack_tools PkgConfig::CLI11)
singletrack_warnings(track_preview)
singletrack_cli_program(track_preview)

# make_models: the rider (skinned) and the bikes (named rigid parts) as glTF.
add_executable(make_models make_models/main.cpp make_models/shapes.cpp make_models/rider_writer.cpp
                           make_models/bike_writer.cpp)
target_link_libraries(make_models PRIVATE singletrack_tools PkgConfig::CLI11)
singletrack_warnings(make_models)
singletrack_cli_program(make_models)

# plot_telemetry: telemetry CSVs to PNG plots through gnuplot (the regression suite's failures).
add_executable(plot_telemetry plot_telemetry/main.cpp)
target_link_libraries(plot_telemetry PRIVATE singletrack::sim PkgConfig::CLI11)
singletrack_warnings(plot_telemetry)
singletrack_cli_program(plot_telemetry)
add_dependencies(singletrack-run plot_telemetry)

# controller_example: the controller API's documented example (docs/CONTROLLERS.md).
add_executable(controller_example controller_example/main.cpp)
target_link_libraries(controller_example PRIVATE singletrack::sim PkgConfig::CLI11)
singletrack_warnings(controller_example)
singletrack_cli_program(controller_example)

# chaos_runner: random-input episodes that try to break the physics (docs/RELIABILITY.md).
add_library(singletrack_chaos STATIC chaos/chaos.cpp)
target_include_directories(singletrack_chaos PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/chaos)
target_link_libraries(singletrack_chaos PUBLIC singletrack::sim)
singletrack_warnings(singletrack_chaos)
add_executable(chaos_runner chaos/main.cpp)
target_link_libraries(chaos_runner PRIVATE singletrack_chaos PkgConfig::CLI11 Threads::Threads)
singletrack_warnings(chaos_runner)
singletrack_cli_program(chaos_runner)
