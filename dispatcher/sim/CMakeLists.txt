# dispatcher/sim: the discrete-event simulator, metrics and invariants.
add_library(fleetplan_sim
  result.cc
  simulator.cc
  engine.cc
  rounds.cc
  outcomes.cc
  metrics.cc
  invariants.cc
)
target_link_libraries(fleetplan_sim PUBLIC fleetplan_policies fleetplan_model PRIVATE fleetplan_warnings)
target_link_libraries(fleetplan_dispatcher INTERFACE fleetplan_sim)
