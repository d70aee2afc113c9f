fleetplan_add_test(test_planner_core
  SOURCES errors_test.cc lifted_task_test.cc
  LIBS fleetplan_planner_core)
