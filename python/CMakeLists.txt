# The Python module `singletrack` (docs/PYTHON.md): its native part _singletrack (pybind11) and
# the package around it, laid out under build/python/singletrack/ so that
# PYTHONPATH=build/python imports it. Built against Debian's own interpreter (/usr/bin/python3),
# which sees Debian's numpy and pytest.
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

set(SINGLETRACK_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "")
# NO_EXTRAS: no link-time optimisation (its serial-LTRANS note would be a build warning).
pybind11_add_module(_singletrack NO_EXTRAS bindings/module.cpp bindings/toml_from_python.cpp)
target_link_libraries(_singletrack PRIVATE singletrack::sim)
target_include_directories(_singletrack PRIVATE ${CMAKE_SOURCE_DIR}/sim)
set_target_properties(_singletrack PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                                              ${SINGLETRACK_PYTHON_DIR}/singletrack)
singletrack_warnings(_singletrack)

# Frames for render(): the player's renderer off screen, in a module of its own so that
# importing singletrack needs no OpenGL (render/scene/offscreen_view.hpp).
pybind11_add_module(_singletrack_render NO_EXTRAS bindings/render_module.cpp)
target_link_libraries(_singletrack_render PRIVATE singletrack_render)
set_target_properties(_singletrack_render PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                                                     ${SINGLETRACK_PYTHON_DIR}/singletrack)
singletrack_warnings(_singletrack_render)

# The pure-Python files beside it (copied at build time, so an edit is picked up by a build).
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/singletrack/*.py)
foreach(f ${package_files})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${SINGLETRACK_PYTHON_DIR}/singletrack/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy ${f} ${SINGLETRACK_PYTHON_DIR}/singletrack/${name}
                     DEPENDS ${f})
  list(APPEND package_outputs ${SINGLETRACK_PYTHON_DIR}/singletrack/${name})
endforeach()
add_custom_target(python_package ALL DEPENDS ${package_outputs} _singletrack _singletrack_render)
