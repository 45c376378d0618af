add_executable(singletrack-run singletrack_run/main.cpp)
target_link_libraries(singletrack-run PRIVATE singletrack::sim PkgConfig::CLI11)
singletrack_warnings(singletrack-run)

# Generates content/tracks/hills (a small real track) deterministically from a seed.
add_executable(make_hills make_hills/main.cpp)
target_link_libraries(make_hills PRIVATE singletrack::sim PkgConfig::CLI11)
singletrack_warnings(make_hills)

# Shared by the content tools: the glTF writer.
add_library(singletrack_tools STATIC common/gltf_writer.cpp)
target_include_directories(singletrack_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(singletrack_tools PUBLIC singletrack::sim PRIVATE nlohmann_json::nlohmann_json PkgConfig::STB)
singletrack_warnings(singletrack_tools)

# heightmap_bake: meshes to track folders with Embree. The core is a library for the tests.
add_library(singletrack_bake STATIC heightmap_bake/bake.cpp)
target_include_directories(singletrack_bake PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/heightmap_bake)
target_link_libraries(singletrack_bake PUBLIC singletrack::sim PRIVATE embree Threads::Threads)
singletrack_warnings(singletrack_bake)

add_executable(heightmap_bake heightmap_bake/main.cpp)
target_link_libraries(heightmap_bake PRIVATE singletrack_bake PkgConfig::CLI11)
singletrack_warnings(heightmap_bake)
