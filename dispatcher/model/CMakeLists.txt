# dispatcher/model: geometry (header only), road map (Boost.Graph shortest paths), robots, tasks and their
# action graphs (Boost.Graph), scenarios; the vocabulary of tasks given as PDDL (task_plan.h:
# a plan instance's request and result, the mapping of plan steps to actions).
add_library(fleetplan_model
  road_map.cc
  robot.cc
  task.cc
  task_plan.cc
)
target_include_directories(fleetplan_model PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(fleetplan_model
  PUBLIC Eigen3::Eigen Boost::headers spdlog::spdlog fmt::fmt fleetplan_planner_core
  PRIVATE fleetplan_warnings)
target_link_libraries(fleetplan_dispatcher INTERFACE fleetplan_model)
