# Heuristics: relaxation heuristics (h^add, h^max, h^FF), LM-cut, landmarks, simple ones.
add_library(fleetplan_heuristics
  landmark_count.cc
  landmark_graph.cc
  landmark_literal_task.cc
  landmark_lookahead.cc
  landmark_rhw.cc
  lm_cut.cc
  relaxation_heuristic.cc
  relaxed_task.cc
  simple_heuristics.cc
)
target_link_libraries(fleetplan_heuristics PUBLIC fleetplan_planner_core fleetplan_ground spdlog::spdlog
                      PRIVATE fleetplan_warnings)
target_link_libraries(fleetplan_planner INTERFACE fleetplan_heuristics)
