# The heavy content is built, not committed: each generated track is made by make_track from
# its configuration in content/generators/ and baked by heightmap_bake into
# <build>/content/tracks/<name>/, where the content search path finds it by name.
#
# Regenerate all of it on purpose: cmake --build <build> --target content

set(generated_tracks velodrome mountain_road offroad)
set(track_outputs)
foreach(track IN LISTS generated_tracks)
  set(dir ${SINGLETRACK_BUILD_CONTENT_DIR}/tracks/${track})
  set(config ${CMAKE_CURRENT_SOURCE_DIR}/generators/${track}.toml)
  add_custom_command(
    OUTPUT ${dir}/track.toml
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${dir}
    COMMAND make_track ${track} --config ${config} --out ${dir}
    COMMAND heightmap_bake ${dir}/track.glb --out ${dir} --layout ${dir}/layout.toml --quiet
    DEPENDS make_track heightmap_bake ${config}
            ${CMAKE_CURRENT_SOURCE_DIR}/bake/materials.toml
            ${CMAKE_CURRENT_SOURCE_DIR}/surfaces.toml
    COMMENT "Generating and baking track '${track}'"
    VERBATIM)
  list(APPEND track_outputs ${dir}/track.toml)
endforeach()
add_custom_target(content ALL DEPENDS ${track_outputs})

# The rider and bike models, into <build>/content/models/.
set(models_dir ${SINGLETRACK_BUILD_CONTENT_DIR}/models)
add_custom_command(
  OUTPUT ${models_dir}/rider.glb ${models_dir}/bicycle.glb ${models_dir}/motocross.glb
  COMMAND make_models --config ${CMAKE_CURRENT_SOURCE_DIR}/generators/models.toml
          --vehicles ${CMAKE_CURRENT_SOURCE_DIR}/vehicles --out ${models_dir}
  DEPENDS make_models ${CMAKE_CURRENT_SOURCE_DIR}/generators/models.toml
          ${CMAKE_CURRENT_SOURCE_DIR}/vehicles/bicycle.toml ${CMAKE_CURRENT_SOURCE_DIR}/vehicles/motocross.toml
  COMMENT "Writing the rider and bike models"
  VERBATIM)
add_custom_target(models ALL DEPENDS ${models_dir}/rider.glb)
add_dependencies(content models)
