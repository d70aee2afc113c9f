# dispatcher/io: the scenario reader (YAML, positioned errors), including scenarios whose tasks
# are given as PDDL (pddl_reader.cc).
add_library(fleetplan_io
  event_reader.cc
  pddl_reader.cc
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
# PDDL tasks: the domain is parsed while reading, and the requests are decompose/'s.
# (fleetplan_decompose is defined after this folder; CMake resolves the name at generation.)
target_link_libraries(fleetplan_io PUBLIC fleetplan_decompose)
if(TARGET fleetplan_pddl)
  target_link_libraries(fleetplan_io PUBLIC fleetplan_pddl)
endif()
target_link_libraries(fleetplan_dispatcher INTERFACE fleetplan_io)
