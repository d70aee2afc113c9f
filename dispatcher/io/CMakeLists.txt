# dispatcher/io: the scenario reader (YAML, positioned errors).
add_library(fleetplan_io
  scenario_reader.cc
  scenario_time.cc
  task_reader.cc
  yaml_field.cc
)
target_link_libraries(fleetplan_io
  PUBLIC fleetplan_planner_core yaml-cpp fmt::fmt
  PRIVATE fleetplan_warnings)
# The model's implementation (Map, ActionGraph::validate) lives in fleetplan_model.
if(TARGET fleetplan_model)
  target_link_libraries(fleetplan_io PUBLIC fleetplan_model)
endif()
target_link_libraries(fleetplan_dispatcher INTERFACE fleetplan_io)
