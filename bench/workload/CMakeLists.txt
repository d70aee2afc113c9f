# bench_workload: the allocation policies on random dynamic workloads (README.md beside this file).
# fleetplan_workload is the generator and the lower bound, which the tests use too.
add_library(fleetplan_workload
  workload.cc
  lower_bound.cc
)
target_include_directories(fleetplan_workload PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fleetplan_workload PUBLIC fleetplan_sim PRIVATE fleetplan_warnings)

add_executable(bench_workload bench_workload.cc tables.cc)
target_link_libraries(bench_workload PRIVATE fleetplan_workload fleetplan_optimum fleetplan_report Boost::program_options
                      nlohmann_json::nlohmann_json Threads::Threads fleetplan_warnings)
