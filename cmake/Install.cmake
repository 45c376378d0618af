# cmake --install <build> --prefix P: the programs, the sim library as the package
# Singletrack (find_package(Singletrack), target Singletrack::sim), its public headers, the
# content (the source tree's and the generated tracks and models, merged), the Python package
# and the documentation. docs/ARCHITECTURE.md ("Installing and linking") says how it is used.
include(CMakePackageConfigHelpers)

set(installed_programs singletrack-run heightmap_bake make_track make_hills track_preview
                       plot_telemetry chaos_runner make_models)
if(TARGET singletrack)
  list(APPEND installed_programs singletrack)
endif()
install(TARGETS ${installed_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The library, exported as Singletrack::sim.
set_target_properties(singletrack_sim PROPERTIES EXPORT_NAME sim)
install(TARGETS singletrack_sim EXPORT SingletrackTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/sim/include/singletrack
                  ${CMAKE_BINARY_DIR}/sim/include/singletrack
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
set(SINGLETRACK_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Singletrack)
install(EXPORT SingletrackTargets NAMESPACE Singletrack:: DESTINATION ${SINGLETRACK_INSTALL_CMAKE_DIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/SingletrackConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/SingletrackConfig.cmake
                              INSTALL_DESTINATION ${SINGLETRACK_INSTALL_CMAKE_DIR}
                              PATH_VARS SINGLETRACK_INSTALL_CONTENT_DIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/SingletrackConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/SingletrackConfig.cmake
              ${CMAKE_BINARY_DIR}/SingletrackConfigVersion.cmake
        DESTINATION ${SINGLETRACK_INSTALL_CMAKE_DIR})

# Content: what the source tree holds and what the build generated, in one tree.
install(DIRECTORY ${SINGLETRACK_SOURCE_CONTENT_DIR}/ DESTINATION ${SINGLETRACK_INSTALL_CONTENT_DIR}
        PATTERN CMakeLists.txt EXCLUDE)
install(DIRECTORY ${SINGLETRACK_BUILD_CONTENT_DIR}/tracks ${SINGLETRACK_BUILD_CONTENT_DIR}/models
        DESTINATION ${SINGLETRACK_INSTALL_CONTENT_DIR})

if(SINGLETRACK_PYTHON)
  install(DIRECTORY ${SINGLETRACK_PYTHON_DIR}/singletrack
          DESTINATION ${SINGLETRACK_INSTALL_PYTHON_DIR} PATTERN __pycache__ EXCLUDE)
endif()

install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
