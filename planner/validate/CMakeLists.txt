# The plan validator: IPC plan reader and an executor on the lifted semantics.
add_library(fleetplan_validate
  plan_reader.cc
  formula_evaluator.cc
  formula_printer.cc
  axiom_evaluator.cc
  validator.cc
)
target_link_libraries(fleetplan_validate
  PUBLIC fleetplan_planner_core Boost::headers
  PRIVATE fleetplan_warnings spdlog::spdlog)
target_link_libraries(fleetplan_planner INTERFACE fleetplan_validate)
