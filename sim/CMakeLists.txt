# sim: the simulation library. No OpenGL here: render/ and tools/ build on it.
add_library(singletrack_sim STATIC
  control/autopilot.cpp
  control/autopilot_params.cpp
  control/riding_line.cpp
  replay/replay.cpp
  batch/batch.cpp
  io/content_paths.cpp
  io/overrides.cpp
  io/paths.cpp
  io/text_format.cpp
  io/toml_reader.cpp
  mesh/mesh_import.cpp
  mesh/obj_writer.cpp
  terrain/heightmap.cpp
  terrain/material_rules.cpp
  terrain/obstacles.cpp
  terrain/png_image.cpp
  terrain/procedural.cpp
  terrain/surfaces.cpp
  terrain/track_io.cpp
  terrain/track_resolve.cpp
  probe/crash_monitor.cpp
  probe/crash_rules.cpp
  probe/probe_scene.cpp
  world/canonical_dispatcher.cpp
  world/contacts.cpp
  world/internal_edges.cpp
  world/world.cpp
  world/world_snapshot.cpp
  vehicle/drivetrain.cpp
  vehicle/drivetrain_params.cpp
  vehicle/engine.cpp
  vehicle/front_assembly.cpp
  vehicle/indicators.cpp
  vehicle/lean_filter.cpp
  vehicle/mass_properties.cpp
  vehicle/part_shape.cpp
  vehicle/pedalling.cpp
  vehicle/rider_mount.cpp
  vehicle/single_track.cpp
  vehicle/single_track_report.cpp
  vehicle/sphere.cpp
  vehicle/stabiliser.cpp
  vehicle/suspension.cpp
  vehicle/steering_law.cpp
  vehicle/tunables.cpp
  vehicle/tyre.cpp
  vehicle/unsprung_hub.cpp
  vehicle/wheel.cpp
  vehicle/wheelie_guard.cpp
  vehicle/wheel_contact.cpp
  vehicle/vehicle_param_table.cpp
  vehicle/vehicle_params.cpp
  vehicle/vehicle_read.cpp
  vehicle/vehicle_file.cpp
  vehicle/vehicle_write.cpp
  scenario/environment.cpp
  scenario/override_table.cpp
  scenario/lap_timer.cpp
  scenario/scenario.cpp
  scenario/simulation.cpp
  scenario/telemetry.cpp
  scenario/telemetry_csv.cpp
  scenario/expectations.cpp
  scenario/controller_env.cpp
  tasks/balance_task.cpp
  tasks/centerline_progress.cpp
  tasks/lap_task.cpp
  tasks/task_file.cpp
  tasks/task_registry.cpp
  tasks/vector_task_env.cpp
  tasks/worker_pool.cpp
)
add_library(singletrack::sim ALIAS singletrack_sim)
find_package(Threads REQUIRED)
# singletrack/version.hpp: the project's version, for every program's --version.
configure_file(version/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/singletrack/version.hpp
               @ONLY)
# Two kinds of headers: include/singletrack/ is the public API, installed, and names no Bullet or
# toml++ type (a project that links Singletrack::sim compiles without either); internal/ holds
# the headers the library shares with its own programs and tests (the Bullet world, the vehicle
# file, the TOML readers), not installed.
target_include_directories(singletrack_sim
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/internal>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Bullet and toml++ are public to the build tree's programs (the internal headers use them) and
# link-only for an installed consumer.
target_link_libraries(singletrack_sim
  PUBLIC $<BUILD_INTERFACE:PkgConfig::BULLET> $<BUILD_INTERFACE:PkgConfig::TOMLPP>
  PRIVATE PkgConfig::BULLET PkgConfig::TOMLPP PkgConfig::SPNG nlohmann_json::nlohmann_json embree assimp::assimp
          Threads::Threads)
target_compile_definitions(singletrack_sim PRIVATE
  SINGLETRACK_SOURCE_CONTENT_DIR="${SINGLETRACK_SOURCE_CONTENT_DIR}"
  SINGLETRACK_BUILD_CONTENT_DIR="${SINGLETRACK_BUILD_CONTENT_DIR}"
  SINGLETRACK_CONTENT_FROM_PROGRAM="${SINGLETRACK_CONTENT_FROM_PROGRAM}"
  SINGLETRACK_CONTENT_FROM_PYTHON_MODULE="${SINGLETRACK_CONTENT_FROM_PYTHON_MODULE}")
# toml++ is compiled header-only in every user of the internal TOML readers (toml_reader.hpp):
# its exceptions on in all of them alike.
target_compile_definitions(singletrack_sim PUBLIC $<BUILD_INTERFACE:TOML_EXCEPTIONS=1>)
if(SINGLETRACK_VALIDATE)
  target_compile_definitions(singletrack_sim PUBLIC SINGLETRACK_VALIDATE=1)
endif()
singletrack_warnings(singletrack_sim)
