fleetplan_add_test(dispatcher_io_test
  SOURCES scenario_reader_test.cc scenario_errors_test.cc task_errors_test.cc scenario_time_test.cc
          event_reader_test.cc
  LIBS fleetplan_io)
# The pddl section: placeholders, planning scenarios (a few plan a task to see the reader's
# problem texts work).
fleetplan_add_test(dispatcher_io_pddl_test
  SOURCES planning_scenario_test.cc placeholders_test.cc placeholder_reader_test.cc
  LIBS fleetplan_io fleetplan_decompose fleetplan_pddl)
