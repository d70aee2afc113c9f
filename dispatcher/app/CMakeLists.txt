add_executable(fleetplan
  main.cc
  command.cc
  cmd_check.cc
  cmd_compare.cc
  cmd_demo.cc
  cmd_dispatch.cc
  cmd_ground.cc
  cmd_plan.cc
  cmd_serve.cc
  cmd_run.cc
  cmd_validate.cc
)
target_link_libraries(fleetplan PRIVATE
  fleetplan::planner
  fleetplan::dispatcher
  Boost::program_options
  spdlog::spdlog
  fleetplan_warnings)
# `fleetplan demo` finds the bundled scenarios in the tree it was built from (cmd_demo.cc).
target_compile_definitions(fleetplan PRIVATE FLEETPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
