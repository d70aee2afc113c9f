# dispatcher: fleet model, allocation policies, simulator, reports, scenario I/O, and the
# `fleetplan` executable (app/). Depends on the planner, never the other way round.

add_library(fleetplan_dispatcher INTERFACE)
add_library(fleetplan::dispatcher ALIAS fleetplan_dispatcher)

foreach(module IN ITEMS model io policies sim world report decompose pipeline live)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

add_subdirectory(app)
