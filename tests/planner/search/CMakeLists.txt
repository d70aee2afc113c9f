fleetplan_add_test(search_test
  SOURCES state_test.cc search_test.cc open_list_test.cc
  LIBS fleetplan_search)

# Golden plans on real files: needs the parser, grounder and validator.
if(TARGET fleetplan_pddl AND TARGET fleetplan_ground AND TARGET fleetplan_validate)
  fleetplan_add_test(search_golden_test
    SOURCES golden_search_plans_test.cc
    LIBS fleetplan_search fleetplan_ground fleetplan_pddl fleetplan_validate)

  # No configuration calls a task with a known plan unsolvable: the repository's plans and Fast
  # Downward's of ../shared/baselines (skipped when absent), whose reader it shares.
  fleetplan_add_test(search_known_plans_test
    SOURCES known_plans_test.cc ../validate/corpus_check.cc ../validate/plan_mutations.cc
    LIBS fleetplan_search fleetplan_ground fleetplan_pddl fleetplan_validate fleetplan_check)
endif()
