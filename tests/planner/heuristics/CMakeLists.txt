fleetplan_add_test(heuristics_test
  SOURCES heuristics_test.cc landmarks_test.cc
  LIBS fleetplan_heuristics)
