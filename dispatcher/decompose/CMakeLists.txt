# dispatcher/decompose: deordering, plan -> action graph, per-task plan instances and their pool.
add_library(fleetplan_decompose
  action_graph_builder.cc
  lifted_types.cc
  deorder.cc
  task_plan_pool.cc
  task_planner.cc
  temporal_graph_builder.cc
  temporal_task_planner.cc
)
target_link_libraries(fleetplan_decompose
  PUBLIC fleetplan_planner_core Boost::headers Threads::Threads
  PRIVATE fleetplan_warnings fmt::fmt spdlog::spdlog)
# The plan instances need the whole planner; the model gives ActionGraph::validate.
foreach(lib IN ITEMS fleetplan_pddl fleetplan_ground fleetplan_search fleetplan_validate
                     fleetplan_temporal fleetplan_model)
  if(TARGET ${lib})
    target_link_libraries(fleetplan_decompose PUBLIC ${lib})
  endif()
endforeach()
target_link_libraries(fleetplan_dispatcher INTERFACE fleetplan_decompose)
