# bench_dispatch: scaling of the dispatcher - whole simulations per policy on random fleets,
# and single allocation rounds (forward auction against the Hungarian method).
add_executable(bench_dispatch
  bench_dispatch.cc
  random_fleet.cc
)
target_link_libraries(bench_dispatch PRIVATE fleetplan_sim Boost::program_options spdlog::spdlog
                      fleetplan_warnings)
