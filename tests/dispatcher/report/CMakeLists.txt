fleetplan_add_test(dispatcher_report_test
  SOURCES metrics_table_test.cc gantt_svg_test.cc json_report_test.cc event_log_test.cc
  LIBS fleetplan_report)
