# bench_temporal: coverage and makespan of the temporal planner (README.md beside this file).
add_executable(bench_temporal
  bench_temporal.cc
  temporal_results.cc
)
target_link_libraries(bench_temporal PRIVATE
  fleetplan_planner_core Boost::program_options nlohmann_json::nlohmann_json spdlog::spdlog
  fleetplan_warnings)
target_include_directories(bench_temporal PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_temporal PRIVATE
  FLEETPLAN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  FLEETPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(bench_temporal fleetplan)
