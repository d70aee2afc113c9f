fleetplan_add_test(world_test
  SOURCES world_test.cc
  LIBS fleetplan_world fleetplan_decompose fleetplan_io fleetplan_sim fleetplan_pddl)
