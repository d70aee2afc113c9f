# Search: packed states, successor generation, eager/lazy best-first search, named configs.
add_library(fleetplan_search
  axiom_evaluator.cc
  eager_search.cc
  heuristic_set.cc
  lazy_search.cc
  plan_output.cc
  planner_configs.cc
  search_control.cc
  state_model.cc
  state_registry.cc
  successor_generator.cc
)
target_link_libraries(fleetplan_search PUBLIC fleetplan_heuristics fleetplan_planner_core
                      spdlog::spdlog PRIVATE fleetplan_warnings)
target_link_libraries(fleetplan_planner INTERFACE fleetplan_search)
