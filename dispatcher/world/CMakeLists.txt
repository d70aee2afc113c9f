# The world a planning scenario's tasks share, and the execution check (docs/world.md).
add_library(fleetplan_world
  world.cc
  execution_check.cc
)
target_link_libraries(fleetplan_world
  PUBLIC fleetplan_planner_core fleetplan_model fleetplan_sim
  PRIVATE fleetplan_warnings fmt::fmt)
foreach(lib IN ITEMS fleetplan_pddl fleetplan_validate)
  if(TARGET ${lib})
    target_link_libraries(fleetplan_world PUBLIC ${lib})
  endif()
endforeach()
target_link_libraries(fleetplan_dispatcher INTERFACE fleetplan_world)
