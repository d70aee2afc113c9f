# dispatcher/policies: the allocation policy interface and one file per policy, plus the
# round solvers (forward auction, Hungarian method).
add_library(fleetplan_policies
  policy.cc
  auction_round.cc
  hungarian.cc
  auction.cc
  auction_paper.cc
  timed_values.cc
  scaled_auction.cc
  greedy.cc
  optimal_round.cc
)
target_link_libraries(fleetplan_policies PUBLIC fleetplan_model PRIVATE fleetplan_warnings)
target_link_libraries(fleetplan_dispatcher INTERFACE fleetplan_policies)
