fleetplan_add_test(planner_check_test
  SOURCES semantic_check_test.cc
  LIBS fleetplan_check fleetplan_ground)
