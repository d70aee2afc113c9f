# fleetplan_pddl: the PDDL front end (X3 grammar -> AST -> semantic pass -> LiftedTask).
# grammar.cc is the only translation unit that instantiates the grammar (slow to compile).
add_library(fleetplan_pddl
  build_context.cc
  build_domain.cc
  build_effects.cc
  build_formula.cc
  build_problem.cc
  build_types.cc
  front_end.cc
  signature.cc
  grammar.cc
  parser.cc
  source_text.cc
  syntax_error.cc
)
target_link_libraries(fleetplan_pddl PUBLIC fleetplan_planner_core Boost::boost
                      PRIVATE fleetplan_warnings)
target_link_libraries(fleetplan_planner INTERFACE fleetplan_pddl)
