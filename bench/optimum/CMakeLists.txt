# bench_optimum: the allocation policies against the clairvoyant optimum of mean completion on
# small instances (README.md beside this file). fleetplan_optimum is the exact branch and bound
# and the small random instances, which the tests use too.
add_library(fleetplan_optimum
  optimum.cc
  optimum_bounds.cc
  optimum_heuristics.cc
  optimum_model.cc
  small_instances.cc
)
target_include_directories(fleetplan_optimum PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fleetplan_optimum PUBLIC fleetplan_sim PRIVATE fleetplan_warnings)

add_executable(bench_optimum bench_optimum.cc)
target_link_libraries(bench_optimum PRIVATE fleetplan_optimum Boost::program_options
                      spdlog::spdlog fleetplan_warnings)
