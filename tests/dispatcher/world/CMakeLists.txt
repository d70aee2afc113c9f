fleetplan_add_test(world_test
  SOURCES world_test.cc random_worlds_test.cc ${PROJECT_SOURCE_DIR}/bench/world/world_workload.cc
  LIBS fleetplan_world fleetplan_pipeline fleetplan_pddl)
