# render: the interactive player, built on sim. Input mapping is kept free of the window system
# (singletrack_input) so that it is tested without a display.
add_library(singletrack_input STATIC input/controls_mapping.cpp input/gamepad_buttons.cpp
  input/gamepad_mappings.cpp
  input/key_help.cpp input/key_presses.cpp
  play/run_recording.cpp)
target_include_directories(singletrack_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(singletrack_input PUBLIC singletrack::sim)
singletrack_warnings(singletrack_input)

add_library(singletrack_render STATIC
  gl/context.cpp
  gl/mesh.cpp
  gl/shader.cpp
  scene/bike_model.cpp
  scene/bike_rig.cpp
  scene/rider_pose.cpp
  scene/offscreen_view.cpp
  scene/renderer.cpp
  scene/rider_model.cpp
  scene/scene_models.cpp
  scene/splat_map.cpp
  scene/track_scene.cpp
  ui/camera.cpp
  ui/debug_overlay.cpp
  ui/hud.cpp
  ui/tuning_panel.cpp
  app/pose_blend.cpp)
target_include_directories(singletrack_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(singletrack_render PUBLIC singletrack_input PkgConfig::GLEW PkgConfig::GLM PkgConfig::IMGUI
                                                 PkgConfig::STB assimp::assimp OpenGL::GL glfw)
singletrack_warnings(singletrack_render)

add_executable(singletrack app/main.cpp app/devices.cpp app/frame_bench.cpp app/hotkeys.cpp
  app/options.cpp app/session.cpp app/window.cpp)
singletrack_cli_program(singletrack)
target_link_libraries(singletrack PRIVATE singletrack_render PkgConfig::CLI11)
singletrack_warnings(singletrack)
