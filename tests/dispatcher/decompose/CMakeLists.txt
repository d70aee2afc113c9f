fleetplan_add_test(test_deorder
  SOURCES deorder_test.cc
  LIBS fleetplan_decompose)
