# Grounding by relaxed reachability: LiftedTask -> GroundTask.
add_library(fleetplan_ground
  action_cost.cc
  atom_model.cc
  constant_facts.cc
  grounder.cc
  h2_pruning.cc
  instantiate.cc
  invariants.cc
  join.cc
  mutex_groups.cc
  variable_order.cc
  relaxed_exploration.cc
  relevance.cc
)
target_link_libraries(fleetplan_ground
  PUBLIC fleetplan_normalize fleetplan_planner_core
  PRIVATE Boost::headers spdlog::spdlog fleetplan_warnings)
target_link_libraries(fleetplan_planner INTERFACE fleetplan_ground)
