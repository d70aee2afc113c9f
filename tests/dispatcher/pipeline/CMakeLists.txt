fleetplan_add_test(pipeline_test
  SOURCES release_planning_test.cc
  LIBS fleetplan_pipeline fleetplan_pddl)
