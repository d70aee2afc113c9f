fleetplan_add_test(ground_test
  SOURCES grounder_test.cc grounder_compile_test.cc invariants_test.cc variable_order_test.cc
  LIBS fleetplan_ground)

# Needs the PDDL front end; the test skips itself when ../shared is absent.
if(TARGET fleetplan_pddl)
  fleetplan_add_test(ground_suite_test
    SOURCES suite_test.cc
    LIBS fleetplan_ground fleetplan_pddl)
endif()
