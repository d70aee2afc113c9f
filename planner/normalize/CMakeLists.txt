# Normalisation: lifted formulas -> conjunctive literals, quantifiers and disjunctions compiled,
# derived predicates stratified.
add_library(fleetplan_normalize
  condition_compiler.cc
  normalize.cc
  normalized_task.cc
  stratify.cc
)
target_link_libraries(fleetplan_normalize PUBLIC fleetplan_planner_core PRIVATE Boost::headers fleetplan_warnings)
target_link_libraries(fleetplan_planner INTERFACE fleetplan_normalize)
