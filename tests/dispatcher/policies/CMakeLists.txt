fleetplan_add_test(dispatcher_policies_test
  SOURCES auction_round_test.cc hungarian_test.cc policy_test.cc timed_values_test.cc
    ${PROJECT_SOURCE_DIR}/bench/dispatch/random_fleet.cc
  LIBS fleetplan_policies)
