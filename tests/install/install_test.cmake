# ctest InstalledTree.* (cmake -P): install the build to a prefix, move the prefix, and use it
# as an outsider would. Fails (FATAL_ERROR) on the first step that does not hold:
#   1. the installed public headers name no toml++ or Bullet header;
#   2. the moved tree's singletrack-run answers --version and runs a scenario on content that
#      exists only in that tree (found relative to the program, not through the source tree);
#   3. a separate CMake project finds the package (find_package(Singletrack)), compiles every
#      public header and links Singletrack::sim, and its program runs a scenario;
#   4. the moved tree's Python package runs the same scenario (when the module is built).
# Variables: BUILD_DIR, SOURCE_DIR, WORK_DIR, GENERATOR, PYTHON (empty: no Python module).
cmake_minimum_required(VERSION 3.25)

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
  set(step_errors "${err}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(staged ${WORK_DIR}/staged)
set(prefix ${WORK_DIR}/moved)
run_step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${staged})
# Moved after installing: nothing may depend on the prefix it was installed to.
file(RENAME ${staged} ${prefix})

# 1. The public headers.
file(GLOB headers ${prefix}/include/singletrack/*.hpp)
list(LENGTH headers count)
if(count LESS 10)
  message(FATAL_ERROR "only ${count} public headers installed in ${prefix}/include/singletrack")
endif()
set(every_header "// Written by install_test.cmake: every installed public header.\n#pragma once\n")
foreach(header ${headers})
  file(STRINGS ${header} leaks REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](toml\\+\\+|bt|Bullet|LinearMath|BulletDynamics|BulletCollision)")
  if(leaks)
    message(FATAL_ERROR "${header} includes a dependency's header: ${leaks}")
  endif()
  get_filename_component(name ${header} NAME)
  string(APPEND every_header "#include \"singletrack/${name}\"\n")
endforeach()

# 2. The moved tree's program, on content only that tree has.
set(content ${prefix}/share/singletrack)
file(COPY_FILE ${content}/vehicles/bicycle.toml ${content}/vehicles/installed_only_bicycle.toml)
file(WRITE ${WORK_DIR}/ride.toml "track = \"velodrome\"\nvehicle = \"installed_only_bicycle\"\nduration_s = 0.5\n[start]\nspeed_mps = 5.0\n")
run_step("installed singletrack-run --version" ${prefix}/bin/singletrack-run --version)
if(NOT step_output MATCHES "singletrack-run [0-9]+\\.[0-9]+\\.[0-9]+")
  message(FATAL_ERROR "singletrack-run --version printed: ${step_output}")
endif()
run_step("installed singletrack-run on the moved tree's content"
         ${CMAKE_COMMAND} -E env --unset=SINGLETRACK_CONTENT_PATH
         ${prefix}/bin/singletrack-run ${WORK_DIR}/ride.toml --out ${WORK_DIR}/ride.csv)
if(NOT step_output MATCHES "installed_only_bicycle")
  message(FATAL_ERROR "the installed run's summary does not name its vehicle:\n${step_output}")
endif()

# 3. A consumer project.
set(consumer_build ${WORK_DIR}/consumer)
file(MAKE_DIRECTORY ${consumer_build})
file(WRITE ${consumer_build}/every_public_header.hpp "${every_header}")
run_step("configuring the consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/consumer
         -B ${consumer_build} -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
         -DCMAKE_PREFIX_PATH=${prefix})
run_step("building the consumer" ${CMAKE_COMMAND} --build ${consumer_build})
run_step("running the consumer" ${consumer_build}/consumer ${WORK_DIR}/ride.toml)
if(NOT step_output MATCHES "steps 120" OR NOT step_output MATCHES "controller_step 10")
  message(FATAL_ERROR "the consumer printed:\n${step_output}")
endif()

# 4. The moved tree's Python package.
if(PYTHON)
  file(GLOB site ${prefix}/lib/python3/dist-packages)
  # (a file, not -c: CMake would split the code's semicolons into arguments)
  file(WRITE ${WORK_DIR}/ride.py "import sys\nimport singletrack\n"
       "telemetry, summary = singletrack.run(sys.argv[1])\n"
       "print(summary['vehicle'], len(telemetry['t']))\n")
  run_step("the installed Python package" ${CMAKE_COMMAND} -E env
           --unset=SINGLETRACK_CONTENT_PATH PYTHONPATH=${site} ${PYTHON} ${WORK_DIR}/ride.py
           ${WORK_DIR}/ride.toml)
  if(NOT step_output MATCHES "installed_only_bicycle 51")
    message(FATAL_ERROR "the installed Python package printed:\n${step_output}\n${step_errors}")
  endif()
endif()
message(STATUS "installed tree at ${prefix}: headers, program, consumer and Python all hold")
