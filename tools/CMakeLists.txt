add_executable(singletrack-run singletrack_run/main.cpp)
target_link_libraries(singletrack-run PRIVATE singletrack::sim PkgConfig::CLI11)
singletrack_warnings(singletrack-run)

# Generates content/tracks/hills (a small real track) deterministically from a seed.
add_executable(make_hills make_hills/main.cpp)
target_link_libraries(make_hills PRIVATE singletrack::sim PkgConfig::CLI11)
singletrack_warnings(make_hills)
