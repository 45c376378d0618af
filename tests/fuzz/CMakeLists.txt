# Fuzz targets (docs/RELIABILITY.md): one per parser. Every build runs each briefly over its seed
# corpus and deterministic mutations of it (ctest label "fuzz"); with SINGLETRACK_FUZZ (the
# "fuzz" preset, clang) they are also built as libFuzzer binaries for tools/fuzz.sh's long runs.
set(fuzz_targets scenario track png_heightmap f32_heightmap vehicle replay mesh input_config)
# Mutations per seed input in the test suite's short run.
set(fuzz_smoke_mutations 150)
foreach(target ${fuzz_targets})
  set(libs singletrack::sim)
  if(target STREQUAL "input_config")
    set(libs singletrack_input)
  endif()
  add_executable(fuzz_smoke_${target} fuzz_${target}.cpp smoke_main.cpp)
  target_include_directories(fuzz_smoke_${target} PRIVATE ${CMAKE_SOURCE_DIR}/render)
  target_link_libraries(fuzz_smoke_${target} PRIVATE ${libs})
  singletrack_warnings(fuzz_smoke_${target})
  add_test(NAME fuzz_smoke.${target}
           COMMAND fuzz_smoke_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                   ${fuzz_smoke_mutations})
  set_tests_properties(fuzz_smoke.${target} PROPERTIES LABELS fuzz)
  if(SINGLETRACK_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_include_directories(fuzz_${target} PRIVATE ${CMAKE_SOURCE_DIR}/render)
    target_link_libraries(fuzz_${target} PRIVATE ${libs})
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
