# planner: PDDL front end, normalisation, grounding, search, heuristics, validation.
# One library per folder; fleetplan::planner bundles them for users of the library.

add_library(fleetplan_planner_core
  errors.cc
  lifted_task.cc
)
target_include_directories(fleetplan_planner_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/fleetplan>)
target_link_libraries(fleetplan_planner_core PUBLIC spdlog::spdlog PRIVATE fleetplan_warnings)

add_library(fleetplan_planner INTERFACE)
add_library(fleetplan::planner ALIAS fleetplan_planner)
target_link_libraries(fleetplan_planner INTERFACE fleetplan_planner_core)

# Sub-libraries in dependency order; each folder's CMakeLists defines fleetplan_<folder> and
# links it into fleetplan_planner.
foreach(module IN ITEMS pddl normalize ground validate heuristics search temporal check)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
