include(GoogleTest)

add_library(singletrack_test_support STATIC support/test_support.cpp)
target_include_directories(singletrack_test_support PUBLIC support ${CMAKE_SOURCE_DIR}/sim)
target_link_libraries(singletrack_test_support PUBLIC singletrack::sim GTest::gtest GTest::gtest_main)
singletrack_warnings(singletrack_test_support)

# One binary per area; every TEST becomes its own ctest entry. The tests named after
# RELEASE_ONLY are labelled `release-only`: the sanitizer pass (test preset "asan") leaves them
# to the release suite.
function(singletrack_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "RELEASE_ONLY")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE singletrack_test_support nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE
    SINGLETRACK_RUN_PATH="$<TARGET_FILE:singletrack-run>"
    PLOT_TELEMETRY_PATH="$<TARGET_FILE:plot_telemetry>"
    CONTROLLER_EXAMPLE_PATH="$<TARGET_FILE:controller_example>"
    MAKE_HILLS_PATH="$<TARGET_FILE:make_hills>"
    HEIGHTMAP_BAKE_PATH="$<TARGET_FILE:heightmap_bake>"
    MAKE_TRACK_PATH="$<TARGET_FILE:make_track>"
    SINGLETRACK_SOURCE_CONTENT_DIR="${SINGLETRACK_SOURCE_CONTENT_DIR}"
    SINGLETRACK_DEFAULT_SCENARIO="${SINGLETRACK_SOURCE_CONTENT_DIR}/scenarios/default.toml")
  singletrack_warnings(${name})
  # The headers every test reads (GoogleTest, Bullet, the standard library), compiled once for
  # all the test binaries (unit_tests, the first, makes it; the others reuse it: 4 s of compile
  # each per build, measured 2026-12-21).
  if(name STREQUAL "unit_tests")
    target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <btBulletDynamicsCommon.h>
      <algorithm> <cmath> <functional> <map> <memory> <optional> <string> <vector>)
  else()
    target_precompile_headers(${name} REUSE_FROM unit_tests)
  endif()
  if(arg_RELEASE_ONLY)
    list(JOIN arg_RELEASE_ONLY ":" release_only)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${release_only}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${release_only}"
                         PROPERTIES LABELS release-only)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

singletrack_test(unit_tests
  unit/autopilot_test.cpp
  unit/batch_test.cpp
  unit/controller_env_test.cpp
  unit/expectations_test.cpp
  unit/replay_test.cpp
  unit/rider_control_test.cpp
  unit/crash_monitor_test.cpp
  unit/crash_test.cpp
  unit/play_api_test.cpp
  unit/drivetrain_test.cpp
  unit/heightmap_test.cpp
  unit/lap_timer_test.cpp
  unit/mass_properties_test.cpp
  unit/probe_test.cpp
  unit/procedural_test.cpp
  unit/rider_mount_test.cpp
  unit/scenario_test.cpp
  unit/snapshot_test.cpp
  unit/sphere_physics_test.cpp
  unit/stabiliser_test.cpp
  unit/task_test.cpp
  unit/structure_test.cpp
  unit/surfaces_environment_test.cpp
  unit/text_format_test.cpp
  unit/track_io_test.cpp
  unit/vehicle_param_table_test.cpp
  unit/vehicle_parts_test.cpp
  unit/tyre_test.cpp
  unit/unsprung_mass_test.cpp
  unit/vehicle_test.cpp
  unit/wheel_test.cpp
  unit/part_shape_test.cpp
  unit/free_hub_test.cpp)

# The physics held against published results (the Meijaard benchmark bicycle).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
singletrack_test(physics_tests physics/benchmark_bicycle_test.cpp)
target_link_libraries(physics_tests PRIVATE Eigen3::Eigen)

# The content pipeline: heightmap_bake's core and the track generators.
singletrack_test(content_tests
  content/bake_test.cpp
  content/models_test.cpp
  content/tracks_test.cpp)
target_link_libraries(content_tests PRIVATE singletrack_bake singletrack_tools assimp::assimp)
add_dependencies(content_tests content)  # the generated tracks are measured

# Play: input mapping, IK and the HUD's figures without a display; the real window under Xvfb.
singletrack_test(input_tests render/input_test.cpp render/gamepad_test.cpp
                 render/newcomer_test.cpp support/newcomer.cpp render/bike_rig_test.cpp render/hud_test.cpp
                 render/debug_overlay_test.cpp render/splat_map_test.cpp render/key_help_test.cpp)
target_link_libraries(input_tests PRIVATE singletrack_render)
add_dependencies(input_tests content)  # the rider and bike models for the rig and IK tests
# The real window under Xvfb: llvmpipe draws each frame on the CPU, and these are most of the
# suite's time (under the sanitizers 230 s of 630). The sanitizer pass keeps the broadest frame
# (sky, track, bike, rider, HUD) and the bad arguments; the rest draw the same code again
# (twice, a replay, every track, a fixed view, the bench) and run in the release suite only.
singletrack_test(render_tests render/render_test.cpp render/display.cpp
  RELEASE_ONLY Render.TheDebugOverlayDrawsOverTheScene Render.TheSameFrameTwiceIsTheSameImage
               Render.EveryGeneratedTrackAndAHeightmapOnlyTrackRender
               Render.ARunIsKeptAndWatchedAsAReplay Render.GroundSurfacesBlendAcrossTheirBorders
               Render.AFixedViewIsCheckedAndHoldsStill Render.BenchFramesPrintsTheFiguresWithinTheGoal)
target_link_libraries(render_tests PRIVATE PkgConfig::STB)
target_compile_definitions(render_tests PRIVATE SINGLETRACK_PATH="$<TARGET_FILE:singletrack>")
add_dependencies(render_tests singletrack content)

singletrack_test(cli_tests
  cli/heightmap_bake_test.cpp
  cli/make_hills_test.cpp
  cli/make_track_test.cpp
  cli/manners_test.cpp
  cli/singletrack_run_test.cpp)
target_include_directories(cli_tests PRIVATE ${CMAKE_SOURCE_DIR}/tools/common)  # progress.hpp
target_compile_definitions(cli_tests PRIVATE
  TRACK_PREVIEW_PATH="$<TARGET_FILE:track_preview>"
  MAKE_MODELS_PATH="$<TARGET_FILE:make_models>"
  CHAOS_RUNNER_PATH="$<TARGET_FILE:chaos_runner>"
  PLAYER_PATH="$<TARGET_FILE:singletrack>")
add_dependencies(cli_tests singletrack-run plot_telemetry controller_example make_hills heightmap_bake
  make_track track_preview make_models chaos_runner singletrack)

# Benchmarks: built with the tests, run by hand (docs/PERFORMANCE.md), never a ctest.
if(SINGLETRACK_BUILD_BENCHMARKS)
  add_executable(vehicle_bench bench/vehicle_bench.cpp)
  target_link_libraries(vehicle_bench PRIVATE singletrack::sim benchmark::benchmark)
  singletrack_warnings(vehicle_bench)
  add_executable(batch_bench bench/batch_bench.cpp support/test_support.cpp)
  target_include_directories(batch_bench PRIVATE support ${CMAKE_SOURCE_DIR}/sim)
  target_link_libraries(batch_bench PRIVATE singletrack::sim benchmark::benchmark)
  singletrack_warnings(batch_bench)
  add_executable(bake_bench bench/bake_bench.cpp)
  target_link_libraries(bake_bench PRIVATE singletrack_bake singletrack_tools)
  singletrack_warnings(bake_bench)
endif()
# The Python module (python/): pytest against the build's package, one ctest per test file.
if(SINGLETRACK_PYTHON)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file ${python_tests})
    get_filename_component(stem ${file} NAME_WE)
    add_test(NAME python.${stem}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
    set_tests_properties(python.${stem} PROPERTIES LABELS python ENVIRONMENT
      "PYTHONPATH=${SINGLETRACK_PYTHON_DIR};SINGLETRACK_RUN=$<TARGET_FILE:singletrack-run>")
  endforeach()
endif()
# The installed tree (tests/install/install_test.cmake): install, move, and use it from outside
# -- the programs, find_package(Singletrack) from a separate project, the Python package.
# Release only: the sanitizer build installs the same files.
add_test(NAME InstalledTree.MovedPrefixRunsProgramsConsumerAndPython
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_BINARY_DIR}/install_test -DGENERATOR=${CMAKE_GENERATOR}
                 -DPYTHON=$<$<BOOL:${SINGLETRACK_PYTHON}>:${Python_EXECUTABLE}>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
set_tests_properties(InstalledTree.MovedPrefixRunsProgramsConsumerAndPython
                     PROPERTIES LABELS release-only)
add_subdirectory(regression)
# Floating-point traps are the release build's property (the sanitizers add nothing to them).
singletrack_test(reliability_tests reliability/long_run_test.cpp reliability/chaos_test.cpp
  reliability/fp_traps_test.cpp RELEASE_ONLY FloatingPointTraps.ChaosEpisodesRunWithTrapsOn)
target_link_libraries(reliability_tests PRIVATE singletrack_chaos)
add_subdirectory(fuzz)
