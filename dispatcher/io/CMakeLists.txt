# dispatcher/io: the scenario reader (YAML, positioned errors), including scenarios whose tasks
# are given as PDDL (pddl_section_reader.cc).
add_library(fleetplan_io
  event_reader.cc
  pddl_section_reader.cc
  placeholders.cc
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
# PDDL tasks: the domain is parsed while reading (the requests are model/task_plan.h's; the
# plan instances, decompose/, are not this folder's business).
# The planner's configuration names check pddl.planner.search.
foreach(lib IN ITEMS fleetplan_pddl fleetplan_search)
  if(TARGET ${lib})
    target_link_libraries(fleetplan_io PUBLIC ${lib})
  endif()
endforeach()
target_link_libraries(fleetplan_dispatcher INTERFACE fleetplan_io)
