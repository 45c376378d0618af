# Fuzz targets (docs/RELIABILITY.md): one per parser. Every build runs each briefly over its seed
# corpus and deterministic mutations of it (ctest label "fuzz"); with SINGLETRACK_FUZZ (the
# "fuzz" preset, clang) they are also built as libFuzzer binaries for tools/fuzz.sh's long runs.
set(fuzz_targets scenario track png_heightmap f32_heightmap vehicle replay mesh input_config)
# Mutations per seed input in the test suite's short run; the mesh target fewer: each of its
# inputs goes through two assimp importers, whose OBJ reader allocates a 16 MiB buffer that
# costs 88 ms per input under ASan (the long libFuzzer runs cover it in depth).
set(fuzz_smoke_mutations 150)
set(fuzz_smoke_mutations_mesh 40)
foreach(target ${fuzz_targets})
  set(libs singletrack::sim)
  if(target STREQUAL "input_config")
    set(libs singletrack_input)
  endif()
  add_executable(fuzz_smoke_${target} fuzz_${target}.cpp smoke_main.cpp)
  target_include_directories(fuzz_smoke_${target} PRIVATE ${CMAKE_SOURCE_DIR}/render)
  target_link_libraries(fuzz_smoke_${target} PRIVATE ${libs})
  singletrack_warnings(fuzz_smoke_${target})
  set(mutations ${fuzz_smoke_mutations})
  if(DEFINED fuzz_smoke_mutations_${target})
    set(mutations ${fuzz_smoke_mutations_${target}})
  endif()
  add_test(NAME fuzz_smoke.${target}
           COMMAND fuzz_smoke_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target} ${mutations})
  # Under the sanitizers: the leak that lives inside assimp (tests/fuzz/lsan.supp) is not ours.
  set_tests_properties(fuzz_smoke.${target} PROPERTIES LABELS fuzz ENVIRONMENT
                       "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
  if(SINGLETRACK_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_include_directories(fuzz_${target} PRIVATE ${CMAKE_SOURCE_DIR}/render)
    target_link_libraries(fuzz_${target} PRIVATE ${libs})
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
