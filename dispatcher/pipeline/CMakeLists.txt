# dispatcher/pipeline: where a planning scenario's parts meet - the scenario as read (io), its
# plan instances (decompose), the simulator's task source and replanner (sim) and the world the
# tasks share (world): plan at release, plan again after a failure (release_planner.h).
add_library(fleetplan_pipeline
  release_planner.cc
)
target_link_libraries(fleetplan_pipeline
  PUBLIC fleetplan_decompose fleetplan_io fleetplan_sim fleetplan_world fleetplan_model
  PRIVATE fleetplan_warnings fmt::fmt)
target_link_libraries(fleetplan_dispatcher INTERFACE fleetplan_pipeline)
