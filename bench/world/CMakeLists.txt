# bench_world: random multi-task world scenarios under every policy, each run checked by the
# execution check (docs/world.md). The generator is compiled into the tests too.
add_library(fleetplan_world_workload world_workload.cc)
target_include_directories(fleetplan_world_workload PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fleetplan_world_workload
  PUBLIC fleetplan_world fleetplan_pipeline fleetplan_decompose fleetplan_io fleetplan_sim
  PRIVATE fleetplan_warnings fmt::fmt)

add_executable(bench_world bench_world.cc)
target_compile_definitions(bench_world PRIVATE FLEETPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_world PRIVATE fleetplan_world_workload Boost::program_options
                      nlohmann_json::nlohmann_json spdlog::spdlog fleetplan_warnings)
