# fleetplan_temporal: durative actions as snap actions, temporal plans, validator, planner.
add_library(fleetplan_temporal
  build_temporal.cc
  ground_temporal.cc
  stn.cc
  search_node.cc
  temporal_files.cc
  reschedule.cc
  reschedule_files.cc
  temporal_plan.cc
  temporal_search.cc
  temporal_validator.cc
)
target_link_libraries(fleetplan_temporal
  PUBLIC fleetplan_pddl fleetplan_ground fleetplan_heuristics fleetplan_validate
    fleetplan_planner_core
  PRIVATE spdlog::spdlog yaml-cpp fleetplan_warnings)
target_link_libraries(fleetplan_planner INTERFACE fleetplan_temporal)
