fleetplan_add_test(temporal_test
  SOURCES temporal_task_test.cc temporal_validator_test.cc temporal_search_test.cc
    reschedule_test.cc
  LIBS fleetplan_temporal)
