# End-to-end tests of the `fleetplan` executable (FLEETPLAN_BINARY is its path).
fleetplan_add_test(app_dispatch_test
  SOURCES dispatch_cli_test.cc
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(app_dispatch_test fleetplan)
fleetplan_add_test(app_e2e_test SOURCES e2e_test.cc LIBS nlohmann_json::nlohmann_json)
add_dependencies(app_e2e_test fleetplan)
fleetplan_add_test(app_temporal_test SOURCES temporal_cli_test.cc)
add_dependencies(app_temporal_test fleetplan)
fleetplan_add_test(app_planner_test
  SOURCES planner_cli_test.cc)
add_dependencies(app_planner_test fleetplan)
