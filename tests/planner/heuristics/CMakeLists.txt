fleetplan_add_test(heuristics_test
  SOURCES heuristics_test.cc landmarks_test.cc landmarks_rhw_test.cc bucket_queue_test.cc
    exploration_test.cc
  LIBS fleetplan_heuristics)
