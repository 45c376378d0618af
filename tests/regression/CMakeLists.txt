# The regression suite: every *.toml here is a scenario with its [expect] table, run by ctest as
# one test (regression.<name>, label "regression"). docs/REGRESSION.md: how to add a case.
file(GLOB regression_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.toml)
set(golden_commands)
foreach(case ${regression_cases})
  get_filename_component(name ${case} NAME_WE)
  # A failing case leaves its telemetry and plots (against its golden trace) under
  # build/regression-plots/<name>/.
  add_test(NAME regression.${name}
           COMMAND singletrack-run --check ${case} --plot-dir ${CMAKE_BINARY_DIR}/regression-plots -q)
  set_tests_properties(regression.${name} PROPERTIES LABELS regression)
  file(READ ${case} case_text)
  if(case_text MATCHES "\\[expect\\.golden\\]")
    list(APPEND golden_commands COMMAND singletrack-run --check ${case} --update-golden -q)
  endif()
endforeach()

# Rewrites the golden traces on purpose (after a change that is meant to move them):
#   cmake --build --preset release --target update-golden
add_custom_target(update-golden ${golden_commands}
                  DEPENDS singletrack-run content
                  COMMENT "Rewriting the regression suite's golden traces"
                  VERBATIM)
