# dispatcher/report: metrics table, Gantt SVG, JSON report, JSON-lines event log.
add_library(fleetplan_report
  comparison.cc
  event_log.cc
  gantt_svg.cc
  json_report.cc
  metrics_table.cc
)
target_link_libraries(fleetplan_report
  PUBLIC fleetplan_planner_core nlohmann_json::nlohmann_json fmt::fmt Eigen3::Eigen
  PRIVATE fleetplan_warnings)
# to_string(EventKind / SegmentKind) of sim/result.h lives in fleetplan_sim.
if(TARGET fleetplan_sim)
  target_link_libraries(fleetplan_report PUBLIC fleetplan_sim)
endif()
if(TARGET fleetplan_model)
  target_link_libraries(fleetplan_report PUBLIC fleetplan_model)
endif()
target_link_libraries(fleetplan_dispatcher INTERFACE fleetplan_report)
