# Tests mirror the source tree: tests/planner/<folder>, tests/dispatcher/<folder>.
include(GoogleTest)

# fleetplan_add_test(NAME SOURCES... LIBS...): one gtest executable, its tests known to ctest.
# Tests find the repository's domains/problems via FLEETPLAN_SOURCE_DIR and the shared data
# (../shared beside the checkout, absent on some machines) via FLEETPLAN_SHARED_DIR.
function(fleetplan_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main fleetplan_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})  # "tests/..." helpers
  target_compile_definitions(${name} PRIVATE
    FLEETPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLEETPLAN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    FLEETPLAN_BINARY="$<TARGET_FILE:fleetplan>")
  # A GTEST_SKIP() shows as skipped in ctest, not as passed.
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()

foreach(dir IN ITEMS planner planner/pddl planner/normalize planner/ground planner/validate
                     planner/heuristics planner/search planner/temporal planner/check dispatcher dispatcher/model dispatcher/io
                     dispatcher/policies dispatcher/sim dispatcher/world dispatcher/report dispatcher/decompose
                     dispatcher/pipeline
                     dispatcher/live fuzz planner/regressions
                     app reliability bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
