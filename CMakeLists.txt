cmake_minimum_required(VERSION 3.25)
project(Singletrack VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every program lands directly in the build folder (build/singletrack-run, ...).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

option(SINGLETRACK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SINGLETRACK_VALIDATE "Enable expensive whole-structure checks" OFF)
option(SINGLETRACK_BUILD_TESTS "Build the test suite" ON)
# The Python module (python/, docs/PYTHON.md). Off in the sanitizer and fuzz builds: an
# instrumented extension needs the sanitizer's runtime loaded into the interpreter first.
option(SINGLETRACK_PYTHON "Build the Python module" ON)
if(SINGLETRACK_SANITIZE OR SINGLETRACK_FUZZ)
  set(SINGLETRACK_PYTHON OFF)
endif()
# Debian's own interpreter (the one that sees python3-numpy and python3-pytest), not whichever
# python3 is first on PATH.
if(SINGLETRACK_PYTHON AND NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the interpreter the module is built for")
endif()
option(SINGLETRACK_BUILD_BENCHMARKS "Build the benchmarks" ON)

include(GNUInstallDirs)
include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)

# Unity builds for the libraries (a dozen sources a unit): each of their sources spent most of
# its compile reading the same standard, Bullet and toml++ headers (the sim library 92 s -> 38 s
# on two cores). Their anonymous namespaces then share a unit: a helper's name is unique per
# library (a clash is a compile error, caught).
option(SINGLETRACK_UNITY_BUILD "Compile the libraries as unity builds" ON)
option(SINGLETRACK_FUZZ "Build the libFuzzer targets (clang; the whole build instrumented)" OFF)
# The sanitizers the fuzz build runs under: ASan + UBSan ("fuzz" preset), or UBSan alone
# ("fuzz-ubsan": for the mesh target, whose every input makes assimp allocate a 16 MiB buffer
# that ASan maps afresh and faults in page by page -- tools/fuzz.sh then replays the corpus the
# run kept under ASan).
set(SINGLETRACK_FUZZ_SANITIZERS "address,undefined" CACHE STRING "sanitizers for SINGLETRACK_FUZZ")
if(SINGLETRACK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SINGLETRACK_FUZZ needs clang (the \"fuzz\" preset sets it)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,${SINGLETRACK_FUZZ_SANITIZERS}
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${SINGLETRACK_FUZZ_SANITIZERS})
endif()

# The sanitizer build ("asan" preset, -O1 -g1): ASan and UBSan less its null and alignment
# checks. Measured on 2026-12-21 on the sim library's largest unit: 55 s at -O2 -g, 12 s at
# -O1 -g1, 8.5 s without those two checks, which instrument every pointer use: a null
# dereference still stops the run, as ASan's SEGV report with its stack, and x86-64 loads
# misaligned data (our binary readers copy with memcpy).
if(SINGLETRACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=null,alignment
                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where content lives: the source tree first, then what the build generates.
set(SINGLETRACK_SOURCE_CONTENT_DIR ${CMAKE_SOURCE_DIR}/content)
set(SINGLETRACK_BUILD_CONTENT_DIR ${CMAKE_BINARY_DIR}/content)

# The installed layout (cmake/Install.cmake): programs in <prefix>/bin, content in
# <prefix>/share/singletrack, the Python package in <prefix>/lib/python3/dist-packages. An
# installed program finds its content by these relative paths, so the tree can be moved.
set(SINGLETRACK_INSTALL_CONTENT_DIR ${CMAKE_INSTALL_DATADIR}/singletrack)
set(SINGLETRACK_INSTALL_PYTHON_DIR lib/python3/dist-packages
    CACHE STRING "where cmake --install puts the Python package, under the prefix")
file(RELATIVE_PATH SINGLETRACK_CONTENT_FROM_PROGRAM /prefix/${CMAKE_INSTALL_BINDIR}
     /prefix/${SINGLETRACK_INSTALL_CONTENT_DIR})
file(RELATIVE_PATH SINGLETRACK_CONTENT_FROM_PYTHON_MODULE
     /prefix/${SINGLETRACK_INSTALL_PYTHON_DIR}/singletrack /prefix/${SINGLETRACK_INSTALL_CONTENT_DIR})

add_subdirectory(sim)
add_subdirectory(tools)
add_subdirectory(content)
add_subdirectory(render)
if(SINGLETRACK_PYTHON)
  # The modules link the sim and render libraries into shared objects: position-independent
  # code.
  set_target_properties(singletrack_sim singletrack_input singletrack_render
                        PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_subdirectory(python)
endif()

include(cmake/Install.cmake)

if(SINGLETRACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(SINGLETRACK_UNITY_BUILD)
  foreach(library singletrack_sim singletrack_input singletrack_render singletrack_tools
                  singletrack_generators)
    set_target_properties(${library} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 12)
  endforeach()
  # The test binaries, the player and the model generator too (eight sources a unit): measured
  # on 2026-12-21, their sources spent most of their compile on the same GoogleTest, sim and
  # ImGui headers again (unit_tests 96 s -> 44 s of compile in the release build).
  foreach(program unit_tests input_tests cli_tests content_tests reliability_tests singletrack
                  make_models)
    if(TARGET ${program})
      set_target_properties(${program} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    endif()
  endforeach()
endif()
