# Reliability (issue 6): robot faults as scenario events, fault injection over random
# scenarios, and the bad-input catalogue (every class of bad input through the real CLI).
fleetplan_add_test(reliability_fault_events_test
  SOURCES fault_events_test.cc live_faults_test.cc
  LIBS fleetplan_sim fleetplan_report fleetplan_io fleetplan_live nlohmann_json::nlohmann_json)
fleetplan_add_test(reliability_fault_injection_test
  SOURCES fault_injection_test.cc
  LIBS fleetplan_sim fmt::fmt)
# The catalogue runs the built executable (tests/app/cli_run.h).
fleetplan_add_test(reliability_bad_input_catalogue_test
  SOURCES bad_input_catalogue_test.cc
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(reliability_bad_input_catalogue_test fleetplan)
