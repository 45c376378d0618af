# All dependencies come from Debian packages (tools/install_deps.sh installs them).
find_package(PkgConfig REQUIRED)

# Debian's BulletConfig.cmake gives a relative include path: use its pkg-config file.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(CLI11 REQUIRED IMPORTED_TARGET CLI11)
pkg_check_modules(GLM REQUIRED IMPORTED_TARGET glm)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(nlohmann_json 3 REQUIRED)
find_package(embree 3.13 REQUIRED)
find_package(assimp REQUIRED)
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(GLEW REQUIRED IMPORTED_TARGET glew)
find_package(Threads REQUIRED)

if(SINGLETRACK_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(SINGLETRACK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
