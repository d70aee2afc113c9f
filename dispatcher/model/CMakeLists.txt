# dispatcher/model: geometry, road map (Boost.Graph shortest paths), robots, tasks and their
# action graphs (Boost.Graph), scenarios.
add_library(fleetplan_model
  geometry.cc
  road_map.cc
  robot.cc
  task.cc
)
target_include_directories(fleetplan_model PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(fleetplan_model
  PUBLIC Eigen3::Eigen Boost::headers spdlog::spdlog
  PRIVATE fleetplan_warnings)
target_link_libraries(fleetplan_dispatcher INTERFACE fleetplan_model)
