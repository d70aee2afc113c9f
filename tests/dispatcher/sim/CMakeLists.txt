fleetplan_add_test(dispatcher_sim_test
  SOURCES simulator_test.cc allocation_test.cc random_invariants_test.cc paper_experiments_test.cc
    timed_orderings_test.cc separation_test.cc present_robot_test.cc task_dependencies_test.cc
    engine_parts_test.cc row_selection_test.cc
  LIBS fleetplan_sim fleetplan_report)
