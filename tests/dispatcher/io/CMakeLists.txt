fleetplan_add_test(dispatcher_io_test
  SOURCES scenario_reader_test.cc scenario_errors_test.cc task_errors_test.cc scenario_time_test.cc
  LIBS fleetplan_io)
