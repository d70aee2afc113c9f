# The differential check of the ground task against the lifted semantics (semantic_check.h).
add_library(fleetplan_check
  instances.cc
  semantic_check.cc
)
target_link_libraries(fleetplan_check
  PUBLIC fleetplan_planner_core
  PRIVATE fleetplan_search fleetplan_validate fleetplan_pddl fleetplan_temporal fleetplan_warnings
          spdlog::spdlog Boost::headers)
target_link_libraries(fleetplan_planner INTERFACE fleetplan_check)
