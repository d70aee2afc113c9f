# bench_plan: the planning benchmark runner (README.md beside this file).
add_executable(bench_plan
  bench_plan.cc
  results.cc
)
target_link_libraries(bench_plan PRIVATE fleetplan_planner_core Boost::program_options spdlog::spdlog
                      fleetplan_warnings)
target_include_directories(bench_plan PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_plan PRIVATE
  FLEETPLAN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  FLEETPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
