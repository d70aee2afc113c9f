# dispatcher/sim: the discrete-event simulator (and the core live mode shares), metrics and
# invariants.
add_library(fleetplan_sim
  result.cc
  simulator.cc
  engine.cc
  estimates.cc
  row_selection.cc
  execution.cc
  external.cc
  faults.cc
  offers.cc
  rounds.cc
  outcomes.cc
  metrics.cc
  invariants.cc
  separation.cc
  temporal_demands.cc
  replans.cc
  compaction.cc
  engine_snapshot.cc
)
target_link_libraries(fleetplan_sim PUBLIC fleetplan_policies fleetplan_model Boost::serialization
                      PRIVATE fleetplan_warnings)
target_link_libraries(fleetplan_dispatcher INTERFACE fleetplan_sim)
