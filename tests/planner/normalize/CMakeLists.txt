fleetplan_add_test(normalize_test
  SOURCES normalize_test.cc
  LIBS fleetplan_normalize)
