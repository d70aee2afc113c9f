fleetplan_add_test(test_deorder
  SOURCES deorder_test.cc
  LIBS fleetplan_decompose)
fleetplan_add_test(decompose_test
  SOURCES golden_task_plans_test.cc task_planner_test.cc
  LIBS fleetplan_decompose fleetplan_io fleetplan_validate fleetplan_pddl)
fleetplan_add_test(decompose_temporal_test
  SOURCES temporal_graph_test.cc
  LIBS fleetplan_decompose fleetplan_temporal)
fleetplan_add_test(decompose_present_test
  SOURCES present_robots_test.cc
  LIBS fleetplan_decompose fleetplan_temporal fleetplan_sim)
