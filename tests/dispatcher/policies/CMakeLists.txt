fleetplan_add_test(dispatcher_policies_test
  SOURCES auction_round_test.cc hungarian_test.cc policy_test.cc
  LIBS fleetplan_policies)
